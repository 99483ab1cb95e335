// The live page in a real browser: `glassbench live` writes a small page, headless Chromium
// (software WebGL2 through SwiftShader) loads it from file:// with ?capture=1, and the page writes
// the 8-bit pixels of its first frame, and of the frame after a scripted slider move, into the DOM
// (--dump-dom). They are compared with the raster library drawing the same scene with the same
// (RGBE round-tripped) cube map through OSMesa/llvmpipe, and the error figures with the same
// statistic computed on the CPU from the reference renderer's image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <sstream>

#include "glassbench/scene/glass.h"
#include "glassbench/experiments/html_report.h"
#include "glassbench/core/image.h"
#include "glassbench/live/live.h"
#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/assets.h"
#include "glassbench/scene/scene_file.h"
#include <fmt/format.h>
#include <cctype>
#include "page_bytes.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

const std::string kSource = GLASSBENCH_SOURCE_DIR;
const std::string kScene = kSource + "/assets/scenes/courtyard_fresnel.json";
const std::string kForest = kSource + "/assets/env/forest.exr";
// A shipped scene with dispersion (BK7): the page and the raster both use its per-channel indices.
const std::string kDispersionScene = kSource + "/assets/scenes/courtyard_dispersion.json";

// Small enough for CI on two cores: 128 x 128 pixels, 64-texel faces, two IORs, one sample.
LiveOptions test_options() {
    LiveOptions o;
    o.size = 128;
    o.face_size = 64;
    o.ior_grid = {1.33, 1.52};
    o.spp = 1;
    o.environments = {kForest};
    return o;
}

struct Capture {
    std::vector<std::uint8_t> rgba;  // rows from the top
    bool reference = false;
    double mean = 0.0;
    double p95 = 0.0;
    std::string shader_errors;  // the editor's error list when the frame was captured
    int compiles = 0;           // texts the editor had compiled by then
};

struct PageLoad {
    std::string dom;
    std::vector<std::string> console;  // the page's console messages but the driver's performance notes
    std::vector<Capture> captures;
};

std::string attribute(const std::string& tag, const std::string& name) {
    std::smatch a;
    return std::regex_search(tag, a, std::regex("\\bdata-" + name + "=\"([^\"]*)\"")) ? a[1].str() : std::string();
}

// Loads the page once with --dump-dom and parses the <pre id="gb-capture-N"> elements. With
// `virtual_ms`, Chromium runs the page's timers in virtual time up to that budget before the dump.
PageLoad load(const std::string& page, const std::string& query, int virtual_ms = 0) {
    const std::string profile = test::make_temp_dir("live-chromium");
    std::vector<std::string> args = {"120", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader",
         "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0", "--dump-dom"};
    if (virtual_ms > 0) args.push_back("--virtual-time-budget=" + std::to_string(virtual_ms));
    args.push_back("file://" + page + "?" + query);
    const auto r = test::run_program("/usr/bin/timeout", args);
    fs::remove_all(profile);
    if (r.exit_code != 0) throw std::runtime_error("chromium failed (run scripts/install-deps.sh?): " + r.err);
    PageLoad p{r.out, {}, {}};
    std::istringstream err(r.err);
    for (std::string line; std::getline(err, line);)
        if (line.find(":CONSOLE") != std::string::npos && line.find("GPU stall due to ReadPixels") == std::string::npos) p.console.push_back(line);
    // Found by hand: std::regex recurses per character and overflows the stack on 100 kB of base64.
    for (auto at = r.out.find("<pre id=\"gb-capture-"); at != std::string::npos; at = r.out.find("<pre id=\"gb-capture-", at + 1)) {
        const auto open_end = r.out.find('>', at), close = r.out.find("</pre>", open_end);
        const std::string tag = r.out.substr(at, open_end - at);
        Capture c;
        c.rgba = test::base64_decode(r.out.substr(open_end + 1, close - open_end - 1));
        c.reference = attribute(tag, "reference") == "1";
        c.shader_errors = attribute(tag, "shader-errors");
        c.compiles = std::stoi(attribute(tag, "compiles"));
        if (c.reference) c.mean = std::stod(attribute(tag, "mean")), c.p95 = std::stod(attribute(tag, "p95"));
        p.captures.push_back(c);
    }
    return p;
}

// The page's scene with the query's changes, drawn by the raster library.
Scene page_scene(const std::string& method, double bias) {
    Scene s = live_scene(load_scene(kScene), test_options());
    s.raster.method = method;
    s.material().fresnel_approx.bias = bias;
    return s;
}

// Whether the sphere covers pixel (x, y) and its eight neighbours: away from the silhouette, where
// the two rasterisers' coverage rules cannot differ.
bool interior(const Image& raster, int x, int y) {
    const int cov = raster.channel_index("coverage");
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= raster.width || yy >= raster.height || raster.at(xx, yy, cov) <= 0.0f) return false;
        }
    return true;
}

