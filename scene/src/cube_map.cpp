#include "glassbench/scene/cube_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "glassbench/core/error.h"
#include "glassbench/core/large_buffer.h"
#include "glassbench/core/simd_clones.h"

namespace glassbench {

namespace {

// OpenGL 4.5 Table 8.19: for each face, (sc, tc) in terms of the direction and the major axis.
void face_sc_tc(int face, const glm::vec3& r, float& sc, float& tc, float& ma) {
    switch (face) {
    case face_px: sc = -r.z; tc = -r.y; ma = r.x; break;
    case face_nx: sc = r.z; tc = -r.y; ma = r.x; break;
    case face_py: sc = r.x; tc = r.z; ma = r.y; break;
    case face_ny: sc = r.x; tc = -r.z; ma = r.y; break;
    case face_pz: sc = r.x; tc = -r.y; ma = r.z; break;
    default: sc = -r.x; tc = -r.y; ma = r.z; break;
    }
}

// The sign bit decides, as in llvmpipe: -0 selects the negative face (only the zero vector has a
// zero major axis).
int face_of_axis(int axis, float component) { return 2 * axis + (std::signbit(component) ? 1 : 0); }

// The 2x2 footprint whose top row starts at p and bottom row at q, as sample_at blends it.
inline void load_footprint(const float* p, const float* q, glm::vec3 t[4]) {
    t[0] = {p[0], p[1], p[2]};
    t[1] = {p[3], p[4], p[5]};
    t[2] = {q[0], q[1], q[2]};
    t[3] = {q[3], q[4], q[5]};
}

// Bilinear blend of a footprint with weights (a, b). llvmpipe's lp_build_lerp computes
// v0 + w (v1 - v0) as a fused multiply-add on FMA-capable hosts; doing the same here makes 99.9% of
// lookups bitwise equal at face size >= 16.
inline glm::vec3 blend(float a, float b, const glm::vec3 t[4]) {
    glm::vec3 result;
    for (int c = 0; c < 3; ++c) {
        const float top = std::fma(a, t[1][c] - t[0][c], t[0][c]);
        const float bottom = std::fma(a, t[3][c] - t[2][c], t[2][c]);
        result[c] = std::fma(b, bottom - top, top);
    }
    return result;
}

// Zeroed texel storage on transparent huge pages (large_buffer.h): lookups in far-apart directions
// (the reference's leaves) then need a handful of TLB entries instead of missing on most of the
// 4600 4 KiB pages of a 512-texel cube (18.9 MB).
float* allocate_texels(std::size_t count) {
    void* p = detail::allocate_bytes(count * sizeof(float));
    std::memset(p, 0, count * sizeof(float));
    return static_cast<float*>(p);
}

}  // namespace

// As llvmpipe's lp_build_cube_lookup (Mesa gallivm/lp_bld_sample.c): X if |x| > |y|, else Y;
// then Z if |z| >= max(|x|, |y|). Ties therefore resolve to Z over Y over X. The projection is
// s = sc * (0.5 / |ma|) + 0.5 in that order of float operations. For the zero vector llvmpipe
// replaces 0.5/|ma| by 0, so it reads the centre of the +Z (or, for -0, -Z) face.
FaceCoord select_face(const glm::vec3& direction) {
    // Non-finite: no face is defined; the result is fixed to the zero vector's (docs/conventions.md),
    // never NaN.
    if (!std::isfinite(direction.x) || !std::isfinite(direction.y) || !std::isfinite(direction.z))
        return FaceCoord{face_pz, 0.5f, 0.5f};
    // 1/|ma| overflows for a denormal major axis and underflows for one above 2^126; scaling by a
    // power of two is exact, changes neither face nor (s, t), and leaves ordinary input untouched.
    glm::vec3 r = direction;
    const float largest = std::max({std::abs(r.x), std::abs(r.y), std::abs(r.z)});
    if (largest > 0.0f && (largest < 0x1p-60f || largest >= 0x1p61f)) {  // ilogb outside [-60, 60]
        const int e = std::ilogb(largest);
        r = glm::vec3(std::ldexp(r.x, -e), std::ldexp(r.y, -e), std::ldexp(r.z, -e));
    }
    const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    int face;
    if (az >= std::max(ax, ay)) face = face_of_axis(2, r.z);
    else if (ax > ay) face = face_of_axis(0, r.x);
    else face = face_of_axis(1, r.y);
    float sc, tc, ma;
    face_sc_tc(face, r, sc, tc, ma);
    const float half_inv = std::abs(ma) > 0.0f ? 0.5f / std::abs(ma) : 0.0f;
    return FaceCoord{face, sc * half_inv + 0.5f, tc * half_inv + 0.5f};
}

glm::dvec3 face_direction(int face, double s, double t) {
    const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
    switch (face) {
    case face_px: return {1.0, -tc, -sc};
    case face_nx: return {-1.0, -tc, sc};
    case face_py: return {sc, 1.0, tc};
    case face_ny: return {sc, -1.0, -tc};
    case face_pz: return {sc, -tc, 1.0};
    default: return {-sc, -tc, -1.0};
    }
}

void CubeMap::FreeTexels::operator()(float* p) const noexcept { std::free(p); }

CubeMap::CubeMap(int size) : m_size(size) {
    if (size < 1) throw Error("cube map: face size must be >= 1");
    m_texels.reset(allocate_texels(6 * face_floats()));
}

CubeMap::CubeMap(const CubeMap& other) : m_size(other.m_size) {
    if (!other.m_texels) return;
    m_texels.reset(allocate_texels(6 * face_floats()));
    std::copy(other.m_texels.get(), other.m_texels.get() + 6 * face_floats(), m_texels.get());
}

CubeMap& CubeMap::operator=(const CubeMap& other) {
    if (this != &other) *this = CubeMap(other);
    return *this;
}

glm::vec3 CubeMap::texel(int face, int i, int j) const {
    const float* p = face_begin(face) + (static_cast<std::size_t>(j) * m_size + i) * 3;
    return {p[0], p[1], p[2]};
}

void CubeMap::set_texel(int face, int i, int j, const glm::vec3& rgb) {
    float* p = face_begin(face) + (static_cast<std::size_t>(j) * m_size + i) * 3;
    p[0] = rgb.x; p[1] = rgb.y; p[2] = rgb.z;
}

glm::dvec3 CubeMap::texel_direction(int face, int i, int j) const {
    return face_direction(face, (i + 0.5) / m_size, (j + 0.5) / m_size);
}

// A texel index just outside a face maps to the edge texel of the neighbouring face that shares
// that edge (seamless filtering, OpenGL 4.5 section 8.13.1). The texel beyond a corner does not
// exist; `exists` reports it so the caller can substitute it.
glm::vec3 CubeMap::fetch_seamless(int face, int i, int j, bool& exists) const {
    const int n = m_size;
    const bool out_i = i < 0 || i >= n, out_j = j < 0 || j >= n;
    exists = !(out_i && out_j);
    if (!exists) return glm::vec3(0.0f);
    if (!out_i && !out_j) return texel(face, i, j);
    // The point on the shared edge, at the centre of the texel along the edge.
    const double s = out_i ? (i < 0 ? 0.0 : 1.0) : (i + 0.5) / n;
    const double t = out_j ? (j < 0 ? 0.0 : 1.0) : (j + 0.5) / n;
    const glm::vec3 d(face_direction(face, s, t));
    const int own_axis = face / 2;
    int axis = -1;
    float best = -1.0f;
    for (int a = 0; a < 3; ++a)
        if (a != own_axis && std::abs(d[a]) > best) { best = std::abs(d[a]); axis = a; }
    const int neighbour = face_of_axis(axis, d[axis]);
    float sc, tc, ma;
    face_sc_tc(neighbour, d, sc, tc, ma);
    const float inv = 1.0f / std::abs(ma);
    const int ni = std::clamp(static_cast<int>(std::floor(0.5f * (sc * inv + 1.0f) * n)), 0, n - 1);
    const int nj = std::clamp(static_cast<int>(std::floor(0.5f * (tc * inv + 1.0f) * n)), 0, n - 1);
    return texel(neighbour, ni, nj);
}

GLASSBENCH_SIMD_CLONES glm::vec3 CubeMap::sample_at(const FaceCoord& fc) const {
    const float u = fc.s * m_size - 0.5f, v = fc.t * m_size - 0.5f;
    const float fu = std::floor(u), fv = std::floor(v);
    const int i0 = static_cast<int>(fu), j0 = static_cast<int>(fv);
    const float a = u - fu, b = v - fv;
    glm::vec3 t[4];
    if (i0 >= 0 && j0 >= 0 && i0 + 1 < m_size && j0 + 1 < m_size) {
        // Inside the face (all but a border of one texel): two pairs of adjacent texels.
        const float* p = face_begin(fc.face) + (static_cast<std::size_t>(j0) * m_size + i0) * 3;
        load_footprint(p, p + static_cast<std::size_t>(m_size) * 3, t);
    } else {
        gather_seamless(fc.face, i0, j0, t);
    }
    return blend(a, b, t);
}

// The 2x2 footprint at (i0, j0) when it crosses the face's edge: texels beyond the edge come from
// the neighbouring face. At a cube corner three faces meet and one of the four texels does not
// exist: it is replaced by the mean of the other three.
void CubeMap::gather_seamless(int face, int i0, int j0, glm::vec3 t[4]) const {
    bool ok[4];
    t[0] = fetch_seamless(face, i0, j0, ok[0]);
    t[1] = fetch_seamless(face, i0 + 1, j0, ok[1]);
    t[2] = fetch_seamless(face, i0, j0 + 1, ok[2]);
    t[3] = fetch_seamless(face, i0 + 1, j0 + 1, ok[3]);
    for (int k = 0; k < 4; ++k)
        if (!ok[k]) t[k] = (t[(k + 1) % 4] + t[(k + 2) % 4] + t[(k + 3) % 4]) / 3.0f;
}

namespace {

// Where sample_many finds a block of directions: each 2x2 footprint's first float, the bilinear
// weights, and whether sample() must handle it (non-finite or extreme directions, footprints across
// a face's edge). Separate arrays, so that the loop filling them vectorises.
template <std::size_t N>
struct Footprints {
    std::int64_t offset[N];
    float a[N], b[N];
    bool special[N];
};

// select_face and sample_at's first steps for direction r into footprint k, with every branch a
// select. The same float operations in the same order give the same bits.
template <std::size_t N>
inline void locate_footprint(const glm::vec3& r, int size, Footprints<N>& fp, std::size_t k) {
    const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    const float largest = std::max(ax, std::max(ay, az));
    // select_face rescales outside [2^-60, 2^61) (infinities included) and maps 0 to +-Z. A NaN
    // component needs no test: sc, tc and ma are the three components, so u or v is NaN and the
    // interior test below fails.
    const bool ordinary = (largest >= 0x1p-60f) & (largest < 0x1p61f);
    const bool z_major = az >= std::max(ax, ay), x_major = ax > ay;
    const bool neg_x = std::signbit(r.x), neg_y = std::signbit(r.y), neg_z = std::signbit(r.z);
    // OpenGL 4.5 Table 8.19, as face_sc_tc.
    const float sc = z_major ? (neg_z ? -r.x : r.x) : x_major ? (neg_x ? r.z : -r.z) : r.x;
    const float tc = (z_major | x_major) ? -r.y : (neg_y ? -r.z : r.z);
    const float ma = z_major ? az : x_major ? ax : ay;
    const int face = z_major ? 4 + neg_z : x_major ? neg_x : 2 + neg_y;
    const float half_inv = 0.5f / (ordinary ? ma : 1.0f);
    const float n = static_cast<float>(size);
    const float u = (sc * half_inv + 0.5f) * n - 0.5f, v = (tc * half_inv + 0.5f) * n - 0.5f;
    const float fu = std::floor(u), fv = std::floor(v);
    // The interior test in float, and the conversion of a selected value, keep the conversion to
    // int defined for every input.
    const bool interior = ordinary & (fu >= 0.0f) & (fv >= 0.0f) & (fu + 1.0f < n) & (fv + 1.0f < n);
    const int i0 = static_cast<int>(interior ? fu : 0.0f), j0 = static_cast<int>(interior ? fv : 0.0f);
    fp.offset[k] = (static_cast<std::int64_t>(face * size + j0) * size + i0) * 3;
    fp.a[k] = u - fu;
    fp.b[k] = v - fv;
    fp.special[k] = !interior;
}

}  // namespace

// Each block is located one block ahead of its reads, and its texels requested then: directions
// scattered over the cube miss the cache on most footprints, and the requests of one block arrive
// while the previous block is blended.
GLASSBENCH_SIMD_CLONES void CubeMap::sample_many(const glm::vec3* directions, std::size_t n, glm::vec3* out) const {
    constexpr std::size_t kBlock = 32;
    const std::size_t row = static_cast<std::size_t>(m_size) * 3;
    const float* texels = m_texels.get();
    Footprints<kBlock> fp[2];
    for (std::size_t next = 0, b = 0; next < n + kBlock; next += kBlock, b ^= 1) {
        if (next < n) {
            const std::size_t count = std::min(kBlock, n - next);
            for (std::size_t k = 0; k < count; ++k) locate_footprint(directions[next + k], m_size, fp[b], k);
            for (std::size_t k = 0; k < count; ++k) {  // both ends of both rows of the footprint
                const float* p = texels + fp[b].offset[k];
                __builtin_prefetch(p);
                __builtin_prefetch(p + 5);
                __builtin_prefetch(p + row);
                __builtin_prefetch(p + row + 5);
            }
        }
        if (next == 0) continue;
        const std::size_t first = next - kBlock, count = std::min(kBlock, n - first);
        const Footprints<kBlock>& f = fp[b ^ 1];
        for (std::size_t k = 0; k < count; ++k) {
            if (f.special[k]) {
                out[first + k] = sample(directions[first + k]);
                continue;
            }
            glm::vec3 t[4];
            load_footprint(texels + f.offset[k], texels + f.offset[k] + row, t);
            out[first + k] = blend(f.a[k], f.b[k], t);
        }
    }
}

glm::vec3 CubeMap::sample_nearest(const glm::vec3& direction) const {
    const FaceCoord fc = select_face(direction);
    const int i = std::clamp(static_cast<int>(std::floor(fc.s * m_size)), 0, m_size - 1);
    const int j = std::clamp(static_cast<int>(std::floor(fc.t * m_size)), 0, m_size - 1);
    return texel(fc.face, i, j);
}

}  // namespace glassbench
