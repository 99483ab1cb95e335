// The progress bar every command shows on a terminal. Kept apart from app_common so that the
// front program (glassbench: check and compare, without the scene library) links it too.
// Depends on fmt only.
#pragma once

#include <functional>
#include <string>

namespace glassbench::app {

// A progress bar "label [####    ] 42%" on stderr, redrawn in place, if stderr is a terminal;
// otherwise (and with --quiet) an empty function: no progress output in logs and pipes.
std::function<void(int done, int total)> progress_bar(const std::string& label);

}  // namespace glassbench::app
