#include "glassbench/scene/provenance.h"

#include <cstdint>

#include <fmt/format.h>

#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

namespace {

// FNV-1a 64-bit hash of the scene's complete JSON (scene_to_json), as 16 hex digits: the same
// scene gives the same hash whatever file it came from.
std::string scene_hash(const Scene& scene) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis
    for (const unsigned char c : scene_to_json(scene).dump()) {
        h ^= c;
        h *= 1099511628211ull;  // FNV prime
    }
    return fmt::format("{:016x}", h);
}

// glassbench's version (CMake's project version).
const char* glassbench_version() { return GLASSBENCH_VERSION; }

std::string grid(int n) { return fmt::format("{}x{}", n, n); }

std::string environment_name(const Scene& scene, EnvironmentLookup lookup, int face_size) {
    if (lookup == EnvironmentLookup::cube) return fmt::format("cube {}", face_size);
    static const char* const kinds[] = {"equirect", "faces", "procedural", "constant"};
    return fmt::format("source {}", kinds[static_cast<int>(scene.environment.kind)]);
}

Attributes common(const Scene& scene, const char* renderer, int face_size) {
    return {{"renderer", renderer}, {"face_size", std::to_string(face_size)}, {"scene_hash", scene_hash(scene)},
            {"version", glassbench_version()}};
}

}  // namespace

Attributes reference_provenance(const Scene& scene, int face_size) {
    const ReferenceSettings& r = scene.reference;
    const int n = spp_side(r.spp);
    const bool stratified = r.sampling == PixelSampling::stratified && r.spp > 1;
    Attributes a = common(scene, "reference", face_size);
    a.insert(a.end(), {{"spp", std::to_string(r.spp)},
                       {"sampling", r.sampling == PixelSampling::grid ? "grid" : "stratified"},
                       {"footprint", (stratified ? "stratified " : "grid ") + grid(n)},
                       {"environment", environment_name(scene, r.environment, face_size)},
                       {"max_depth", std::to_string(r.max_depth)},
                       {"min_weight", fmt::format("{}", r.min_weight)}});
    if (r.spectral > 0) a.push_back({"spectral", fmt::format("{} wavelengths, {:g}-{:g} nm", r.spectral, kSpectralRangeNm[0], kSpectralRangeNm[1])});
    return a;
}

Attributes raster_provenance(const Scene& scene, int face_size) {
    const RasterSettings& r = scene.raster;
    Attributes a = common(scene, "raster", face_size);
    a.insert(a.end(), {{"method", r.method},
                       {"msaa", std::to_string(r.msaa)},
                       {"ssaa", std::to_string(r.ssaa)},
                       {"background", r.background == BackgroundRays::exact ? "exact" : "seed"},
                       {"footprint", "grid " + grid(r.ssaa) + (r.msaa > 1 ? fmt::format(", msaa {}", r.msaa) : "")},
                       {"environment", environment_name(scene, EnvironmentLookup::cube, face_size)},
                       {"lookup", parallax_lookup(r) ? "parallax" : "direction"}});
    return a;
}

std::string reference_kind_label(int wavelengths) {
    return wavelengths > 0 ? fmt::format("spectral reference, {} wavelengths", wavelengths) : "RGB reference";
}

int spectral_wavelengths(const Attributes& attributes) {
    const std::string value = attribute(attributes, "spectral");
    int n = 0;
    for (const char c : value) {
        if (c < '0' || c > '9') break;
        n = 10 * n + (c - '0');
        if (n > kSpectralRange.hi) return 0;  // not a count reference_provenance writes
    }
    return n;
}

std::string attribute(const Attributes& attributes, const std::string& key) {
    for (const auto& [k, v] : attributes)
        if (k == key) return v;
    return {};
}

std::vector<std::string> provenance_mismatches(const Attributes& reference, const Attributes& test) {
    std::vector<std::string> out;
    for (const char* key : {"footprint", "environment"}) {
        const std::string a = attribute(reference, key), b = attribute(test, key);
        if (!a.empty() && !b.empty() && a != b) out.push_back(fmt::format("{}s differ: {} vs {}", key, a, b));
    }
    return out;
}


}  // namespace glassbench
