#include "glassbench/compare/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "glassbench/core/aces_fit.h"
#include "glassbench/core/simd_clones.h"
#include "separable_filter.h"

namespace glassbench {

namespace {

using detail::Kernel;
using Mat3 = std::array<std::array<double, 3>, 3>;

constexpr double pi = 3.14159265358979323846;

// Linear sRGB (Rec. 709, D65) to CIE XYZ, the exact rational form FLIP's reference code uses.
constexpr Mat3 rgb_to_xyz{{{10135552.0 / 24577794, 8788810.0 / 24577794, 4435075.0 / 24577794},
                           {2613072.0 / 12288897, 8788810.0 / 12288897, 887015.0 / 12288897},
                           {1425312.0 / 73733382, 8788810.0 / 73733382, 70074185.0 / 73733382}}};

Mat3 inverse(const Mat3& m) {
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            // Cofactor of m[j][i] (adjugate = transposed cofactor matrix).
            const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
            r[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
        }
    return r;
}

// The colour transforms of the per-pixel loops, in float (as FLIP's reference code computes
// them), with the D65 white (the XYZ of linear RGB (1, 1, 1)) folded in: to_norm maps linear RGB
// to (X/Xn, Y/Yn, Z/Zn), to_rgb maps back.
struct Coefficients {
    float to_norm[9];  // diag(1 / white) rgb_to_xyz, row-major
    float to_rgb[9];   // rgb_to_xyz^-1 diag(white), row-major
};

Coefficients make_coefficients() {
    const Mat3 inv = inverse(rgb_to_xyz);
    Coefficients c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double white_i = rgb_to_xyz[i][0] + rgb_to_xyz[i][1] + rgb_to_xyz[i][2];
            const double white_j = rgb_to_xyz[j][0] + rgb_to_xyz[j][1] + rgb_to_xyz[j][2];
            c.to_norm[3 * i + j] = static_cast<float>(rgb_to_xyz[i][j] / white_i);
            c.to_rgb[3 * i + j] = static_cast<float>(inv[i][j] * white_j);
        }
    return c;
}

const Coefficients& coefficients() {
    static const Coefficients c = make_coefficients();
    return c;
}

// Cube root for t > 0: an exponent-thirding bit estimate refined by two Halley steps (cubic
// convergence; relative error below 1e-7, under float precision). std::cbrt was the single most
// expensive call of LDR-FLIP.
[[gnu::always_inline]] inline float cube_root(float t) {
    std::uint32_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    bits = bits / 3 + 709921077u;
    float y;
    std::memcpy(&y, &bits, sizeof y);
    for (int k = 0; k < 2; ++k) {
        const float y3 = y * y * y;
        y *= (y3 + 2 * t) / (2 * y3 + t);
    }
    return y;
}

// CIELAB's f (CIE 15): cube root above (6/29)^3, linear below.
[[gnu::always_inline]] inline float lab_f(float t) {
    constexpr float delta = 6.0f / 29.0f;
    return t > delta * delta * delta ? cube_root(t) : t * (1 / (3 * delta * delta)) + 4.0f / 29.0f;
}

struct Lab {
    float l, a, b;
};

// CIELAB of linear RGB (CIE 15), relative to the D65 white, then the Hunt adjustment of the FLIP
// paper (Eq. 2): a and b scaled by 0.01 L.
[[gnu::always_inline]] inline Lab hunt_lab(float r, float g, float b, const Coefficients& k) {
    const float* n = k.to_norm;
    const float fx = lab_f(n[0] * r + n[1] * g + n[2] * b), fy = lab_f(n[3] * r + n[4] * g + n[5] * b),
                fz = lab_f(n[6] * r + n[7] * g + n[8] * b);
    const float l = 116 * fy - 16;
    return {l, 0.01f * l * 500 * (fx - fy), 0.01f * l * 200 * (fy - fz)};
}

// v clamped to [0, 1] as min/max (vectorised with -fno-trapping-math; std::clamp's branches are not).
float unit(float v) { return std::min(std::max(v, 0.0f), 1.0f); }

// sqrt(a^2 + b^2) for the bounded values here (Lab components, filter responses), where x^2
// cannot overflow, in a form that vectorises (std::hypot does not).
float length(float a, float b) { return std::sqrt(a * a + b * b); }

// HDR-FLIP's tone mapper: Narkowicz's ACES fit of 0.6 x (core/aces_fit.h).
float aces(float x) { return aces_fit(x, 0.6f); }

// x^y for x >= 0 as 2^(y log2 x), branch-free so that the error loop vectorises (libm's powf, a
// call per pixel, was a seventh of HDR-FLIP). log2 x = e + ln(m)/ln 2 with the mantissa m in
// [sqrt(1/2), sqrt(2)) and ln m = 2 atanh((m - 1)/(m + 1)) by its series to s^9 (truncation below
// 4e-10); 2^z = 2^n 2^f with n = round(z), |f| <= 1/2, 2^f by its Taylor series to degree 7 (below
// 6e-9). Results below 2^-126 flush to 0; 0^y is 0 for y > 0 and x^0 is 1, as pow.
[[gnu::always_inline]] inline float pow_nonneg(float x, float y) {
    const bool subnormal = x < 0x1p-126f;
    const float xs = subnormal ? x * 0x1p24f : x;
    std::uint32_t bits;
    std::memcpy(&bits, &xs, sizeof bits);
    const std::uint32_t mantissa_bits = (bits & 0x007fffffu) | 0x3f800000u;  // m in [1, 2)
    float m;
    std::memcpy(&m, &mantissa_bits, sizeof m);
    const bool upper = m > 1.41421356f;
    m = upper ? 0.5f * m : m;
    const int e = static_cast<int>(bits >> 23) - (subnormal ? 151 : 127) + (upper ? 1 : 0);
    const float s = (m - 1) / (m + 1), s2 = s * s;
    const float ln_m = 2 * s * (1 + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9)))));
    // z = y log2 x in double: in float, e + log2 m would lose log2 m's low bits for large |e|.
    const double z = std::min(std::max(y * (e + ln_m * 1.4426950408889634), -127.0), 127.0);
    const double n = (z + 0x1.8p52) - 0x1.8p52;  // round to nearest (|z| <= 127 < 2^51)
    const float a = static_cast<float>((z - n) * 0.6931471805599453);
    const float p =
        1 + a * (1 + a * (0.5f + a * (1.0f / 6 + a * (1.0f / 24 + a * (1.0f / 120 + a * (1.0f / 720 + a * (1.0f / 5040)))))));
    const std::uint32_t scale_bits = static_cast<std::uint32_t>(static_cast<int>(n) + 127) << 23;  // 2^n; n = -127 gives 0
    float scale;
    std::memcpy(&scale, &scale_bits, sizeof scale);
    return x > 0 ? p * scale : (y == 0 ? 1.0f : 0.0f);
}