// 8-bit sRGB as the page's display pass writes it (exposure 0, clamped).
std::vector<std::uint8_t> to_srgb8(const Image& image) {
    std::vector<std::uint8_t> out;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                out.push_back(static_cast<std::uint8_t>(std::lround(255.0f * linear_to_srgb(std::clamp(image.at(x, y, c), 0.0f, 1.0f)))));
    return out;
}

// Fraction of pixels whose three 8-bit channels are all within `levels` of the raster's; with
// `interior_of`, only the pixels whose 3 x 3 neighbourhood that image's sphere covers entirely.
double agreement(const Capture& page, const std::vector<std::uint8_t>& raster, int levels = 1, const Image* interior_of = nullptr) {
    const std::size_t n = raster.size() / 3;
    std::size_t close = 0, counted = 0;
    for (std::size_t p = 0; p < n; ++p) {
        if (interior_of && !interior(*interior_of, static_cast<int>(p) % interior_of->width, static_cast<int>(p) / interior_of->width))
            continue;
        bool ok = true;
        for (int c = 0; c < 3; ++c) ok = ok && std::abs(int{page.rgba[4 * p + c]} - int{raster[3 * p + c]}) <= levels;
        close += ok;
        ++counted;
    }
    return static_cast<double>(close) / static_cast<double>(counted);
}

// The page's error statistic on the CPU: mean over R, G, B of |raster - reference| (reference
// RGBE round-tripped as embedded), over pixels either image covers.
double cpu_mean_error(const Image& raster, const Image& reference) {
    const RgbeImage rgbe = encode_rgbe(reference, reference.width);
    const int rc = raster.channel_index("coverage"), fc = reference.channel_index("coverage");
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < raster.height; ++y)
        for (int x = 0; x < raster.width; ++x) {
            if (raster.at(x, y, rc) <= 0.0f && std::lround(255.0f * reference.at(x, y, fc)) == 0) continue;
            float ref[3];
            decode_rgbe(&rgbe.bytes[4 * (static_cast<std::size_t>(y) * raster.width + x)], ref);
            for (int c = 0; c < 3; ++c) sum += std::abs(raster.at(x, y, c) - ref[c]) / 3.0;
            ++n;
        }
    return sum / static_cast<double>(n);
}

// Writes a page of `scene` by the CLI with test_options() (minus `--env` when `extra_env` is false,
// plus `more`) into a new temporary directory and returns it.
std::string write_test_page(const std::string& scene, bool extra_env, const std::vector<std::string>& more = {}) {
    const std::string dir = test::make_temp_dir("live-page");
    std::vector<std::string> args{"live", "--scene", scene, "-o", dir, "--size", "128", "--face-size", "64", "--ior-grid", "1.33,1.52", "--spp", "1"};
    if (extra_env) args.insert(args.end(), {"--env", kForest});
    args.insert(args.end(), more.begin(), more.end());
    const auto r = test::run_glassbench(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, dir + "/live.html\n");
    return dir;
}

class LivePage : public ::testing::Test {
protected:
    static void SetUpTestSuite() { s_dir = new std::string(write_test_page(kScene, true)); }
    static void TearDownTestSuite() {
        fs::remove_all(*s_dir);
        delete s_dir;
    }
    static std::string page() { return *s_dir + "/live.html"; }
    static std::string* s_dir;
};
std::string* LivePage::s_dir = nullptr;

}  // namespace

// Issue 8: every channel within 1/255 on 99% of pixels. The sphere shaders take the eye ray from
// gl_FragCoord and interpolate the mesh normal themselves (surface.glsl), so SwiftShader and
// llvmpipe agree off the silhouette: measured at this test's 128 x 128 with 64-texel faces, 100% of
// the interior pixels within one level for every program and both environments, 99.93-99.95% of
// all pixels (99.82-99.93% exactly equal); the 8-12 pixels that differ by more all lie on the
// silhouette, where the two rasterisers' coverage rules differ for pixels whose centre the edge
// passes closely (docs/live.md).
constexpr double kWithinOneLevel = 0.99;          // the bound, over the whole image
constexpr double kInteriorWithinOneLevel = 0.999; // off the silhouette: at most ~6 of ~6100 pixels

// The page's first frame against the raster, whole image and interior, printed for docs/live.md.
void expect_agreement(const Capture& page, const Image& raster, const std::string& what) {
    const auto raster8 = to_srgb8(raster);
    const double all = agreement(page, raster8), inner = agreement(page, raster8, 1, &raster), exact = agreement(page, raster8, 0);
    std::printf("agreement %s: %.4f within 1 level (%.4f exactly), interior %.4f\n", what.c_str(), all, exact, inner);
    EXPECT_GE(all, kWithinOneLevel) << what;
    EXPECT_GE(inner, kInteriorWithinOneLevel) << what;
}

