// Image: a float image with named channels, and reading/writing it (EXR, PNG, JPEG, HDR).
// Files are read as linear float (8/16-bit PNG/JPEG decoded from sRGB unless asked for raw values);
// every write goes through an OutputBatch (atomic_file.h). EXR and plain PNG files are read with
// OpenEXR and libpng; everything else, and every write, goes through OIIO, loaded on first use
// (oiio_module.h).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace glassbench {

class OutputBatch;

// Interleaved float pixels; row 0 is the top row of the written file.
struct Image {
    int width = 0;                      // pixels
    int height = 0;                     // pixels
    std::vector<std::string> channels;  // channel names, e.g. {"R","G","B"} or {"R","G","B","A","coverage"}
    std::vector<float> pixels;          // width*height*channels.size() values, row-major from the top
    // Text metadata, written into EXR headers as "glassbench:<key>" string attributes and read back
    // from them (provenance.h); other formats drop it.
    std::vector<std::pair<std::string, std::string>> attributes;

    Image() = default;
    Image(int w, int h, std::vector<std::string> names);

    int num_channels() const { return static_cast<int>(channels.size()); }
    std::size_t index(int x, int y, int c) const {
        return (static_cast<std::size_t>(y) * width + x) * channels.size() + c;
    }
    float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
    float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }
    // Index of the named channel, or -1.
    int channel_index(const std::string& name) const;
    // A new image holding only the named channels, in that order; throws InputError if one is missing.
    Image select(const std::vector<std::string>& names) const;
};

// How integer-valued files (PNG, JPEG, 8/16-bit TIFF) are turned into floats.
enum class Decode {
    srgb_to_linear,  // colour images: the sRGB transfer curve is undone (float files are kept linear)
    raw,             // data images such as normal maps: value/max, no curve
};

struct ReadOptions {
    Decode decode = Decode::srgb_to_linear;  // see Decode
    long long max_pixels = 1LL << 28;        // larger images are rejected as bad input (memory guard)
};

struct ImageFile {
    Image image;
    bool float_format = false;  // stored as half/float (kept linear), not as integers
};

// Reads any image OIIO can read. Throws InputError naming the path for a missing, unreadable,
// truncated, corrupt or oversized file.
ImageFile read_image_file(const std::string& path, const ReadOptions& options = {});

// read_image_file's image.
Image read_image(const std::string& path, const ReadOptions& options = {});

// Counts NaN and infinite values in the image.
std::size_t count_nonfinite(const Image& image);

// How an OpenEXR output is encoded (docs/cli.md, "Image outputs").
struct ExrOptions {
    bool half = false;                // 16-bit half floats instead of 32-bit floats (3 significant digits)
    std::string compression = "zip";  // one of exr_compression_names()
    bool main_layer_only = false;     // drop every channel in a named layer ("order0.R"), keep R, G, B, coverage, ...
};

// The OpenEXR compressions an output may use: none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa,
// dwab (pxr24, b44, b44a, dwaa and dwab are lossy).
const std::vector<std::string>& exr_compression_names();

// Writes a linear OpenEXR with the image's channel names.
void write_exr(const std::string& path, const Image& image, const ExrOptions& options = {});

// The display curves of 8-bit outputs, applied after the exposure gain (docs/cli.md, "Image outputs").
enum class ToneMap {
    clip,  // min(max(v, 0), 1)
    aces,  // the ACES filmic fit of Narkowicz (2015): v(2.51v + 0.03) / (v(2.43v + 0.59) + 0.14), clipped to [0, 1]
};

// "clip", "aces", in ToneMap order.
const std::vector<std::string>& tone_map_names();
// The curve named `name`; throws InputError naming `what` and the valid names otherwise.
ToneMap tone_map_by_name(const std::string& what, const std::string& name);

// The display value in [0, 1] (still linear, before the sRGB encoding) of linear value v times
// 2^exposure through `curve`; NaN and infinities give 0. The one tone map of every 8-bit output
// (PNG, JPEG, compare's sheet).
float tone_map(float v, float exposure, ToneMap curve);

// How 8-bit outputs (PNG, JPEG) turn linear values into bytes.
struct PngOptions {
    float exposure = 0.0f;          // stops: pixel values are multiplied by 2^exposure before the curve
    bool srgb = true;               // encode with the sRGB transfer curve (false: linear values are clamped as is)
    ToneMap tonemap = ToneMap::clip;  // the display curve
};

// Writes an 8-bit RGB(A) PNG of the first three channels (plus "A" if present), tone-mapped by
// exposure and curve and encoded to sRGB.
void write_png(const std::string& path, const Image& image, const PngOptions& options = {});

// Chooses the writer by extension: .exr (exr options), .png and .jpg/.jpeg (png options; JPEG
// drops "A"), .hdr (RGB only); a `format` (image_output_extension) names it whatever the path.
void write_image(const std::string& path, const Image& image, const PngOptions& png = {}, const ExrOptions& exr = {},
                 const std::string& format = "");

// As write_exr, but encoded into a temporary of `batch`: the file appears at batch.commit().
void stage_exr(OutputBatch& batch, const std::string& path, const Image& image, const ExrOptions& options = {});

// As write_image, but encoded into a temporary of `batch`: the file appears at batch.commit().
void stage_image(OutputBatch& batch, const std::string& path, const Image& image, const PngOptions& png = {},
                 const ExrOptions& exr = {}, const std::string& format = "");

// The encodings an image output may name (--format): exr, png, jpg, jpeg, hdr.
const std::vector<std::string>& image_format_names();

// The lower-case extension write_image chooses the writer by: .exr, .png, .jpg, .jpeg or .hdr;
// throws OutputError naming the path for any other. A non-empty `format` (one of
// image_format_names, else Error) decides instead, and lets `path` be "-" (standard output): an
// image reaches stdout only when its encoding is named.
std::string image_output_extension(const std::string& path, const std::string& format = "");

// Throws OutputError unless write_image could write `path`: a supported extension and
// check_output_path(). Call for every output before any work, so no run writes some outputs and fails.
void check_image_output_path(const std::string& path, const std::string& format = "");
// The same for write_exr and stage_exr, which write OpenEXR under any name.
void check_exr_output_path(const std::string& path);

// sRGB transfer functions (IEC 61966-2-1), exact piecewise form.
float srgb_to_linear(float v);
float linear_to_srgb(float v);

}  // namespace glassbench