// HyAB distance (FLIP paper, Eq. 3): |dL| + ||(da, db)||.
float hyab(float dl, float da, float db) { return std::abs(dl) + length(da, db); }

// The contrast sensitivity filters of the FLIP paper (Eq. 1 and Table 1) for the achromatic,
// red-green and blue-yellow channels: S(x) = a1 sqrt(pi/b1) exp(-pi^2 x^2/b1) + a2 sqrt(pi/b2)
// exp(-pi^2 x^2/b2), x in degrees, on a square of radius ceil(3 sqrt(b_max / (2 pi^2)) ppd).
// Each 2D term is a product of 1D Gaussians, so a channel's filter is a weighted sum of (at most
// two) separable Gaussian filters; the weights carry the 2D normalisation sum(S) = 1.
struct CsfChannel {
    std::vector<Kernel> kernels;  // normalised 1D Gaussians
    std::vector<float> weights;   // weight of each separable term, summing to 1
};

CsfChannel csf_channel(double a1, double b1, double a2, double b2, double ppd) {
    const int radius = static_cast<int>(std::ceil(3 * std::sqrt(0.04 / (2 * pi * pi)) * ppd));
    CsfChannel ch;
    std::vector<double> mass;
    for (auto [a, b] : {std::pair{a1, b1}, std::pair{a2, b2}}) {
        if (a == 0) continue;
        Kernel k{radius, std::vector<float>(2 * radius + 1)};
        double sum = 0;
        for (int i = -radius; i <= radius; ++i) {
            const double x = i / ppd;
            sum += k.taps[i + radius] = static_cast<float>(std::exp(-pi * pi * x * x / b));
        }
        for (auto& t : k.taps) t = static_cast<float>(t / sum);
        ch.kernels.push_back(k);
        mass.push_back(a * std::sqrt(pi / b) * sum * sum);
    }
    double total = 0;
    for (double m : mass) total += m;
    for (double m : mass) ch.weights.push_back(static_cast<float>(m / total));
    return ch;
}

