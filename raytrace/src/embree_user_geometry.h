// One user-defined primitive attached to an Embree 3 scene: the set-up the caster's analytic
// sphere and raytrace_bench's bare-Embree baseline share. Private to the raytrace library (and its
// benchmark). Depends on Embree 3.
#pragma once

#include <embree3/rtcore.h>

namespace glassbench::detail {

// Creates a one-primitive user geometry with these callbacks, commits it and attaches it to
// `scene`, which keeps it; returns its geometry id. Embree reports failures through the device's
// error function.
inline unsigned attach_user_primitive(RTCDevice device, RTCScene scene, void* user_data, RTCBoundsFunction bounds,
                                  RTCIntersectFunctionN intersect) {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, 1);
    rtcSetGeometryUserData(geom, user_data);
    rtcSetGeometryBoundsFunction(geom, bounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, intersect);
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    return id;
}

}  // namespace glassbench::detail
