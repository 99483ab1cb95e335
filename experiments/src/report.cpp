#include "glassbench/experiments/html_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/core/json_file.h"
#include "glassbench/core/page_scripts.h"
#include "glassbench/compare/heatmap.h"
#include "glassbench/compare/metrics.h"
#include "glassbench/scene/provenance.h"
#include "glassbench/scene/validate.h"
#include "report_detail.h"
#include "report_files.h"

namespace glassbench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace report_detail;

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// What the page embeds: HDR images by id, heatmap data URIs by id, and one entry per row.
struct PageData {
    json images = json::object();
    json heatmaps = json::object();
    json rows = json::array();
    std::map<std::string, std::string> ids;  // file path -> id, so a shared reference is embedded once
};

std::string embed_hdr(PageData& page, const std::string& path, const ReportOptions& options) {
    if (auto it = page.ids.find(path); it != page.ids.end()) return it->second;
    const Image image = read_image(path);
    if (image.channel_index("R") < 0 || image.channel_index("G") < 0 || image.channel_index("B") < 0)
        throw InputError(path + ": image has no R, G, B channels");
    const RgbeImage rgbe = encode_rgbe(image, options.max_image_size);
    const std::string id = "i" + std::to_string(page.images.size());
    page.images[id] = {{"w", rgbe.width}, {"h", rgbe.height},
                       {"rgbe", base64_encode(rgbe.bytes.data(), rgbe.bytes.size())}};
    return page.ids[path] = id;
}