// Edge and point detectors (FLIP paper, Section 3.2): first and second derivatives of a Gaussian
// with sigma = 0.5 * 0.082 degrees, radius ceil(3 sigma); positive taps sum to 1 and negative taps
// to -1. The 2D kernels are d(x) g(y), so they factor into 1D passes exactly.
struct FeatureKernels {
    Kernel gauss, edge, point;
};

Kernel normalise_signed(Kernel k) {
    double pos = 0, neg = 0;
    for (float t : k.taps) (t > 0 ? pos : neg) += t;
    for (auto& t : k.taps) t = static_cast<float>(t > 0 ? t / pos : t / -neg);
    return k;
}

FeatureKernels feature_kernels(double ppd) {
    const double sd = 0.5 * 0.082 * ppd;
    const int radius = static_cast<int>(std::ceil(3 * sd));
    FeatureKernels f{detail::gaussian_kernel(sd, radius), {radius, {}}, {radius, {}}};
    for (int i = -radius; i <= radius; ++i) {
        const double g = std::exp(-i * i / (2 * sd * sd));
        f.edge.taps.push_back(static_cast<float>(-i * g));
        f.point.taps.push_back(static_cast<float>((i * i / (sd * sd) - 1) * g));
    }
    f.edge = normalise_signed(f.edge);
    f.point = normalise_signed(f.point);
    return f;
}

struct Filters {
    CsfChannel channels[3];  // achromatic, red-green, blue-yellow (the order of Y', Cx, Cz)
    FeatureKernels features;
    int radius = 0;  // the largest radius of every kernel: how far a row's taps reach
};

Filters make_filters(double ppd) {
    Filters f{{csf_channel(1, 0.0047, 0, 1e-5, ppd), csf_channel(1, 0.0053, 0, 1e-5, ppd),
               csf_channel(34.1, 0.04, 13.5, 0.025, ppd)},
              feature_kernels(ppd)};
    f.radius = f.features.gauss.radius;
    for (const auto& ch : f.channels)
        for (const auto& k : ch.kernels) f.radius = std::max(f.radius, k.radius);
    return f;
}

// How an input value becomes a display value in [0, 1]: LDR-FLIP clamps; HDR-FLIP first scales by
// 2^exposure and tone-maps.
struct Display {
    bool tone_map = false;
    float gain = 1.0f;
};

// The per-pixel steps of one image row on raw pointers and scalars, so that GCC vectorises them
// (the module is built with -fno-trapping-math, which lets it evaluate both sides of the clamps
// and of the CIELAB branch). YCxCz opponent space (FLIP paper, Section 3.1): Y' = 116 Y/Yn - 16,
// Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn); the feature pipeline uses (Y' + 16)/116 = Y/Yn.
template <bool ToneMap>
[[gnu::always_inline]] inline void to_opponent_loop(const float* __restrict r, const float* __restrict g,
                                                    const float* __restrict b, float gain, const Coefficients& c,
                                                    float* __restrict lum, float* __restrict yy,
                                                    float* __restrict cx, float* __restrict cz, int n) {
    const Coefficients k = c;
    const float* m = k.to_norm;
    for (int i = 0; i < n; ++i) {
        const float dr = ToneMap ? aces(gain * r[i]) : unit(r[i]), dg = ToneMap ? aces(gain * g[i]) : unit(g[i]),
                    db = ToneMap ? aces(gain * b[i]) : unit(b[i]);
        const float x = m[0] * dr + m[1] * dg + m[2] * db, y = m[3] * dr + m[4] * dg + m[5] * db,
                    z = m[6] * dr + m[7] * dg + m[8] * db;
        lum[i] = y;
        yy[i] = 116 * y - 16;
        cx[i] = 500 * (x - y);
        cz[i] = 200 * (y - z);
    }
}

GLASSBENCH_SIMD_CLONES
void to_opponent_row(const float* r, const float* g, const float* b, const Display& display, float* lum, float* yy,
                     float* cx, float* cz, int n) {
    if (display.tone_map) to_opponent_loop<true>(r, g, b, display.gain, coefficients(), lum, yy, cx, cz, n);
    else to_opponent_loop<false>(r, g, b, display.gain, coefficients(), lum, yy, cx, cz, n);
}

