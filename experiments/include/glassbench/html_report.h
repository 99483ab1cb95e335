// The HTML report of a sweep directory: one self-contained page (no external fetches, works from
// file://) with the reference and approximation images as HDR data (RGBE in base64, tone-mapped
// in a canvas by the page's own script: exposure slider, A/B flip, method and point pickers), the
// heatmaps (PNG data URIs), the charts (inline SVG), and the statistics, budget and fit tables.
// Input layout: docs/experiments.md. Depends on the scene library (images, JSON, atomic files).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "glassbench/image.h"

namespace glassbench {

struct ReportOptions {
    int max_image_size = 512;      // embedded images are box-filtered down so neither side exceeds this, pixels
    std::string title = "glassbench report";  // page title and heading
    std::string live_link;         // URL of a live page (`glassbench live`) to link, relative to the report (live_page_link); empty: no link
};

// The URL of `live_page` relative to the directory of `report_path` (forward slashes, characters
// outside RFC 3986's unreserved set and '/' percent-encoded), so the report and the live page can
// be moved or served together. Throws InputError if `live_page` is not an existing file.
std::string live_page_link(const std::string& live_page, const std::string& report_path);

// An image as the page embeds it: Radiance RGBE, 4 bytes per pixel, rows from the top.
struct RgbeImage {
    int width = 0;                 // pixels
    int height = 0;                // pixels
    std::vector<std::uint8_t> bytes;  // width*height*4: R, G, B mantissas and a shared exponent
};

// The image box-filtered by the smallest integer factor that brings both sides to at most
// `max_size` (the image itself if it already fits); negative and non-finite values count as 0.
Image box_downsample(const Image& image, int max_size);

// Encodes the "R", "G", "B" channels (linear) after box_downsample; negative and non-finite values
// become 0, which RGBE cannot hold (Ward, "Real Pixels", Graphics Gems II, 1991).
RgbeImage encode_rgbe(const Image& image, int max_size);
// The inverse of encode_rgbe for one pixel (the page's script does the same): linear RGB.
void decode_rgbe(const std::uint8_t* rgbe, float rgb[3]);

std::string base64_encode(const std::uint8_t* data, std::size_t size);

// Builds the page for the sweep directory `dir`. Throws InputError naming the file and field for a
// missing directory, a missing or malformed results.json, budget.json or fit.json, or a missing or
// unreadable image it references.
std::string build_report(const std::string& dir, const ReportOptions& options = {});

// build_report, then writes the page atomically to `output` (OutputError if it cannot).
void write_report(const std::string& dir, const std::string& output, const ReportOptions& options = {});

}  // namespace glassbench
