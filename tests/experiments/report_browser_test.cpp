// The report in a real browser: headless Chromium (Debian `chromium`, installed by
// scripts/install-deps.sh) loads the page once from file://, dumps the DOM after the load event and
// takes a screenshot. Flags from docs/platform notes: software GL, no network chatter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "glassbench/core/image.h"
#include "report_fixture.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

std::string find_chromium() {
    std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin");
    for (std::string dir; std::getline(path, dir, ':');)
        if (fs::exists(dir + "/chromium")) return dir + "/chromium";
    return {};
}

// Loads `url` once; the DOM after load is returned in out, console lines are in err.
test::RunResult load_page(const std::string& url, const std::string& screenshot) {
    const std::string chromium = find_chromium();
    if (chromium.empty()) throw std::runtime_error("chromium not found on PATH: run scripts/install-deps.sh");
    const std::string profile = test::make_temp_dir("chromium-profile");
    // coreutils timeout: a hung browser fails the test instead of stalling CI.
    const auto r = test::run_program("/usr/bin/timeout",
        {"120", chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-unsafe-swiftshader", "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0",
         "--window-size=1280,1800", "--screenshot=" + screenshot, "--dump-dom", url});
    fs::remove_all(profile);
    return r;
}

// Console messages (log, warning, error, uncaught exception) reach stderr as "...:CONSOLE(...)]".
std::vector<std::string> console_lines(const std::string& err) {
    std::vector<std::string> lines;
    std::stringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (line.find(":CONSOLE") != std::string::npos) lines.push_back(line);
    return lines;
}

// The opening tag matching `tag_pattern` (a regex), or an empty string.
std::string find_tag(const std::string& dom, const std::string& tag_pattern) {
    std::smatch m;
    return std::regex_search(dom, m, std::regex(tag_pattern)) ? m.str() : std::string();
}

std::string element_tag(const std::string& dom, const std::string& id) {
    return find_tag(dom, "<[a-z]+[^>]*\\bid=\"" + id + "\"[^>]*>");
}

std::string attribute(const std::string& tag, const std::string& name) {
    std::smatch a;
    return std::regex_search(tag, a, std::regex("\\b" + name + "=\"([^\"]*)\"")) ? a[1].str() : "<no " + name + ">";
}

}  // namespace

TEST(ReportBrowser, PageLoadsWithoutConsoleMessagesDrawsEveryImageAndShowsThem) {
    const std::string dir = test::make_temp_dir("report-browser");
    const auto fixture = test::write_report_fixture(dir);
    const auto built = test::run_glassbench({"report", dir});
    ASSERT_EQ(built.exit_code, 0) << built.err;
    const std::string shot = dir + "/screenshot.png";
    // The view named in the link: the last point, flipped to its approximation, +1 stop.
    const auto r = load_page("file://" + dir + "/report.html#row=3&flip=b&exposure=1", shot);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(console_lines(r.err).empty()) << console_lines(r.err).front();
    // The page's script marks the body when it has decoded every embedded image and drawn row 0.
    const std::string n = std::to_string(fixture.hdr_images);
    const std::string body = find_tag(r.out, "<body[^>]*>");
    EXPECT_EQ(attribute(body, "data-ready"), "1") << body;
    EXPECT_EQ(attribute(body, "data-images"), n) << body;
    EXPECT_EQ(attribute(body, "data-decoded"), n) << body;
    for (const char* canvas : {"ref", "approx", "ab"})
        EXPECT_EQ(attribute(element_tag(r.out, canvas), "data-drawn").rfind("i", 0), 0u) << canvas;
    EXPECT_EQ(attribute(body, "data-row"), "3");
    EXPECT_EQ(attribute(element_tag(r.out, "ab"), "data-drawn"), attribute(element_tag(r.out, "approx"), "data-drawn"));
    EXPECT_NE(attribute(element_tag(r.out, "ab"), "data-drawn"), attribute(element_tag(r.out, "ref"), "data-drawn"));
    EXPECT_NE(r.out.find("1.0 stops"), std::string::npos);
    EXPECT_NE(r.out.find("B: approximation"), std::string::npos);
    EXPECT_EQ(find_tag(r.out, "<section class=\"row-detail\" data-row=\"3\"[^>]*>").find("hidden"), std::string::npos);
    EXPECT_EQ(attribute(element_tag(r.out, "heatmap"), "src").rfind("data:image/png;base64,", 0), 0u);
    ReadOptions raw;
    raw.decode = Decode::raw;
    const Image png = read_image(shot, raw);
    std::set<std::array<int, 3>> colours;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < png.width; ++x)
            colours.insert({static_cast<int>(png.at(x, y, 0) * 255 + 0.5f), static_cast<int>(png.at(x, y, 1) * 255 + 0.5f),
                            static_cast<int>(png.at(x, y, 2) * 255 + 0.5f)});
    // Text and table rules alone give a few dozen grey levels; the tone-mapped gradients of the
    // images, the heatmap and the charts' coloured series give hundreds.
    EXPECT_GT(colours.size(), 200u);
    fs::remove_all(dir);
}

