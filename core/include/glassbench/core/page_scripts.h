// Scripts every HTML page of glassbench shares (core/page/), embedded at build time by
// cmake/embed_text_files.cmake: page_data.js decodes the base64 and RGBE data the pages embed.
// Depends on the standard library only.
#pragma once

#include <string_view>

namespace glassbench {

// The text of the shared page script `name` (e.g. "page_data.js"); throws Error if there is none.
std::string_view page_script(std::string_view name);

}  // namespace glassbench
