#include "glassbench/core/image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"

namespace OIIO = OIIO_NAMESPACE;
namespace fs = std::filesystem;

namespace glassbench {

namespace {
const std::string kAttributePrefix = "glassbench:";  // EXR header attributes holding Image::attributes
}  // namespace

Image::Image(int w, int h, std::vector<std::string> names)
    : width(w), height(h), channels(std::move(names)),
      pixels(static_cast<std::size_t>(w) * h * channels.size(), 0.0f) {}

int Image::channel_index(const std::string& name) const {
    const auto it = std::find(channels.begin(), channels.end(), name);
    return it == channels.end() ? -1 : static_cast<int>(it - channels.begin());
}

Image Image::select(const std::vector<std::string>& names) const {
    std::vector<int> src;
    for (const auto& n : names) {
        const int c = channel_index(n);
        if (c < 0) throw InputError("image has no channel '" + n + "'");
        src.push_back(c);
    }
    Image out(width, height, names);
    const std::size_t count = static_cast<std::size_t>(width) * height;
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t k = 0; k < src.size(); ++k)
            out.pixels[p * names.size() + k] = pixels[p * channels.size() + src[k]];
    return out;
}

float srgb_to_linear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {

std::vector<std::string> channel_names(const OIIO::ImageSpec& spec) {
    std::vector<std::string> names;
    for (int c = 0; c < spec.nchannels; ++c) {
        std::string n = c < static_cast<int>(spec.channelnames.size()) ? spec.channelnames[c] : "";
        if (n.empty()) n = "C" + std::to_string(c);
        names.push_back(n);
    }
    return names;
}

void check_readable(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": file does not exist");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not an image");
    if (fs::file_size(path, ec) == 0) throw InputError(path + ": file is empty");
}

// OpenEXR 3.1 allocates and clears an attribute's declared size before reading it, so a few bytes
// declaring a 2 GB string cost gigabytes and seconds (found by fuzz_image_reader). An attribute
// (name, type, int32 little-endian size, value: OpenEXR file layout, "Header Attributes") can never
// be larger than the rest of the file, so such a header is refused before OpenEXR sees it.
void check_exr_header(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char head[8] = {};
    if (!in.read(reinterpret_cast<char*>(head), 8) || head[0] != 0x76 || head[1] != 0x2f || head[2] != 0x31 ||
        head[3] != 0x01)
        return;
    const bool multipart = head[5] & 0x10;
    const auto file_size = static_cast<long long>(fs::file_size(path));
    const auto read_name = [&](std::string& name) {
        name.clear();
        for (char c; in.get(c) && c != '\0' && name.size() < 256;) name.push_back(c);
        return static_cast<bool>(in);
    };
    std::string name, type;
    for (bool header_empty = true; read_name(name);) {
        if (name.empty()) {
            if (!multipart || header_empty) return;
            header_empty = true;
            continue;
        }
        header_empty = false;
        unsigned char size_bytes[4] = {};
        if (!read_name(type) || !in.read(reinterpret_cast<char*>(size_bytes), 4)) return;
        const std::int32_t size = static_cast<std::int32_t>(size_bytes[0] | size_bytes[1] << 8 | size_bytes[2] << 16 |
                                                            static_cast<std::uint32_t>(size_bytes[3]) << 24);
        const long long rest = file_size - static_cast<long long>(in.tellg());
        if (size < 0 || size > rest) {
            // The name is file bytes: keep the message one printable line.
            std::replace_if(name.begin(), name.end(), [](char c) { return c < 0x20 || c > 0x7e; }, '?');
            throw InputError(path + ": EXR header attribute '" + name + "' declares " + std::to_string(size) +
                             " bytes, more than the " + std::to_string(rest) + " left in the file");
        }
        in.seekg(size, std::ios::cur);
    }
}

// CRC-32 of PNG chunks (ISO 3309 polynomial, PNG specification section 5.5).
std::uint32_t png_crc(const unsigned char* data, std::size_t size) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

std::uint32_t big_endian(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// libpng reports a truncated or corrupt file by printing "libpng error: ..." on stderr itself
// before OIIO sees the failure, so such files are refused here first: every chunk must lie inside
// the file with a matching CRC, and the last must be IEND. Files without the PNG signature are
// left to OIIO, which names the format problem.
void check_png_structure(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    static const char signature[] = "\x89PNG\r\n\x1a\n";
    if (bytes.size() < 8 || bytes.compare(0, 8, signature, 8) != 0) return;
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const auto fail = [&](const std::string& why) {
        throw InputError(path + ": cannot read pixels (truncated or corrupt file): " + why);
    };
    std::size_t at = 8;
    std::string type;
    while (type != "IEND") {
        if (bytes.size() - at < 12) fail(fmt::format("the file ends inside a chunk header at byte {}", at));
        const std::size_t length = big_endian(b + at);
        type = bytes.substr(at + 4, 4);
        if (length > bytes.size() - at - 12)
            fail(fmt::format("PNG chunk at byte {} needs {} bytes, the file ends {} bytes later", at, length + 12, bytes.size() - at));
        if (png_crc(b + at + 4, length + 4) != big_endian(b + at + 8 + length))
            fail(fmt::format("PNG chunk at byte {} has a wrong CRC", at));
        at += length + 12;
    }
}

}  // namespace