// Measures the laid-out page from inside it: a copy of the report with this script before
// </body>, which runs after the page's own and records what it finds on <body> for --dump-dom.
const char* kProbe = R"(<script>
window.addEventListener('load', () => {
  const b = document.body.dataset;
  let min = 1e9, texts = 0;
  for (const el of document.querySelectorAll('#heatmap-legend *')) {
    if (!Array.from(el.childNodes).some((n) => n.nodeType === 3 && n.textContent.trim())) continue;
    texts += 1;
    min = Math.min(min, parseFloat(getComputedStyle(el).fontSize), el.getBoundingClientRect().height);
  }
  b.probeLegendTexts = String(texts);
  b.probeLegendMin = String(min);
  const zooms = [];
  for (const id of ['ref', 'approx', 'ab', 'heatmap']) {
    const el = document.getElementById(id);
    const natural = el.tagName === 'IMG' ? el.naturalWidth : el.width;
    zooms.push(id + ':' + (el.getBoundingClientRect().width / natural) + ':' + getComputedStyle(el).imageRendering);
  }
  b.probeZooms = zooms.join(' ');
  b.probeSections = Array.from(document.querySelectorAll('h2')).map((h) => h.textContent).join('|');
  b.probeStatsTables = String(document.querySelectorAll('section.row-detail[data-row="3"] table.stats').length);
});
</script>)";

// Writes `report_dir`'s page (glassbench report), a copy of it with `probe` before </body> as
// probe.html, and loads that copy with `fragment` appended to its URL.
test::RunResult load_probed_report(const std::string& report_dir, const char* probe, const std::string& fragment = "") {
    const auto built = test::run_glassbench({"report", report_dir});
    if (built.exit_code != 0) throw std::runtime_error("glassbench report failed: " + built.err);
    std::string html = test::read_file(report_dir + "/report.html");
    const auto end = html.rfind("</body>");
    if (end == std::string::npos) throw std::runtime_error(report_dir + "/report.html: no </body>");
    html.insert(end, probe);
    test::write_file(report_dir + "/probe.html", html);
    return load_page("file://" + report_dir + "/probe.html" + fragment, report_dir + "/shot.png");
}

// The probe's data-probe-zooms on <body>: every one of the four images at a whole number of
// screen pixels per image pixel (at least 1), drawn pixelated.
void expect_integer_zooms(const std::string& body) {
    std::stringstream zooms(attribute(body, "data-probe-zooms"));
    int images = 0;
    for (std::string z; zooms >> z; ++images) {
        const auto a = z.find(':'), b = z.rfind(':');
        const double zoom = std::stod(z.substr(a + 1, b - a - 1));
        EXPECT_GE(zoom, 1.0) << z;
        EXPECT_DOUBLE_EQ(zoom, std::round(zoom)) << z;
        EXPECT_EQ(z.substr(b + 1), "pixelated") << z;
    }
    EXPECT_EQ(images, 4);
}

