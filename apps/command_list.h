// The subcommands of glassbench in the order --help lists them, each with its one-line description,
// shared by the two programs: glassbench runs the commands that need neither a renderer nor the
// experiments (check, compare) and hands every other command to glassbench-full, which holds them
// all (docs/cli.md, start-up time). Depends on the standard library only.
#pragma once

#include <string>
#include <vector>

namespace glassbench::app {

struct CommandInfo {
    const char* name;
    const char* description;
    bool in_front;  // run by glassbench itself, without loading the renderers
};

const std::vector<CommandInfo>& command_list();

// The description of the named command; throws Error for a name not in command_list().
const char* command_description(const std::string& name);

}  // namespace glassbench::app
