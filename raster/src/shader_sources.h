// The shader files of raster/shaders/, embedded into the library at build time by
// cmake/embed_text_files.cmake. Depends on the standard library only.
#pragma once

#include <string>
#include <string_view>

namespace glassbench::raster_detail {

// The text of the embedded shader file `name` (e.g. "sphere.vert"); throws Error if there is none.
std::string_view shader_source(std::string_view name);

}  // namespace glassbench::raster_detail
