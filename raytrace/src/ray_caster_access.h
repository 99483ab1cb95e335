// Internal, for tests: RayCaster's Embree traversal without the closed-form shortcut that cast()
// takes for rays leaving the analytic sphere, so that tests can hold the two against each other.
// Depends on ray_caster.h.
#pragma once

#include <cstddef>
#include <optional>

#include "glassbench/raytrace/ray_caster.h"

namespace glassbench::detail {

struct RayCasterAccess {
    // Every ray through rtcIntersect16 and the intersect callbacks, whatever it leaves.
    static void cast_through_embree(const RayCaster& caster, const CastRay* rays, std::size_t n,
                                    std::optional<SurfaceHit>* hits);
};

}  // namespace glassbench::detail
