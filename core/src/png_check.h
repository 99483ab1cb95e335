// The PNG check read_image makes before OIIO opens a PNG: libpng prints "libpng error: ..." on
// stderr itself for a file it cannot decode, before OIIO sees the failure, so every such file is
// refused here first, with glassbench's one line. Internal to the core library.
#pragma once

#include <string>

namespace glassbench::detail {

// Throws InputError "path: cannot read pixels (truncated or corrupt file): why" unless a file
// that starts with the PNG signature is one libpng decodes without complaint: every chunk inside
// the file with a matching CRC, IHDR first and valid (PNG specification 11.2.2), a palette
// before the data of a palette image, the image data one run of IDAT chunks that inflates to
// exactly the rows the header declares, each starting with a filter type 0-4, and IEND last.
// Files without the signature are left to OIIO, which names the format problem.
void check_png_file(const std::string& path);

}  // namespace glassbench::detail
