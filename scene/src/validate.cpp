#include "glassbench/scene/validate.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/core/error.h"
#include "glassbench/scene/camera.h"

namespace glassbench {

namespace {

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Builds "<source>: <field>: <rule>, got <value>" messages for one scene.
class Checker {
public:
    explicit Checker(std::string source) : m_source(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        throw InputError(fmt::format("{}: {}: {}", m_source, field, problem));
    }
    void range(const std::string& field, long long value, IntRange r) const {
        if (value < r.lo || value > r.hi) fail(field, fmt::format("must be in [{}, {}], got {}", r.lo, r.hi, value));
    }
    void positive(const std::string& field, double value) const {
        if (!(std::isfinite(value) && value > 0.0)) fail(field, fmt::format("must be > 0, got {}", value));
    }
    void finite(const std::string& field, double value) const {
        if (!std::isfinite(value)) fail(field, fmt::format("must be finite, got {}", value));
    }
    void finite(const std::string& field, const glm::dvec3& v) const {
        if (!finite3(v)) fail(field, fmt::format("must be finite, got [{}, {}, {}]", v.x, v.y, v.z));
    }

private:
    std::string m_source;
};

void check_camera(const Checker& c, const CameraSettings& cam) {
    c.finite("camera.eye", cam.eye);
    c.finite("camera.target", cam.target);
    c.finite("camera.up", cam.up);
    c.finite("camera.orbit_deg", cam.orbit_deg);
    if (!(cam.fov_y > 0.0 && cam.fov_y < 180.0)) c.fail("camera.fov_y", fmt::format("must be in (0, 180) degrees, got {}", cam.fov_y));
    c.range("camera.width", cam.width, kImageSideRange);
    c.range("camera.height", cam.height, kImageSideRange);
    if (glm::length(cam.target - cam.eye) < 1e-9) c.fail("camera.target", "must differ from camera.eye");
    if (glm::length(cam.up) < 1e-12) c.fail("camera.up", "must not be the zero vector");
    const glm::dvec3 view = glm::normalize(cam.target - cam.eye);
    if (glm::length(glm::cross(view, glm::normalize(cam.up))) < 1e-6)
        c.fail("camera.up", "must not be parallel to the view direction (target - eye)");
}

void check_sphere(const Checker& c, const Scene& s) {
    c.finite("sphere.center", s.sphere.center);
    c.positive("sphere.radius", s.sphere.radius);
    c.range("sphere.tessellation.segments", s.sphere.segments, kSegmentsRange);
    c.range("sphere.tessellation.rings", s.sphere.rings, kRingsRange);
    const double d = glm::length(orbited_eye(s.camera) - s.sphere.center);
    if (d <= s.sphere.radius * (1.0 + 1e-9))
        c.fail("camera.eye", fmt::format("is inside the sphere (distance {} <= radius {})", d, s.sphere.radius));
}

// A finite environment is a sphere around the scene: the eye and the sphere must lie strictly inside
// it, or rays would start beyond what they look up.
void check_environment_distance(const Checker& c, const Scene& s) {
    const EnvironmentSettings& e = s.environment;
    if (!e.finite()) {
        if (!std::isinf(e.distance) || e.distance < 0.0) c.fail("environment.distance", fmt::format("must be > 0 or \"infinite\", got {}", e.distance));
        if (e.center != glm::dvec3(0.0)) c.fail("environment.center", "needs a finite environment.distance");
        return;
    }
    if (!(e.distance > 0.0 && e.distance <= kMaxEnvironmentDistance))
        c.fail("environment.distance", fmt::format("must be in (0, {}] or \"infinite\", got {}", kMaxEnvironmentDistance, e.distance));
    c.finite("environment.center", e.center);
    const double eye = glm::length(orbited_eye(s.camera) - e.center);
    if (!(eye < e.distance))
        c.fail("camera.eye", fmt::format("must be inside the environment's sphere (distance {} from its centre, radius {})", eye, e.distance));
    const double far_side = glm::length(s.sphere.center - e.center) + s.sphere.radius;
    if (!(far_side < e.distance))
        c.fail("sphere", fmt::format("must lie inside the environment's sphere (reaches {} from its centre, radius {})", far_side,
                                     e.distance));
}

void check_environment(const Checker& c, const EnvironmentSettings& e) {
    c.range("environment.face_size", e.face_size, kFaceSizeRange);
    c.finite("environment.rotation_deg", e.rotation_deg);
    if (e.kind == EnvironmentKind::constant) {
        const glm::dvec3 k = e.constant;
        if (!finite3(k) || std::min({k.x, k.y, k.z}) < 0.0 || std::max({k.x, k.y, k.z}) > kMaxRadiance)
            c.fail("environment.constant", fmt::format("must be finite and >= 0, and at most {}", kMaxRadiance));
    }
}

void check_material(const Checker& c, const MaterialSettings& m) {
    c.positive("material.ior", m.ior);
    c.positive("material.ior_outside", m.ior_outside);
    if (m.dispersion)
        for (int k = 0; k < 3; ++k)
            if (!(std::isfinite((*m.dispersion)[k]) && (*m.dispersion)[k] > 0.0))
                c.fail("material.dispersion.ior", fmt::format("every index must be > 0, got {}", (*m.dispersion)[k]));
    for (int k = 0; k < 3; ++k)
        if (!(std::isfinite(m.absorption[k]) && m.absorption[k] >= 0.0))
            c.fail("material.absorption", fmt::format("every coefficient must be finite and >= 0, got {}", m.absorption[k]));
    const double strength = m.normal_map.strength;
    if (!(strength >= 0.0 && strength <= kMaxNormalStrength))
        c.fail("material.normal_map.strength", fmt::format("must be in [0, {}], got {}", kMaxNormalStrength, strength));
    const FresnelApprox& f = m.fresnel_approx;
    c.finite("material.fresnel_approx.bias", f.bias);
    c.finite("material.fresnel_approx.scale", f.scale);
    if (!(std::isfinite(f.power) && f.power >= 0.0))
        c.fail("material.fresnel_approx.power", fmt::format("must be >= 0, got {}", f.power));
}

void check_reference(const Checker& c, const ReferenceSettings& r) {
    if (spp_side(r.spp) == 0)
        c.fail("reference.spp", fmt::format("must be a perfect square n*n in [{}, {}], got {}", kSppRange.lo, kSppRange.hi, r.spp));
    c.range("reference.max_depth", r.max_depth, kDepthRange);
    if (!(r.min_weight > 0.0 && r.min_weight < 1.0)) c.fail("reference.min_weight", fmt::format("must be in (0, 1), got {}", r.min_weight));
    if (r.seed > static_cast<unsigned long long>(kSeedRange.hi))
        c.fail("reference.seed", fmt::format("must be in [0, {}], got {}", kSeedRange.hi, r.seed));
}

void check_raster(const Checker& c, const Scene& s) {
    const RasterSettings& r = s.raster;
    if (r.method != kReferenceMethod) check_raster_method(r.method, s.source + ": raster.method");
    if (r.msaa != 1 && r.msaa != 2 && r.msaa != 4) c.fail("raster.msaa", fmt::format("must be 1, 2 or 4, got {}", r.msaa));
    c.range("raster.ssaa", r.ssaa, kSsaaRange);
    c.range("raster.bounces", r.bounces, kBouncesRange);
    const long long side = std::max(s.camera.width, s.camera.height) * static_cast<long long>(r.ssaa);
    if (side > kImageSideRange.hi)
        c.fail("raster.ssaa", fmt::format("{} x {}x{} pixels exceeds {} pixels per side", r.ssaa, s.camera.width,
                                          s.camera.height, kImageSideRange.hi));
}

}  // namespace

const std::vector<std::string>& raster_method_names() {
    static const std::vector<std::string> names = {"background", "normal", "reflect", "refract", "fresnel",
                                                   "dispersion", "fresnel-exact", "sphere-exact", "parallax"};
    return names;
}

void check_raster_method(const std::string& method, const std::string& where) {
    const auto& names = raster_method_names();
    if (std::find(names.begin(), names.end(), method) == names.end())
        throw InputError(fmt::format("{}: unknown raster method \"{}\" (valid: {})", where, method, fmt::join(names, ", ")));
}

int spp_side(long long spp) {
    if (spp < kSppRange.lo || spp > kSppRange.hi) return 0;
    const auto n = static_cast<long long>(std::llround(std::sqrt(static_cast<double>(spp))));
    return n * n == spp ? static_cast<int>(n) : 0;
}

void validate_scene(const Scene& scene) {
    const Checker c(scene.source);
    check_camera(c, scene.camera);
    check_sphere(c, scene);
    check_environment(c, scene.environment);
    check_environment_distance(c, scene);
    check_material(c, scene.material);
    check_reference(c, scene.reference);
    check_raster(c, scene);
}

void validate_camera(const CameraSettings& camera, const std::string& source) { check_camera(Checker(source), camera); }

}  // namespace glassbench
