#include "glassbench/scene/validate.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/core/error.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/mesh_file.h"

namespace glassbench {

bool spectral_traceable(const MaterialSettings& m) { return m.kind != MaterialKind::glass || !m.dispersion || m.glass_holds(); }

namespace {

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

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
    void coordinates(const std::string& field, const glm::dvec3& v) const {
        if (max_abs(v) > kMaxCoordinate)
            fail(field, fmt::format("every coordinate must be within +-{:g} (float precision), got [{:g}, {:g}, {:g}]", kMaxCoordinate, v.x, v.y, v.z));
    }
    void index(const std::string& field, double value) const {
        if (!(value >= kMinIor && value <= kMaxIor))
            fail(field, fmt::format("must be in [{:g}, {:g}] (float precision), got {}", kMinIor, kMaxIor, value));
    }

private:
    std::string m_source;
};

void check_camera(const Checker& c, const CameraSettings& cam) {
    c.finite("camera.eye", cam.eye);
    c.finite("camera.target", cam.target);
    c.finite("camera.up", cam.up);
    c.finite("camera.orbit_deg", cam.orbit_deg);
    c.coordinates("camera.eye", orbited_eye(cam));
    c.coordinates("camera.target", cam.target);
    if (!(cam.fov_y > 0.0 && cam.fov_y < 180.0)) c.fail("camera.fov_y", fmt::format("must be in (0, 180) degrees, got {}", cam.fov_y));
    c.range("camera.width", cam.width, kImageSideRange);
    c.range("camera.height", cam.height, kImageSideRange);
    if (glm::length(cam.target - cam.eye) < 1e-9) c.fail("camera.target", "must differ from camera.eye");
    if (glm::length(cam.up) < 1e-12) c.fail("camera.up", "must not be the zero vector");
    const glm::dvec3 view = glm::normalize(cam.target - cam.eye);
    if (glm::length(glm::cross(view, glm::normalize(cam.up))) < 1e-6)
        c.fail("camera.up", "must not be parallel to the view direction (target - eye)");
}

// Where object i's fields are in the file: the top-level sphere and material of a one-object scene,
// or objects[i] of a list (whose sphere fields sit in the object itself).
std::string object_path(const Scene& s, std::size_t i, const std::string& section) {
    if (!s.objects_listed) return section;
    const std::string object = fmt::format("objects[{}]", i);
    return section == "sphere" ? object : object + "." + section;
}

void check_sphere(const Checker& c, const Scene& s, std::size_t i) {
    const SphereSettings& sphere = s.objects[i].sphere;
    const std::string at = object_path(s, i, "sphere");
    c.finite(at + ".center", sphere.center);
    c.positive(at + ".radius", sphere.radius);
    c.range(at + ".tessellation.segments", sphere.segments, kSegmentsRange);
    c.range(at + ".tessellation.rings", sphere.rings, kRingsRange);
    const double d = glm::length(orbited_eye(s.camera) - sphere.center);
    if (d <= sphere.radius * (1.0 + 1e-9))
        c.fail("camera.eye", fmt::format("is inside {} (distance {} <= radius {})", s.objects_listed ? at : "the sphere", d, sphere.radius));
}

void check_mesh(const Checker& c, const Scene& s, std::size_t i) {
    const MeshTransform& t = s.objects[i].mesh.transform;
    const std::string at = object_path(s, i, "transform");
    if (s.objects[i].mesh.file.empty()) c.fail(object_path(s, i, "file"), "a mesh needs a file (OBJ, PLY or glTF 2.0)");
    c.finite(at + ".translate", t.translate);
    c.finite(at + ".rotate_deg", t.rotate_deg);
    c.finite(at + ".scale", t.scale);
    if (std::min({t.scale.x, t.scale.y, t.scale.z}) <= 0.0) c.fail(at + ".scale", "every factor must be > 0");
}

// Spheres must not touch: light passes from one object to another only through the outside medium.
// Meshes are checked against everything once their files are loaded (check_scene_geometry).
void check_sphere_overlaps(const Checker& c, const Scene& s) {
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        for (std::size_t j = i + 1; j < s.objects.size(); ++j) {
            const ObjectSettings &a = s.objects[i], &b = s.objects[j];
            if (a.shape != ShapeKind::sphere || b.shape != ShapeKind::sphere) continue;
            const double d = glm::length(a.sphere.center - b.sphere.center);
            if (!(d > (a.sphere.radius + b.sphere.radius) * (1.0 + 1e-9)))
                c.fail(fmt::format("objects[{}]", j), fmt::format("overlaps objects[{}] (centres {} apart, radii {} and {})", i, d,
                                                                  a.sphere.radius, b.sphere.radius));
        }
}

// Every object meets the same outside medium, and only the first object, a sphere, may carry a
// normal map (it is indexed by the sphere's UV).
void check_objects_together(const Checker& c, const Scene& s) {
    for (std::size_t i = 1; i < s.objects.size(); ++i) {
        if (s.objects[i].material.ior_outside != s.objects[0].material.ior_outside)
            c.fail(object_path(s, i, "material.ior_outside"),
                   fmt::format("must equal objects[0]'s ({}): every object sits in the same outside medium, got {}",
                               s.objects[0].material.ior_outside, s.objects[i].material.ior_outside));
        if (s.objects[i].material.normal_map.enabled())
            c.fail(object_path(s, i, "material.normal_map"), "only the first object, a sphere, may carry a normal map");
    }
    if (s.objects[0].shape == ShapeKind::mesh && s.objects[0].material.normal_map.enabled())
        c.fail(object_path(s, 0, "material.normal_map"), "a normal map needs a sphere (its UV parametrisation)");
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
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const SphereSettings& sphere = s.objects[i].sphere;
        if (s.objects[i].shape != ShapeKind::sphere) continue;  // meshes: check_scene_geometry
        const double far_side = glm::length(sphere.center - e.center) + sphere.radius;
        if (!(far_side < e.distance))
            c.fail(object_path(s, i, "sphere"), fmt::format("must lie inside the environment's sphere (reaches {} from its centre, radius {})",
                                                            far_side, e.distance));
    }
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

void check_material(const Checker& c, const MaterialSettings& m, const std::string& at) {
    c.index(at + ".ior", m.ior);
    c.index(at + ".ior_outside", m.ior_outside);
    if (m.dispersion)
        for (int k = 0; k < 3; ++k) c.index(at + ".dispersion.ior", (*m.dispersion)[k]);
    for (int k = 0; k < 3; ++k)
        if (!(std::isfinite(m.absorption[k]) && m.absorption[k] >= 0.0))
            c.fail(at + ".absorption", fmt::format("every coefficient must be finite and >= 0, got {}", m.absorption[k]));
    const double strength = m.normal_map.strength;
    if (!(strength >= 0.0 && strength <= kMaxNormalStrength))
        c.fail(at + ".normal_map.strength", fmt::format("must be in [0, {}], got {}", kMaxNormalStrength, strength));
    const FresnelApprox& f = m.fresnel_approx;
    c.finite(at + ".fresnel_approx.bias", f.bias);
    c.finite(at + ".fresnel_approx.scale", f.scale);
    if (!(std::isfinite(f.power) && f.power >= 0.0))
        c.fail(at + ".fresnel_approx.power", fmt::format("must be >= 0, got {}", f.power));
}

void check_reference(const Checker& c, const ReferenceSettings& r) {
    if (spp_side(r.spp) == 0)
        c.fail("reference.spp", fmt::format("must be a perfect square n*n in [{}, {}], got {}", kSppRange.lo, kSppRange.hi, r.spp));
    c.range("reference.max_depth", r.max_depth, kDepthRange);
    if (!(r.min_weight > 0.0 && r.min_weight < 1.0)) c.fail("reference.min_weight", fmt::format("must be in (0, 1), got {}", r.min_weight));
    if (r.seed > static_cast<unsigned long long>(kSeedRange.hi))
        c.fail("reference.seed", fmt::format("must be in [0, {}], got {}", kSeedRange.hi, r.seed));
    c.range("reference.spectral", r.spectral, kSpectralRange);
}

void check_spectral_material(const Checker& c, const MaterialSettings& m, const std::string& at) {
    if (!spectral_traceable(m))
        c.fail(at + ".dispersion", "reference.spectral needs the glass's formula (material.glass or dispersion.glass); "
                                   "three channel indices (dispersion.ior) give no index between them");
}

void check_raster(const Checker& c, const Scene& s) {
    const RasterSettings& r = s.raster;
    if (r.method != kReferenceMethod) check_raster_method(r.method, s, s.source + ": raster.method");
    if (r.msaa != 1 && r.msaa != 2 && r.msaa != 4) c.fail("raster.msaa", fmt::format("must be 1, 2 or 4, got {}", r.msaa));
    c.range("raster.ssaa", r.ssaa, kSsaaRange);
    c.range("raster.bounces", r.bounces, kBouncesRange);
    c.range("raster.dynamic_cube.size", r.dynamic_cube.size, kDynamicCubeSizeRange);
    c.range("raster.dynamic_cube.depth", r.dynamic_cube.depth, kDynamicCubeDepthRange);
    const long long side = std::max(s.camera.width, s.camera.height) * static_cast<long long>(r.ssaa);
    if (side > kImageSideRange.hi)
        c.fail("raster.ssaa", fmt::format("{} x {}x{} pixels exceeds {} pixels per side", r.ssaa, s.camera.width,
                                          s.camera.height, kImageSideRange.hi));
}

// The field a precision rule names for object i: a sphere's centre or radius, a mesh's transform.
std::string bounds_field(const Scene& s, std::size_t i, const char* sphere_field) {
    if (s.objects[i].shape == ShapeKind::mesh) return object_path(s, i, "transform");
    return object_path(s, i, "sphere") + "." + sphere_field;
}

// Every object within kMaxCoordinate, and every size and eye gap at least the extent's
// 1/kMaxExtentRatio and kMinLength: the lengths float must resolve at the scene's magnitude.
void check_resolution(const Checker& c, const Scene& s, const std::vector<ObjectBounds>& bounds) {
    const glm::dvec3 eye = orbited_eye(s.camera);
    double extent = max_abs(eye);
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (!bounds[i].known) continue;
        const double reach = bounds[i].reach;
        if (reach > kMaxCoordinate)
            c.fail(bounds_field(s, i, "center"), fmt::format("every coordinate must be within +-{:g} (float precision), got a reach of {:g} along an axis",
                                                             kMaxCoordinate, reach));
        extent = std::max(extent, reach);
    }
    const double least = std::max(kMinLength, extent / kMaxExtentRatio);
    const std::string why = fmt::format("(1/{:g} of the scene's extent {:g}, and {:g} at least) for float to resolve it", kMaxExtentRatio,
                                        extent, kMinLength);
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (!bounds[i].known) continue;
        if (bounds[i].size < least)
            c.fail(bounds_field(s, i, "radius"), fmt::format("the object's size must be at least {:g} {}, got {:g}", least, why, bounds[i].size));
        if (bounds[i].eye_gap < least)
            c.fail("camera.eye", fmt::format("must be at least {:g} from the surface of {} {}, got {:g}", least,
                                             s.objects_listed ? fmt::format("objects[{}]", i) : std::string("the sphere"), why, bounds[i].eye_gap));
    }
}