std::string png_bytes_uri(const std::string& bytes) {
    return "data:image/png;base64," + base64_encode(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

// `image` as an 8-bit PNG data URI (write_png with `png`), box-filtered (in linear light) to the
// page's cap when larger, through a temporary file.
std::string png_data_uri(const Image& image, const PngOptions& png, const ReportOptions& options) {
    const TemporaryFile tmp;
    write_png(tmp.path(), std::max(image.width, image.height) > options.max_image_size ? box_downsample(image, options.max_image_size) : image, png);
    return png_bytes_uri(read_bytes(tmp.path()));
}

// The PNG's top left map_w x map_h pixels (the map beside its legend), or the whole PNG when
// map_w is 0; larger than the cap, box-filtered (in linear light) and re-encoded through a
// temporary PNG, so the page stays small whatever the sweep's resolution.
std::string embed_png(PageData& page, const std::string& path, const ReportOptions& options, int map_w = 0, int map_h = 0) {
    const std::string bytes = read_bytes(path);
    if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw InputError(path + ": not a PNG file");
    Image image = read_image(path);
    const bool crop = map_w > 0 && (map_w < image.width || map_h < image.height);
    if (map_w > image.width || map_h > image.height)
        throw InputError(fmt::format("{}: heatmap_legend.map {}x{} is larger than the image ({}x{})", path, map_w, map_h, image.width, image.height));
    if (crop) {
        Image map(map_w, map_h, image.channels);
        for (int y = 0; y < map_h; ++y)
            for (int x = 0; x < map_w; ++x)
                for (int c = 0; c < image.num_channels(); ++c) map.at(x, y, c) = image.at(x, y, c);
        image = std::move(map);
    }
    const std::string id = "h" + std::to_string(page.heatmaps.size());
    page.heatmaps[id] = crop || std::max(image.width, image.height) > options.max_image_size ? png_data_uri(image, {}, options)
                                                                                            : png_bytes_uri(bytes);
    return id;
}

// The results.json fields the report reads, checked before anything is embedded.
void check_row(const json& row, const std::string& where) {
    if (!row.is_object()) throw InputError(where + ": must be an object, got " + describe_json(row));
    if (!row.contains("method") || !row["method"].is_string()) throw InputError(where + ".method: must be a string");
    if (row.contains("index") && !row["index"].is_number_integer())
        throw InputError(where + ".index: must be an integer, got " + describe_json(row["index"]));
    for (const char* key : {"params", "timings", "counts", "stats", "images"})
        if (row.contains(key) && !row[key].is_object())
            throw InputError(fmt::format("{}.{}: must be an object, got {}", where, key, describe_json(row[key])));
    const json images = row.value("images", json::object());
    for (const char* key : {"reference", "approx"})
        if (!images.contains(key)) throw InputError(fmt::format("{}.images.{}: is missing", where, key));
    for (const auto& [key, v] : images.items())
        if (!v.is_string() || v.get<std::string>().empty())
            throw InputError(fmt::format("{}.images.{}: must be a file name, got {}", where, key, describe_json(v)));
}

std::string row_label(const json& row, std::size_t position) {
    std::string label;
    const json params = row.value("params", json::object());
    for (const auto& [key, v] : params.items())
        if (key != "raster.method") label += (label.empty() ? "" : ", ") + key + " = " + cell_text(v);
    const std::string index = std::to_string(row.value("index", static_cast<long long>(position)));
    return label.empty() ? "point " + index : "#" + index + ": " + label;
}

// The wavelengths of the reference of a sweep row or a budget step (its truth.spectral: sweep.h's
// rows, run_budget's steps), 0 when it says nothing of its truth.
int truth_wavelengths(const json& step, const std::string& at) {
    if (!step.is_object() || !step.contains("truth")) return 0;
    const json& truth = step["truth"];
    if (!truth.is_object()) throw InputError(at + ".truth: must be an object, got " + describe_json(truth));
    if (truth.contains("spectral") && !truth["spectral"].is_number_integer())
        throw InputError(at + ".truth.spectral: must be an integer, got " + describe_json(truth["spectral"]));
    const long long n = truth.value("spectral", 0LL);
    if (n < kSpectralRange.lo || n > kSpectralRange.hi)
        throw InputError(fmt::format("{}.truth.spectral: must be in [{}, {}], got {}", at, kSpectralRange.lo, kSpectralRange.hi, n));
    return static_cast<int>(n);
}

// `where` names the row ("results.json: rows[0]", a field path) or its file ("DIR/compare.json:");
// the name of its field `key` after it.
std::string field_of(const std::string& where, const std::string& key) {
    return where + (!where.empty() && where.back() == ':' ? " " : ".") + key;
}

void embed_row(PageData& page, const json& row, std::size_t position, const std::string& dir,
               const std::string& where, const ReportOptions& options) {
    const json& images = row["images"];
    for (const auto& [key, v] : images.items()) {
        const std::string path = (fs::path(dir) / v.get<std::string>()).string();
        std::error_code ec;
        if (!fs::is_regular_file(path, ec))
            throw InputError(fmt::format("{}.{}: {}: image does not exist", field_of(where, "images"), key, path));
    }
    const auto path_of = [&](const char* key) { return (fs::path(dir) / images[key].get<std::string>()).string(); };
    json entry = json::object();
    entry["method"] = row["method"];
    entry["label"] = row_label(row, position);
    entry["reference"] = embed_hdr(page, path_of("reference"), options);
    entry["approx"] = embed_hdr(page, path_of("approx"), options);
    entry["heatmap"] = nullptr;
    entry["legend"] = nullptr;
    const int wavelengths = truth_wavelengths(row, where);
    entry["reference_label"] = wavelengths > 0 ? json(reference_kind_label(wavelengths)) : json(nullptr);
    // With its legend as data the page shows the bare map and draws the legend itself, legible at
    // any zoom; without it (older results) the PNG as written.
    if (images.contains("heatmap") && row.contains("heatmap_legend")) {
        const json& legend = row["heatmap_legend"];
        const std::string at = field_of(where, "heatmap_legend");
        if (!legend.is_object() || !legend.contains("map") || !legend["map"].is_array() || legend["map"].size() != 2 ||
            !legend["map"][0].is_number_integer() || !legend["map"][1].is_number_integer() || legend["map"][0] < 1 || legend["map"][1] < 1)
            throw InputError(at + ".map: must be [width, height], positive integers");
        entry["legend"] = legend_html(legend, "legend-" + std::to_string(position), at);
        entry["heatmap"] = embed_png(page, path_of("heatmap"), options, legend["map"][0].get<int>(), legend["map"][1].get<int>());
    } else if (images.contains("heatmap")) {
        entry["heatmap"] = embed_png(page, path_of("heatmap"), options);
    }
    page.rows.push_back(std::move(entry));
}

// The columns of the overview: every key of params, timings and counts over all rows.
std::vector<std::pair<std::string, std::string>> overview_columns(const json& rows) {
    std::vector<std::pair<std::string, std::string>> columns;
    for (const char* group : {"params", "timings", "counts"})
        for (const auto& row : rows) {
            const json members = row.value(group, json::object());
            for (const auto& [key, v] : members.items())
                if (std::find(columns.begin(), columns.end(), std::make_pair(std::string(group), key)) == columns.end())
                    columns.emplace_back(group, key);
        }
    return columns;
}

std::string overview_table(const json& rows) {
    const auto columns = overview_columns(rows);
    std::string html = "<table id=\"overview\"><thead><tr><th>#</th><th>method</th>";
    for (const auto& c : columns) html += "<th>" + html_escape(c.second) + "</th>";
    html += "</tr></thead><tbody>\n";
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const json& row = rows[k];
        html += fmt::format("<tr data-row=\"{}\"><td>{}</td><td>{}</td>", k, row.value("index", static_cast<long long>(k)),
                            html_escape(row["method"].get<std::string>()));
        for (const auto& [group, key] : columns) {
            const json g = row.value(group, json::object());
            html += "<td>" + (g.contains(key) ? html_escape(cell_text(g[key])) : std::string()) + "</td>";
        }
        html += "</tr>\n";
    }
    return html + "</tbody></table>\n";
}

std::string row_details(const json& rows, const json& entries) {
    std::string html;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        html += fmt::format("<section class=\"row-detail\" data-row=\"{}\" hidden>\n<h3>{}: {}</h3>\n", k,
                            html_escape(rows[k]["method"].get<std::string>()),
                            html_escape(entries[k]["label"].get<std::string>()));
        if (entries[k]["reference_label"].is_string())
            html += "<p class=\"reference-kind\">Reference: " + html_escape(entries[k]["reference_label"].get<std::string>()) + "</p>\n";
        for (const auto& [key, title] : {std::pair{"timings", "Timings (ms)"}, {"counts", "Pixel counts"}})
            if (rows[k].contains(key) && !rows[k][key].empty())
                html += "<h4>" + std::string(title) + "</h4>\n" + json_tables(rows[k][key], 5);
        if (rows[k].contains("stats") && !rows[k]["stats"].empty())
            html += "<h4>Statistics (click a column to sort)</h4>\n" + stats_table(rows[k]["stats"]);
        html += "</section>\n";
    }
    return html;
}

