#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "glassbench/cube_map.h"

using namespace glassbench;

namespace {

// A cube map whose texels hold the unit direction through their centre: a smooth function of
// direction, so a seamless sampler must be continuous everywhere.
CubeMap direction_cube(int size) {
    CubeMap cube(size);
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) cube.set_texel(f, i, j, glm::vec3(glm::normalize(cube.texel_direction(f, i, j))));
    return cube;
}

}  // namespace

// OpenGL 4.5 Table 8.19: major axis direction -> face, sc, tc.
TEST(CubeMap, FaceSelectionFollowsTheSpecificationTable) {
    struct Row { glm::vec3 d; int face; float sc; float tc; };
    const float a = 0.25f, b = -0.5f;
    const Row rows[] = {
        {{1, a, b}, face_px, -b, -a}, {{-1, a, b}, face_nx, b, -a},
        {{a, 1, b}, face_py, a, b},   {{a, -1, b}, face_ny, a, -b},
        {{a, b, 1}, face_pz, a, -b},  {{a, b, -1}, face_nz, -a, -b},
    };
    for (const Row& r : rows) {
        const FaceCoord fc = select_face(r.d * 3.0f);
        EXPECT_EQ(fc.face, r.face);
        EXPECT_FLOAT_EQ(fc.s, 0.5f * (r.sc + 1.0f));
        EXPECT_FLOAT_EQ(fc.t, 0.5f * (r.tc + 1.0f));
    }
}

TEST(CubeMap, FaceDirectionInvertsFaceSelection) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.01, 0.99);
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 200; ++k) {
            const double s = u(rng), t = u(rng);
            const FaceCoord fc = select_face(glm::vec3(face_direction(f, s, t)));
            EXPECT_EQ(fc.face, f);
            EXPECT_NEAR(fc.s, s, 1e-6);
            EXPECT_NEAR(fc.t, t, 1e-6);
        }
}

TEST(CubeMap, BilinearLookupAtATexelCentreReturnsThatTexel) {
    const CubeMap cube = direction_cube(16);
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 16; j += 5)
            for (int i = 0; i < 16; i += 3) {
                const glm::vec3 got = cube.sample(glm::vec3(cube.texel_direction(f, i, j)));
                const glm::vec3 want = cube.texel(f, i, j);
                EXPECT_LT(glm::length(got - want), 1e-5f);  // float s,t: weights off by < 1e-6
                EXPECT_EQ(cube.sample_nearest(glm::vec3(cube.texel_direction(f, i, j))), want);
            }
}

// Every edge of the cube is crossed at many points; on each side of the edge, 1e-4 of a face
// away, the seamless sampler must return nearly the same value. A non-seamless sampler (clamping
// at the face border) differs there by about half a texel step of the content, ~1/size.
TEST(CubeMap, SeamlessFilteringIsContinuousAcrossEveryEdgeAndCorner) {
    const int size = 8;
    const CubeMap cube = direction_cube(size);
    const double eps = 1e-4;
    double worst = 0.0;
    for (int f = 0; f < 6; ++f)
        for (int edge = 0; edge < 4; ++edge)
            for (int k = 0; k <= 20; ++k) {
                const double along = k / 20.0;
                double s = along, t = along;
                if (edge == 0) s = 0.0; else if (edge == 1) s = 1.0; else if (edge == 2) t = 0.0; else t = 1.0;
                const glm::dvec3 on_edge = glm::normalize(face_direction(f, s, t));
                const glm::dvec3 inward = glm::normalize(face_direction(f, 0.5, 0.5)) - on_edge;
                const glm::vec3 inside(on_edge + eps * inward), outside(on_edge - eps * inward);
                worst = std::max(worst, double(glm::length(cube.sample(inside) - cube.sample(outside))));
            }
    // Content changes by at most |d(direction)| ~ 2*eps across the probe pair plus float noise.
    EXPECT_LT(worst, 1e-3);
}

TEST(CubeMap, CornerLookupAveragesTheThreeFacesThatMeet) {
    CubeMap cube(4);
    // Distinct constants per face: at the exact corner the three adjoining faces contribute equally.
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) cube.set_texel(f, i, j, glm::vec3(float(f)));
    const glm::vec3 corner = cube.sample(glm::vec3(1.0f, 1.0f, 1.0f));
    EXPECT_NEAR(corner.x, (face_px + face_py + face_pz) / 3.0f, 1e-5f);
}