TEST_F(LivePage, FirstFrameMatchesTheRasterWithinOneLevelOn99PercentOfPixels) {
    for (const std::string method : {"normal", "reflect", "refract", "fresnel", "fresnel-exact", "sphere-exact"}) {
        const PageLoad p = load(page(), "capture=1&method=" + method);
        ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
        const Scene s = page_scene(method, 0.1);
        expect_agreement(p.captures[0], render_raster(s, live_environment(s, test_options())), method);
    }
}

TEST_F(LivePage, TheSecondEnvironmentMatchesTheRasterToo) {
    const PageLoad p = load(page(), "capture=1&env=forest");
    ASSERT_EQ(p.captures.size(), 1u);
    Scene s = page_scene("fresnel", 0.1);
    s.environment.equirect = kForest;
    expect_agreement(p.captures[0], render_raster(s, live_environment(s, test_options())), "fresnel, forest");
}

// The dispersion program against a shipped scene with dispersion (BK7 at the scene's wavelengths):
// the page adds the scene's offsets (its indices minus its ior) to the IOR slider, which starts at
// the scene's ior, so both renderers refract each channel with the scene's own index. Same bounds.
TEST(LiveDispersion, FirstFrameMatchesTheRasterWithTheScenesIndices) {
    const std::string dir = write_test_page(kDispersionScene, false);
    const PageLoad p = load(dir + "/live.html", "capture=1&method=dispersion");
    fs::remove_all(dir);
    ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
    const Scene s = live_scene(load_scene(kDispersionScene), test_options());
    ASSERT_EQ(s.raster.method, "dispersion");
    ASSERT_TRUE(s.material().dispersion.has_value());
    expect_agreement(p.captures[0], render_raster(s, live_environment(s, test_options())), "dispersion");
}

// A scene whose own indices are not BK7's (F2, a flint, disperses about 1.7 times as much) must be
// drawn with them, not with the BK7 offsets the page falls back to without scene dispersion: the
// frame matches the raster with F2's indices and fails the bound against the one with the BK7
// fallback (measured 99.93% and 91.5%: the fallback moves about a fifth of the sphere's pixels).
TEST(LiveDispersion, ThePageTakesTheScenesOwnIndicesNotBk7s) {
    Scene scene = load_scene(kDispersionScene);
    scene.material().dispersion_glass = "F2";
    scene.material().dispersion = sellmeier_indices("F2", scene.material().wavelengths_nm);
    scene.material().ior = scene.material().dispersion->g;
    LiveOptions o = test_options();
    o.environments.clear();
    o.ior_grid.clear();  // only the scene's ior: three references
    const std::string dir = test::make_temp_dir("live-f2");
    write_live_page(scene, o, dir);
    const PageLoad p = load(dir + "/live.html", "capture=1&method=dispersion");
    fs::remove_all(dir);
    ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
    const Scene own = live_scene(scene, o);
    Scene fallback = own;
    const glm::dvec3 bk7 = sellmeier_indices("BK7", scene.material().wavelengths_nm);
    fallback.material().dispersion = glm::dvec3(scene.material().ior) + bk7 - glm::dvec3(bk7.g);
    const Environment env = live_environment(own, o);
    expect_agreement(p.captures[0], render_raster(own, env), "dispersion, F2");
    const double with_fallback = agreement(p.captures[0], to_srgb8(render_raster(fallback, env)));
    std::printf("agreement with the BK7 fallback: %.4f\n", with_fallback);
    EXPECT_LT(with_fallback, kWithinOneLevel);
}

