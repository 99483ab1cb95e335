#include "glassbench/scene/equirect_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/gtc/constants.hpp>

#include "glassbench/core/error.h"
#include "glassbench/core/simd_clones.h"
#include "glassbench/scene/environment.h"

namespace glassbench {

namespace {

constexpr double kPi = glm::pi<double>();
constexpr double kTanPi8 = 0.41421356237309504880;  // tan(pi/8) = sqrt(2) - 1

// atan(x)/x = Q(x^2) on [0, tan(pi/8)]: least squares on 2000 Chebyshev nodes in x^2 (a
// near-minimax fit), max |x Q(x^2) - atan x| = 8.1e-12 on 200001 uniform points.
constexpr double kAtanQ[7] = {0.9999999999791953, -0.33333332128123655, 0.19999885910003334, -0.14281639484333297,
                              0.11041056333311522, -0.08459119247264273, 0.04713015269968788};

// atan(a) for a in [0, 1]: above tan(pi/8), atan a = pi/4 + atan((a - 1)/(a + 1)) brings the
// argument into [-tan(pi/8), tan(pi/8)], where the polynomial holds (it is odd).
inline double atan_unit(double a) {
    const bool high = a > kTanPi8;
    const double x = high ? (a - 1.0) / (a + 1.0) : a;
    const double t = x * x;
    double q = kAtanQ[6];
    for (int k = 5; k >= 0; --k) q = q * t + kAtanQ[k];
    return (high ? 0.25 * kPi : 0.0) + x * q;
}

// polynomial_atan2, inlined into the lookup's loop (a call keeps it scalar). The quadrant comes
// from comparisons, not std::signbit (which keeps GCC's vectoriser out): a signed zero counts as +0,
// which moves nothing but an exact pole's column, where the map's top or bottom row is read.
inline double atan2_inline(double y, double x) {
    const double ax = std::abs(x), ay = std::abs(y);
    const double big = std::max(ax, ay), small = std::min(ax, ay);
    const double r = atan_unit(small / (big > 0.0 ? big : 1.0));
    const double octant = ay > ax ? 0.5 * kPi - r : r;       // atan2 for x, y >= 0
    const double half = x < 0.0 ? kPi - octant : octant;     // the left half-plane
    return y < 0.0 ? -half : half;
}

// The bilinear cell of texel coordinates (u, v) on a w x h map: the two columns (u wraps), the
// two rows (v clamps) and the weights. Selects and min/max only, so that a loop over it vectorises.
struct Cell {
    int i0, i1, j0, j1;
    float a, b;
};

inline Cell cell(double u, double v, int w, int h) {
    const double x = u * w - 0.5, y = v * h - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    const int i0 = i < 0 ? w - 1 : (i >= w ? i - w : i);
    const int i1 = i0 + 1 >= w ? 0 : i0 + 1;
    return {i0, i1, std::clamp(j, 0, h - 1), std::clamp(j + 1, 0, h - 1), static_cast<float>(x - fx),
            static_cast<float>(y - fy)};
}

// Where a lookup reads: the first float of the four texels and the bilinear weights.
struct Footprint {
    std::int64_t t00, t10, t01, t11;
    float a, b;
};

// The footprint of a cell on a w-texel-wide map of `stride` floats per texel.
inline Footprint footprint(const Cell& c, int w, std::int64_t stride) {
    const std::int64_t r0 = std::int64_t{c.j0} * w, r1 = std::int64_t{c.j1} * w;
    return {(r0 + c.i0) * stride, (r0 + c.i1) * stride, (r1 + c.i0) * stride, (r1 + c.i1) * stride, c.a, c.b};
}

// glm::mix(x, y, a) = x (1 - a) + y a, per channel, across then down.
inline glm::vec3 blend(const float* texels, const Footprint& f) {
    glm::vec3 out;
    for (int c = 0; c < 3; ++c) {
        const float top = texels[f.t00 + c] * (1.0f - f.a) + texels[f.t10 + c] * f.a;
        const float bottom = texels[f.t01 + c] * (1.0f - f.a) + texels[f.t11 + c] * f.a;
        out[c] = top * (1.0f - f.b) + bottom * f.b;
    }
    return out;
}

// A direction the lookup can locate: non-finite and zero ones read (1, 0, 0), the texel at (0.5, 0.5).
// Bitwise & and | and a select per component, so that the loop calling it vectorises.
inline glm::dvec3 locatable(const glm::dvec3& d) {
    const bool ok = (std::isfinite(d.x) & std::isfinite(d.y) & std::isfinite(d.z)) & ((d.x != 0.0) | (d.y != 0.0) | (d.z != 0.0));
    return {ok ? d.x : 1.0, ok ? d.y : 0.0, ok ? d.z : 0.0};
}

}  // namespace

double polynomial_atan2(double y, double x) { return atan2_inline(y, x); }

EquirectMap::EquirectMap(const Image& image) : m_width(image.width), m_height(image.height) {
    if (image.width < 1 || image.height < 1 || image.num_channels() < 3)
        throw InputError("equirect map: needs an RGB image of at least 1x1 texels");
    const std::size_t n = static_cast<std::size_t>(m_width) * m_height;
    m_texels.resize(3 * n);
    for (std::size_t p = 0; p < n; ++p)
        for (int c = 0; c < 3; ++c) {
            m_texels[3 * p + c] = image.pixels[p * image.channels.size() + c];
            m_max = std::max(m_max, m_texels[3 * p + c]);
        }
}

glm::vec3 equirect_bilinear(const float* texels, int stride, int width, int height, double u, double v) {
    // footprint() wraps one period and clamps; any finite (u, v) is first brought into [0, 1].
    if (!std::isfinite(u) || !std::isfinite(v)) u = v = 0.5;
    return blend(texels, footprint(cell(u - std::floor(u), std::clamp(v, 0.0, 1.0), width, height), width, stride));
}

glm::vec3 EquirectMap::sample(const glm::dvec3& direction) const {
    const glm::dvec2 uv = direction_to_equirect(locatable(direction));
    return equirect_bilinear(m_texels.data(), 3, m_width, m_height, uv.x, uv.y);
}

// Passes over blocks of plain arrays, the first three loops without branches (they vectorise: the
// directions deinterleaved, both polynomial atan2 per direction, the bilinear cells), then the
// footprints with their texels prefetched, then the blends, which wait on memory.
GLASSBENCH_SIMD_CLONES_WIDE void EquirectMap::sample_many(const glm::dvec3* directions, std::size_t n, glm::vec3* out) const {
    constexpr std::size_t kBlock = 256;
    double x[kBlock], y[kBlock], z[kBlock], u[kBlock], v[kBlock];
    int i0[kBlock], i1[kBlock], j0[kBlock], j1[kBlock];
    float a[kBlock], b[kBlock];
    const float* texels = m_texels.data();
    for (std::size_t first = 0; first < n; first += kBlock) {
        const std::size_t count = std::min(kBlock, n - first);
        for (std::size_t k = 0; k < count; ++k) {
            const glm::dvec3 d = locatable(directions[first + k]);
            x[k] = d.x, y[k] = d.y, z[k] = d.z;
        }
        for (std::size_t k = 0; k < count; ++k) {
            u[k] = 0.5 + atan2_inline(z[k], x[k]) / (2.0 * kPi);
            v[k] = atan2_inline(std::sqrt(x[k] * x[k] + z[k] * z[k]), y[k]) / kPi;
        }
        for (std::size_t k = 0; k < count; ++k) {
            const Cell c = cell(u[k], v[k], m_width, m_height);
            i0[k] = c.i0, i1[k] = c.i1, j0[k] = c.j0, j1[k] = c.j1, a[k] = c.a, b[k] = c.b;
        }
        for (std::size_t k = 0; k < count; ++k) {
            const Footprint f = footprint(Cell{i0[k], i1[k], j0[k], j1[k], a[k], b[k]}, m_width, 3);
            __builtin_prefetch(texels + f.t00);
            __builtin_prefetch(texels + f.t01);
        }
        for (std::size_t k = 0; k < count; ++k)
            out[first + k] = blend(texels, footprint(Cell{i0[k], i1[k], j0[k], j1[k], a[k], b[k]}, m_width, 3));
    }
}

}  // namespace glassbench
