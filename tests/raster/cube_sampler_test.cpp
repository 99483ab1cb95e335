// The CPU cube-map sampler (scene/src/cube_map.cpp) against llvmpipe for the same directions: face
// table and orientation, bilinear weights, seamless edges and the corner rule, and exact ties of
// the major axis. Texels are random so that any wrong texel or weight shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "glassbench/scene/cube_map.h"
#include "glassbench/raster/raster.h"

namespace glassbench {
namespace {

CubeMap random_cube(int size, unsigned seed) {
    CubeMap cube(size);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (int f = 0; f < 6; ++f)
        for (float& v : cube.face_data(f)) v = value(rng);
    return cube;
}

// Largest channel difference between llvmpipe and the CPU sampler over the directions.
double max_difference(const CubeMap& cube, const std::vector<glm::vec3>& directions) {
    const std::vector<glm::vec3> gl = gl_cube_lookup(cube, directions);
    double worst = 0.0;
    for (std::size_t k = 0; k < directions.size(); ++k) {
        const glm::vec3 cpu = cube.sample(directions[k]);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, static_cast<double>(std::abs(gl[k][c] - cpu[c])));
    }
    return worst;
}

std::vector<glm::vec3> uniform_directions(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> g(0.0f, 1.0f);
    std::vector<glm::vec3> d(n);
    for (auto& v : d) v = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
    return d;
}

// Both sides agree to float rounding of the texel coordinates: texel values are in [0, 1] and the
// coordinate error is ~1e-7 of a face, so 1e-5 leaves a wide margin yet catches any wrong texel
// (differences ~0.1-1) or a weight off by more than 1e-5.
constexpr double kTolerance = 1e-5;

TEST(CubeSamplerVsLlvmpipe, RandomDirectionsAgree) {
    for (int size : {1, 2, 5, 16}) {
        const CubeMap cube = random_cube(size, 7u + size);
        EXPECT_LE(max_difference(cube, uniform_directions(20000, 11u)), kTolerance) << "face size " << size;
    }
}

TEST(CubeSamplerVsLlvmpipe, FaceInteriorsAgreeForEveryFace) {
    // Texel centres of every face: the face table and the (s, t) orientation must match exactly.
    const CubeMap cube = random_cube(4, 3u);
    std::vector<glm::vec3> dirs;
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) dirs.push_back(glm::vec3(glm::normalize(cube.texel_direction(f, i, j))));
    const std::vector<glm::vec3> gl = gl_cube_lookup(cube, dirs);
    for (int f = 0, k = 0; f < 6; ++f)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i, ++k)
                for (int c = 0; c < 3; ++c) {
                    EXPECT_NEAR(gl[k][c], cube.texel(f, i, j)[c], kTolerance) << "face " << f << " texel " << i << "," << j;
                    EXPECT_NEAR(cube.sample(dirs[k])[c], cube.texel(f, i, j)[c], kTolerance) << "CPU, face " << f;
                }
}

TEST(CubeSamplerVsLlvmpipe, EdgeAndCornerNeighbourhoodsAgree) {
    // Directions within a few degrees of the 12 edges and 8 corners, where seamless filtering
    // reaches into neighbouring faces and, at a corner, one of the four texels does not exist.
    const CubeMap cube = random_cube(6, 5u);
    std::mt19937 rng(17u);
    std::uniform_real_distribution<float> jitter(-0.08f, 0.08f), along(-1.0f, 1.0f);
    std::vector<glm::vec3> dirs;
    for (int k = 0; k < 4000; ++k) {
        const float sx = (k & 1) ? 1.0f : -1.0f, sy = (k & 2) ? 1.0f : -1.0f, sz = (k & 4) ? 1.0f : -1.0f;
        glm::vec3 d(sx, sy, sz);
        if ((k >> 3) % 4 != 3) d[(k >> 3) % 4] = along(rng);  // an edge; otherwise the corner itself
        dirs.push_back(d + glm::vec3(jitter(rng), jitter(rng), jitter(rng)));
    }
    EXPECT_LE(max_difference(cube, dirs), kTolerance);
}