std::string charts_section(const std::string& dir) {
    const fs::path charts = fs::path(dir) / "charts";
    std::error_code ec;
    if (!fs::is_directory(charts, ec)) return "<p>No charts (no charts/ directory).</p>\n";
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(charts, ec))
        if (entry.path().extension() == ".svg") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::string html;
    // Each chart is an <img> of a data URI, never inlined markup: an image cannot run a script or
    // reach the page, whatever the file holds.
    for (const auto& file : files) {
        const std::string svg = read_bytes(file.string());
        if (svg.find("<svg") == std::string::npos) throw InputError(file.string() + ": not an SVG file (no <svg element)");
        const std::string name = html_escape(file.stem().string());
        html += "<figure class=\"chart\">\n<img alt=\"" + name + "\" src=\"data:image/svg+xml;base64," +
                base64_encode(reinterpret_cast<const std::uint8_t*>(svg.data()), svg.size()) + "\">\n<figcaption>" +
                name + "</figcaption></figure>\n";
    }
    return html.empty() ? "<p>No charts (charts/ holds no .svg file).</p>\n" : html;
}

std::string optional_tables(const std::string& dir, const char* file, const char* title) {
    const std::string path = (fs::path(dir) / file).string();
    std::error_code ec;
    if (!fs::exists(path, ec)) return {};
    return fmt::format("<h2>{}</h2>\n", title) + json_tables(read_json_file(path), 3);
}

