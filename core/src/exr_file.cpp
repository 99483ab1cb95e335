#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfThreading.h>

#include "glassbench/core/error.h"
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

// Sizes OpenEXR's global thread pool to the cores, once; returns its size.
int pool_threads() {
    static const int threads = [] {
        const int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        Imf::setGlobalThreadCount(n);
        return n;
    }();
    return threads;
}

}  // namespace

bool read_exr(const std::string& path, long long max_pixels, oiio_module::DecodedImage& out) {
    if (!has_exr_magic(path)) return false;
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
        check_decoded_size(path, width, height, static_cast<int>(channels.size()));
        if (width * height >= (1 << 18)) file = open_exr(path, pool_threads());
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
