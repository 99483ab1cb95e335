// The HTML report of a sweep directory: one self-contained page (no external fetches, works from
// file://) with the reference and approximation images as HDR data (RGBE in base64, tone-mapped
// in a canvas by the page's own script: exposure slider, A/B flip, method and point pickers), the
// heatmaps (PNG data URIs), the charts (inline SVG), and the statistics, budget and fit tables.
// Input layout: docs/experiments.md. Depends on the scene library (images, JSON, atomic files).
#pragma once

#include <string>
#include <vector>

#include "glassbench/core/image.h"
#include "glassbench/core/rgbe.h"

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

// Builds the page for the sweep directory `dir`. Throws InputError naming the file and field for a
// missing directory, a missing or malformed results.json, budget.json or fit.json, or a missing or
// unreadable image it references.
std::string build_report(const std::string& dir, const ReportOptions& options = {});

// build_report, then writes the page atomically to `output` (OutputError if it cannot).
void write_report(const std::string& dir, const std::string& output, const ReportOptions& options = {});

}  // namespace glassbench
