// Small scenes for the built-in experiments' tests: a 32² camera on the unit sphere under the
// procedural sky at face size 32, so each rendered point costs milliseconds.
#pragma once

#include <string>

#include "glassbench/scene/scene.h"

namespace glassbench::test {

inline Scene tiny_glass_scene(int size = 32) {
    Scene scene;
    scene.source = "<test>";
    scene.base_dir = ".";  // the sweep keys environments by an absolute base directory
    scene.camera.width = scene.camera.height = size;
    scene.environment.kind = EnvironmentKind::procedural;
    scene.environment.procedural = ProceduralEnv::sky;
    scene.environment.face_size = 32;
    scene.sphere().segments = 48;
    scene.sphere().rings = 24;
    return scene;
}

}  // namespace glassbench::test