// Back from filtered YCxCz to linear RGB, clamped to the unit cube (the displayable gamut), then
// Hunt-adjusted Lab.
[[gnu::always_inline]] inline void to_lab_loop(const Coefficients& c, const float* __restrict yy,
                                               const float* __restrict cx, const float* __restrict cz,
                                               float* __restrict lo, float* __restrict ao, float* __restrict bo,
                                               int n) {
    const Coefficients k = c;
    const float* m = k.to_rgb;
    for (int i = 0; i < n; ++i) {
        const float y = (yy[i] + 16) * (1.0f / 116), x = y + cx[i] * (1.0f / 500), z = y - cz[i] * (1.0f / 200);
        const float r = unit(m[0] * x + m[1] * y + m[2] * z), g = unit(m[3] * x + m[4] * y + m[5] * z),
                    b = unit(m[6] * x + m[7] * y + m[8] * z);
        const Lab lab = hunt_lab(r, g, b, k);
        lo[i] = lab.l;
        ao[i] = lab.a;
        bo[i] = lab.b;
    }
}

GLASSBENCH_SIMD_CLONES
void to_lab_row(const float* yy, const float* cx, const float* cz, float* l, float* a, float* b, int n) {
    to_lab_loop(coefficients(), yy, cx, cz, l, a, b, n);
}

// a = w0 a + w1 b: the two terms of a two-Gaussian CSF (FLIP paper, Eq. 1).
GLASSBENCH_SIMD_CLONES
void blend_row(float* __restrict a, const float* __restrict b, float w0, float w1, int n) {
    for (int i = 0; i < n; ++i) a[i] = w0 * a[i] + w1 * b[i];
}

// sqrt(x^2 + y^2) into x: a detector's response to its kernel pair (d(x) g(y), g(x) d(y)).
GLASSBENCH_SIMD_CLONES
void magnitude_row(float* __restrict x, const float* __restrict y, int n) {
    for (int i = 0; i < n; ++i) x[i] = length(x[i], y[i]);
}

constexpr int kGroup = 8;  // output rows computed together (they share the column taps' input rows)

// Rows of one plane kept while the column pass still reads them: image row j in slot j % size.
// With size 2R + kGroup, the ring holds every row the column taps of a group of output rows
// reach. Slots are a cache line longer than a multiple of 64 bytes, so that the rows one pass
// reads do not all fall into the same cache sets (with 4 KB rows they would: 1024-pixel images).
class RowRing {
public:
    RowRing(int size, int width)
        : m_size(size), m_stride((width + 15) / 16 * 16 + 16), m_data(static_cast<std::size_t>(size) * m_stride) {}
    float* row(int j) { return m_data.data() + static_cast<std::size_t>(j % m_size) * m_stride; }

private:
    int m_size, m_stride;
    std::vector<float> m_data;
};

// One image's state in the row-streaming pipeline: a source row in YCxCz and luminance, padded
// with replicated edges (the padding of FLIP's reference code) for the row pass; the rings of
// row-filtered rows; and a group of output rows, the Hunt-adjusted Lab of the CSF-filtered image
// and the magnitudes of its edge and point responses. About a megabyte, so the pipeline runs in
// cache; full-image planes had made it wait on memory and page faults.
struct ImageStream {
    ImageStream(const Filters& f, int width);
    int width, pad;
    std::vector<float> padded[4];  // Y', Cx, Cz and Y/Yn of the current source row
    std::vector<RowRing> csf[3];   // per opponent channel, one ring per CSF term
    std::vector<RowRing> features;  // luminance filtered by the Gaussian, edge and point kernels
    std::vector<float> opponent[3], term, response[2];  // column-pass rows (kGroup rows each)
    std::vector<float> l, a, b, edge, point;          // the output rows (kGroup rows each)
    std::vector<const float*> taps;                   // input row pointers of one pass
    std::vector<float*> outputs;                      // output row pointers of one pass
};

