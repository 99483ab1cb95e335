#include "glassbench/raytrace/ray_caster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/core/error.h"
#include "glassbench/scene/triangle_mesh.h"
#include "embree_user_geometry.h"
#include "ray_caster_access.h"

namespace glassbench {

namespace {

constexpr int kPacket = 16;  // rays per rtcIntersect16 call

// Embree hands the context pointer back to the geometry callbacks, so extending it carries the
// double-precision rays to them: a ray's Embree id indexes `rays` and `t`. `embree` must stay the
// first member. `count` bounds the ids: how Embree splits a 16-ray packet depends on the CPU's ISA,
// and on some it calls a callback for a padding lane too, so a callback checks the id itself.
struct CastContext {
    RTCIntersectContext embree;
    const CastRay* rays = nullptr;
    unsigned count = 0;  // rays in the packet; lanes with id >= count are padding
    double t[kPacket];  // double-precision distance of each ray's accepted hit
};

struct AnalyticSphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
    int primitive = 0;  // the sphere's id among the scene's primitives (CastRay::leaving)
};

// Nearest positive root of |o + t d - c|^2 = r^2 in double precision. The discriminant is formed as
// r^2 - |f - (f.d) d|^2 and the smaller root as c/q (Haines et al., "Precision Improvements for
// Ray/Sphere Intersection", Ray Tracing Gems, 2019, ch. 7), which stays accurate for distant origins
// and tangent rays. A ray leaving the sphere's surface can only meet it again at the far end of its
// chord, t = -2 f.d, so the self-hit at t ~ 0 is excluded exactly.
bool sphere_distance(const AnalyticSphere& s, const CastRay& ray, double& t) {
    const glm::dvec3 f = ray.origin - s.center;
    const double b = glm::dot(f, ray.direction);
    if (ray.leaving == s.primitive) {
        t = -2.0 * b;
        return b < 0.0;
    }
    const glm::dvec3 l = f - b * ray.direction;
    const double disc = s.radius * s.radius - glm::dot(l, l);
    if (disc < 0.0) return false;
    const double q = -b - std::copysign(std::sqrt(disc), b);
    if (q == 0.0) return false;
    const double c = glm::dot(f, f) - s.radius * s.radius;
    double t0 = c / q, t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    t = t0 > 0.0 ? t0 : t1;
    return t > 0.0;
}

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* s = static_cast<const AnalyticSphere*>(args->geometryUserPtr);
    // Padded by a relative 1e-6 so that float rounding never cuts the sphere off.
    const glm::dvec3 lo = s->center - s->radius * (1.0 + 1e-6), hi = s->center + s->radius * (1.0 + 1e-6);
    *args->bounds_o = RTCBounds{float(lo.x), float(lo.y), float(lo.z), 0.0f, float(hi.x), float(hi.y), float(hi.z), 0.0f};
}

// Any packet width: each valid lane is tested with its double-precision ray.
void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
    auto* ctx = reinterpret_cast<CastContext*>(args->context);
    const auto& sphere = *static_cast<const AnalyticSphere*>(args->geometryUserPtr);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        const unsigned id = RTCRayN_id(rays, args->N, i);
        if (id >= ctx->count) continue;
        double t = 0.0;
        if (!sphere_distance(sphere, ctx->rays[id], t)) continue;
        if (t < RTCRayN_tnear(rays, args->N, i) || t > RTCRayN_tfar(rays, args->N, i)) continue;
        ctx->t[id] = t;
        RTCRayN_tfar(rays, args->N, i) = static_cast<float>(t);
        RTCHitN_u(hits, args->N, i) = RTCHitN_v(hits, args->N, i) = 0.0f;
        RTCHitN_primID(hits, args->N, i) = args->primID;
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
    }
}

// A mesh's first primitive among the scene's (its triangles' ids follow on).
struct MeshBase {
    int first = 0;
};

// A ray leaving a triangle never hits that triangle again (it is planar).
void reject_leaving_triangle(const RTCFilterFunctionNArguments* args) {
    const auto* ctx = reinterpret_cast<const CastContext*>(args->context);
    const int first = static_cast<const MeshBase*>(args->geometryUserPtr)->first;
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        const unsigned id = RTCRayN_id(args->ray, args->N, i);
        if (id >= ctx->count || first + static_cast<int>(RTCHitN_primID(args->hit, args->N, i)) == ctx->rays[id].leaving)
            args->valid[i] = 0;
    }
}