TEST(ReportBrowser, EverySectionIsThereLegendsAreLegibleAndImagesSitAtIntegerZoom) {
    const std::string dir = test::make_temp_dir("report-browser-probe");
    test::write_report_fixture(dir);
    const auto r = load_probed_report(dir, kProbe, "#row=3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(console_lines(r.err).empty()) << console_lines(r.err).front();
    const std::string body = find_tag(r.out, "<body[^>]*>");
    for (const char* section : {"Images", "All points", "Charts"})
        EXPECT_NE(attribute(body, "data-probe-sections").find(section), std::string::npos) << section << ": " << body;
    // The legend is HTML/SVG text at the page's resolution: heading, tick labels and notes.
    EXPECT_GE(std::stoi(attribute(body, "data-probe-legend-texts")), 5) << body;
    // 12 CSS px: the smallest text size the page's own tables use (0.9 x 14 px body, rounded down),
    // where the box-filtered PNG legend measured 5 px.
    EXPECT_GE(std::stod(attribute(body, "data-probe-legend-min")), 12.0) << body;
    expect_integer_zooms(body);
    // One statistics table for the point (region x map rows), not one per map.
    EXPECT_EQ(attribute(body, "data-probe-stats-tables"), "1");
    fs::remove_all(dir);
}

TEST(ReportBrowser, TheConsoleCheckSeesAnUncaughtScriptError) {
    const std::string dir = test::make_temp_dir("report-browser-control");
    test::write_file(dir + "/broken.html", "<!DOCTYPE html><html><body><script>undefined_function();</script></body></html>");
    const auto r = load_page("file://" + dir + "/broken.html", dir + "/shot.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto lines = console_lines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find("undefined_function"), std::string::npos) << lines[0];
    fs::remove_all(dir);
}

// A compare directory's page (`glassbench compare REF TEST -o DIR`, then `report DIR`): the same
// viewer over one row, so the same probe measures it.
TEST(ReportBrowser, ACompareReportLoadsCleanlyWithItsImagesAtIntegerZoomAndItsLegendAsText) {
    const std::string dir = test::make_temp_dir("report-browser-compare");
    test::write_report_fixture(dir);
    const auto compared = test::run_glassbench({"compare", dir + "/ref/ior1.52.exr", dir + "/points/00003/approx.exr", "-o", dir + "/compare"});
    ASSERT_EQ(compared.exit_code, 0) << compared.err;
    const auto r = load_probed_report(dir + "/compare", kProbe);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(console_lines(r.err).empty()) << console_lines(r.err).front();
    const std::string body = find_tag(r.out, "<body[^>]*>");
    EXPECT_EQ(attribute(body, "data-ready"), "1") << body;
    EXPECT_EQ(attribute(body, "data-decoded"), "2") << body;  // the reference and the test
    for (const char* section : {"Images", "PSNR and RMSE per region", "Inputs and options"})
        EXPECT_NE(attribute(body, "data-probe-sections").find(section), std::string::npos) << section << ": " << body;
    EXPECT_GE(std::stoi(attribute(body, "data-probe-legend-texts")), 5) << body;
    EXPECT_GE(std::stod(attribute(body, "data-probe-legend-min")), 12.0) << body;  // as the sweep page's legend
    expect_integer_zooms(body);
    fs::remove_all(dir);
}

// A budget directory's page: a click on a header of its steps table sorts the rows by that column
// with the script the statistics tables use. The probe records the steps' order before and after
// clicking "error", then after a second click; it runs after the page's own scripts.
const char* kSortProbe = R"(<script>
window.addEventListener('load', () => {
  const table = document.getElementById('budget-steps');
  const order = () => Array.from(table.tBodies[0].rows).map((tr) => tr.children[0].textContent).join('|');
  const header = Array.from(table.querySelectorAll('thead th')).find((th) => th.textContent === 'error');
  const b = document.body.dataset;
  b.probeBefore = order();
  header.click();
  b.probeAscending = order();
  header.click();
  b.probeDescending = order();
  b.probeSortMark = header.dataset.sort || '';
});
</script>)";

TEST(ReportBrowser, ABudgetPagesStepsTableSortsByTheClickedColumn) {
    const std::string dir = test::make_temp_dir("report-browser-budget");
    test::write_budget_fixture(dir);
    const auto r = load_probed_report(dir, kSortProbe);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(console_lines(r.err).empty()) << console_lines(r.err).front();
    const std::string body = find_tag(r.out, "<body[^>]*>");
    // The fixture's steps in budget.json's order have errors 0.01, 0.05, 0.03.
    const std::string floor = "environment resampling (face_size 32)", seed = "seed fresnel (mesh)", exact = "exact Fresnel";
    EXPECT_EQ(attribute(body, "data-probe-before"), floor + "|" + seed + "|" + exact) << body;
    EXPECT_EQ(attribute(body, "data-probe-ascending"), floor + "|" + exact + "|" + seed) << body;
    EXPECT_EQ(attribute(body, "data-probe-descending"), seed + "|" + exact + "|" + floor) << body;
    EXPECT_EQ(attribute(body, "data-probe-sort-mark"), "down") << body;
    fs::remove_all(dir);
}
