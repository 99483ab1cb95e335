#include "png_check.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

#include <fmt/format.h>
#include <zlib.h>

#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"

namespace glassbench::detail {

namespace {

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

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw InputError(path + ": cannot read pixels (truncated or corrupt file): " + why);
}

struct Header {
    std::uint32_t width = 0, height = 0;
    int depth = 0, colour = 0, interlace = 0;
};

// IHDR's fields (PNG specification 11.2.2): the bit depths each colour type allows.
Header parse_header(const std::string& path, const unsigned char* d, std::size_t length) {
    if (length != 13) fail(path, "PNG IHDR chunk is not 13 bytes long");
    Header h{big_endian(d), big_endian(d + 4), d[8], d[9], d[12]};
    if (h.width == 0 || h.height == 0 || h.width > 0x7fffffffu || h.height > 0x7fffffffu)
        fail(path, fmt::format("PNG IHDR declares {}x{} pixels", h.width, h.height));
    const bool ok_depth = (h.colour == 0 && (h.depth == 1 || h.depth == 2 || h.depth == 4 || h.depth == 8 || h.depth == 16)) ||
                          (h.colour == 3 && (h.depth == 1 || h.depth == 2 || h.depth == 4 || h.depth == 8)) ||
                          ((h.colour == 2 || h.colour == 4 || h.colour == 6) && (h.depth == 8 || h.depth == 16));
    if (!ok_depth) fail(path, fmt::format("PNG IHDR: colour type {} with bit depth {} is not valid", h.colour, h.depth));
    if (d[10] != 0 || d[11] != 0 || h.interlace > 1)
        fail(path, "PNG IHDR: unknown compression, filter or interlace method");
    return h;
}

// (rows, bytes per filtered row) of each pass the header implies, flattened: one pass, or Adam7's
// seven less the empty ones (PNG specification 8.2).
std::vector<std::uint64_t> row_lengths(const Header& h) {
    static const int start_x[] = {0, 4, 0, 2, 0, 1, 0}, start_y[] = {0, 0, 4, 0, 2, 0, 1};
    static const int step_x[] = {8, 8, 4, 4, 2, 2, 1}, step_y[] = {8, 8, 8, 4, 4, 2, 2};
    const int samples = h.colour == 2 ? 3 : h.colour == 4 ? 2 : h.colour == 6 ? 4 : 1;
    const auto row = [&](std::uint64_t w) { return 1 + (w * samples * h.depth + 7) / 8; };
    if (h.interlace == 0) return {h.height, row(h.width)};
    std::vector<std::uint64_t> passes;  // (rows, row length) of each non-empty pass
    for (int p = 0; p < 7; ++p) {
        const std::uint64_t w = h.width > std::uint32_t(start_x[p]) ? (h.width - start_x[p] + step_x[p] - 1) / step_x[p] : 0;
        const std::uint64_t rows = h.height > std::uint32_t(start_y[p]) ? (h.height - start_y[p] + step_y[p] - 1) / step_y[p] : 0;
        if (w && rows) passes.insert(passes.end(), {rows, row(w)});
    }
    return passes;
}

// Inflates the image data block by block, checking each row's filter byte and the total length.
void check_image_data(const std::string& path, const Header& h, const std::string& data) {
    const std::vector<std::uint64_t> passes = row_lengths(h);
    const std::size_t pass_count = passes.size() / 2;
    std::size_t pass = 0;
    std::uint64_t rows_left = passes[0], next_row = 0, at = 0;  // at: inflated bytes so far
    z_stream z{};
    if (inflateInit(&z) != Z_OK) throw Error(path + ": zlib cannot start");
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = static_cast<uInt>(data.size());
    std::vector<unsigned char> out(1 << 16);
    int rc = Z_OK;
    bool bad_filter = false;
    while (rc == Z_OK && !bad_filter) {
        z.next_out = out.data();
        z.avail_out = static_cast<uInt>(out.size());
        rc = inflate(&z, Z_NO_FLUSH);
        const std::uint64_t produced = out.size() - z.avail_out;
        while (pass < pass_count && next_row < at + produced && !bad_filter) {
            bad_filter = out[next_row - at] > 4;
            next_row += passes[2 * pass + 1];
            if (--rows_left == 0 && ++pass < pass_count) rows_left = passes[2 * pass];
        }
        at += produced;
        if (produced == 0 && z.avail_in == 0) break;
    }
    inflateEnd(&z);
    if (bad_filter) fail(path, "PNG image data has an unknown row filter type");
    if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) fail(path, "PNG image data is not a valid zlib stream");
    if (pass < pass_count || at != next_row) fail(path, "PNG image data does not hold the rows its header declares");
    if (rc != Z_STREAM_END) fail(path, "PNG image data is not a complete zlib stream");
}

}  // namespace

void check_png_file(const std::string& path) {
    {
        std::ifstream in(path, std::ios::binary);
        char head[8] = {};
        if (!in.read(head, 8) || std::string(head, 8) != std::string("\x89PNG\r\n\x1a\n", 8)) return;
    }
    const std::string bytes = read_input_file(path, "an image", ~0ull);
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t at = 8;
    std::string type, previous, data;
    Header header;
    bool palette = false, data_done = false;
    while (type != "IEND") {
        if (bytes.size() - at < 12) fail(path, fmt::format("the file ends inside a chunk header at byte {}", at));
        const std::size_t length = big_endian(b + at);
        type = bytes.substr(at + 4, 4);
        if (length > bytes.size() - at - 12)
            fail(path, fmt::format("PNG chunk at byte {} needs {} bytes, the file ends {} bytes later", at, length + 12, bytes.size() - at));
        if (png_crc(b + at + 4, length + 4) != big_endian(b + at + 8 + length))
            fail(path, fmt::format("PNG chunk at byte {} has a wrong CRC", at));
        if ((at == 8) != (type == "IHDR")) fail(path, "PNG IHDR chunk is not the first chunk");
        if (type == "IHDR") header = parse_header(path, b + at + 8, length);
        if (type == "PLTE") palette = true;
        if (type == "IDAT") {
            if (data_done || (header.colour == 3 && !palette)) fail(path, fmt::format("PNG IDAT chunk at byte {} is out of place", at));
            data.append(bytes, at + 8, length);
        } else if (previous == "IDAT") {
            data_done = true;
        }
        previous = type;
        at += length + 12;
    }
    if (data.empty()) fail(path, "PNG file has no image data (IDAT)");
    check_image_data(path, header, data);
}

}  // namespace glassbench::detail