// Moving the bias slider (a scripted input event) redraws the image as the raster draws it with the
// new bias, and the page's mean error follows the CPU's: raising the bias from 0.1 to 0.5 adds
// reflection the glass does not have, so the error grows (measured: mean 0.977 -> 1.116).
TEST_F(LivePage, MovingTheBiasSliderChangesTheImageAndTheErrorAsTheRasterDoes) {
    const PageLoad p = load(page(), "capture=1&then=bias:0.5");
    ASSERT_EQ(p.captures.size(), 2u);
    const Scene before = page_scene("fresnel", 0.1), after = page_scene("fresnel", 0.5);
    const Environment env = live_environment(before, test_options());
    const Image raster_before = render_raster(before, env), raster_after = render_raster(after, env);
    EXPECT_GE(agreement(p.captures[1], to_srgb8(raster_after)), kWithinOneLevel);
    EXPECT_LT(agreement(p.captures[1], to_srgb8(raster_before)), 0.9);  // the sphere (about 40% of pixels) changed
    const Image reference = ReferenceRenderer(before, env).render().image;
    ASSERT_TRUE(p.captures[0].reference && p.captures[1].reference);
    const double cpu_before = cpu_mean_error(raster_before, reference), cpu_after = cpu_mean_error(raster_after, reference);
    // SwiftShader's and llvmpipe's float rounding differ far below 1% of the error itself.
    EXPECT_NEAR(p.captures[0].mean, cpu_before, 0.01 * cpu_before);
    EXPECT_NEAR(p.captures[1].mean, cpu_after, 0.01 * cpu_after);
    std::printf("mean before %g after %g, cpu %g %g\n", p.captures[0].mean, p.captures[1].mean, cpu_before, cpu_after);
    EXPECT_GT(p.captures[1].mean, 1.05 * p.captures[0].mean);
    EXPECT_GE(p.captures[1].p95, p.captures[1].mean);
}

TEST_F(LivePage, SaysSoWhenNoReferenceExistsForTheSettings) {
    for (const std::string query : {"ior=1.4", "normal_map=bumps", "orbit=30", "method=normal"}) {
        const PageLoad p = load(page(), "capture=1&" + query);
        ASSERT_EQ(p.captures.size(), 1u) << query;
        EXPECT_FALSE(p.captures[0].reference) << query;
        EXPECT_NE(p.dom.find("<p id=\"no_reference\">No reference for the current settings"), std::string::npos) << query;
    }
    const PageLoad on_grid = load(page(), "capture=1&ior=1.33");
    EXPECT_TRUE(on_grid.captures.at(0).reference);
}


// Issue 21: the URL is validated. An unknown method or environment and a non-number are ignored
// with a message on the page (the frame is then the scene's own), and a number beyond its slider is
// clamped to the slider's end: bias=3.5 draws as bias 1, the slider's maximum.
TEST_F(LivePage, UrlParametersAreValidatedAndSaidOnThePage) {
    const PageLoad p = load(page(), "capture=1&method=foo&env=nosuch&ior=abc&bias=3.5");
    ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
    for (const std::string note : {"method=foo ignored: not one of", "env=nosuch ignored: not one of courtyard",
                                   "ior=abc ignored: not a number", "bias=3.5 clamped to 1 (the slider runs from -1 to 1)"})
        EXPECT_NE(p.dom.find(note), std::string::npos) << note << "\n" << p.dom.substr(0, 3000);
    EXPECT_EQ(p.dom.find("<p id=\"url_notes\" hidden"), std::string::npos);
    EXPECT_EQ(p.dom.find("<p id=\"failure\">"), std::string::npos);  // no exception reached the page
    const Scene s = page_scene("fresnel", 1.0);
    expect_agreement(p.captures[0], render_raster(s, live_environment(s, test_options())), "fresnel, bias clamped to 1");
    const PageLoad high = load(page(), "capture=1&ior=3.5");
    ASSERT_EQ(high.captures.size(), 1u);
    EXPECT_EQ(attribute(high.dom.substr(high.dom.find("<pre id=\"gb-capture-0\""), 400), "ior"), "2.5");
    EXPECT_NE(high.dom.find("ior=3.5 clamped to 2.5"), std::string::npos);
    const PageLoad clean = load(page(), "capture=1&bias=0.2");
    EXPECT_NE(clean.dom.find("<p id=\"url_notes\" hidden"), std::string::npos);  // nothing to say
}

// The live sphere-exact program absorbs as the raster's does (Beer-Lambert over the path inside):
// its frame matches the raster with the scene's absorption under the same bounds, and misses the
// frame without absorption by far (exp(-sigma * length) darkens every refracted pixel). The page
// says which programs model it.
TEST(LiveAbsorption, SphereExactAbsorbsAsTheRasterDoes) {
    Scene scene = load_scene(kScene);
    scene.material().absorption = glm::dvec3(0.5, 1.0, 2.0);
    LiveOptions o = test_options();
    o.environments.clear();
    o.ior_grid.clear();
    const std::string dir = test::make_temp_dir("live-absorption");
    write_live_page(scene, o, dir);
    const PageLoad p = load(dir + "/live.html", "capture=1&method=sphere-exact");
    fs::remove_all(dir);
    ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
    EXPECT_NE(p.dom.find("sphere-exact models it, as the raster does"), std::string::npos);
    Scene s = live_scene(scene, o);
    s.raster.method = "sphere-exact";
    const Environment env = live_environment(s, o);
    expect_agreement(p.captures[0], render_raster(s, env), "sphere-exact with absorption");
    Scene clear = s;
    clear.material().absorption = glm::dvec3(0.0);
    EXPECT_LT(agreement(p.captures[0], to_srgb8(render_raster(clear, env))), kWithinOneLevel);
}

