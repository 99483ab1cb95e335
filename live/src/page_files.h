// The page's template, stylesheet and script (live/page/), embedded at build time by
// cmake/embed_text_files.cmake. Depends on the standard library only.
#pragma once

#include <string>
#include <string_view>

namespace glassbench::live_detail {

// The text of the embedded page file `name` (e.g. "live.js"); throws Error if there is none.
std::string_view page_file(std::string_view name);

}  // namespace glassbench::live_detail
