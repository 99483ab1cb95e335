// Fuzz target: read_image on arbitrary bytes (an EXR, PNG, HDR, TIFF or JPEG file by its magic bytes). OIIO is
// not instrumented, so coverage guides only glassbench's side; crashes inside OIIO still show.
// Built once more per format with GLASSBENCH_FUZZ_IMAGE_EXTENSION (".png", ...): every input is then
// given to that format's reader whatever its bytes, so mutations that break the magic still test it,
// each from its own seed corpus (tests/fuzz/CMakeLists.txt).
#include "fuzz_support.h"
#include "glassbench/core/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace glassbench;
#ifdef GLASSBENCH_FUZZ_IMAGE_EXTENSION
    const std::string path = fuzz::write_input(data, size, GLASSBENCH_FUZZ_IMAGE_EXTENSION);
#else
    const std::string path = fuzz::write_input(data, size, fuzz::image_extension(data, size));
#endif
    ReadOptions options;
    options.max_pixels = 1 << 20;  // keeps one input's allocation far below libFuzzer's RSS limit
    fuzz::expect_clean_error([&] {
        const Image img = read_image(path, options);
        if (img.pixels.size() != static_cast<std::size_t>(img.width) * img.height * img.channels.size())
            fuzz::finding("read_image returned an inconsistent image", path);
    });
    return 0;
}