std::string live_section(const ReportOptions& options) {
    if (options.live_link.empty()) return {};
    return "<p id=\"live-link\"><a href=\"" + html_escape(options.live_link) +
           "\">Live view</a>: the seed's application in the browser (WebGL2), with the reference and a live error map "
           "beside it.</p>\n";
}

std::string controls(const json& rows) {
    std::vector<std::string> methods;
    for (const auto& row : rows)
        if (std::find(methods.begin(), methods.end(), row["method"]) == methods.end()) methods.push_back(row["method"]);
    std::string options;
    for (const auto& m : methods) options += "<option>" + html_escape(m) + "</option>";
    return "<div class=\"controls\">\n<label>Method <select id=\"method\">" + options + "</select></label>\n"
           "<label>Point <select id=\"point\"></select></label>\n"
           "<label>Exposure <input type=\"range\" id=\"exposure\" min=\"-10\" max=\"10\" step=\"0.1\" value=\"0\"> "
           "<span id=\"exposure-value\"></span></label>\n"
           "<button id=\"flip\" type=\"button\">A/B flip (f)</button>\n</div>\n"
           "<div class=\"images\">\n"
           "<figure><canvas id=\"ref\"></canvas><figcaption id=\"ref-caption\">Reference</figcaption></figure>\n"
           "<figure><canvas id=\"approx\"></canvas><figcaption id=\"approx-caption\">Approximation</figcaption></figure>\n"
           "<figure><canvas id=\"ab\"></canvas><figcaption id=\"ab-label\">A: reference</figcaption></figure>\n"
           "<figure class=\"heat\"><div class=\"heat-row\"><img id=\"heatmap\" alt=\"error heatmap\"><div id=\"heatmap-legend\"></div></div>"
           "<figcaption>Error heatmap</figcaption></figure>\n</div>\n";
}

// JSON inside <script>: "</script" would end the element and "<!--" change how it is parsed.
// '<' can only occur inside JSON strings, where \u003c means the same character.
std::string script_json(const json& value) {
    std::string text = value.dump();
    for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 6)) text.replace(at, 1, "\\u003c");
    return text;
}

void check_dir(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(dir + ": is not a directory (give a sweep, compare or budget output directory)");
}

json load_results(const std::string& dir) {
    const std::string source = (fs::path(dir) / "results.json").string();
    JsonLimits limits;
    limits.max_bytes = 256u << 20;  // a large sweep's rows; the images are separate files
    json results = read_json_file(source, limits);
    if (!results.is_object()) throw InputError(source + ": must be a JSON object");
    if (!results.contains("rows") || !results["rows"].is_array()) throw InputError(source + ": rows: must be an array");
    if (results["rows"].empty()) throw InputError(source + ": rows: is empty, nothing to report");
    for (std::size_t k = 0; k < results["rows"].size(); ++k)
        check_row(results["rows"][k], fmt::format("{}: rows[{}]", source, k));
    return results;
}

std::string page_start(const ReportOptions& options) {
    return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + html_escape(options.title) +
           "</title>\n<style>" + std::string(report_file("report.css")) + "</style></head>\n<body>\n<h1>" +
           html_escape(options.title) + "</h1>\n";
}