// Embree's hit record of one ray, whatever the packet it came in.
struct RawHit {
    unsigned geom = 0, prim = 0;
    float tfar = 0.0f, u = 0.0f, v = 0.0f;
};

}  // namespace

// One object as Embree holds it: an analytic sphere, or triangles (a mesh object, or a sphere's
// UV mesh in mesh mode).
struct Part {
    int object = 0;                     // index in the scene's objects
    int first = 0;                      // its first primitive among the scene's
    bool analytic = false;
    AnalyticSphere sphere;
    MeshBase base;                      // the filter's view of `first`
    std::vector<glm::dvec3> positions;  // the mesh as Embree holds it (float-rounded), in double
    std::vector<glm::dvec3> normals;
    std::vector<std::array<unsigned, 3>> triangles;
    std::vector<glm::dvec3> face_normals;  // unit, outward
    double offset = 0.0;                   // origin offset off a leaving triangle, scene units
    int count() const { return analytic ? 1 : static_cast<int>(triangles.size()); }
};

struct RayCaster::Impl {
    GeometryMode mode = GeometryMode::analytic;
    std::vector<Part> parts;  // by Embree geometry id; primitives numbered on in this order
    bool single_sphere = false;  // one analytic sphere: every leaving ray takes the closed form
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::mutex error_mutex;
    std::string error;  // first error Embree reported

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
    // Embree's error callback only records; check() turns the record into an exception.
    static void record_error(void* user, RTCError code, const char* message) {
        auto* impl = static_cast<Impl*>(user);
        const std::lock_guard<std::mutex> lock(impl->error_mutex);
        if (impl->error.empty()) impl->error = fmt::format("{} (error code {})", message ? message : "unknown error", int(code));
    }
    void check(const char* step) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error.empty()) throw BackendError(fmt::format("embree: {}: {}", step, error));
    }
    void start();
    void add_analytic(Part& part);
    void add_mesh(Part& part, const TriangleMesh& mesh, double extent);
    void finish();
    const Part& part_of(int primitive) const;
    SurfaceHit mesh_hit(const CastRay& ray, const RawHit& raw) const;
    void analytic_hit(const Part& part, const CastRay& ray, double t, std::optional<SurfaceHit>& hit) const;
    CastRay offset_from_leaving(const CastRay& ray) const;
    bool closed_form(const CastRay& ray) const;
    void closed_form_hit(const CastRay& ray, std::optional<SurfaceHit>& hit) const;
    void cast_embree(const CastRay* rays, std::size_t n, std::optional<SurfaceHit>* hits) const;
};

void RayCaster::Impl::add_analytic(Part& part) {
    part.sphere.primitive = part.first;
    if (detail::attach_user_primitive(device, scene, &part.sphere, sphere_bounds, sphere_intersect) != parts.size() - 1)
        throw Error("embree: geometry ids out of order");
    check("setting up the sphere geometry");
}

void RayCaster::Impl::add_mesh(Part& part, const TriangleMesh& mesh, double extent) {
    std::vector<glm::dvec3>& positions = part.positions;
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    check("creating the mesh geometry");
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.positions.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), mesh.triangles.size()));
    check("allocating the mesh buffers");
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        const glm::vec3 p(mesh.positions[k]);
        v[3 * k] = p.x; v[3 * k + 1] = p.y; v[3 * k + 2] = p.z;
        positions.emplace_back(p);  // refinement uses exactly the triangles Embree traverses
    }
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
        for (int c = 0; c < 3; ++c) idx[3 * k + c] = mesh.triangles[k][c];
    part.normals = mesh.normals;
    part.triangles = mesh.triangles;
    for (const auto& t : part.triangles)
        part.face_normals.push_back(glm::normalize(glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]])));
    // About 8 float ulps of the largest coordinate: more than the rounding of the origin to float.
    part.offset = 1e-6 * extent;
    part.base.first = part.first;
    rtcSetGeometryUserData(geom, &part.base);
    rtcSetGeometryIntersectFilterFunction(geom, reject_leaving_triangle);
    rtcCommitGeometry(geom);
    if (rtcAttachGeometry(scene, geom) != parts.size() - 1) throw Error("embree: geometry ids out of order");
    rtcReleaseGeometry(geom);
    check("setting up the mesh geometry");
}

