// Helpers shared by the glassbench subcommands: loading a scene with a note on stderr about what
// environment loading did, and printing diagnostics. Depends on the scene library and CLI11.
#pragma once

#include <string>

#include "glassbench/environment.h"
#include "glassbench/scene.h"

namespace glassbench::app {

// Prints "glassbench: note: <text>" on stderr.
void note(const std::string& text);

// Loads the environment of a scene and notes on stderr anything it clamped.
Environment load_environment_noted(const Scene& scene);

}  // namespace glassbench::app