// The depth rule (kDepthResolution) where two surfaces can cover one pixel: several objects, or a
// mesh. Skipped until every object's bounds are known.
void check_depth_resolution(const Checker& c, const Scene& s, const std::vector<ObjectBounds>& bounds) {
    if (s.objects.size() < 2 && s.objects.front().shape == ShapeKind::sphere) return;
    double smallest = INFINITY, farthest = 0.0;
    for (const ObjectBounds& b : bounds) {
        if (!b.known) return;
        smallest = std::min(smallest, b.size);
        farthest = std::max(farthest, b.eye_reach);
    }
    const double factor = near_plane_factor(s.camera.fov_y, static_cast<double>(s.camera.width) / s.camera.height);
    const double least = kDepthEpsilon * farthest * farthest / (kDepthResolution * smallest * factor);
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (bounds[i].eye_gap >= least) continue;
        const ObjectSettings& o = s.objects[i];
        c.fail("camera.eye", fmt::format("{:g} from objects[{}] ({}); both renderers need at least {:g}, where the raster's float depth "
                                         "buffer still resolves 1/{:g} of the smallest object's size {:g} at the farthest surface, {:g} away",
                                         bounds[i].eye_gap, i, o.shape == ShapeKind::mesh ? "mesh " + o.mesh.file : std::string("a sphere"),
                                         least, 1.0 / kDepthResolution, smallest, farthest));
    }
}