const Part& RayCaster::Impl::part_of(int primitive) const {
    const auto it = std::upper_bound(parts.begin(), parts.end(), primitive, [](int p, const Part& part) { return p < part.first; });
    return *(it - 1);
}

// Embree finds the triangle in float; the distance and barycentrics are recomputed in double
// (Moller & Trumbore 1997) on the same float-rounded vertices, falling back to Embree's values for a
// ray in the triangle's plane.
SurfaceHit RayCaster::Impl::mesh_hit(const CastRay& ray, const RawHit& raw) const {
    const Part& part = parts[raw.geom];
    const auto& tri = part.triangles[raw.prim];
    const glm::dvec3 &p0 = part.positions[tri[0]], &p1 = part.positions[tri[1]], &p2 = part.positions[tri[2]];
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::dvec3 pv = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, pv);
    double t = raw.tfar, u = raw.u, v = raw.v;
    if (std::abs(det) > 1e-300) {
        const glm::dvec3 tv = ray.origin - p0, qv = glm::cross(tv, e1);
        u = glm::dot(tv, pv) / det;
        v = glm::dot(ray.direction, qv) / det;
        t = glm::dot(e2, qv) / det;
    }
    u = std::clamp(u, 0.0, 1.0);
    v = std::clamp(v, 0.0, 1.0 - u);
    SurfaceHit h;
    h.t = std::max(t, 0.0);
    h.position = ray.origin + h.t * ray.direction;
    h.geometric_normal = glm::normalize(glm::cross(e1, e2));
    const auto& n = part.normals;
    h.shading_normal = glm::normalize((1.0 - u - v) * n[tri[0]] + u * n[tri[1]] + v * n[tri[2]]);
    h.primitive = part.first + static_cast<int>(raw.prim);
    h.object = part.object;
    return h;
}

// Constructed in place (see transport.h: a copied temporary stalls store forwarding).
void RayCaster::Impl::analytic_hit(const Part& part, const CastRay& ray, double t, std::optional<SurfaceHit>& hit) const {
    const SpherePoint p = sphere_point(part.sphere.center, part.sphere.radius, ray.origin, ray.direction, t);
    hit.emplace(t, p.position, p.normal, p.normal, part.first, part.object);
}

// Float traversal cannot tell on which side of a triangle a float-rounded origin lies, so a ray
// leaving a mesh starts a few ulps off its triangle, on the side it heads to (Woop-style
// offsetting; cf. Wachter & Binder, Ray Tracing Gems ch. 6). With the convex mesh this leaves no
// self-hit of the neighbouring triangles and no missed exit (measured in tests/raytrace).
CastRay RayCaster::Impl::offset_from_leaving(const CastRay& ray) const {
    const Part& part = part_of(ray.leaving);
    if (part.analytic) return ray;  // the sphere's callback excludes its own chord start exactly
    const glm::dvec3& n = part.face_normals[static_cast<std::size_t>(ray.leaving - part.first)];
    CastRay r = ray;
    r.origin += (glm::dot(ray.direction, n) < 0.0 ? -part.offset : part.offset) * n;
    return r;
}

