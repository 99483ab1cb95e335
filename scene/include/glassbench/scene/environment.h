// Environment: the scene's infinitely distant radiance, held as its source (an equirect's texels,
// six faces, a procedural function, a constant), which the reference samples by default, and as the
// float cube map built from it that the raster samples (and the reference with "cube"). Converts
// back to equirect and measures the cube's resampling error. Depends on cube_map.h,
// equirect_map.h, image.h, scene.h, GLM.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include "glassbench/scene/cube_map.h"
#include "glassbench/scene/equirect_map.h"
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

// Progress of a cube map's conversion from its source: (rows done, rows in all), called from any
// thread but never two calls at once.
using CubeProgress = std::function<void(int done, int total)>;

// One thing worth telling the user about a loaded environment, and the input file it is about (the
// equirect, or the first of six faces), so an app prints it once per file however often it loads.
struct EnvironmentNote {
    std::string file;     // the resolved path of the input
    std::string message;  // one line, naming the file as the scene gives it
};

class Environment;
// The notes of `env` as loaded for `scene`: negative texels clamped, an equirect that is not 2:1.
std::vector<EnvironmentNote> environment_notes(const Scene& scene, const Environment& env);

class Environment {
public:
    // Reads the scene's source (an equirect image, six faces, a procedural or a constant). The cube
    // map is built from it on first use (cube()), at environment.face_size or, for 0, at
    // automatic_face_size. Throws InputError naming the file or field.
    static Environment load(const Scene& scene);
    // A cube map as the source itself (as six faces are), rotated by rotation_deg about +Y.
    Environment(CubeMap cube, double rotation_deg);

    // The cube map the raster samples, built on the first call (thread-safe) unless the source is one;
    // `progress` follows that first call's conversion (later calls return at once).
    const CubeMap& cube(const CubeProgress& progress = {}) const;
    int face_size() const { return m_face_size; }  // the cube's face size, known without building it
    EnvironmentKind kind() const;
    const EnvironmentReport& report() const { return m_report; }
    double rotation_deg() const { return m_rotation_deg; }
    // Rotates world directions into the environment's frame: env = world_to_env * world.
    glm::mat3 world_to_env() const { return m_world_to_env; }
    // Radiance arriving from world direction `direction` (not necessarily normalised), through the cube.
    glm::vec3 radiance(const glm::vec3& direction) const { return cube().sample(m_world_to_env * direction); }
    // radiance(directions[k]) into out[k] for k < n, bitwise the same, vectorised over the
    // directions (CubeMap::sample_many). out may alias directions.
    void radiance_many(const glm::vec3* directions, std::size_t n, glm::vec3* out) const;
    // Radiance from the source itself, with no resampling: an equirect's own texels (EquirectMap),
    // the faces as given, the procedural function, the constant.
    glm::vec3 source_radiance(const glm::dvec3& direction) const;
    // source_radiance(directions[k]) into out[k] for k < n; for an equirect, EquirectMap::sample_many.
    void source_radiance_many(const glm::dvec3* directions, std::size_t n, glm::vec3* out) const;
    // The lookup `lookup` names (world directions).
    glm::vec3 radiance(const glm::dvec3& direction, EnvironmentLookup lookup) const;
    // Largest radiance the lookup can return (bounds the reference's cut tail).
    float brightest(EnvironmentLookup lookup) const;
    // Bytes the cube map occupies (built or not), and the source's own texels (0 for a function).
    std::size_t cube_bytes() const;
    std::size_t source_bytes() const;

private:
    struct Source;
    struct CubeCache;
    Environment() = default;
    std::shared_ptr<const Source> m_source;
    std::shared_ptr<CubeCache> m_cube;
    int m_face_size = 0;
    double m_rotation_deg = 0.0;
    glm::mat3 m_world_to_env{1.0f};
    glm::dmat3 m_world_to_env_exact{1.0};
    EnvironmentReport m_report;
};

// The face size a cube map gets when environment.face_size is 0: for an equirect W texels wide,
// W / 2 clamped to [16, 2048] (two cube texels per equirect texel along the equator at a face's
// centre, where cube texels are largest; 2048 keeps the cube at 302 MB, below llvmpipe's limits);
// the faces' own size for faces; 512 for a procedural or constant environment.
int automatic_face_size(EnvironmentKind kind, int source_width);

// The direction in which the environment is looked up for a ray leaving the scene from `origin`
// along the unit `direction`. Infinitely distant: the direction itself. Painted on a sphere of
// radius R about c (environment.distance, environment.center): the direction from c to where the
// ray meets it, f + t d with f = origin - c and t the positive root of |f + t d|^2 = R^2, normalised
// (origin inside the sphere, so the root is unique). This is the world the reference sees; the
// raster's programs look up `direction` itself, which is the approximation being measured.
glm::dvec3 environment_direction(const EnvironmentSettings& environment, const glm::dvec3& origin, const glm::dvec3& direction);

// The cube map's resampling error against the source over a set of directions: per direction the
// mean over R, G, B of |cube - source|.
struct ResamplingError {
    std::size_t directions = 0;
    double mean = 0.0;          // mean |d|
    double p99 = 0.0;           // 99th percentile of |d|
    double max = 0.0;           // largest |d|
    double max_relative = 0.0;  // largest |d| / max(|source|, 1), as the renderers' agreement is stated
};
// Over `count` directions spread evenly over the sphere (a Fibonacci lattice: equal solid angle each).
ResamplingError resampling_error(const Environment& environment, std::size_t count = std::size_t{1} << 20);
// Over the given world directions (for instance a camera's background rays).
ResamplingError resampling_error(const Environment& environment, const std::vector<glm::dvec3>& directions);

// Equirect convention (docs/conventions.md): u = 0.5 + atan2(d.z, d.x)/(2 pi), v = acos(d.y)/pi,
// v measured from the top row.
glm::dvec2 direction_to_equirect(const glm::dvec3& direction);
glm::dvec3 equirect_to_direction(double u, double v);

// Bilinear lookup of an equirect image at (u, v): u wraps, v clamps, texel centres at (i+0.5)/w
// (equirect_bilinear on the image's first three channels).
glm::vec3 sample_equirect(const Image& equirect, double u, double v);

// Resamples an equirect map to a cube map: each texel is the mean of supersample^2 bilinear
// lookups (EquirectMap::sample) spread over the texel's square (a box filter over its footprint).
CubeMap equirect_to_cube(const EquirectMap& equirect, int face_size, int supersample = 3, const CubeProgress& progress = {});

// Evaluates a procedural environment into a cube map with supersample^2 samples per texel.
CubeMap procedural_to_cube(ProceduralEnv kind, int face_size, int supersample = 3, const CubeProgress& progress = {});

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
