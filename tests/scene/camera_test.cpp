#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "glassbench/scene/camera.h"
#include "glassbench/core/error.h"

using namespace glassbench;

namespace {

CameraSettings odd_camera() {
    CameraSettings s;
    s.eye = {1.0, 2.0, 5.0};
    s.target = {0.1, -0.2, 0.3};
    s.up = {0.1, 1.0, 0.0};
    s.fov_y = 37.0;
    s.width = 61;
    s.height = 43;
    s.orbit_deg = 23.0;
    return s;
}

}  // namespace

TEST(Camera, RayThroughEveryPixelCentreProjectsBackToThatCentre) {
    const Camera cam(odd_camera());
    const double near_plane = 0.1, far_plane = 100.0;
    double worst = 0.0;
    for (int j = 0; j < cam.height(); ++j)
        for (int i = 0; i < cam.width(); ++i) {
            const Ray r = cam.ray(i + 0.5, j + 0.5);
            const glm::dvec2 p = cam.project(r.origin + 3.7 * r.direction, near_plane, far_plane);
            worst = std::max({worst, std::abs(p.x - (i + 0.5)), std::abs(p.y - (j + 0.5))});
        }
    // Double-precision matrices: the round trip is exact up to a few ulps of the pixel coordinate.
    EXPECT_LT(worst, 1e-9);
}

TEST(Camera, CentreRayLooksAtTargetAndEdgeRaysSpanTheFieldOfView) {
    CameraSettings s;
    s.width = 64;
    s.height = 64;
    const Camera cam(s);
    const Ray centre = cam.ray(32.0, 32.0);
    EXPECT_NEAR(glm::dot(centre.direction, glm::dvec3(0, 0, -1)), 1.0, 1e-15);
    const Ray top = cam.ray(32.0, 0.0);
    const double angle = std::acos(glm::dot(top.direction, centre.direction));
    EXPECT_NEAR(glm::degrees(angle), s.fov_y / 2.0, 1e-12);
    EXPECT_GT(top.direction.y, 0.0);  // row 0 is the top of the image
    EXPECT_GT(cam.ray(64.0, 32.0).direction.x, 0.0);  // column growth is +x (right)
}

TEST(Camera, OrbitRotatesTheEyeAboutTheUpAxisThroughTheTarget) {
    CameraSettings s;
    s.orbit_deg = 90.0;
    const glm::dvec3 e = orbited_eye(s);
    EXPECT_NEAR(e.x, 4.0, 1e-12);  // right-handed rotation about +Y takes +Z to +X
    EXPECT_NEAR(e.y, 0.0, 1e-12);
    EXPECT_NEAR(e.z, 0.0, 1e-12);
    s.target = {1.0, 0.0, 0.0};
    s.eye = {1.0, 1.0, 3.0};
    s.orbit_deg = 137.0;
    EXPECT_NEAR(glm::length(orbited_eye(s) - s.target), glm::length(s.eye - s.target), 1e-12);
    EXPECT_NEAR(orbited_eye(s).y, 1.0, 1e-12);  // height along the up axis is kept
}

TEST(Camera, RejectsUpParallelToTheViewDirection) {
    CameraSettings s;
    s.up = {0.0, 0.0, 1.0};
    EXPECT_THROW(Camera{s}, InputError);
}
