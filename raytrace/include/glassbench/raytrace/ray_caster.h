// RayCaster: the scene's objects in one Embree 3 scene (each sphere an analytic double-precision
// user geometry, or the raster's UV-sphere mesh; each mesh object its triangles with interpolated
// normals) and the one query the reference is built on, the next surface hit of a double-precision
// ray. A ray leaving a surface names the primitive it leaves, which rules out self-hits (exactly on
// an analytic sphere; by a few-ulp offset on a mesh). Embree's device, scene and errors stay behind
// the pimpl. Depends on Embree (hidden), GLM, scene.h, triangle_mesh.h.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <vector>

#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"

namespace glassbench {

namespace detail {
struct RayCasterAccess;  // raytrace/src/ray_caster_access.h: the traversal path for tests
}

struct CastRay {
    glm::dvec3 origin{0.0};     // world position
    glm::dvec3 direction{0.0};  // unit length
    int leaving = -1;           // primitive the origin lies on (a hit's `primitive`), or -1 if off the surface

    CastRay() = default;
    CastRay(const glm::dvec3& origin_, const glm::dvec3& direction_, int leaving_)
        : origin(origin_), direction(direction_), leaving(leaving_) {}
};

struct SurfaceHit {
    double t = 0.0;                     // distance along the ray, scene units (mesh: from the offset origin, see ray_caster.cpp)
    glm::dvec3 position{0.0};           // hit point (analytic: projected onto the sphere in double precision)
    glm::dvec3 geometric_normal{0.0};   // unit, outward (the triangle's plane normal in mesh mode)
    glm::dvec3 shading_normal{0.0};     // unit, outward (the exact sphere normal, or interpolated vertex normals)
    int primitive = -1;                 // among the scene's primitives: the objects' in order, one per
                                        // analytic sphere, one per triangle (0 for a one-sphere scene)
    int object = 0;                     // index of the object hit in the scene's objects

    SurfaceHit() = default;
    SurfaceHit(double t_, const glm::dvec3& position_, const glm::dvec3& geometric_normal_, const glm::dvec3& shading_normal_,
               int primitive_, int object_ = 0)
        : t(t_), position(position_), geometric_normal(geometric_normal_), shading_normal(shading_normal_), primitive(primitive_),
          object(object_) {}
};

// Rays and their hits as columns (structure of arrays) of n entries each, for callers that handle
// many rays in vectorised loops. Views only: the caller owns the storage.
struct RayColumns {
    const double *ox, *oy, *oz;  // origins, world
    const double *dx, *dy, *dz;  // unit directions
    const int* leaving;          // as CastRay::leaving
};

struct HitColumns {
    char* hit;                   // 1 if the ray hit; the other columns of a miss are unspecified
    double* t;                   // as SurfaceHit, column by column
    double *px, *py, *pz;        // position
    double *gx, *gy, *gz;        // geometric normal
    double *sx, *sy, *sz;        // shading normal
    int* primitive;
    int* object;
};

// The analytic sphere's closed form, shared by RayCaster and the transport so that both give the
// same bits. A ray from a point `origin` of the sphere meets it again iff chord_projection < 0, at
// t = -2 * chord_projection (the far end of its chord).
inline double chord_projection(const glm::dvec3& center, const glm::dvec3& origin, const glm::dvec3& direction) {
    return glm::dot(origin - center, direction);
}

// Where a ray meets the analytic sphere at distance t: the unit outward normal of origin + t d, and
// the position projected onto the sphere in double precision, so that no error accumulates over
// bounces.
struct SpherePoint {
    glm::dvec3 position, normal;
};
inline SpherePoint sphere_point(const glm::dvec3& center, double radius, const glm::dvec3& origin, const glm::dvec3& direction,
                                double t) {
    const glm::dvec3 n = glm::normalize(origin + t * direction - center);
    return SpherePoint{center + radius * n, n};
}

class RayCaster {
public:
    // Builds the Embree device and scene of one sphere; throws BackendError with Embree's message if it fails.
    RayCaster(const SphereSettings& sphere, GeometryMode mode);
    // The same for every object of the scene: spheres analytic or as their UV mesh (sphere_mode), mesh
    // objects from (*meshes)[i], placed (mesh_file.h; null when there are none).
    RayCaster(const Scene& scene, const std::vector<TriangleMesh>* meshes, GeometryMode sphere_mode);
    ~RayCaster();
    RayCaster(RayCaster&&) noexcept;
    RayCaster& operator=(RayCaster&&) noexcept;

    GeometryMode mode() const;
    // One analytic sphere and nothing else: every ray leaving it takes the closed form.
    bool single_sphere() const;
    // The nearest hit along the ray, or none. Thread-safe.
    std::optional<SurfaceHit> cast(const CastRay& ray) const;
    // The same for rays[k], k < n, into hits[k], traced as packets of 16 (Embree's rtcIntersect16);
    // rays leaving an analytic sphere inward (or leaving the only object, a sphere) get the intersect
    // callback's closed form without traversal (the same bits). What one ray gets does not depend on the others. Thread-safe.
    void cast(const CastRay* rays, std::size_t n, std::optional<SurfaceHit>* hits) const;
    // The same, bitwise, for n rays and hits as columns, traversed rays gathered into full packets.
    // Thread-safe.
    void cast(const RayColumns& rays, std::size_t n, const HitColumns& hits) const;

private:
    friend struct detail::RayCasterAccess;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace glassbench