ImageStream::ImageStream(const Filters& f, int w) : width(w), pad(f.radius), taps(2 * f.radius + kGroup) {
    const int ring = 2 * f.radius + kGroup;
    const std::size_t group = static_cast<std::size_t>(kGroup) * w;
    for (auto& p : padded) p.resize(static_cast<std::size_t>(w + 2 * pad));
    for (int c = 0; c < 3; ++c) csf[c].assign(f.channels[c].kernels.size(), RowRing(ring, w));
    features.assign(3, RowRing(ring, w));
    for (auto* row : {&opponent[0], &opponent[1], &opponent[2], &term, &response[0], &response[1], &l, &a, &b, &edge,
                      &point})
        row->resize(group);
}

// dst[i] = kernel k[i] along the padded row (replicated edges), for n <= 3 kernels of one radius
// <= pad: one pass over the row for all of them.
void row_pass(ImageStream& s, const std::vector<float>& padded, const Kernel* const* k, int n, float* const* dst) {
    const int count = 2 * k[0]->radius + 1;
    const float* taps[3];
    for (int i = 0; i < n; ++i) taps[i] = k[i]->taps.data();
    for (int t = 0; t < count; ++t) s.taps[t] = padded.data() + (s.pad - k[0]->radius) + t;
    detail::weighted_row_sums(s.taps.data(), taps, n, count, dst, 1, s.width);
}

// Output rows [y, y + rows) of kernels k[i] (n <= 3, one radius) down the ring's columns, rows
// clamped to the image (replicated edges); kernel i's rows go to dst[i], one row after another.
void column_pass(ImageStream& s, RowRing& ring, int y, int rows, int height, const Kernel* const* k, int n,
                 float* const* dst) {
    const int r = k[0]->radius;
    const float* taps[3];
    for (int i = 0; i < n; ++i) taps[i] = k[i]->taps.data();
    for (int t = 0; t < 2 * r + rows; ++t) s.taps[t] = ring.row(std::clamp(y + t - r, 0, height - 1));
    s.outputs.clear();
    for (int i = 0; i < n; ++i)
        for (int g = 0; g < rows; ++g) s.outputs.push_back(dst[i] + static_cast<std::size_t>(g) * s.width);
    detail::weighted_row_sums(s.taps.data(), taps, n, 2 * r + 1, s.outputs.data(), rows, s.width);
}

// Source row j of img through the display into YCxCz and luminance, then through every row kernel.
// The kernels of a CSF channel share a radius, as do the three detectors.
void produce_row(const ColourPlanes& img, int j, const Display& display, const Filters& f, ImageStream& s) {
    const int w = s.width, pad = s.pad;
    const std::size_t at = static_cast<std::size_t>(j) * w;
    to_opponent_row(img.r.data() + at, img.g.data() + at, img.b.data() + at, display, s.padded[3].data() + pad,
                    s.padded[0].data() + pad, s.padded[1].data() + pad, s.padded[2].data() + pad, w);
    for (auto& p : s.padded) {
        std::fill(p.begin(), p.begin() + pad, p[pad]);
        std::fill(p.begin() + pad + w, p.end(), p[pad + w - 1]);
    }
    for (int c = 0; c < 3; ++c) {
        const Kernel* kernels[3] = {};
        float* rows[3];
        const int n = static_cast<int>(s.csf[c].size());
        for (int k = 0; k < n; ++k) {
            kernels[k] = &f.channels[c].kernels[static_cast<std::size_t>(k)];
            rows[k] = s.csf[c][static_cast<std::size_t>(k)].row(j);
        }
        row_pass(s, s.padded[c], kernels, n, rows);
    }
    const Kernel* detectors[3] = {&f.features.gauss, &f.features.edge, &f.features.point};
    float* rows[3] = {s.features[0].row(j), s.features[1].row(j), s.features[2].row(j)};
    row_pass(s, s.padded[3], detectors, 3, rows);
}