// The raster uploads every triangle as its own corner vertices: the scene's total within the budget.
void check_triangles(const Checker& c, const Scene& s, long long mesh_triangles) {
    long long total = mesh_triangles;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const SphereSettings& sphere = s.objects[i].sphere;
        if (s.objects[i].shape != ShapeKind::sphere) continue;
        total += 2LL * sphere.segments * (sphere.rings - 1);
        if (total > kMaxSceneTriangles)
            c.fail(object_path(s, i, "sphere") + ".tessellation",
                   fmt::format("{} segments x {} rings bring the scene to {} triangles; the raster draws at most {} (its vertex memory)",
                               sphere.segments, sphere.rings, total, kMaxSceneTriangles));
    }
    if (total > kMaxSceneTriangles)
        c.fail("objects", fmt::format("the meshes bring the scene to {} triangles; the raster draws at most {} (its vertex memory)", total,
                                      kMaxSceneTriangles));
}

}  // namespace

double near_plane_factor(double fov_y_deg, double aspect) {
    const double tan_corner = std::tan(0.5 * fov_y_deg * M_PI / 180.0) * std::sqrt(1.0 + aspect * aspect);
    return kNearFraction / std::sqrt(1.0 + tan_corner * tan_corner);  // kNearFraction cos θ
}