void RayCaster::Impl::start() {
    device = rtcNewDevice(nullptr);
    if (!device) throw BackendError(fmt::format("embree: cannot create a device (error code {})", int(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(device, Impl::record_error, this);
    scene = rtcNewScene(device);
    check("creating the scene");
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);  // watertight traversal: no ray slips between triangles
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
}

void RayCaster::Impl::finish() {
    rtcCommitScene(scene);
    check("building the scene");
}

namespace {

double largest_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// The offset scale of a placed mesh: its box centre's largest coordinate plus its largest half-extent.
double mesh_extent(const TriangleMesh& mesh) {
    const MeshBounds b = mesh_bounds(mesh);
    return largest_abs(b.centre()) + largest_abs(b.half_extent());
}

Scene one_sphere_scene(const SphereSettings& sphere) {
    Scene scene;
    scene.sphere() = sphere;
    return scene;
}

}  // namespace

RayCaster::RayCaster(const SphereSettings& sphere, GeometryMode mode) : RayCaster(one_sphere_scene(sphere), nullptr, mode) {}

RayCaster::RayCaster(const Scene& scene, const std::vector<TriangleMesh>* meshes, GeometryMode sphere_mode)
    : m_impl(std::make_unique<Impl>()) {
    Impl& m = *m_impl;
    m.mode = sphere_mode;
    m.start();
    m.parts.reserve(scene.objects.size());  // the callbacks keep pointers to the parts
    int first = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectSettings& o = scene.objects[i];
        if (o.shape == ShapeKind::sphere && !(o.sphere.radius > 0.0))
            throw InputError(fmt::format("sphere.radius: must be > 0, got {}", o.sphere.radius));
        if (o.shape == ShapeKind::mesh && (!meshes || meshes->size() <= i || (*meshes)[i].triangles.empty()))
            throw Error(fmt::format("RayCaster: objects[{}] is a mesh and no triangles were given for it", i));
        Part& part = m.parts.emplace_back();
        part.object = static_cast<int>(i);
        part.first = first;
        part.analytic = o.shape == ShapeKind::sphere && sphere_mode == GeometryMode::analytic;
        if (part.analytic) {
            part.sphere = AnalyticSphere{o.sphere.center, o.sphere.radius, first};
            m.add_analytic(part);
        } else if (o.shape == ShapeKind::sphere) {
            m.add_mesh(part, uv_sphere_mesh(o.sphere), largest_abs(o.sphere.center) + o.sphere.radius);
        } else {
            m.add_mesh(part, (*meshes)[i], mesh_extent((*meshes)[i]));
        }
        first += part.count();
    }
    m.single_sphere = m.parts.size() == 1 && m.parts.front().analytic;
    m.finish();
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

GeometryMode RayCaster::mode() const { return m_impl->mode; }

bool RayCaster::single_sphere() const { return m_impl->single_sphere; }

std::optional<SurfaceHit> RayCaster::cast(const CastRay& ray) const {
    std::optional<SurfaceHit> hit;
    cast(&ray, 1, &hit);
    return hit;
}

// A ray leaving an analytic sphere inward meets it again at its chord's end before anything else
// (no object overlaps it); one leaving the only object outward meets nothing.
bool RayCaster::Impl::closed_form(const CastRay& ray) const {
    if (ray.leaving < 0) return false;
    if (single_sphere) return true;
    const Part& part = part_of(ray.leaving);
    return part.analytic && chord_projection(part.sphere.center, ray.origin, ray.direction) < 0.0;
}

void RayCaster::Impl::closed_form_hit(const CastRay& ray, std::optional<SurfaceHit>& hit) const {
    const Part& part = single_sphere ? parts.front() : part_of(ray.leaving);
    double t = 0.0;
    if (sphere_distance(part.sphere, ray, t)) analytic_hit(part, ray, t, hit);
    else hit.reset();
}

// Packets of up to 16 rays; the double-precision rays (offset off their triangle in mesh mode) go
// to the callbacks through the context, and each lane's Embree id is its index in the packet.
void RayCaster::Impl::cast_embree(const CastRay* rays, std::size_t n, std::optional<SurfaceHit>* hits) const {
    const bool offsets = !single_sphere;
    for (std::size_t base = 0; base < n; base += kPacket) {
        const int count = static_cast<int>(std::min<std::size_t>(kPacket, n - base));
        CastRay offset[kPacket];
        const CastRay* packet = rays + base;
        if (offsets) {
            for (int k = 0; k < count; ++k) offset[k] = packet[k].leaving >= 0 ? offset_from_leaving(packet[k]) : packet[k];
            packet = offset;
        }
        CastContext ctx;
        rtcInitIntersectContext(&ctx.embree);
        ctx.rays = packet;
        ctx.count = static_cast<unsigned>(count);
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[kPacket];
        for (int k = 0; k < kPacket; ++k) {
            const CastRay& r = packet[k < count ? k : 0];
            valid[k] = k < count ? -1 : 0;
            rh.ray.org_x[k] = float(r.origin.x), rh.ray.org_y[k] = float(r.origin.y), rh.ray.org_z[k] = float(r.origin.z);
            rh.ray.dir_x[k] = float(r.direction.x), rh.ray.dir_y[k] = float(r.direction.y), rh.ray.dir_z[k] = float(r.direction.z);
            // A padding lane is also inactive by Embree's own rule (tnear > tfar).
            rh.ray.tnear[k] = k < count ? 0.0f : std::numeric_limits<float>::infinity();
            rh.ray.tfar[k] = k < count ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
            rh.ray.time[k] = 0.0f;
            rh.ray.mask[k] = ~0u;
            rh.ray.id[k] = static_cast<unsigned>(k);
            rh.ray.flags[k] = 0;
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &ctx.embree, &rh);
        for (int k = 0; k < count; ++k) {
            std::optional<SurfaceHit>& out = hits[base + k];
            const unsigned geom = rh.hit.geomID[k];
            if (geom == RTC_INVALID_GEOMETRY_ID) out.reset();
            else if (!parts[geom].analytic) out = mesh_hit(packet[k], RawHit{geom, rh.hit.primID[k], rh.ray.tfar[k], rh.hit.u[k], rh.hit.v[k]});
            else analytic_hit(parts[geom], packet[k], ctx.t[k], out);
        }
    }
}

// On the analytic sphere a ray leaving the surface gets what the intersect callback would compute
// (sphere_distance's chord) without Embree: with one convex primitive in a padded box, traversal
// only decides whether the callback runs, and the callback rejects outward rays itself
// (docs/reference.md, Geometry). Camera rays and every mesh ray are traversed; runs of consecutive
// traversed rays keep their packets full.
void RayCaster::cast(const CastRay* rays, std::size_t n, std::optional<SurfaceHit>* hits) const {
    const Impl& m = *m_impl;
    std::size_t k = 0;
    while (k < n) {
        if (m.closed_form(rays[k])) {
            m.closed_form_hit(rays[k], hits[k]);
            ++k;
            continue;
        }
        std::size_t end = k + 1;
        while (end < n && !m.closed_form(rays[end])) ++end;
        m.cast_embree(rays + k, end - k, hits + k);
        k = end;
    }
}

// Leaving rays of the analytic sphere in closed form (as cast() above); the others gathered into
// full packets.
void RayCaster::cast(const RayColumns& r, std::size_t n, const HitColumns& h) const {
    const Impl& m = *m_impl;
    CastRay packet[kPacket];
    std::size_t lane[kPacket];
    std::optional<SurfaceHit> out[kPacket];
    const auto store = [&h](std::size_t k, const std::optional<SurfaceHit>& hit) {
        h.hit[k] = hit ? 1 : 0;
        if (!hit) return;
        h.t[k] = hit->t;
        h.px[k] = hit->position.x, h.py[k] = hit->position.y, h.pz[k] = hit->position.z;
        h.gx[k] = hit->geometric_normal.x, h.gy[k] = hit->geometric_normal.y, h.gz[k] = hit->geometric_normal.z;
        h.sx[k] = hit->shading_normal.x, h.sy[k] = hit->shading_normal.y, h.sz[k] = hit->shading_normal.z;
        h.primitive[k] = hit->primitive;
        h.object[k] = hit->object;
    };
    std::size_t count = 0;
    const auto flush = [&] {
        m.cast_embree(packet, count, out);
        for (std::size_t j = 0; j < count; ++j) store(lane[j], out[j]);
        count = 0;
    };
    for (std::size_t k = 0; k < n; ++k) {
        const CastRay ray(glm::dvec3(r.ox[k], r.oy[k], r.oz[k]), glm::dvec3(r.dx[k], r.dy[k], r.dz[k]), r.leaving[k]);
        if (m.closed_form(ray)) {
            std::optional<SurfaceHit> hit;
            m.closed_form_hit(ray, hit);
            store(k, hit);
            continue;
        }
        packet[count] = ray;
        lane[count] = k;
        if (++count == kPacket) flush();
    }
    if (count > 0) flush();
}

void detail::RayCasterAccess::cast_through_embree(const RayCaster& caster, const CastRay* rays, std::size_t n,
                                                  std::optional<SurfaceHit>* hits) {
    caster.m_impl->cast_embree(rays, n, hits);
}

}  // namespace glassbench