// Output rows [y, y + rows): the CSF-filtered opponent channels (a two-term channel is
// w0 G0 + w1 G1) to Hunt Lab, and each detector's response to (d(x) g(y), g(x) d(y)).
void consume_rows(int y, int rows, int height, const Filters& f, ImageStream& s) {
    const int n = rows * s.width;
    for (int c = 0; c < 3; ++c) {
        const CsfChannel& ch = f.channels[c];
        const Kernel* first = &ch.kernels[0];
        float* out = s.opponent[c].data();
        column_pass(s, s.csf[c][0], y, rows, height, &first, 1, &out);
        if (ch.kernels.size() == 1) continue;
        const Kernel* second = &ch.kernels[1];
        float* term = s.term.data();
        column_pass(s, s.csf[c][1], y, rows, height, &second, 1, &term);
        blend_row(s.opponent[c].data(), s.term.data(), ch.weights[0], ch.weights[1], n);
    }
    to_lab_row(s.opponent[0].data(), s.opponent[1].data(), s.opponent[2].data(), s.l.data(), s.a.data(), s.b.data(), n);
    const FeatureKernels& k = f.features;
    const Kernel* gauss = &k.gauss;
    float* edge = s.edge.data();
    float* point = s.point.data();
    column_pass(s, s.features[1], y, rows, height, &gauss, 1, &edge);
    column_pass(s, s.features[2], y, rows, height, &gauss, 1, &point);
    const Kernel* derivatives[2] = {&k.edge, &k.point};
    float* responses[2] = {s.response[0].data(), s.response[1].data()};
    column_pass(s, s.features[0], y, rows, height, derivatives, 2, responses);
    magnitude_row(edge, responses[0], n);
    magnitude_row(point, responses[1], n);
}

// Colour error redistribution (FLIP paper, Eq. 4): HyAB^qc with qc = 0.7, mapped so that the
// lower pc = 0.4 of its range [0, cmax] fills [0, pt = 0.95]; cmax is the distance of green to blue.
float redistribute(float e, float cmax) {
    constexpr float pc = 0.4f, pt = 0.95f;
    const float pccmax = pc * cmax;
    return e < pccmax ? pt / pccmax * e : pt + (e - pccmax) / (cmax - pccmax) * (1 - pt);
}

// Colour error (Eq. 4), feature error (Eq. 5) and their combination dE_c^(1 - dE_f) (Eq. 6) of the
// first n pixels of the output rows: out = value when first, else max(out, value).
[[gnu::always_inline]] inline float flip_value(float dl, float da, float db, float dedge, float dpoint, float cmax) {
    constexpr float qc = 0.7f;
    const float colour_error = redistribute(pow_nonneg(hyab(dl, da, db), qc), cmax);
    const float feature_error = std::sqrt(std::max(std::abs(dedge), std::abs(dpoint)) * (1 / std::sqrt(2.0f)));  // q_f = 0.5
    return pow_nonneg(colour_error, 1 - feature_error);
}

GLASSBENCH_SIMD_CLONES
void combine_rows(const ImageStream& r, const ImageStream& t, float cmax, bool first, float* __restrict out, int n) {
    const float *rl = r.l.data(), *ra = r.a.data(), *rb = r.b.data(), *re = r.edge.data(), *rp = r.point.data();
    const float *tl = t.l.data(), *ta = t.a.data(), *tb = t.b.data(), *te = t.edge.data(), *tp = t.point.data();
    // Two loops: GCC does not vectorise a select on the loop-invariant `first`.
    if (first)
        for (int i = 0; i < n; ++i)
            out[i] = flip_value(rl[i] - tl[i], ra[i] - ta[i], rb[i] - tb[i], re[i] - te[i], rp[i] - tp[i], cmax);
    else
        for (int i = 0; i < n; ++i)
            out[i] = std::max(out[i], flip_value(rl[i] - tl[i], ra[i] - ta[i], rb[i] - tb[i], re[i] - te[i],
                                                 rp[i] - tp[i], cmax));
}

// Both images' streams of one thread.
struct StreamPair {
    ImageStream ref, test;
};

// LDR-FLIP of the pair under each display in turn, max-combined, for output rows [y0, y1), kGroup
// rows at a time. A group needs the source rows within the filters' radius R, so the chunk starts
// R rows early and each ring keeps 2R + kGroup row-filtered rows.
void flip_rows(const ColourPlanes& ref, const ColourPlanes& test, const std::vector<Display>& displays,
               const Filters& f, StreamPair& s, int y0, int y1, float* out) {
    const Lab green = hunt_lab(0, 1, 0, coefficients()), blue = hunt_lab(0, 0, 1, coefficients());
    const float cmax = std::pow(hyab(green.l - blue.l, green.a - blue.a, green.b - blue.b), 0.7f);
    const int h = ref.height;
    for (std::size_t k = 0; k < displays.size(); ++k) {
        int next = std::max(0, y0 - f.radius);
        for (int y = y0; y < y1; y += kGroup) {
            const int rows = std::min(kGroup, y1 - y);
            for (; next <= std::min(h - 1, y + rows - 1 + f.radius); ++next) {
                produce_row(ref, next, displays[k], f, s.ref);
                produce_row(test, next, displays[k], f, s.test);
            }
            consume_rows(y, rows, h, f, s.ref);
            consume_rows(y, rows, h, f, s.test);
            combine_rows(s.ref, s.test, cmax, k == 0, out + static_cast<std::size_t>(y) * ref.width, rows * ref.width);
        }
    }
}