// The script that sorts every table.sortable by a clicked header, on every kind of page.
std::string sort_script() { return "<script>" + std::string(report_file("table_sort.js")) + "</script>\n"; }

// The page's data and scripts: the image viewer of report.js over `page`'s rows.
std::string page_end(const PageData& page) {
    const json data = {{"images", page.images}, {"heatmaps", page.heatmaps}, {"rows", page.rows}};
    return "<script type=\"application/json\" id=\"gb-data\">" + script_json(data) + "</script>\n<script>" +
           std::string(page_script("page_data.js")) + "</script>\n<script>" + std::string(report_file("report.js")) +
           "</script>\n" + sort_script() + "</body></html>\n";
}

std::string sweep_page(const std::string& dir, const ReportOptions& options) {
    const json results = load_results(dir);
    const json& rows = results["rows"];
    PageData page;
    for (std::size_t k = 0; k < rows.size(); ++k)
        embed_row(page, rows[k], k, dir, fmt::format("results.json: rows[{}]", k), options);
    const std::string charts = charts_section(dir);
    const std::string extra = optional_tables(dir, "budget.json", "Error budget") +
                              optional_tables(dir, "fit.json", "Fresnel fit");
    std::string html = page_start(options);
    html += fmt::format("<p>{} points from {}.</p>\n", rows.size(), html_escape(dir)) + live_section(options);
    html += "<h2>Images</h2>\n";
    html += controls(rows) + row_details(rows, page.rows);
    html += "<h2>All points</h2>\n" + overview_table(rows) + "<h2>Charts</h2>\n" + charts + extra;
    if (results.contains("spec"))
        html += "<h2>Sweep specification</h2>\n<details><summary>spec</summary><pre>" +
                html_escape(results["spec"].dump(2)) + "</pre></details>\n";
    return html + page_end(page);
}

// compare.json's reference or test image: its path is relative to compare.json's own directory
// (compare writes it so, comparison_json's base_dir) or absolute, so the report finds it from any
// working directory.
std::string compare_input(const json& compare, const char* role, const std::string& dir, const std::string& source) {
    const std::string at = fmt::format("{}: {}.path", source, role);
    if (!compare.contains(role) || !compare[role].is_object() || !compare[role].contains("path") || !compare[role]["path"].is_string() ||
        compare[role]["path"].get<std::string>().empty())
        throw InputError(at + ": must be a file name");
    const fs::path path = fs::path(dir) / compare[role]["path"].get<std::string>();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw InputError(fmt::format("{}: {}: image does not exist (a relative path is read from compare.json's directory)", at, path.string()));
    return fs::absolute(path).lexically_normal().string();
}

// An input's provenance in compare.json ({key: text}) as the attributes it was read from.
Attributes provenance_attributes(const json& input) {
    Attributes out;
    if (input.contains("provenance") && input["provenance"].is_object())
        for (const auto& [key, v] : input["provenance"].items())
            if (v.is_string()) out.emplace_back(key, v.get<std::string>());
    return out;
}

// compare.json as the sweep page's one row: the inputs as reference and approximation, the
// heatmap with its legend, the statistics as {region: {map: {stat: value}}}.
json compare_row(const json& compare, const std::string& dir, const std::string& source) {
    if (!compare.is_object()) throw InputError(source + ": must be a JSON object");
    if (!compare.contains("regions") || !compare["regions"].is_object()) throw InputError(source + ": regions: must be an object");
    json stats = json::object();
    for (const auto& [region, r] : compare["regions"].items()) {
        if (!r.is_object() || !r.contains("maps") || !r["maps"].is_object())
            throw InputError(fmt::format("{}: regions.{}.maps: must be an object", source, region));
        stats[region] = r["maps"];
    }
    json images = {{"reference", compare_input(compare, "reference", dir, source)}, {"approx", compare_input(compare, "test", dir, source)}};
    std::error_code ec;
    if (fs::is_regular_file(fs::path(dir) / "heatmap.png", ec)) images["heatmap"] = "heatmap.png";
    const json provenance = compare["test"].value("provenance", json::object());
    json row = {{"method", provenance.contains("method") && provenance["method"].is_string() ? provenance["method"] : json("test")},
                {"stats", stats}, {"images", images},
                {"truth", {{"spectral", spectral_wavelengths(provenance_attributes(compare["reference"]))}}}};
    if (compare.contains("heatmap_legend")) row["heatmap_legend"] = compare["heatmap_legend"];
    return row;
}

