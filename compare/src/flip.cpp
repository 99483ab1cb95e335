#include "glassbench/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <tbb/parallel_for.h>

#include "separable_filter.h"

namespace glassbench {

namespace {

using detail::Kernel;
using detail::Plane;
using Mat3 = std::array<std::array<double, 3>, 3>;
using Vec3 = std::array<float, 3>;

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

Vec3 mul(const Mat3& m, const Vec3& v) {
    Vec3 out{};
    for (int i = 0; i < 3; ++i)
        out[i] = static_cast<float>(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
    return out;
}

// Everything the per-pixel colour transforms need, computed once.
struct Colour {
    Mat3 to_xyz = rgb_to_xyz;
    Mat3 to_rgb = inverse(rgb_to_xyz);
    Vec3 white = mul(rgb_to_xyz, {1, 1, 1});  // D65 white of linear RGB (1, 1, 1)
};

const Colour& colour() {
    static const Colour c;
    return c;
}

// Cube root for t > 0: an exponent-thirding bit estimate refined by two Halley steps (cubic
// convergence; relative error below 1e-7, under float precision). std::cbrt was the single most
// expensive call of LDR-FLIP.
float cube_root(float t) {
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

// CIELAB of linear RGB (CIE 15), relative to the D65 white, then the Hunt adjustment of the FLIP
// paper (Eq. 2): a and b scaled by 0.01 L.
Vec3 hunt_lab(const Vec3& rgb) {
    const Colour& c = colour();
    const Vec3 xyz = mul(c.to_xyz, rgb);
    constexpr float delta = 6.0f / 29.0f;
    auto f = [&](float t) {
        return t > delta * delta * delta ? cube_root(t) : t / (3 * delta * delta) + 4.0f / 29.0f;
    };
    const float fx = f(xyz[0] / c.white[0]), fy = f(xyz[1] / c.white[1]), fz = f(xyz[2] / c.white[2]);
    const float l = 116 * fy - 16;
    return {l, 0.01f * l * 500 * (fx - fy), 0.01f * l * 200 * (fy - fz)};
}

// HyAB distance (FLIP paper, Eq. 3): |dL| + ||(da, db)||.
float hyab(const Vec3& p, const Vec3& q) {
    return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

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

// Filters `plane` in place; tmp and part are scratch planes of the same size.
void apply_csf(Plane& plane, Plane& tmp, Plane& part, int w, int h, const CsfChannel& ch) {
    if (ch.kernels.size() == 1) {  // weight 1: one separable pass
        detail::filter_separable(plane.data(), part.data(), tmp.data(), w, h, ch.kernels[0], ch.kernels[0]);
        plane.swap(part);
        return;
    }
    Plane sum = detail::plane(plane.size());
    for (std::size_t t = 0; t < ch.kernels.size(); ++t) {
        detail::filter_separable(plane.data(), part.data(), tmp.data(), w, h, ch.kernels[t], ch.kernels[t]);
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += ch.weights[t] * part[i];
    }
    plane.swap(sum);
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
    CsfChannel achromatic, red_green, blue_yellow;
    FeatureKernels features;
};

Filters make_filters(double ppd) {
    return {csf_channel(1, 0.0047, 0, 1e-5, ppd), csf_channel(1, 0.0053, 0, 1e-5, ppd),
            csf_channel(34.1, 0.04, 13.5, 0.025, ppd), feature_kernels(ppd)};
}

// One image after both FLIP pipelines: Hunt-adjusted Lab of the CSF-filtered image, and the
// magnitudes of its edge and point responses.
struct Prepared {
    std::vector<Vec3, detail::HugePageAllocator<Vec3>> lab;
    Plane edge, point;
};

// Magnitude of the response to the 2D kernel pair (d(x) g(y), g(x) d(y)) into out; rows is scratch.
void feature_magnitude(const Plane& y, const Plane& y_gauss_rows, Plane& rows, Plane& out, int w, int h,
                       const FeatureKernels& f, const Kernel& d) {
    Plane gy = detail::plane(y.size());
    detail::filter_rows(y.data(), rows.data(), w, h, d);
    detail::filter_columns(rows.data(), out.data(), w, h, f.gauss);
    detail::filter_columns(y_gauss_rows.data(), gy.data(), w, h, d);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::hypot(out[i], gy[i]);
}

Prepared prepare(const ColourPlanes& img, const Filters& filters) {
    const Colour& c = colour();
    const int w = img.width, h = img.height;
    const std::size_t n = img.size();
    // YCxCz opponent space (FLIP paper, Section 3.1): Y' = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn),
    // Cz = 200 (Y/Yn - Z/Zn). The feature pipeline uses (Y' + 16) / 116 = Y / Yn.
    Plane yy = detail::plane(n), cx = detail::plane(n), cz = detail::plane(n), lum = detail::plane(n),
          tmp = detail::plane(n), part = detail::plane(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        const Vec3 xyz = mul(c.to_xyz, {std::clamp(img.r[i], 0.0f, 1.0f), std::clamp(img.g[i], 0.0f, 1.0f),
                                        std::clamp(img.b[i], 0.0f, 1.0f)});
        const float x = xyz[0] / c.white[0], y = xyz[1] / c.white[1], z = xyz[2] / c.white[2];
        lum[i] = y;
        yy[i] = 116 * y - 16;
        cx[i] = 500 * (x - y);
        cz[i] = 200 * (y - z);
    });
    apply_csf(yy, tmp, part, w, h, filters.achromatic);
    apply_csf(cx, tmp, part, w, h, filters.red_green);
    apply_csf(cz, tmp, part, w, h, filters.blue_yellow);
    Prepared p;
    p.lab.resize(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        // Back to linear RGB, clamped to the unit cube (the displayable gamut), then Lab.
        const float y = (yy[i] + 16) / 116;
        const Vec3 xyz{(y + cx[i] / 500) * c.white[0], y * c.white[1], (y - cz[i] / 200) * c.white[2]};
        Vec3 rgb = mul(c.to_rgb, xyz);
        for (auto& v : rgb) v = std::clamp(v, 0.0f, 1.0f);
        p.lab[i] = hunt_lab(rgb);
    });
    // tmp holds the Gaussian-filtered rows shared by both detectors; part is scratch.
    detail::filter_rows(lum.data(), tmp.data(), w, h, filters.features.gauss);
    p.edge = detail::plane(n);
    p.point = detail::plane(n);
    feature_magnitude(lum, tmp, part, p.edge, w, h, filters.features, filters.features.edge);
    feature_magnitude(lum, tmp, part, p.point, w, h, filters.features, filters.features.point);
    return p;
}

// Colour error redistribution (FLIP paper, Eq. 4): HyAB^qc with qc = 0.7, mapped so that the
// lower pc = 0.4 of its range [0, cmax] fills [0, pt = 0.95]; cmax is the distance of green to blue.
float redistribute(float e, float cmax) {
    constexpr float pc = 0.4f, pt = 0.95f;
    const float pccmax = pc * cmax;
    return e < pccmax ? pt / pccmax * e : pt + (e - pccmax) / (cmax - pccmax) * (1 - pt);
}

}  // namespace

double pixels_per_degree(double distance_m, double width_m, double width_px) {
    return distance_m * width_px / width_m * pi / 180;
}

std::vector<float> flip_ldr(const ColourPlanes& ref, const ColourPlanes& test, const FlipOptions& options) {
    const Filters filters = make_filters(options.pixels_per_degree);
    const Prepared pr = prepare(ref, filters), pt = prepare(test, filters);
    constexpr float qc = 0.7f, qf = 0.5f;
    const float cmax = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), qc);
    std::vector<float> out = detail::large_vector<float>(ref.size());
    tbb::parallel_for(std::size_t{0}, out.size(), [&](std::size_t i) {
        const float colour_error = redistribute(std::pow(hyab(pr.lab[i], pt.lab[i]), qc), cmax);
        // Feature error (Eq. 5) and the final combination (Eq. 6): dE_c^(1 - dE_f).
        const float feature = std::max(std::abs(pr.edge[i] - pt.edge[i]), std::abs(pr.point[i] - pt.point[i]));
        const float feature_error = std::pow(feature / std::sqrt(2.0f), qf);
        out[i] = std::pow(colour_error, 1 - feature_error);
    });
    return out;
}