DepthPlanes depth_planes(const std::vector<ObjectBounds>& bounds, double fov_y_deg, double aspect) {
    double gap = INFINITY, reach = 0.0;
    for (const ObjectBounds& b : bounds) {
        if (!b.known) throw Error("depth_planes: every object's bounds are needed");
        gap = std::min(gap, b.eye_gap);
        reach = std::max(reach, b.eye_reach);
    }
    if (!(gap > 0.0) || !(reach > gap)) throw Error(fmt::format("depth_planes: the eye must lie outside every object, got a gap of {}", gap));
    return DepthPlanes{near_plane_factor(fov_y_deg, aspect) * gap, 2.0 * reach};
}

void check_precision(const Scene& scene, const std::vector<ObjectBounds>& bounds, long long mesh_triangles) {
    if (bounds.size() != scene.objects.size()) throw Error("check_precision: one bounds slot per object is needed");
    const Checker c(scene.source);
    check_resolution(c, scene, bounds);
    check_depth_resolution(c, scene, bounds);
    check_triangles(c, scene, mesh_triangles);
}

const std::vector<std::string>& raster_method_names() {
    static const std::vector<std::string> names = {"background", "normal", "reflect", "refract", "fresnel",
                                                   "dispersion", "fresnel-exact", "sphere-exact", kParallaxMethod,
                                                   kDynamicCubeMethod, kTwoSidedMethod, kUserShaderMethod};
    return names;
}

std::string method_cannot_draw(const Scene& scene, const std::string& method) {
    if (method != "sphere-exact") return "";
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].shape != ShapeKind::sphere)
            return fmt::format("sphere-exact traces a sphere in closed form and cannot draw objects[{}], a mesh", i);
    return "";
}

bool parallax_lookup(const RasterSettings& raster) {
    return raster.method == kParallaxMethod || (raster.parallax && (raster.method == "fresnel-exact" || raster.method == "sphere-exact"));
}

void check_raster_method(const std::string& method, const std::string& where) {
    const auto& names = raster_method_names();
    if (std::find(names.begin(), names.end(), method) == names.end())
        throw InputError(fmt::format("{}: unknown raster method \"{}\" (valid: {})", where, method, fmt::join(names, ", ")));
}

void check_raster_method(const std::string& method, const Scene& scene, const std::string& where) {
    check_raster_method(method, where);
    if (method == kUserShaderMethod && scene.raster.shader.empty())
        throw InputError(fmt::format("{}: \"{}\" draws with the user's GLSL file and the scene names none "
                                     "(set raster.shader, or raster --shader FILE)",
                                     where, kUserShaderMethod));
}

int spp_side(long long spp) {
    if (spp < kSppRange.lo || spp > kSppRange.hi) return 0;
    const auto n = static_cast<long long>(std::llround(std::sqrt(static_cast<double>(spp))));
    return n * n == spp ? static_cast<int>(n) : 0;
}

void validate_scene(const Scene& scene) {
    const Checker c(scene.source);
    check_camera(c, scene.camera);
    if (scene.objects.empty() || scene.objects.size() > static_cast<std::size_t>(kMaxObjects))
        c.fail("objects", fmt::format("must hold 1 to {} objects, got {}", kMaxObjects, scene.objects.size()));
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (scene.objects[i].shape == ShapeKind::sphere) check_sphere(c, scene, i);
        else check_mesh(c, scene, i);
        check_material(c, scene.objects[i].material, object_path(scene, i, "material"));
        if (scene.reference.spectral > 0) check_spectral_material(c, scene.objects[i].material, object_path(scene, i, "material"));
    }
    check_precision(scene, object_bounds(scene, nullptr, orbited_eye(scene.camera)), 0);  // meshes: check_scene_geometry
    check_sphere_overlaps(c, scene);
    check_objects_together(c, scene);
    check_environment(c, scene.environment);
    check_environment_distance(c, scene);
    check_reference(c, scene.reference);
    check_raster(c, scene);
}

void validate_camera(const CameraSettings& camera, const std::string& source) { check_camera(Checker(source), camera); }

}  // namespace glassbench