namespace {

const std::string kTwoObjects = kSource + "/assets/scenes/glass_beside_chrome.json";
const std::string kTorus = kSource + "/assets/scenes/torus_glass.json";
const std::string kNearbyRoom = kSource + "/assets/scenes/nearby_room.json";

// Whether the page loaded without a console message (an uncaught exception, a WebGL error; the
// driver's notes that a readback stalls aside), without an exception reaching it (window.onerror
// fills #failure), and finished its first frames.
bool page_ran_cleanly(const PageLoad& p) {
    for (const auto& line : p.console) ADD_FAILURE() << "console: " << line;
    return p.console.empty() && p.dom.find("<p id=\"failure\" hidden") != std::string::npos && p.dom.find("data-ready=\"1\"") != std::string::npos;
}

// The raster of `scene_file` as the page draws it, with its meshes.
Image page_raster(const std::string& scene_file, const std::string& method) {
    Scene s = live_scene(load_scene(scene_file), test_options());
    s.raster.method = method;
    const std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(s);
    const Environment env = live_environment(s, test_options());
    return render_raster(s, RenderAssets(env, nullptr, meshes.empty() ? nullptr : &meshes));
}

std::string url_encode(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.') out += static_cast<char>(c);
        else out += fmt::format("%{:02X}", c);
    }
    return out;
}

}  // namespace

// Several objects: the page draws each with the program and its own material (the glass sphere
// and the chrome one of glass_beside_chrome), from the raster's own triangles and uniforms, so the
// frame agrees with the OSMesa raster under the single sphere's bounds: the two rasterisers still
// differ only on silhouettes, now two of them (interior: both spheres' pixels off their rims).
TEST(LiveObjects, TwoObjectsRenderAsTheRasterDoes) {
    const std::string dir = write_test_page(kTwoObjects, false);
    for (const std::string method : {"fresnel", "fresnel-exact", "reflect"}) {
        const PageLoad p = load(dir + "/live.html", "capture=1&method=" + method);
        ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
        EXPECT_TRUE(page_ran_cleanly(p)) << method;
        EXPECT_TRUE(p.captures[0].reference) << method;  // the multi-object reference exists at the scene's point
        expect_agreement(p.captures[0], page_raster(kTwoObjects, method), "two objects, " + method);
    }
    fs::remove_all(dir);
}

// A closed triangle mesh (the torus): the page draws the placed triangles the raster uploads; the
// normals are interpolated in the fragment shader from the triangle's corners as on the sphere, so
// the same bounds hold. sphere-exact cannot draw a mesh: the page lists it as unavailable with why.
TEST(LiveObjects, AMeshRendersAsTheRasterDoes) {
    const std::string dir = write_test_page(kTorus, false);
    const PageLoad p = load(dir + "/live.html", "capture=1");
    fs::remove_all(dir);
    ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
    EXPECT_TRUE(page_ran_cleanly(p));
    EXPECT_TRUE(p.captures[0].reference);
    expect_agreement(p.captures[0], page_raster(kTorus, "fresnel-exact"), "torus mesh, fresnel-exact");
    EXPECT_NE(p.dom.find("sphere-exact (sphere-exact traces a sphere in closed form and cannot draw objects[0], a mesh)"), std::string::npos);
    // The methods with passes before the frame are on the page too: only sphere-exact is refused.
    const auto note = p.dom.find("<p id=\"method_note\">");
    ASSERT_NE(note, std::string::npos);
    EXPECT_EQ(p.dom.substr(note, p.dom.find("</p>", note) - note),
              "<p id=\"method_note\">Not on this page: sphere-exact (sphere-exact traces a sphere in closed form and cannot draw objects[0], a mesh).");
}

namespace {

// The raster of `scene` (a page's scene: live_scene) with `method`, with its meshes and the page's
// environment.
Image scene_raster(Scene s, const std::string& method) {
    s.raster.method = method;
    const std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(s);
    const Environment env = live_environment(s, test_options());
    return render_raster(s, RenderAssets(env, nullptr, meshes.empty() ? nullptr : &meshes));
}

// Loads `page` at `method`, switches to `extra` and back (menu change events), and checks each
// switch: no console message or exception, the frame back at `method` is the first one bit for
// bit (no pass leaves state behind), and the frame at `extra` is not the first one. Returns the
// frame at `extra`.
Capture switch_methods(const std::string& page, const std::string& method, const std::string& extra) {
    const PageLoad p = load(page, "capture=1&method=" + method + "&then=method:" + extra + "&then=method:" + method);
    EXPECT_TRUE(page_ran_cleanly(p)) << method << " -> " << extra;
    if (p.captures.size() != 3u) {
        ADD_FAILURE() << p.dom.substr(0, 3000);
        return {};
    }
    EXPECT_EQ(p.captures[2].rgba, p.captures[0].rgba) << method << " -> " << extra << " -> " << method;
    EXPECT_NE(p.captures[1].rgba, p.captures[0].rgba) << extra;
    return p.captures[1];
}

}  // namespace