float flip_tone_map(float x) {
    // Narkowicz's ACES fit (x (2.51 x + 0.03)) / (x (2.43 x + 0.59) + 0.14) of 0.6 x, as in HDR-FLIP.
    // Evaluated in double so that x^2 cannot overflow for any finite float x.
    constexpr double k0 = 0.6 * 0.6 * 2.51, k1 = 0.6 * 0.03, k3 = 0.6 * 0.6 * 2.43, k4 = 0.6 * 0.59, k5 = 0.14;
    if (!(x > 0)) return 0.0f;
    if (!std::isfinite(x)) return 1.0f;
    const double d = x;
    return static_cast<float>(std::clamp((k0 * d * d + k1 * d) / (k3 * d * d + k4 * d + k5), 0.0, 1.0));
}

FlipExposures flip_exposure_range(const ColourPlanes& ref, const std::vector<unsigned char>& valid) {
    // x_max: the input the tone mapper maps to 0.85 (HDR-FLIP paper, Section 3), the positive root
    // of (k0 - t k3) x^2 + (k1 - t k4) x - t k5 = 0.
    constexpr double t = 0.85, k0 = 0.6 * 0.6 * 2.51, k1 = 0.6 * 0.03, k3 = 0.6 * 0.6 * 2.43, k4 = 0.6 * 0.59,
                     k5 = 0.14;
    const double a = k0 - t * k3, b = k1 - t * k4, c = -t * k5;
    const double x_max = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
    std::vector<float> lum;
    const std::vector<float> all = ref.luminance();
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

std::vector<float> flip_hdr(const ColourPlanes& ref, const ColourPlanes& test, const FlipExposures& exposures,
                            const FlipOptions& options) {
    std::vector<float> out = detail::large_vector<float>(ref.size());
    const double step = (exposures.stop - exposures.start) / std::max(exposures.count - 1, 1);
    auto tone_mapped = [](const ColourPlanes& src, float gain) {
        ColourPlanes t = src;
        for (auto* plane : {&t.r, &t.g, &t.b})
            for (auto& v : *plane) v = flip_tone_map(gain * v);
        return t;
    };
    for (int k = 0; k < exposures.count; ++k) {
        const float gain = static_cast<float>(std::exp2(exposures.start + k * step));
        const auto ldr = flip_ldr(tone_mapped(ref, gain), tone_mapped(test, gain), options);
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::max(out[i], ldr[i]);
    }
    return out;
}

}  // namespace glassbench