Image read_image(const std::string& path, const ReadOptions& options) {
    check_readable(path);
    check_exr_header(path);
    check_png_structure(path);
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::string why = OIIO::geterror();
        if (why.empty()) why = "not a readable image";
        std::replace(why.begin(), why.end(), '\n', ' ');
        throw InputError(path + ": " + why);
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(path + ": image has no pixels");
    if (static_cast<long long>(spec.width) * spec.height > options.max_pixels)
        throw InputError(path + ": image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         " pixels exceeds the limit of " + std::to_string(options.max_pixels) + " pixels");
    Image image(spec.width, spec.height, channel_names(spec));
    for (const OIIO::ParamValue& p : spec.extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING && OIIO::Strutil::starts_with(p.name().string(), kAttributePrefix))
            image.attributes.emplace_back(p.name().string().substr(kAttributePrefix.size()), p.get_string());
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        std::string why = in->geterror();
        std::replace(why.begin(), why.end(), '\n', ' ');
        throw InputError(path + ": cannot read pixels (truncated or corrupt file): " + why);
    }
    const bool integer_format = !spec.format.is_floating_point();
    if (integer_format && options.decode == Decode::srgb_to_linear) {
        const int alpha = spec.alpha_channel;
        const int nc = spec.nchannels;
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            if (static_cast<int>(i % nc) != alpha) image.pixels[i] = srgb_to_linear(image.pixels[i]);
    }
    return image;
}

std::size_t count_nonfinite(const Image& image) {
    return static_cast<std::size_t>(std::count_if(image.pixels.begin(), image.pixels.end(),
                                                  [](float v) { return !std::isfinite(v); }));
}

namespace {

void write_with_oiio(const std::string& path, const std::string& tmp, const OIIO::ImageSpec& spec,
                     OIIO::TypeDesc format, const void* data) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw OutputError(path + ": no image writer for this file extension");
    if (!out->open(tmp, spec)) throw OutputError(path + ": " + out->geterror());
    if (!out->write_image(format, data)) throw OutputError(path + ": " + out->geterror());
    if (!out->close()) throw OutputError(path + ": " + out->geterror());
}

void check_image(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels.empty() ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels.size())
        throw Error(path + ": image to write is empty or inconsistent");
}

}  // namespace

void write_exr(const std::string& path, const Image& image) {
    check_image(path, image);
    OIIO::ImageSpec spec(image.width, image.height, image.num_channels(), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels;
    spec.alpha_channel = image.channel_index("A");
    spec.attribute("compression", "zip");
    for (const auto& [key, value] : image.attributes) spec.attribute(kAttributePrefix + key, value);
    write_atomically(path, [&](const std::string& tmp) {
        write_with_oiio(path, tmp, spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
    });
}

void write_png(const std::string& path, const Image& image, const PngOptions& options) {
    check_image(path, image);
    if (image.num_channels() < 3) throw Error(path + ": PNG output needs at least three channels");
    const int alpha = image.channel_index("A");
    const int nc = alpha >= 0 ? 4 : 3;
    const float gain = std::exp2(options.exposure);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(image.width) * image.height * nc);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < nc; ++c) {
                float v = image.at(x, y, c == 3 ? alpha : c);
                if (c < 3) {
                    v = std::isfinite(v) ? std::clamp(v * gain, 0.0f, 1.0f) : 0.0f;
                    if (options.srgb) v = linear_to_srgb(v);
                }
                v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
                bytes[(static_cast<std::size_t>(y) * image.width + x) * nc + c] =
                    static_cast<unsigned char>(std::lround(v * 255.0f));
            }
    OIIO::ImageSpec spec(image.width, image.height, nc, OIIO::TypeDesc::UINT8);
    if (alpha >= 0) spec.alpha_channel = 3;
    spec.attribute("oiio:ColorSpace", options.srgb ? "sRGB" : "Linear");
    write_atomically(path, [&](const std::string& tmp) {
        write_with_oiio(path, tmp, spec, OIIO::TypeDesc::UINT8, bytes.data());
    });
}

namespace {

// The lower-case extension of an image output path; throws OutputError if write_image cannot write it.
std::string output_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".exr" && ext != ".png" && ext != ".hdr")
        throw OutputError(path + ": unsupported output extension '" + ext + "' (use .exr, .png or .hdr)");
    return ext;
}

}  // namespace

void check_image_output_path(const std::string& path) {
    output_extension(path);
    check_output_path(path);
}

void write_image(const std::string& path, const Image& image, const PngOptions& png) {
    const std::string ext = output_extension(path);
    if (ext == ".exr") return write_exr(path, image);
    if (ext == ".png") return write_png(path, image, png);
    // .hdr, the only other extension output_extension accepts.
    if (image.num_channels() < 3) throw Error(path + ": HDR output needs three channels");
    const Image rgb = image.select({image.channels[0], image.channels[1], image.channels[2]});
    OIIO::ImageSpec spec(rgb.width, rgb.height, 3, OIIO::TypeDesc::FLOAT);
    write_atomically(path, [&](const std::string& tmp) {
        write_with_oiio(path, tmp, spec, OIIO::TypeDesc::FLOAT, rgb.pixels.data());
    });
}

}  // namespace glassbench
