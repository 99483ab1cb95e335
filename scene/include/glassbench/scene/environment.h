// Environment: the scene's infinitely distant radiance, always held as one float cube map that both
// renderers sample with the same texels. Builds it from an equirect image, six faces, a procedural
// sky or a constant, and converts back to equirect. Depends on cube_map.h, image.h, scene.h, GLM.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include "glassbench/scene/cube_map.h"
#include "glassbench/core/image.h"
#include "glassbench/scene/scene.h"

namespace glassbench {

// What loading did to the input, for the app to report on stderr.
struct EnvironmentReport {
    std::size_t clamped_negative = 0;  // texels in [-0.05, 0) set to 0 (lossy-compression noise)
    float min_value = 0.0f;            // smallest input value before clamping
    float max_value = 0.0f;            // largest input value
    int equirect_width = 0;            // size of an equirect input (0 for other sources): the app
    int equirect_height = 0;           // warns unless it is 2:1, the lat-long aspect
};

class Environment {
public:
    // Builds the cube map the scene describes. Throws InputError naming the file or field.
    static Environment load(const Scene& scene);
    // Wraps an existing cube map (rotation_deg about +Y).
    Environment(CubeMap cube, double rotation_deg);

    const CubeMap& cube() const { return m_cube; }
    const EnvironmentReport& report() const { return m_report; }
    double rotation_deg() const { return m_rotation_deg; }
    // Rotates world directions into the cube map's frame: env = world_to_env * world.
    glm::mat3 world_to_env() const { return m_world_to_env; }
    // Radiance arriving from world direction `direction` (not necessarily normalised).
    glm::vec3 radiance(const glm::vec3& direction) const { return m_cube.sample(m_world_to_env * direction); }
    // radiance(directions[k]) into out[k] for k < n, bitwise the same, vectorised over the
    // directions (CubeMap::sample_many). out may alias directions.
    void radiance_many(const glm::vec3* directions, std::size_t n, glm::vec3* out) const;

private:
    CubeMap m_cube;
    double m_rotation_deg = 0.0;
    glm::mat3 m_world_to_env{1.0f};
    EnvironmentReport m_report;
};

// Equirect convention (docs/conventions.md): u = 0.5 + atan2(d.z, d.x)/(2 pi), v = acos(d.y)/pi,
// v measured from the top row.
glm::dvec2 direction_to_equirect(const glm::dvec3& direction);
glm::dvec3 equirect_to_direction(double u, double v);

// Bilinear lookup of an equirect image at (u, v): u wraps, v clamps, texel centres at (i+0.5)/w.
glm::vec3 sample_equirect(const Image& equirect, double u, double v);

// Resamples an equirect image to a cube map: each texel is the mean of supersample^2 bilinear
// lookups spread over the texel's square (a box filter over its footprint).
CubeMap equirect_to_cube(const Image& equirect, int face_size, int supersample = 3);

// Evaluates a procedural environment into a cube map with supersample^2 samples per texel.
CubeMap procedural_to_cube(ProceduralEnv kind, int face_size, int supersample = 3);

// Radiance of a procedural environment in direction d (unit), before any cube-map sampling.
glm::vec3 procedural_radiance(ProceduralEnv kind, const glm::dvec3& d);

// Exports a cube map as an equirect image of the given width (height = width/2), each pixel the
// bilinear cube lookup at its centre direction.
Image cube_to_equirect(const CubeMap& cube, int width);

// The six faces as RGB images in +X -X +Y -Y +Z -Z order; row 0 of each image is t = 0.
std::array<Image, 6> cube_to_face_images(const CubeMap& cube);
// Conventional file-name suffixes of the faces: px nx py ny pz nz.
const std::array<const char*, 6>& face_suffixes();

}  // namespace glassbench