// Method two-sided on the page (docs/live.md): before each glass object's front pass, its back
// faces go into a frame-sized RGBA32F texture (normal, eye distance) with the raster's own ES 3.00
// back-face program, and the front pass (the raster's two-sided program, d_N per vertex from the
// C++) reads it. On the torus the exit point often lands on another part of the ring, and on the
// default sphere every refracted pixel reads the texture; both frames match the raster under the
// single-pass programs' bounds (issue 8's, kWithinOneLevel and kInteriorWithinOneLevel): the back
// faces are found from the pixel's own ray (surface.glsl) in both renderers and the projected exit
// normal is a bilinear read of RGBA32F texels both filter alike, so only the silhouettes differ.
// Measured: torus 99.96% within one level (99.87% exactly), interior 99.98%; sphere 99.93%
// (99.86%), interior 100%.
TEST(LiveObjects, TwoSidedDrawsTheBackFacePassAsTheRasterDoes) {
    const std::string torus = write_test_page(kTorus, false), sphere = write_test_page(kScene, false);
    const Capture on_torus = switch_methods(torus + "/live.html", "fresnel-exact", "two-sided");
    const Capture on_sphere = switch_methods(sphere + "/live.html", "fresnel", "two-sided");
    fs::remove_all(torus);
    fs::remove_all(sphere);
    ASSERT_FALSE(on_torus.rgba.empty() || on_sphere.rgba.empty());
    expect_agreement(on_torus, page_raster(kTorus, "two-sided"), "torus mesh, two-sided");
    expect_agreement(on_sphere, page_raster(kScene, "two-sided"), "sphere, two-sided");
    // The second refraction moves most refracted pixels: the frames are not fresnel-exact's.
    const double torus_single = agreement(on_torus, to_srgb8(page_raster(kTorus, "fresnel-exact")));
    const double sphere_single = agreement(on_sphere, to_srgb8(page_raster(kScene, "fresnel-exact")));
    std::printf("agreement with the raster's fresnel-exact: torus %.4f, sphere %.4f\n", torus_single, sphere_single);
    EXPECT_LT(torus_single, kWithinOneLevel);
    EXPECT_LT(sphere_single, kWithinOneLevel);
}

// Method dynamic-cube on the page: before the frame each object's cube of the rest of the scene
// (background, then the other objects with fresnel-exact at level 1, with dynamic-cube from level
// 2 on), six views whose uniforms and objects come from the C++ (raster_cube_faces), then the frame
// sampling it. On glass_beside_chrome the glass shows the chrome sphere and the chrome the glass,
// which fresnel-exact (the environment alone) does not: the frame matches the raster's
// dynamic-cube, at depth 1 and 2, and not its fresnel-exact, under the same bounds as the
// single-pass programs: the cube views' texels come from the same programs and uniforms, and the
// cubes are sampled linearly and seamlessly in both (ES 3.00 cube maps are always seamless, the
// raster enables it). Measured at 32 texels: 99.90% within one level (99.79-99.81% exactly),
// interior 100%, at both depths.
TEST(LiveObjects, DynamicCubeDrawsEachObjectsCubeAsTheRasterDoes) {
    for (const int depth : {1, 2}) {
        Scene scene = load_scene(kTwoObjects);
        scene.raster.dynamic_cube.size = 32;  // small: 12 faces of 32 x 32 per level
        scene.raster.dynamic_cube.depth = depth;
        LiveOptions o = test_options();
        o.environments.clear();
        const std::string dir = test::make_temp_dir("live-dynamic-cube");
        write_live_page(scene, o, dir);
        const Capture frame = switch_methods(dir + "/live.html", "fresnel-exact", "dynamic-cube");
        fs::remove_all(dir);
        ASSERT_FALSE(frame.rgba.empty());
        Scene s = live_scene(scene, o);
        expect_agreement(frame, scene_raster(s, "dynamic-cube"), fmt::format("two objects, dynamic-cube depth {}", depth));
        EXPECT_LT(agreement(frame, to_srgb8(scene_raster(s, "fresnel-exact"))), kWithinOneLevel);
        s.raster.dynamic_cube.depth = 3 - depth;  // the other depth
        const double other = agreement(frame, to_srgb8(scene_raster(s, "dynamic-cube")));
        std::printf("agreement with the raster at depth %d: %.4f\n", 3 - depth, other);
        EXPECT_LT(other, kWithinOneLevel);  // measured 98.69% both ways: the page draws the scene's depth
    }
}

