#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "glassbench/scene/cube_map.h"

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

// Inside a face the lookup is the bilinear mean of the 2x2 texels around (s, t) (OpenGL 4.5
// equation 8.10), here recomputed in double from texel() at random directions and random texel
// values: the interior fast path and the seamless path must agree with it. Float weights and
// fused lerps differ from the double mean by a few ulps of values in [0, 1]: 1e-6.
TEST(CubeMap, LookupInsideAFaceIsTheBilinearMeanOfItsFourTexels) {
    const int n = 8;
    CubeMap cube(n);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (float& v : cube.face_data(3)) v = value(rng);
    std::uniform_real_distribution<double> st(0.0, 1.0);
    int interior = 0;
    for (int k = 0; k < 2000; ++k) {
        const glm::vec3 d(face_direction(face_ny, st(rng), st(rng)));
        const FaceCoord fc = select_face(d);
        ASSERT_EQ(fc.face, face_ny);
        const double u = double(fc.s) * n - 0.5, v = double(fc.t) * n - 0.5;
        const int i = int(std::floor(u)), j = int(std::floor(v));
        if (i < 0 || j < 0 || i + 1 >= n || j + 1 >= n) continue;
        ++interior;
        const double a = u - i, b = v - j;
        const glm::dvec3 want = (1 - a) * (1 - b) * glm::dvec3(cube.texel(face_ny, i, j)) +
                                a * (1 - b) * glm::dvec3(cube.texel(face_ny, i + 1, j)) +
                                (1 - a) * b * glm::dvec3(cube.texel(face_ny, i, j + 1)) +
                                a * b * glm::dvec3(cube.texel(face_ny, i + 1, j + 1));
        const glm::vec3 got = cube.sample(d);
        EXPECT_EQ(cube.sample_at(fc), got);
        EXPECT_LT(glm::length(glm::dvec3(got) - want), 1e-6) << "s " << fc.s << " t " << fc.t;
    }
    EXPECT_GT(interior, 1000);  // 7/8 of each axis is interior at n = 8
}

// Copies are deep and equal, whatever the storage (2 MiB-aligned huge-page storage from 1 MiB up,
// ordinary below; large_buffer.h); every texel of every face keeps its value, the last one of the last face included.
TEST(CubeMap, CopiesAreDeepAndKeepEveryTexel) {
    for (const int n : {3, 512}) {
        CubeMap a(n);
        for (int f = 0; f < 6; ++f) {
            EXPECT_EQ(a.face_data(f).size(), std::size_t(n) * n * 3);
            a.set_texel(f, 0, 0, glm::vec3(float(f), 1.0f, 2.0f));
            a.set_texel(f, n - 1, n - 1, glm::vec3(float(f) + 0.5f, 3.0f, 4.0f));
        }
        CubeMap b = a;
        CubeMap c(1);
        c = b;
        b.set_texel(5, n - 1, n - 1, glm::vec3(9.0f));
        for (int f = 0; f < 6; ++f) {
            EXPECT_EQ(c.texel(f, 0, 0), glm::vec3(float(f), 1.0f, 2.0f));
            EXPECT_EQ(c.texel(f, n - 1, n - 1), glm::vec3(float(f) + 0.5f, 3.0f, 4.0f));
            EXPECT_EQ(c.texel(f, 1 % n, 0), glm::vec3(0.0f));  // zero-initialised
        }
        EXPECT_EQ(a.texel(5, n - 1, n - 1), glm::vec3(5.5f, 3.0f, 4.0f));
        EXPECT_EQ(c.face_data(0).data() + std::size_t(n) * n * 3, c.face_data(1).data());  // faces adjacent
    }
}

// sample_many is sample() for a block at a time with the branches turned into selects: it must give
// the same bits for every direction, including those it hands back to sample() (zero, signed zeros,
// NaN, infinities, denormal and huge components, exact ties between axes, footprints across edges
// and corners), at sizes where every footprint is special (1, 2) and where most are interior, for
// counts that are not a multiple of its block, and in place.
TEST(CubeMap, SampleManyGivesTheBitsOfSample) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<glm::vec3> dirs = {{0, 0, 0}, {-0.0f, 0, -0.0f}, {nan, 1, 0}, {1, nan, 0}, {0, 0, nan}, {inf, 1, 0},
                                   {1, -inf, 2}, {1e-40f, -2e-40f, 0}, {3e30f, 1, -1}, {1, 1, 1}, {-1, 1, -1},
                                   {1, -1, 0}, {0, 1, -1}, {1e-19f, 0, 0}, {0, -0.0f, 1}};
    std::mt19937 rng(11);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::uniform_real_distribution<double> st(0.0, 1.0);
    for (int k = 0; k < 3000; ++k) dirs.emplace_back(normal(rng), normal(rng), normal(rng));
    for (int f = 0; f < 6; ++f)  // near edges and corners of every face
        for (int k = 0; k < 200; ++k) dirs.emplace_back(face_direction(f, st(rng) < 0.5 ? st(rng) * 0.02 : 1.0 - st(rng) * 0.02, st(rng)));
    for (const int n : {1, 2, 7, 64}) {
        CubeMap cube(n);
        std::uniform_real_distribution<float> value(0.0f, 4.0f);
        for (int f = 0; f < 6; ++f)
            for (float& v : cube.face_data(f)) v = value(rng);
        for (const std::size_t count : {dirs.size(), std::size_t(63), std::size_t(1)}) {
            std::vector<glm::vec3> got(count);
            cube.sample_many(dirs.data(), count, got.data());
            std::vector<glm::vec3> in_place(dirs.begin(), dirs.begin() + std::ptrdiff_t(count));
            cube.sample_many(in_place.data(), count, in_place.data());
            for (std::size_t k = 0; k < count; ++k) {
                const glm::vec3 want = cube.sample(dirs[k]);
                for (int c = 0; c < 3; ++c) {
                    ASSERT_EQ(std::memcmp(&got[k][c], &want[c], sizeof(float)), 0) << "n " << n << " direction " << k;
                    ASSERT_EQ(std::memcmp(&in_place[k][c], &want[c], sizeof(float)), 0) << "n " << n << " direction " << k;
                }
            }
        }
    }
}