// FLIP over the whole image in chunks of rows, in parallel; one StreamPair per thread. Chunks of at
// least 4R rows keep the recomputed rows above each chunk below a third of the row work, about
// eight chunks keep both cores busy, and whole groups keep the column passes' blocks full.
MapValues flip_map(const ColourPlanes& ref, const ColourPlanes& test, const std::vector<Display>& displays,
                            double ppd) {
    const Filters f = make_filters(ppd);
    MapValues out(ref.size());
    tbb::enumerable_thread_specific<StreamPair> streams(
        [&] { return StreamPair{ImageStream(f, ref.width), ImageStream(f, ref.width)}; });
    const int h = ref.height, rows = (std::max(4 * f.radius, (h + 7) / 8) + kGroup - 1) / kGroup * kGroup;
    tbb::parallel_for(0, (h + rows - 1) / rows, [&](int c) {
        flip_rows(ref, test, displays, f, streams.local(), c * rows, std::min(h, (c + 1) * rows), out.data());
    });
    return out;
}

}  // namespace

double pixels_per_degree(double distance_m, double width_m, double width_px) {
    return distance_m * width_px / width_m * pi / 180;
}

MapValues flip_ldr(const ColourPlanes& ref, const ColourPlanes& test, const FlipOptions& options) {
    return flip_map(ref, test, {Display{}}, options.pixels_per_degree);
}

float flip_tone_map(float x) { return aces(x); }

float flip_pow(float x, float y) { return pow_nonneg(x, y); }

FlipExposures flip_exposure_range(const ColourPlanes& ref, const std::vector<unsigned char>& valid) {
    // x_max: the input the tone mapper maps to 0.85 (HDR-FLIP paper, Section 3), the positive root
    // of (k0 - t k3) x^2 + (k1 - t k4) x - t k5 = 0.
    constexpr double t = 0.85, k0 = 0.6 * 0.6 * 2.51, k1 = 0.6 * 0.03, k3 = 0.6 * 0.6 * 2.43, k4 = 0.6 * 0.59,
                     k5 = 0.14;
    const double a = k0 - t * k3, b = k1 - t * k4, c = -t * k5;
    const double x_max = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
    const MapValues all = ref.luminance();
    MapValues lum;
    lum.reserve(all.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        if ((valid.empty() || valid[i]) && std::isfinite(all[i])) lum.push_back(std::max(all[i], 0.0f));
    FlipExposures e;
    if (lum.empty()) return e;
    const float y_max = *std::max_element(lum.begin(), lum.end());
    if (y_max <= 0) return e;
    auto mid = lum.begin() + static_cast<std::ptrdiff_t>(lum.size() / 2);
    std::nth_element(lum.begin(), mid, lum.end());
    float y_median = *mid;
    if (y_median <= 0) {
        // More than half the reference is black: use the median of the lit pixels instead of +inf.
        lum.erase(std::remove(lum.begin(), lum.end(), 0.0f), lum.end());
        mid = lum.begin() + static_cast<std::ptrdiff_t>(lum.size() / 2);
        std::nth_element(lum.begin(), mid, lum.end());
        y_median = *mid;
    }
    e.start = std::log2(x_max / y_max);
    e.stop = std::log2(x_max / y_median);
    e.count = std::max(2, static_cast<int>(std::ceil(e.stop - e.start)));
    return e;
}

MapValues flip_hdr(const ColourPlanes& ref, const ColourPlanes& test, const FlipExposures& exposures,
                            const FlipOptions& options) {
    const double step = (exposures.stop - exposures.start) / std::max(exposures.count - 1, 1);
    std::vector<Display> displays;
    for (int k = 0; k < exposures.count; ++k)
        displays.push_back(Display{true, static_cast<float>(std::exp2(exposures.start + k * step))});
    return flip_map(ref, test, displays, options.pixels_per_degree);
}

}  // namespace glassbench
