// Cube map: six square float RGB faces and the CPU sampler both renderers agree on. Face selection
// follows the OpenGL 4.5 specification, Table 8.19 (section 8.13); bilinear filtering is seamless
// across faces and reproduces what llvmpipe returns for GL_TEXTURE_CUBE_MAP_SEAMLESS (docs/conventions.md).
// Depends on GLM.
#pragma once

#include <cstddef>
#include <memory>

#include <glm/vec3.hpp>

namespace glassbench {

// Face order of GL_TEXTURE_CUBE_MAP_POSITIVE_X + index.
enum CubeFace : int { face_px = 0, face_nx = 1, face_py = 2, face_ny = 3, face_pz = 4, face_nz = 5 };

// A direction's face and its (s, t) in [0, 1] on that face (OpenGL Table 8.19: s = (sc/|ma|+1)/2).
struct FaceCoord {
    int face = 0;
    float s = 0.0f;
    float t = 0.0f;
};

// Face selection by the major axis; ties resolve to Z over Y over X (as llvmpipe does). The zero
// vector maps to the centre of the +Z face (-Z for a negative zero z), as llvmpipe reads it.
FaceCoord select_face(const glm::vec3& direction);

// The (unnormalised) direction through the point (s, t) of a face: the inverse of select_face.
glm::dvec3 face_direction(int face, double s, double t);

// A run of floats inside a cube map's storage: one face's RGB texels, row-major.
template <typename T>
struct TexelSpan {
    T* first = nullptr;
    std::size_t count = 0;
    T* data() const { return first; }
    std::size_t size() const { return count; }
    T* begin() const { return first; }
    T* end() const { return first + count; }
    T& operator[](std::size_t i) const { return first[i]; }
};

class CubeMap {
public:
    CubeMap() = default;
    explicit CubeMap(int size);  // all texels 0
    CubeMap(const CubeMap& other);
    CubeMap& operator=(const CubeMap& other);
    CubeMap(CubeMap&&) noexcept = default;
    CubeMap& operator=(CubeMap&&) noexcept = default;

    int size() const { return m_size; }
    // Texel (i, j) of a face: column i along s, row j along t; row 0 is t = 0, the first row
    // uploaded to OpenGL and the top row of a face image.
    glm::vec3 texel(int face, int i, int j) const;
    void set_texel(int face, int i, int j, const glm::vec3& rgb);
    TexelSpan<const float> face_data(int face) const { return {face_begin(face), face_floats()}; }  // RGB, row-major
    TexelSpan<float> face_data(int face) { return {face_begin(face), face_floats()}; }
    // Direction through the centre of texel (i, j).
    glm::dvec3 texel_direction(int face, int i, int j) const;

    // Bilinear, seamless lookup (no mipmaps), as GL_LINEAR with GL_TEXTURE_CUBE_MAP_SEAMLESS.
    glm::vec3 sample(const glm::vec3& direction) const { return sample_at(select_face(direction)); }
    // The same lookup at a direction already located with select_face.
    glm::vec3 sample_at(const FaceCoord& fc) const;
    // sample(directions[k]) into out[k] for k < n, bitwise the same. Locates a block of directions
    // at once without branches (the face choice of scattered directions is unpredictable), then
    // reads their texels; edge footprints and unusual directions take sample(). out may alias
    // directions.
    void sample_many(const glm::vec3* directions, std::size_t n, glm::vec3* out) const;
    // Nearest-texel lookup (GL_NEAREST), used by tests.
    glm::vec3 sample_nearest(const glm::vec3& direction) const;

private:
    glm::vec3 fetch_seamless(int face, int i, int j, bool& exists) const;
    void gather_seamless(int face, int i0, int j0, glm::vec3 t[4]) const;

    std::size_t face_floats() const { return static_cast<std::size_t>(m_size) * m_size * 3; }
    float* face_begin(int face) const { return m_texels.get() + face * face_floats(); }

    struct FreeTexels {
        void operator()(float* p) const noexcept;
    };
    int m_size = 0;
    std::unique_ptr<float[], FreeTexels> m_texels;  // the six faces one after the other (cube_map.cpp)
};

}  // namespace glassbench
