// Normal maps and the sphere's surface parameterisation, shared by both renderers: one UV mapping
// and tangent frame (docs/conventions.md), four procedural tangent-space maps and maps loaded from
// images, sampled bilinearly exactly as OpenGL does (u repeats, v clamps). Depends on GLM, image.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace glassbench {

// UV and tangent frame at a point of the sphere with outward unit normal n:
// u = 0.5 + atan2(n.z, n.x)/(2 pi), v = acos(n.y)/pi (v from the top, as the equirect mapping);
// t = normalize(cross(n, +Y)) points along increasing u, b = cross(t, n) points north
// (decreasing v). At the poles t = +X.
struct SurfaceFrame {
    double u = 0.0;
    double v = 0.0;
    glm::dvec3 n{0.0, 0.0, 1.0};
    glm::dvec3 t{1.0, 0.0, 0.0};
    glm::dvec3 b{0.0, 1.0, 0.0};
};
SurfaceFrame sphere_frame(const glm::dvec3& n);

// Shading normal from a tangent-space normal m: normalize(strength*m.x*t + strength*m.y*b + m.z*n).
glm::dvec3 perturb_normal(const SurfaceFrame& frame, const glm::dvec3& m, double strength);

// The largest side of a normal map loaded from an image, texels: OpenGL 4.5's minimum
// GL_MAX_TEXTURE_SIZE (core profile spec, table 23.53), so that every map one renderer accepts the
// other accepts too (the raster uploads it as one 2D texture).
constexpr int kMaxNormalMapSide = 16384;

class NormalMap {
public:
    // Names of the built-in procedural maps: waves, bumps, tiles, noise.
    static const std::vector<std::string>& builtin_names();
    // Generates a built-in map; throws InputError for an unknown name.
    static NormalMap builtin(const std::string& name, int width = 1024, int height = 512);
    // Loads an image whose RGB encode a tangent-space normal as 0.5*(m+1) (8-bit values read raw).
    // Throws InputError naming the file for a side above kMaxNormalMapSide.
    static NormalMap from_image(const std::string& path);

    int width() const { return m_width; }
    int height() const { return m_height; }
    const std::vector<float>& data() const { return m_data; }  // xyz per texel, row 0 = v near 0
    glm::vec3 texel(int i, int j) const;
    // Bilinear lookup: u wraps (GL_REPEAT), v clamps (GL_CLAMP_TO_EDGE), texel centres at (i+0.5)/w.
    glm::vec3 sample(double u, double v) const;

private:
    NormalMap(int width, int height);
    int m_width = 0;
    int m_height = 0;
    std::vector<float> m_data;
};

struct Scene;

// The scene's normal map: its built-in, or its image resolved against the scene file; none if the
// material has neither. Both renderers load it through this, so they sample the same texels.
std::optional<NormalMap> load_normal_map(const Scene& scene);

}  // namespace glassbench
