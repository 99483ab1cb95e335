#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <thread>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfTileDescription.h>
#include <OpenEXR/ImfThreading.h>

#include "glassbench/core/error.h"
#include "glassbench/core/memory_budget.h"
#include "image_files.h"

namespace glassbench::image_files {

namespace {

bool has_exr_magic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char head[4] = {};
    return in.read(reinterpret_cast<char*>(head), 4) && head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 &&
           head[3] == 0x01;
}

// OIIO puts the channels of each layer (the name before the last '.') in the order R, G, B, Y, A,
// then the rest in the file's (sorted) order, unlayered channels first. Its list of such names is
// longer and partly case-blind ("b", "red", "Z", "depth", ...), so only names seen to keep their
// place are taken: R, G, B, Y, A and lower-case words of two or more characters outside that list.
int rank_in_layer(const std::string& base) {
    static const char* const first[] = {"R", "G", "B", "Y", "A"};
    for (int k = 0; k < 5; ++k)
        if (base == first[k]) return k;
    return 5;
}

bool ordinary_word(const std::string& s) {
    static const char* const special[] = {"red", "green", "blue", "alpha", "real", "imag", "depth", "zback"};
    if (s.size() < 2 || !(s[0] >= 'a' && s[0] <= 'z')) return false;
    for (char c : s)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return std::none_of(std::begin(special), std::end(special), [&](const char* w) { return s == w; });
}

struct Channel {
    std::string name, layer;
    int rank;
};

// The channels in OIIO's order, or an empty list if one of them is not taken (see rank_in_layer).
std::vector<Channel> oiio_order(const Imf::ChannelList& list) {
    std::vector<Channel> channels;
    std::vector<std::string> layers{""};
    for (auto it = list.begin(); it != list.end(); ++it) {
        const std::string name = it.name();
        const auto dot = name.rfind('.');
        const std::string layer = dot == std::string::npos ? "" : name.substr(0, dot);
        const std::string base = dot == std::string::npos ? name : name.substr(dot + 1);
        const bool layer_ok = layer.empty() || ordinary_word(layer);
        if (!layer_ok || (rank_in_layer(base) == 5 && !ordinary_word(base))) return {};
        if (it.channel().type == Imf::UINT || it.channel().xSampling != 1 || it.channel().ySampling != 1) return {};
        if (std::find(layers.begin(), layers.end(), layer) == layers.end()) layers.push_back(layer);
        channels.push_back({name, layer, rank_in_layer(base)});
    }
    const auto layer_index = [&](const Channel& c) { return std::find(layers.begin(), layers.end(), c.layer) - layers.begin(); };
    std::stable_sort(channels.begin(), channels.end(), [&](const Channel& a, const Channel& b) {
        const auto la = layer_index(a), lb = layer_index(b);
        return la != lb ? la < lb : a.rank < b.rank;
    });
    return channels;
}

std::string one_line(std::string why) {
    std::replace(why.begin(), why.end(), '\n', ' ');
    return why;
}

// OIIO's wording of OpenEXR's failures, so that messages do not depend on which reader ran.
std::unique_ptr<Imf::InputFile> open_exr(const std::string& path, int threads) {
    try {
        return std::make_unique<Imf::InputFile>(path.c_str(), threads);
    } catch (const std::exception& e) {
        throw InputError(path + ": OpenEXR exception: " + one_line(e.what()));
    }
}

// Files of this many pixels or more decompress their chunks on every core.
constexpr long long kThreadedPixels = 1LL << 18;

// Sizes OpenEXR's global thread pool to the cores, once; returns its size.
int pool_threads() {
    static const int threads = [] {
        const int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        Imf::setGlobalThreadCount(n);
        return n;
    }();
    return threads;
}

// The encoded sizes of OpenEXR's fixed-size attribute types (OpenEXR file layout, "Attribute
// Types"). OpenEXR reads these fields whatever size the attribute declares.
std::uint32_t fixed_size(const std::string& type) {
    static const std::pair<const char*, std::uint32_t> sizes[] = {
        {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1}, {"deepImageState", 1}, {"double", 8},
        {"envmap", 1}, {"float", 4}, {"int", 4}, {"keycode", 28}, {"lineOrder", 1}, {"m33f", 36}, {"m33d", 72},
        {"m44f", 64}, {"m44d", 128}, {"rational", 8}, {"tiledesc", 9}, {"timecode", 8}, {"v2i", 8}, {"v2f", 8},
        {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}};
    for (const auto& [name, size] : sizes)
        if (type == name) return size;
    return 0;
}

std::uint32_t little_endian(const unsigned char* b) {
    return b[0] | b[1] << 8 | b[2] << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

// Whether a value's encoding ends exactly at its declared size, for the types OpenEXR parses by
// their own structure rather than by the size: a channel list (entries of a name and 16 bytes,
// ended by an empty name), a preview (width, height, then 4 bytes a pixel), a string vector
// (length-prefixed strings). Any other type is read by its size.
bool value_fits(const std::string& type, const std::string& v) {
    if (type == "chlist") {
        std::size_t at = 0;
        for (;;) {
            const std::size_t end = v.find('\0', at);
            if (end == std::string::npos || end - at > 255) return false;
            if (end == at) return end + 1 == v.size();
            at = end + 1 + 16;
            if (at > v.size()) return false;
        }
    }
    if (type == "preview") {
        if (v.size() < 8 || (v.size() - 8) % 4 != 0) return false;
        const auto* b = reinterpret_cast<const unsigned char*>(v.data());
        // The pixel count fits in 64 bits (two 32-bit factors); 4 times it need not, so compare counts.
        return std::uint64_t{little_endian(b)} * little_endian(b + 4) == (v.size() - 8) / 4;
    }
    if (type == "stringvector") {
        for (std::size_t at = 0; at < v.size();) {
            if (v.size() - at < 4) return false;
            const std::uint64_t length = little_endian(reinterpret_cast<const unsigned char*>(v.data()) + at);
            at += 4;
            if (length > v.size() - at) return false;
            at += static_cast<std::size_t>(length);
        }
    }
    return true;
}

// Every attribute a header declares must be what OpenEXR will read. OpenEXR allocates a value at
// the size it reads before reading it, and parses fixed-size types and channel lists by their own
// structure whatever size they declare, so one attribute that lies desynchronises the rest: a
// file of a few hundred bytes then costs gigabytes before it fails (found by fuzz_normal_map).
// Headers are attribute lists (name, type name, 32-bit little-endian size, value) ended by an
// empty name; a multi-part file holds one per part, ended by an empty header. Throws InputError.
void check_header_sizes(const std::string& path, std::ifstream& in, std::uint64_t file_size, int version) {
    constexpr int kLongNames = 0x400, kMultiPart = 0x1000;  // version flags (OpenEXR file layout, "Version Field")
    const auto fail = [&](const std::string& why) { throw InputError(path + ": OpenEXR header: " + why); };
    // Without the long-names flag OpenEXR reads at most 31 characters of a name and takes what
    // follows for the type and the size, so a longer name is refused here rather than misread.
    const std::size_t longest = version & kLongNames ? 255 : 31;
    const auto name = [&]() {
        std::string text;
        if (!std::getline(in, text, '\0')) fail("an attribute name or type runs past the end of the file");
        if (text.size() > longest) fail("an attribute name or type is longer than " + std::to_string(longest) + " characters");
        return text;
    };
    for (int part = 0;; ++part) {
        std::string attribute = name();
        if (attribute.empty()) {
            if (part == 0 || !(version & kMultiPart)) fail("a header holds no attribute");
            return;  // the empty header ending a multi-part file's list
        }
        for (; !attribute.empty(); attribute = name()) {
            const std::string type = name();
            unsigned char size_bytes[4];
            if (!in.read(reinterpret_cast<char*>(size_bytes), 4)) fail("attribute " + attribute + " has no size");
            const std::uint64_t size = little_endian(size_bytes);
            const std::uint64_t left = file_size - static_cast<std::uint64_t>(in.tellg());
            if (size > left)
                fail("attribute " + attribute + " declares " + std::to_string(size) + " bytes, the file holds " +
                     std::to_string(left) + " more");
            const std::uint32_t fixed = fixed_size(type);
            if (fixed != 0 && size != fixed)
                fail("attribute " + attribute + " of type " + type + " declares " + std::to_string(size) + " bytes, the type has " +
                     std::to_string(fixed));
            std::string value(static_cast<std::size_t>(size), '\0');
            in.read(value.data(), static_cast<std::streamsize>(size));
            if (!value_fits(type, value)) fail("attribute " + attribute + " of type " + type + " does not fill its " + std::to_string(size) + " bytes");
        }
        if (!(version & kMultiPart)) return;
    }
}

// What the first part's header declares, read from the header alone after check_header_sizes:
// its data window, and the bytes OpenEXR holds per chunk buffer as it decodes (Imf::InputFile
// allocates its buffers as it opens, sized by the header, whatever the file holds).
struct DeclaredLayout {
    Imath::Box2i window;
    int channels = 0;
    std::uint64_t chunk_bytes = 0;  // one chunk, uncompressed: its rows (or tile) times the pixel's bytes
    std::string chunk;              // what a chunk is, for messages ("16-row chunk 4096 pixels wide", "64x64 tile")
};

// Scan lines per chunk by compression (OpenEXR file layout, "Scan Line Based Images": NONE, RLE,
// ZIPS 1; ZIP, PXR24 16; PIZ, B44, B44A, DWAA 32; DWAB 256). A value outside the enum counts as
// the largest.
int rows_per_chunk(int compression) {
    static const int rows[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    return compression >= 0 && compression < 10 ? rows[compression] : 256;
}

DeclaredLayout declared_layout(const std::string& path) {
    std::ifstream raw(path, std::ios::binary);
    unsigned char head[8] = {};
    if (!raw.read(reinterpret_cast<char*>(head), 8)) throw InputError(path + ": OpenEXR header: shorter than its magic number and version");
    int version = head[4] | head[5] << 8 | head[6] << 16 | head[7] << 24;
    check_header_sizes(path, raw, std::filesystem::file_size(path), version);
    raw.clear();
    raw.seekg(8);
    Imf::StdIFStream in(raw, path.c_str());
    Imf::Header header;
    header.readFrom(in, version);
    DeclaredLayout layout;
    layout.window = header.dataWindow();
    std::uint64_t pixel = 0;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it, ++layout.channels)
        pixel += it.channel().type == Imf::HALF ? 2 : 4;
    const std::uint64_t width = static_cast<std::uint64_t>(std::max<long long>(0, static_cast<long long>(layout.window.max.x) - layout.window.min.x + 1));
    if (header.hasTileDescription()) {
        const Imf::TileDescription& tile = header.tileDescription();
        layout.chunk_bytes = std::uint64_t{tile.xSize} * tile.ySize * pixel;
        layout.chunk = std::to_string(tile.xSize) + "x" + std::to_string(tile.ySize) + " tile";
    } else {
        const int rows = rows_per_chunk(static_cast<int>(header.compression()));
        layout.chunk_bytes = width * static_cast<std::uint64_t>(rows) * pixel;
        layout.chunk = std::to_string(rows) + "-row chunk " + std::to_string(width) + " pixels wide";
    }
    return layout;
}

// Refuses, before Imf::InputFile allocates anything, an image whose decoding would not fit the
// memory budget: the decoded floats (check_decoded_size), then those together with OpenEXR's
// chunk buffers, each beside its decompressor's output: one while read_exr's single-threaded file
// is open, and 2 x threads more for a large image, whose threaded file opens before that one
// closes. A 660-byte file declaring 4 rows 11M pixels wide in ZIP asks 2.1 GB a buffer (found by
// fuzz_normal_map).
void check_footprint(const std::string& path, const DeclaredLayout& declared, long long width, long long height) {
    check_decoded_size(path, width, height, declared.channels);
    const std::uint64_t buffers = 1 + (width * height >= kThreadedPixels ? 2 * static_cast<std::uint64_t>(pool_threads()) : 0);
    const std::uint64_t decoded = static_cast<std::uint64_t>(width * height) * static_cast<std::uint64_t>(declared.channels) * sizeof(float);
    const std::uint64_t most = std::numeric_limits<std::uint64_t>::max() - decoded;
    const std::uint64_t held = declared.chunk_bytes > most / (2 * buffers) ? most : 2 * buffers * declared.chunk_bytes;
    check_memory_budget(decoded + held, 1,
                        path + ": the decoded image with OpenEXR's " + std::to_string(buffers) + " chunk buffer(s), each a " + declared.chunk);
}

// Decodes the window's last rows (about 2^16 pixels of them, at least one row) into a scratch
// buffer. A header may declare any window, while its pixels are only as real as its chunks: this
// fails a truncated or lying file (a 344-byte file declared gigabytes of floats, found by
// fuzz_normal_map) before the whole window is allocated, at the cost of decoding a few rows twice.
void decode_last_rows(Imf::InputFile& file, const std::vector<Channel>& channels, const Imath::Box2i& window) {
    const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long rows = std::clamp<long long>((1LL << 16) / width, 1, static_cast<long long>(window.max.y) - window.min.y + 1);
    const int first = static_cast<int>(window.max.y - rows + 1);
    std::vector<float> scratch(static_cast<std::size_t>(width * rows));
    char* const base = reinterpret_cast<char*>(scratch.data()) - window.min.x * static_cast<std::ptrdiff_t>(sizeof(float)) -
                       first * static_cast<std::ptrdiff_t>(width * sizeof(float));
    Imf::FrameBuffer frame;
    frame.insert(channels.front().name, Imf::Slice(Imf::FLOAT, base, sizeof(float), width * sizeof(float)));
    file.setFrameBuffer(frame);
    file.readPixels(first, window.max.y);
}

}  // namespace

bool read_exr(const std::string& path, long long max_pixels, oiio_module::DecodedImage& out) {
    if (!has_exr_magic(path)) return false;
    try {
        const DeclaredLayout declared = declared_layout(path);
        const long long w = static_cast<long long>(declared.window.max.x) - declared.window.min.x + 1;
        const long long h = static_cast<long long>(declared.window.max.y) - declared.window.min.y + 1;
        if (w > 0 && h > 0 && w * h > max_pixels)
            throw InputError(path + ": image of " + std::to_string(w) + "x" + std::to_string(h) +
                             " pixels exceeds the limit of " + std::to_string(max_pixels) + " pixels");
        if (w > 0 && h > 0) check_footprint(path, declared, w, h);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path + ": OpenEXR exception: " + one_line(e.what()));
    }
    std::unique_ptr<Imf::InputFile> file = open_exr(path, 0);
    try {
        const Imf::Header& header = file->header();
        if (header.hasType() && Imf::isDeepData(header.type())) return false;
        const std::vector<Channel> channels = oiio_order(header.channels());
        if (channels.empty()) return false;
        const Imath::Box2i window = header.dataWindow();
        const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
        const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
        if (width <= 0 || height <= 0) throw InputError(path + ": image has no pixels");
        if (width * height > max_pixels)
            throw InputError(path + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels exceeds the limit of " + std::to_string(max_pixels) + " pixels");
        // Large files decompress their chunks on every core, as OIIO has OpenEXR do; for small
        // ones starting the threads costs more than it saves. (header is not used past this.)
        const std::string prefix = oiio_module::kAttributePrefix;
        out.attributes.clear();
        for (auto it = header.begin(); it != header.end(); ++it) {
            const std::string name = it.name();
            const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
            if (text && name.rfind(prefix, 0) == 0) out.attributes.emplace_back(name.substr(prefix.size()), text->value());
        }
        decode_last_rows(*file, channels, window);
        if (width * height >= kThreadedPixels) file = open_exr(path, pool_threads());
        const std::size_t nc = channels.size();
        out.width = static_cast<int>(width);
        out.height = static_cast<int>(height);
        out.channels.clear();
        out.pixels.assign(static_cast<std::size_t>(width * height) * nc, 0.0f);
        // The slices address pixel (x, y) of the data window at base + y * row + x * pixel.
        const std::size_t pixel = nc * sizeof(float), row = pixel * static_cast<std::size_t>(width);
        char* const base = reinterpret_cast<char*>(out.pixels.data()) - window.min.x * static_cast<std::ptrdiff_t>(pixel) -
                           window.min.y * static_cast<std::ptrdiff_t>(row);
        Imf::FrameBuffer frame;
        for (std::size_t c = 0; c < nc; ++c) {
            out.channels.push_back(channels[c].name);
            frame.insert(channels[c].name, Imf::Slice(Imf::FLOAT, base + c * sizeof(float), pixel, row));
        }
        file->setFrameBuffer(frame);
        file->readPixels(window.min.y, window.max.y);
        out.float_format = true;
        const auto alpha = std::find(out.channels.begin(), out.channels.end(), "A");
        out.alpha_channel = alpha == out.channels.end() ? -1 : static_cast<int>(alpha - out.channels.begin());
        return true;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path + ": cannot read pixels (truncated or corrupt file): Failed OpenEXR read: " +
                         one_line(e.what()));
    }
}

}  // namespace glassbench::image_files