TEST(CubeSamplerVsLlvmpipe, ExactMajorAxisTiesAgree) {
    // |x| = |y|, |y| = |z|, |x| = |z| and |x| = |y| = |z| exactly, every sign: the tie-break picks
    // the face, and at a corner tie the corner rule decides the value.
    const CubeMap cube = random_cube(3, 9u);
    std::vector<glm::vec3> dirs;
    for (float third : {0.0f, 0.3f, -0.7f, 1.0f})
        for (int signs = 0; signs < 8; ++signs) {
            const float a = (signs & 1) ? 1.0f : -1.0f, b = (signs & 2) ? 1.0f : -1.0f, c = (signs & 4) ? 1.0f : -1.0f;
            dirs.push_back({a, b, c * third});
            dirs.push_back({c * third, a, b});
            dirs.push_back({a, c * third, b});
            dirs.push_back({0.5f * a, 0.5f * b, 0.5f * c});
        }
    EXPECT_LE(max_difference(cube, dirs), kTolerance);
}

TEST(CubeSamplerVsLlvmpipe, NearestLookupPicksTheSameFaceAtTies) {
    // Linear seamless lookups are equal on both faces of a seam, so ties only show with GL_NEAREST:
    // every face gets its own constant colour and the tie directions must land on the same face.
    CubeMap cube(2);
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) cube.set_texel(f, i, j, glm::vec3(f, i, j));
    std::vector<glm::vec3> dirs;
    for (int signs = 0; signs < 8; ++signs) {
        const float a = (signs & 1) ? 1.0f : -1.0f, b = (signs & 2) ? 1.0f : -1.0f, c = (signs & 4) ? 1.0f : -1.0f;
        dirs.insert(dirs.end(), {{a, b, 0.5f * c}, {0.5f * c, a, b}, {a, 0.5f * c, b}, {a, b, c}, {a, b, 0.0f}});
    }
    const std::vector<glm::vec3> gl = gl_cube_lookup(cube, dirs, CubeFilter::nearest);
    for (std::size_t k = 0; k < dirs.size(); ++k)
        EXPECT_EQ(gl[k], cube.sample_nearest(dirs[k])) << "direction " << dirs[k].x << "," << dirs[k].y << "," << dirs[k].z;
}

TEST(CubeSamplerVsLlvmpipe, ZeroVectorReadsTheZFaceCentreLikeLlvmpipe) {
    // refract() returns vec3(0) at total internal reflection and the seed looks that up; GLSL
    // leaves the result undefined, llvmpipe reads the centre of the +Z face (-Z for z = -0).
    const CubeMap cube = random_cube(4, 13u);
    const std::vector<glm::vec3> zeros = {{0.0f, 0.0f, 0.0f}, {-0.0f, -0.0f, -0.0f}, {0.0f, 0.0f, -0.0f}};
    for (CubeFilter filter : {CubeFilter::linear, CubeFilter::nearest}) {
        const std::vector<glm::vec3> gl = gl_cube_lookup(cube, zeros, filter);
        for (std::size_t k = 0; k < zeros.size(); ++k) {
            const glm::vec3 cpu = filter == CubeFilter::linear ? cube.sample(zeros[k]) : cube.sample_nearest(zeros[k]);
            EXPECT_EQ(gl[k], cpu) << "zero vector " << k << (filter == CubeFilter::linear ? " linear" : " nearest");
        }
    }
    EXPECT_EQ(select_face(glm::vec3(0.0f)).face, face_pz);
    EXPECT_EQ(select_face(glm::vec3(0.0f, 0.0f, -0.0f)).face, face_nz);
}

TEST(CubeSampler, IsContinuousAcrossEdgesAndCorners) {
    // Seamless filtering: stepping by 1e-4 (in direction units, ~3e-4 texel at size 6) across any
    // edge or corner changes the value by at most the texel range times the step in texels.
    const CubeMap cube = random_cube(6, 21u);
    std::mt19937 rng(23u);
    std::uniform_real_distribution<float> along(-1.0f, 1.0f);
    const float step = 1e-4f;
    for (int k = 0; k < 2000; ++k) {
        const glm::vec3 edge((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k % 3 == 0) ? along(rng) : ((k & 4) ? 1.0f : -1.0f));
        const glm::vec3 across = glm::normalize(glm::vec3(edge.y, -edge.x, 0.0f));
        const glm::vec3 a = cube.sample(edge - step * across), b = cube.sample(edge + step * across);
        for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(a[c] - b[c]), 0.01f) << "at " << edge.x << "," << edge.y << "," << edge.z;
    }
}

}  // namespace
}  // namespace glassbench