namespace {

// The nearby room (environment.distance 5) with distances 5 and 10 and offsets -0.5, 0, 0.5.
std::string write_room_page() { return write_test_page(kNearbyRoom, false, {"--distance-grid", "2", "--offset-grid", "-0.5,0.5"}); }

double capture_mean(const PageLoad& p) {
    EXPECT_EQ(p.captures.size(), 1u);
    EXPECT_TRUE(!p.captures.empty() && p.captures[0].reference) << p.dom.substr(0, 3000);
    return p.captures.empty() ? 0.0 : p.captures[0].mean;
}

}  // namespace

// The distance slider: at a grid distance the page shows that distance's reference and error map;
// between grid points it says the distance is off the grid rather than showing another distance's
// reference. The offset slider the same along its grid.
TEST(LiveDistance, AGridDistanceHasAReferenceAndOffTheGridSaysWhy) {
    const std::string dir = write_room_page();
    const std::string page = dir + "/live.html";
    const PageLoad at_ten = load(page, "capture=1&distance=10");
    ASSERT_EQ(at_ten.captures.size(), 1u) << at_ten.dom.substr(0, 2000);
    EXPECT_TRUE(at_ten.captures[0].reference);
    EXPECT_NE(at_ten.dom.find("distance 10, offset 0"), std::string::npos);
    const PageLoad off = load(page, "capture=1&distance=7");
    ASSERT_EQ(off.captures.size(), 1u);
    EXPECT_FALSE(off.captures[0].reference);
    EXPECT_NE(off.dom.find("environment distance 7 is not on the grid (5, 10)"), std::string::npos) << off.dom.substr(0, 3000);
    const PageLoad moved = load(page, "capture=1&offset=0.5");
    EXPECT_TRUE(moved.captures.at(0).reference);
    EXPECT_NE(moved.dom.find("<p id=\"url_notes\" hidden"), std::string::npos);  // 0.5 is one of the slider's steps
    // Between the slider's steps (400 over [-0.5, 0.5]) an offset goes to the nearer, where the
    // dynamic cubes' views are: 0.1234 to -0.5 + 249 x 0.0025.
    const PageLoad between = load(page, "capture=1&offset=0.1234");
    EXPECT_NE(between.dom.find("offset=0.1234 moved to 0.1225, the slider's nearest step (steps of 0.0025)"), std::string::npos)
        << between.dom.substr(0, 3000);
    const PageLoad both = load(page, "capture=1&offset=0.5&distance=10");  // not on one axis from the scene's point
    EXPECT_FALSE(both.captures.at(0).reference);
    EXPECT_NE(both.dom.find("the references vary one axis at a time"), std::string::npos);
    fs::remove_all(dir);
}

// The offset slider moves object 0 along +x in the world the page draws: its frame at offset 0.5
// is the raster of the scene with the glass moved 0.5, under the first frame's bounds (the same
// programs, uniforms and triangles; the rasterisers differ on silhouettes only), and not the
// unmoved one's (the sphere, about a third of the frame, moved by a tenth of the frame).
TEST(LiveDistance, TheOffsetSliderDrawsTheMovedObjectAsTheRasterDoes) {
    const std::string dir = write_room_page();
    for (const std::string method : {"fresnel", "parallax"}) {
        const PageLoad p = load(dir + "/live.html", "capture=1&offset=0.5&method=" + method);
        ASSERT_EQ(p.captures.size(), 1u) << p.dom.substr(0, 2000);
        EXPECT_TRUE(page_ran_cleanly(p)) << method;
        EXPECT_TRUE(p.captures[0].reference) << method;  // 0.5 is on the offset grid
        Scene s = live_scene(load_scene(kNearbyRoom), test_options());
        s.raster.method = method;
        const Environment env = live_environment(s, test_options());
        const Image unmoved = render_raster(s, env);
        s.sphere().center.x += 0.5;
        expect_agreement(p.captures[0], render_raster(s, env), "offset 0.5, " + method);
        EXPECT_LT(agreement(p.captures[0], to_srgb8(unmoved)), 0.9) << method;
    }
    fs::remove_all(dir);
}