std::string compare_page(const std::string& dir, const ReportOptions& options) {
    const std::string source = (fs::path(dir) / "compare.json").string();
    const json compare = read_json_file(source);
    const json rows = json::array({compare_row(compare, dir, source)});
    PageData page;
    embed_row(page, rows[0], 0, dir, source + ":", options);
    const std::string ref = fs::path(compare["reference"]["path"].get<std::string>()).filename().string();
    const std::string test = fs::path(compare["test"]["path"].get<std::string>()).filename().string();
    page.rows[0]["label"] = ref + " vs " + test;
    json quantities = json::object();
    for (const auto& [region, r] : compare["regions"].items())
        if (r.contains("quantities") && r["quantities"].is_object() && !r["quantities"].empty()) quantities[region] = r["quantities"];
    std::string html = page_start(options);
    html += fmt::format("<p>The comparison in {}: reference {}, test {}.</p>\n", html_escape(dir), html_escape(ref), html_escape(test));
    html += "<h2>Images</h2>\n" + controls(rows) + row_details(rows, page.rows);
    if (!quantities.empty()) html += "<h2>PSNR and RMSE per region</h2>\n" + json_tables(quantities, 3);
    json inputs = json::object();
    for (const char* key : {"reference", "test", "options", "width", "height", "excluded_pixels"})
        if (compare.contains(key)) inputs[key] = compare[key];
    html += "<h2>Inputs and options</h2>\n<details><summary>compare.json</summary>" + json_tables(inputs, 3) + "</details>\n";
    return html + page_end(page);
}

// budget.json's steps or fixes as one sortable table, a column per field of `columns`; numbers
// carry their full value in data-v, which the sort reads.
std::string budget_table(const json& budget, const char* key, const std::vector<const char*>& columns, const std::string& source) {
    if (!budget.contains(key) || !budget[key].is_array()) throw InputError(fmt::format("{}: {}: must be an array", source, key));
    std::string html = fmt::format("<table class=\"budget sortable\" id=\"budget-{}\"><thead><tr>", key);
    for (const char* c : columns) html += fmt::format("<th>{}</th>", c);
    html += "</tr></thead><tbody>\n";
    for (std::size_t k = 0; k < budget[key].size(); ++k) {
        const json& row = budget[key][k];
        html += "<tr>";
        for (const char* c : columns) {
            const std::string at = fmt::format("{}: {}[{}].{}", source, key, k, c);
            if (!row.is_object() || !row.contains(c)) throw InputError(at + ": is missing");
            const json& v = row[c];
            if (!v.is_string() && !v.is_number() && !v.is_null())
                throw InputError(at + ": must be a string, a number or null, got " + describe_json(v));
            html += v.is_number() ? fmt::format("<td data-v=\"{}\">{}</td>", v.dump(), cell_text(v))
                                  : "<td>" + html_escape(cell_text(v)) + "</td>";
        }
        html += "</tr>\n";
    }
    return html + "</tbody></table>\n";
}

