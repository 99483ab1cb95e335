#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <memory>

#include <png.h>

#include "glassbench/core/error.h"
#include "glassbench/core/memory_budget.h"
#include "image_files.h"

namespace glassbench::image_files {

namespace {

// libpng reports errors through a callback that must not return: it jumps back to read_rows with
// the message kept here. Warnings (an unusual colour profile, say) do not stop reading and are
// not printed: library code never prints.
struct PngErrors {
    std::jmp_buf jump;
    char message[256] = {};
};

void on_error(png_structp png, png_const_charp text) {
    auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::snprintf(errors->message, sizeof errors->message, "%s", text);
    std::longjmp(errors->jump, 1);
}

void on_warning(png_structp, png_const_charp) {}

struct PngFile {
    std::FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngFile() {
        if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        if (file) std::fclose(file);
    }
};

// OIIO turns n-bit values v into floats as v * (1 / (2^n - 1)) in single precision.
template <typename T>
void to_float(const std::vector<unsigned char>& bytes, std::vector<float>& out, float scale) {
    const auto* v = reinterpret_cast<const T*>(bytes.data());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(v[i]) * scale;
}

// Reads the header and, if the file is one read_png takes, the rows; false if it is not.
// No object with a destructor lives in this frame, which a jump from libpng would leave unwound.
bool read_rows(PngFile& f, PngErrors& errors, long long max_pixels, std::uint64_t budget, std::vector<unsigned char>& bytes,
               std::vector<png_bytep>& rows, png_uint_32& width, png_uint_32& height, int& channels, int& depth) {
    if (setjmp(errors.jump)) return false;  // errors.message says why
    png_init_io(f.png, f.file);
    png_read_info(f.png, f.info);
    const int colour = png_get_color_type(f.png, f.info);
    depth = png_get_bit_depth(f.png, f.info);
    // OIIO leaves values as stored whatever the gAMA, sRGB or iCCP chunks say, and so does this.
    if ((colour != PNG_COLOR_TYPE_GRAY && colour != PNG_COLOR_TYPE_RGB) || (depth != 8 && depth != 16) ||
        png_get_valid(f.png, f.info, PNG_INFO_tRNS)) {
        channels = 0;
        return true;
    }
    width = png_get_image_width(f.png, f.info);
    height = png_get_image_height(f.png, f.info);
    channels = colour == PNG_COLOR_TYPE_RGB ? 3 : 1;
    if (static_cast<long long>(width) * height > max_pixels) {
        channels = -1;
        return true;
    }
    // read_png names the budget it exceeds: no exception is thrown in this frame, which libpng jumps to.
    if (static_cast<std::uint64_t>(width) * height > budget / (static_cast<std::uint64_t>(channels) * sizeof(float))) {
        channels = -2;
        return true;
    }
    if (depth == 16) png_set_swap(f.png);  // PNG stores big-endian; this machine reads little-endian
    png_set_interlace_handling(f.png);
    png_read_update_info(f.png, f.info);
    const std::size_t row = png_get_rowbytes(f.png, f.info);
    bytes.assign(row * height, 0);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = bytes.data() + y * row;
    png_read_image(f.png, rows.data());
    png_read_end(f.png, nullptr);
    return true;
}

}  // namespace

bool read_png(const std::string& path, long long max_pixels, oiio_module::DecodedImage& out) {
    PngFile f;
    f.file = std::fopen(path.c_str(), "rb");
    if (!f.file) return false;
    unsigned char signature[8] = {};
    if (std::fread(signature, 1, 8, f.file) != 8 || png_sig_cmp(signature, 0, 8) != 0) return false;
    std::rewind(f.file);
    PngErrors errors;
    f.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
    if (!f.png) return false;
    f.info = png_create_info_struct(f.png);
    if (!f.info) return false;
    std::vector<unsigned char> bytes;
    std::vector<png_bytep> rows;
    png_uint_32 width = 0, height = 0;
    int channels = 0, depth = 0;
    const std::uint64_t budget = memory_budget();
    if (!read_rows(f, errors, max_pixels, budget, bytes, rows, width, height, channels, depth))
        throw InputError(path + ": cannot read pixels (truncated or corrupt file): " + errors.message);
    if (channels == 0) return false;
    if (channels == -2) {
        const int colour = png_get_color_type(f.png, f.info);
        check_decoded_size(path, width, height, colour == PNG_COLOR_TYPE_RGB ? 3 : 1);
    }
    if (channels < 0)
        throw InputError(path + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels exceeds the limit of " + std::to_string(max_pixels) + " pixels");
    out.width = static_cast<int>(width);
    out.height = static_cast<int>(height);
    out.channels = channels == 3 ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"Y"};
    out.pixels.resize(static_cast<std::size_t>(width) * height * channels);
    if (depth == 16)
        to_float<png_uint_16>(bytes, out.pixels, 1.0f / 65535.0f);
    else
        to_float<png_byte>(bytes, out.pixels, 1.0f / 255.0f);
    out.float_format = false;
    out.alpha_channel = -1;
    return true;
}

}  // namespace glassbench::image_files
