#include "app_common.h"

#include <fmt/format.h>

namespace glassbench::app {

void note(const std::string& text) { fmt::print(stderr, "glassbench: note: {}\n", text); }

Environment load_environment_noted(const Scene& scene) {
    Environment env = Environment::load(scene);
    const auto& r = env.report();
    if (r.clamped_negative > 0)
        note(fmt::format("environment: {} negative texel value(s) (down to {}) clamped to 0", r.clamped_negative, r.min_value));
    return env;
}

}  // namespace glassbench::app