// The reference's per-order layers (budget.json's orders: {name: file}) as PNG data URIs.
std::string orders_section(const json& budget, const std::string& dir, const std::string& source, const ReportOptions& options) {
    if (!budget.contains("orders") || !budget["orders"].is_object()) throw InputError(source + ": orders: must be an object");
    PageData images;
    std::string html = "<div class=\"orders\">\n";
    for (const auto& [name, file] : budget["orders"].items()) {
        const std::string at = fmt::format("{}: orders.{}", source, name);
        if (!file.is_string()) throw InputError(at + ": must be a file name, got " + describe_json(file));
        const std::string path = (fs::path(dir) / file.get<std::string>()).string();
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) throw InputError(fmt::format("{}: {}: image does not exist", at, path));
        const std::string id = embed_png(images, path, options);
        html += "<figure><img class=\"order\" alt=\"" + html_escape(name) + "\" src=\"" + images.heatmaps[id].get<std::string>() +
                "\"><figcaption>" + html_escape(name) + "</figcaption></figure>\n";
    }
    return html + "</div>\n";
}

// A budget step's image `key` (its images.reference or images.approx, relative to DIR), read.
Image step_image(const json& step, const char* key, const std::string& dir, const std::string& at) {
    if (!step.contains("images") || !step["images"].is_object() || !step["images"].contains(key) || !step["images"][key].is_string())
        throw InputError(fmt::format("{}.images.{}: must be a file name", at, key));
    const std::string path = (fs::path(dir) / step["images"][key].get<std::string>()).string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(fmt::format("{}.images.{}: {}: image does not exist", at, key, path));
    const Image image = read_image(path);
    if (image.channel_index("R") < 0 || image.channel_index("G") < 0 || image.channel_index("B") < 0)
        throw InputError(path + ": image has no R, G, B channels");
    return image.select({"R", "G", "B"});
}

// The steps whose truth is spectral (the rung "three wavelengths -> spectrum"): the spectral
// reference beside the three-wavelength reference of the nearest RGB step before it and the
// rung's approximation, at one exposure (the spectral reference's automatic one) and at an integer
// zoom, so the smooth fringes the three wavelengths draw as three copies compare by eye.
std::string spectral_section(const json& budget, const std::string& dir, const std::string& source, const ReportOptions& options) {
    const json& steps = budget["steps"];  // budget_table has checked it is an array
    std::string html;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const std::string at = fmt::format("{}: steps[{}]", source, k);
        const int wavelengths = truth_wavelengths(steps[k], at);
        if (wavelengths == 0) continue;
        std::vector<std::pair<Image, std::string>> figures{{step_image(steps[k], "reference", dir, at), reference_kind_label(wavelengths)}};
        for (std::size_t j = k; j-- > 0;)
            if (truth_wavelengths(steps[j], fmt::format("{}: steps[{}]", source, j)) == 0 && steps[j].contains("images")) {
                figures.push_back({step_image(steps[j], "reference", dir, fmt::format("{}: steps[{}]", source, j)),
                                   reference_kind_label(0) + " (three wavelengths), the truth of " + cell_text(steps[j]["step"])});
                break;
            }
        figures.push_back({step_image(steps[k], "approx", dir, at), "approximation: " + cell_text(steps[k]["method"])});
        PngOptions png;
        png.exposure = static_cast<float>(automatic_exposure(colour_planes(figures.front().first, at)));
        html += "<h3>" + html_escape(cell_text(steps[k]["step"])) + "</h3>\n<div class=\"orders spectral\">\n";
        for (const auto& [image, caption] : figures) {
            const Image shown = std::max(image.width, image.height) > options.max_image_size ? box_downsample(image, options.max_image_size) : image;
            const int zoom = std::max(1, 256 / std::max(shown.width, shown.height));  // about 256 CSS px, whole screen pixels per image pixel
            html += fmt::format("<figure><img class=\"order\" alt=\"{0}\" width=\"{1}\" src=\"{2}\"><figcaption>{0}</figcaption></figure>\n",
                                html_escape(caption), zoom * shown.width, png_data_uri(shown, png, options));
        }
        html += fmt::format("</div>\n<p>One exposure for all three ({}), the spectral reference's automatic one.</p>\n",
                            exposure_label(png.exposure));
    }
    return html.empty() ? std::string() : "<h2>Spectral reference</h2>\n" + html;
}

