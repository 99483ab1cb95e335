// RayCaster: the scene's sphere inside Embree 3 and the one query the reference is built on, the
// next surface hit of a double-precision ray. The sphere is either an analytic user geometry (a
// double-precision quadratic) or the raster's UV-sphere mesh with interpolated normals. A ray that
// leaves the surface names the primitive it leaves: on the analytic sphere that rules the self-hit
// out exactly, without an epsilon; on the mesh the origin is moved a few float ulps off its triangle. Embree's device, scene and errors stay behind the pimpl. Depends on Embree (hidden), GLM.
#pragma once

#include <memory>
#include <optional>

#include <glm/vec3.hpp>

#include "glassbench/scene.h"

namespace glassbench {

struct CastRay {
    glm::dvec3 origin{0.0};     // world position
    glm::dvec3 direction{0.0};  // unit length
    int leaving = -1;           // primitive the origin lies on (a hit's `primitive`), or -1 if off the surface
};

struct SurfaceHit {
    double t = 0.0;                     // distance along the ray, scene units (mesh: from the offset origin, see ray_caster.cpp)
    glm::dvec3 position{0.0};           // hit point (analytic: projected onto the sphere in double precision)
    glm::dvec3 geometric_normal{0.0};   // unit, outward (the triangle's plane normal in mesh mode)
    glm::dvec3 shading_normal{0.0};     // unit, outward (the exact sphere normal, or interpolated vertex normals)
    int primitive = -1;                 // 0 for the analytic sphere, the triangle index in mesh mode
};

class RayCaster {
public:
    // Builds the Embree device and scene; throws BackendError with Embree's message if it fails.
    RayCaster(const SphereSettings& sphere, GeometryMode mode);
    ~RayCaster();
    RayCaster(RayCaster&&) noexcept;
    RayCaster& operator=(RayCaster&&) noexcept;

    GeometryMode mode() const;
    // The nearest hit along the ray, or none. Thread-safe.
    std::optional<SurfaceHit> cast(const CastRay& ray) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace glassbench
