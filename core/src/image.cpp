#include "glassbench/core/image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <cstring>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <fcntl.h>
#include <unistd.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"
#include "glassbench/core/memory_budget.h"
#include "png_check.h"

namespace OIIO = OIIO_NAMESPACE;
namespace fs = std::filesystem;

namespace glassbench {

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
            throw InputError(path + ": EXR header attribute '" + name + "' declares " + std::to_string(size) +
                             " bytes, more than the " + std::to_string(rest) + " left in the file");
        }
        in.seekg(size, std::ios::cur);
    }
}

}  // namespace

Image read_image(const std::string& path, const ReadOptions& options) {
    check_input_file(path, "an image");
    check_exr_header(path);
    detail::check_png_file(path);
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::string why = OIIO::geterror();
        if (why.empty()) why = "not a readable image";
        throw InputError(path + ": " + why);
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(path + ": image has no pixels");
    if (static_cast<long long>(spec.width) * spec.height > options.max_pixels)
        throw InputError(path + ": image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         " pixels exceeds the limit of " + std::to_string(options.max_pixels) + " pixels");
    check_memory_budget(static_cast<std::uint64_t>(spec.width) * spec.height * spec.nchannels, sizeof(float),
                        path + ": image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                            std::to_string(spec.nchannels) + " channels");
    Image image(spec.width, spec.height, channel_names(spec));
    // The TIFF and JPEG readers report a truncated file as success, with zeros or grey for the
    // missing rows, and leave only an error message: a message is a failure.
    const bool read = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
    const std::string why = in->geterror();
    if (!read || !why.empty()) {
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

// The encoder writes through this proxy into the output's temporary file, so a failed write
// reports the system's reason ("No space left on device") under the output's own name.
class DescriptorOutput : public OIIO::Filesystem::IOProxy {
public:
    DescriptorOutput(const std::string& name, const std::string& tmp)
        : IOProxy(name, Write), m_fd(::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC)) {
        if (m_fd < 0) throw OutputError(name + ": cannot write: " + std::strerror(errno));
    }
    ~DescriptorOutput() override { close(); }
    const char* proxytype() const override { return "glassbench-descriptor"; }
    void close() override {
        if (m_fd >= 0 && ::close(m_fd) != 0 && m_errno == 0) m_errno = errno;
        m_fd = -1;
        m_mode = Closed;
    }
    std::size_t write(const void* buf, std::size_t size) override {
        const std::size_t n = pwrite(buf, size, m_pos);
        m_pos += static_cast<std::int64_t>(n);
        m_end = std::max(m_end, m_pos);
        return n;
    }
    std::size_t pwrite(const void* buf, std::size_t size, std::int64_t offset) override {
        std::size_t done = 0;
        while (done < size && m_fd >= 0) {
            const ssize_t n = ::pwrite(m_fd, static_cast<const char*>(buf) + done, size - done, offset + done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                if (m_errno == 0) m_errno = n < 0 ? errno : ENOSPC;
                break;
            }
            done += static_cast<std::size_t>(n);
        }
        return done;
    }
    std::size_t size() const override { return static_cast<std::size_t>(m_end); }
    // The first failure's reason, or empty.
    std::string failure() const { return m_errno ? std::strerror(m_errno) : ""; }

private:
    int m_fd;
    int m_errno = 0;
    std::int64_t m_end = 0;
};

// Encodes into `tmp` in the format of `format_name`'s extension; names `name` in errors.
void encode(const std::string& name, const std::string& format_name, const std::string& tmp,
            const OIIO::ImageSpec& spec, OIIO::TypeDesc format, const void* data) {
    DescriptorOutput proxy(name, tmp);
    auto out = OIIO::ImageOutput::create(format_name, &proxy);
    if (!out) throw OutputError(name + ": no image writer for this file extension");
    const auto fail = [&](std::string why) {
        if (!proxy.failure().empty()) why = proxy.failure();
        throw OutputError(name + ": cannot write: " + why);
    };
    if (!out->open(format_name, spec) || !out->write_image(format, data)) fail(out->geterror());
    if (!out->close()) fail(out->geterror());
    proxy.close();
    if (!proxy.failure().empty()) fail("");
}

void check_image(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels.empty() ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels.size())
        throw Error(path + ": image to write is empty or inconsistent");
}

void stage_png(OutputBatch& batch, const std::string& path, const Image& image, const PngOptions& options) {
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
    encode(path, "out.png", batch.add(path), spec, OIIO::TypeDesc::UINT8, bytes.data());
}

// The lower-case extension of an image output path; throws OutputError if stage_image cannot write it.
std::string output_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".exr" && ext != ".png" && ext != ".hdr")
        throw OutputError(path + ": unsupported output extension '" + ext + "' (use .exr, .png or .hdr)");
    return ext;
}

}  // namespace

void stage_exr(OutputBatch& batch, const std::string& path, const Image& image) {
    check_image(path, image);
    OIIO::ImageSpec spec(image.width, image.height, image.num_channels(), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels;
    spec.alpha_channel = image.channel_index("A");
    spec.attribute("compression", "zip");
    encode(path, "out.exr", batch.add(path), spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
}

void write_exr(const std::string& path, const Image& image) {
    OutputBatch batch;
    stage_exr(batch, path, image);
    batch.commit();
}

void write_png(const std::string& path, const Image& image, const PngOptions& options) {
    OutputBatch batch;
    stage_png(batch, path, image, options);
    batch.commit();
}

void check_image_output_path(const std::string& path) {
    output_extension(path);
    check_output_path(path);
}

void stage_image(OutputBatch& batch, const std::string& path, const Image& image, const PngOptions& png) {
    const std::string ext = output_extension(path);
    if (ext == ".exr") return stage_exr(batch, path, image);
    if (ext == ".png") return stage_png(batch, path, image, png);
    // .hdr, the only other extension output_extension accepts.
    if (image.num_channels() < 3) throw Error(path + ": HDR output needs three channels");
    const Image rgb = image.select({image.channels[0], image.channels[1], image.channels[2]});
    OIIO::ImageSpec spec(rgb.width, rgb.height, 3, OIIO::TypeDesc::FLOAT);
    encode(path, "out.hdr", batch.add(path), spec, OIIO::TypeDesc::FLOAT, rgb.pixels.data());
}

void write_image(const std::string& path, const Image& image, const PngOptions& png) {
    OutputBatch batch;
    stage_image(batch, path, image, png);
    batch.commit();
}

}  // namespace glassbench
