// The report page's stylesheet and script (experiments/page/), embedded at build time by
// cmake/embed_text_files.cmake. Depends on the standard library only.
#pragma once

#include <string_view>

namespace glassbench::report_detail {

// The text of the embedded report file `name` ("report.css", "report.js"); throws Error if there is none.
std::string_view report_file(std::string_view name);

}  // namespace glassbench::report_detail
