#include "fuzz_support.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace glassbench::fuzz {

std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension) {
    static const std::string stem =
        (std::filesystem::temp_directory_path() / ("glassbench-fuzz-" + std::to_string(getpid()))).string();
    const std::string path = stem + extension;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) finding("cannot write the scratch input", path);
    return path;
}

std::string image_extension(const std::uint8_t* data, std::size_t size) {
    const auto starts = [&](const char* magic, std::size_t n) { return size >= n && std::memcmp(data, magic, n) == 0; };
    if (starts("\x89PNG", 4)) return ".png";
    if (starts("#?", 2)) return ".hdr";
    if (starts("II*\0", 4) || starts("MM\0*", 4)) return ".tif";
    if (starts("\xff\xd8\xff", 3)) return ".jpg";
    return ".exr";  // OpenEXR's magic is 76 2f 31 01; everything else is given to the EXR reader too
}

void finding(const std::string& what, const std::string& detail) {
    std::fprintf(stderr, "fuzz finding: %s: %s\n", what.c_str(), detail.c_str());
    std::abort();
}

}  // namespace glassbench::fuzz
