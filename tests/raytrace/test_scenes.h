// Small scenes for the reference renderer's tests: a sphere of radius 1 at the origin seen from
// +Z, environments built at a low face size so that tests stay fast. Depends on the scene library.
#pragma once

#include <glm/vec3.hpp>

#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene.h"

namespace glassbench::test {

// A glass sphere filling ~80% of a w x h image (fov 32 deg at distance 4), spp 1 (pixel centres),
// a procedural "direction" environment (radiance 0.5 (d + 1), so every direction has its own
// colour) at face size 64.
inline Scene small_scene(int w = 32, int h = 32) {
    Scene s;
    s.source = "<test>";
    s.camera.width = w;
    s.camera.height = h;
    s.camera.fov_y = 32.0;
    s.environment.kind = EnvironmentKind::procedural;
    s.environment.procedural = ProceduralEnv::direction;
    s.environment.face_size = 64;
    s.reference.spp = 1;
    return s;
}

// The same scene under a constant white environment (radiance 1 everywhere).
inline Scene white_scene(int w = 32, int h = 32) {
    Scene s = small_scene(w, h);
    s.environment.kind = EnvironmentKind::constant;
    s.environment.constant = glm::dvec3(1.0);
    s.environment.face_size = 4;
    return s;
}

}  // namespace glassbench::test