// The parallax program looks the nearby room up where the ray meets its sphere, as the reference
// does, so at each grid distance its error over the object is below that of fresnel-exact, the same
// program looking up by direction alone. On the forest: under the courtyard's sun the glass's error
// is dominated by where the one refraction (both programs ignore the exit) puts the sun, and the
// means measured 0.369 (parallax) against 0.332. The mirror's error (reflect, one lookup and no
// refraction) shows the parallax the direction lookup ignores grow as the environment nears:
// measured 0.259 at distance 10 and 0.391 at 5, on the courtyard; parallax 0.105 / fresnel-exact
// 0.115 at 5 and 0.109 / 0.125 at 10 on the forest.
TEST(LiveDistance, ParallaxErrsLessThanTheDirectionLookupAtAGridDistance) {
    const std::string dir = write_test_page(kNearbyRoom, true, {"--distance-grid", "2", "--offset-grid", "-0.5,0.5"});
    const std::string page = dir + "/live.html";
    for (const std::string distance : {"5", "10"}) {
        const double parallax = capture_mean(load(page, "capture=1&env=forest&method=parallax&distance=" + distance));
        const double exact = capture_mean(load(page, "capture=1&env=forest&method=fresnel-exact&distance=" + distance));
        std::printf("object error at distance %s, forest: parallax %g, fresnel-exact %g\n", distance.c_str(), parallax, exact);
        EXPECT_LT(parallax, exact) << distance;
    }
    const double near = capture_mean(load(page, "capture=1&method=reflect"));
    const double far = capture_mean(load(page, "capture=1&method=reflect&distance=10"));
    fs::remove_all(dir);
    std::printf("mirror's error: %g at distance 5, %g at 10\n", near, far);
    EXPECT_GT(near, far);
}

// Expects `frame` to be what the raster draws with the user shader `text` (method shader, the
// page's scene); returns the page's environment.
Environment expect_the_raster_of_user_shader(const Capture& frame, const std::string& text, const std::string& what) {
    Scene s = page_scene("shader", 0.1);
    s.raster.shader = "editor.glsl";  // named for validation; the text is handed over as the asset
    const UserShader user{"editor.glsl", text};
    Environment env = live_environment(s, test_options());
    expect_agreement(frame, render_raster(s, RenderAssets(env, nullptr, nullptr, &user)), what);
    return env;
}

// The editor: a syntax error on the text's third line is shown inline as line 3 while the frame on
// screen stays the last good one (identical pixels); a text that compiles again is drawn, and
// matches the raster drawing the same user shader.
TEST(LiveEditor, ASyntaxErrorIsShownAtItsLineAndFixingItRendersAgain) {
    const std::string dir = write_test_page(kScene, false);
    const std::string broken = "vec3 user_shade(Surface s) {\n    vec3 c = env(reflect(s.incident, s.normal));\n    return c +;\n}\n";
    const std::string fixed = "vec3 user_shade(Surface s) {\n    vec3 c = env(reflect(s.incident, s.normal));\n    return c;\n}\n";
    const PageLoad p = load(dir + "/live.html", "capture=1&then=shader_text:" + url_encode(broken) + "&then=shader_text:" + url_encode(fixed));
    fs::remove_all(dir);
    ASSERT_EQ(p.captures.size(), 3u) << p.dom.substr(0, 3000);
    EXPECT_EQ(p.captures[1].rgba, p.captures[0].rgba);  // the last good frame is kept
    EXPECT_EQ(p.captures[1].shader_errors.rfind("line 3: ", 0), 0u) << p.captures[1].shader_errors;
    EXPECT_EQ(p.captures[2].shader_errors, "");
    const Environment env = expect_the_raster_of_user_shader(p.captures[2], fixed, "editor's user shader");
    EXPECT_LT(agreement(p.captures[2], to_srgb8(render_raster(page_scene("fresnel", 0.1), env))), 0.9);  // it changed
}

// The editor compiles when the typing stops: four input events in one task (a fast typist's burst,
// the text unfinished in the first three) change neither the frame nor the compile count, since no
// timer runs inside a task; once the editor's delay has run out (in virtual time) one compile draws
// the whole text, as the raster draws that user shader.
TEST(LiveEditor, ABurstOfEditsCompilesOnceWhenTheTypingStops) {
    const std::string dir = write_test_page(kScene, false);
    const std::string text = "vec3 user_shade(Surface s) {\n    return env(reflect(s.incident, s.normal)) * 0.5;\n}\n";
    const PageLoad p = load(dir + "/live.html", "capture=1&typed=" + url_encode(text), 10000);
    fs::remove_all(dir);
    ASSERT_EQ(p.captures.size(), 3u) << p.dom.substr(0, 3000);
    EXPECT_EQ(p.captures[0].compiles, 0);
    EXPECT_EQ(p.captures[1].compiles, 0);  // typing: nothing compiled yet
    EXPECT_TRUE(p.captures[1].rgba == p.captures[0].rgba) << "the frame changed while typing";
    EXPECT_EQ(p.captures[2].compiles, 1);  // the burst: one compile, of the whole text
    EXPECT_EQ(p.captures[2].shader_errors, "");
    expect_the_raster_of_user_shader(p.captures[2], text, "typed user shader");
}