// The page of a budget directory: its tables, charts and images are static; its one script sorts
// the tables.
std::string budget_page(const std::string& dir, const ReportOptions& options) {
    const std::string source = (fs::path(dir) / "budget.json").string();
    const json budget = read_json_file(source);
    if (!budget.is_object()) throw InputError(source + ": must be a JSON object");
    json summary = json::object();
    for (const char* key : {"scene", "metric", "truth_spp", "total_error"})
        if (budget.contains(key)) summary[key] = budget[key];
    std::string html = page_start(options) + fmt::format("<p>The error budget in {}.</p>\n", html_escape(dir));
    html += "<h2>Error budget</h2>\n" + json_tables(summary, 3) + "<h3>Steps (click a column to sort)</h3>\n" +
            budget_table(budget, "steps", {"step", "method", "error", "removed", "share_percent"}, source);
    if (budget.contains("residual")) html += "<h3>Residual</h3>\n" + json_tables(budget["residual"], 4);
    html += "<h3>Fixes (click a column to sort)</h3>\n" +
            budget_table(budget, "fixes", {"step", "method", "based_on", "error", "removed", "share_percent"}, source);
    html += spectral_section(budget, dir, source, options);
    html += "<h2>Charts</h2>\n" + charts_section(dir) + "<h2>Orders of the reference</h2>\n" +
            orders_section(budget, dir, source, options);
    return html + sort_script() + "</body></html>\n";
}

}  // namespace

const char* report_kind_name(ReportKind kind) {
    switch (kind) {
        case ReportKind::sweep: return "sweep";
        case ReportKind::compare: return "compare";
        case ReportKind::budget: return "budget";
    }
    return "unknown";
}

ReportKind report_kind(const std::string& dir) {
    check_dir(dir);
    // A sweep directory may hold a budget.json of its own (shown as a table), so results.json comes first.
    const std::pair<const char*, ReportKind> kinds[] = {
        {"results.json", ReportKind::sweep}, {"compare.json", ReportKind::compare}, {"budget.json", ReportKind::budget}};
    std::error_code ec;
    for (const auto& [file, kind] : kinds)
        if (fs::exists(fs::path(dir) / file, ec)) return kind;
    throw InputError(dir + ": is no sweep, compare or budget directory (holds none of results.json, compare.json, budget.json)");
}

std::string build_report(const std::string& dir, const ReportOptions& options) {
    if (options.max_image_size < 1) throw InputError("report: max image size must be >= 1");
    switch (report_kind(dir)) {
        case ReportKind::compare: return compare_page(dir, options);
        case ReportKind::budget: return budget_page(dir, options);
        case ReportKind::sweep: break;
    }
    return sweep_page(dir, options);
}

std::string live_page_link(const std::string& live_page, const std::string& report_path) {
    std::error_code ec;
    if (!fs::is_regular_file(live_page, ec)) throw InputError(live_page + ": live page does not exist (write it with glassbench live)");
    fs::path base = fs::path(report_path).parent_path();
    if (base.empty()) base = ".";
    const std::string relative = fs::relative(live_page, base, ec).generic_string();
    if (ec || relative.empty()) throw InputError(live_page + ": cannot be reached by a relative link from " + base.string());
    std::string url;
    for (const unsigned char c : relative)
        url += std::isalnum(c) || std::strchr("-._~/", c) ? std::string(1, static_cast<char>(c)) : fmt::format("%{:02X}", c);
    return url;
}

void write_report(const std::string& dir, const std::string& output, const ReportOptions& options) {
    report_kind(dir);  // a missing or unknown input is reported as such, not as an unwritable DIR/report.html
    check_output_path(output);
    write_text_file(output, build_report(dir, options));
}

}  // namespace glassbench
