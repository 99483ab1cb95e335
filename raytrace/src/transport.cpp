#include "transport.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "glassbench/raytrace/fresnel.h"
#include "glassbench/core/simd_clones.h"
#include "glassbench/scene/spectrum.h"

// The scatter loop's clones give the same bits only if no clone contracts a * b + c to a fused
// multiply-add (raytrace/CMakeLists.txt sets the flag and this definition together).
#ifndef GLASSBENCH_RAYTRACE_FP_CONTRACT_OFF
#error "transport.cpp must be built with -ffp-contract=off (target glassbench_raytrace)"
#endif

namespace glassbench::detail {

namespace {

// Hit i of one set of columns into entry j of another.
void copy_hit(const HitColumns& from, std::size_t i, const HitColumns& to, std::size_t j) {
    to.hit[j] = from.hit[i], to.t[j] = from.t[i], to.primitive[j] = from.primitive[i], to.object[j] = from.object[i];
    to.px[j] = from.px[i], to.py[j] = from.py[i], to.pz[j] = from.pz[i];
    to.gx[j] = from.gx[i], to.gy[j] = from.gy[i], to.gz[j] = from.gz[i];
    to.sx[j] = from.sx[i], to.sy[j] = from.sy[i], to.sz[j] = from.sz[i];
}
}  // namespace

std::uint64_t CounterRng::mix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double CounterRng::next() {
    const std::uint64_t bits = mix(m_key ^ mix(m_counter++));
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

void Lanes::reserve(std::size_t needed) {
    if (ox.size() >= needed) return;
    const std::size_t n = std::max(needed, 2 * ox.size());  // geometric growth: amortised O(1) per lane
    for (auto* c : {&ox, &oy, &oz, &dx, &dy, &dz, &t, &px, &py, &pz, &nx, &ny, &nz, &probability, &wavelength}) c->resize(n);
    for (int k = 0; k < 3; ++k) {
        ws[k].resize(n);
        wp[k].resize(n);
    }
    for (auto* c : {&leaving, &root, &group, &order, &depth, &inside, &from, &met}) c->resize(n);
    rng.resize(n);
}

RayColumns Lanes::rays(std::size_t begin) const {
    return RayColumns{ox.data() + begin, oy.data() + begin, oz.data() + begin, dx.data() + begin,
                      dy.data() + begin, dz.data() + begin, leaving.data() + begin};
}

void HitStore::reserve(std::size_t n) {
    if (hit.size() >= n) return;
    hit.resize(n);
    for (auto* c : {&t, &px, &py, &pz, &gx, &gy, &gz, &sx, &sy, &sz}) c->resize(n);
    primitive.resize(n);
    object.resize(n);
}

HitColumns HitStore::columns() {
    return HitColumns{hit.data(), t.data(), px.data(), py.data(), pz.data(), gx.data(), gy.data(), gz.data(),
                      sx.data(), sy.data(), sz.data(), primitive.data(), object.data()};
}

HitColumns Block::hits() { return HitColumns{hit, t, px, py, pz, gx, gy, gz, sx, sy, sz, primitive, object}; }

std::vector<glm::dvec3> channel_groups(const Scene& scene) {
    const auto same = [&scene](int a, int b) {
        return std::all_of(scene.objects.begin(), scene.objects.end(),
                           [&](const ObjectSettings& o) { return o.material.channel_ior()[a] == o.material.channel_ior()[b]; });
    };
    std::vector<glm::dvec3> masks;
    std::array<int, 3> first{};  // each group's first channel
    for (int c = 0; c < 3; ++c) {
        std::size_t g = 0;
        while (g < masks.size() && !same(first[g], c)) ++g;
        if (g == masks.size()) masks.emplace_back(0.0), first[g] = c;
        masks[g][c] = 1.0;
    }
    return masks;
}

Optics::Optics(const Scene& scene, std::size_t object, const NormalMap* normal_map, int spectral_) {
    const MaterialSettings& m = scene.objects.at(object).material;
    mirror = m.kind == MaterialKind::mirror;
    absorption = m.absorption;
    this->normal_map = normal_map;
    normal_strength = m.normal_map.strength;
    average = m.polarization == Polarization::average || normal_map != nullptr;
    spectral = spectral_;
    ior = m.ior;
    outside = m.ior_outside;
    if (m.glass_holds()) {
        terms = static_cast<int>(m.formula->b.size());
        std::copy(m.formula->b.begin(), m.formula->b.end(), sellmeier_b);
        std::copy(m.formula->c.begin(), m.formula->c.end(), sellmeier_c);
    }
    if (spectral > 0) {  // one group per wavelength, all channels; the indices are per lane (prepare)
        groups.assign(static_cast<std::size_t>(spectral), Group{interface_indices(m.ior_outside, m.ior), glm::dvec3(1.0)});
        return;
    }
    const glm::dvec3 ior3 = m.channel_ior();
    for (const glm::dvec3& mask : channel_groups(scene)) {
        const int c = mask.x != 0.0 ? 0 : mask.y != 0.0 ? 1 : 2;
        groups.push_back(Group{interface_indices(m.ior_outside, ior3[c]), mask});
    }
}

bool Optics::absorbing() const { return max_component(absorption) > 0.0; }

glm::dvec3 beer_lambert(const glm::dvec3& sigma, double length) {
    return glm::dvec3(std::exp(-sigma.x * length), std::exp(-sigma.y * length), std::exp(-sigma.z * length));
}

glm::dvec3 shading_normal(const Optics& optics, const glm::dvec3& n) {
    if (!optics.normal_map) return n;
    const SurfaceFrame frame = sphere_frame(n);
    return perturb_normal(frame, glm::dvec3(optics.normal_map->sample(frame.u, frame.v)), optics.normal_strength);
}

ArrivedSplit interface_optics(const Optics& optics, std::size_t group, const Arrival& a) {
    ArrivedSplit out{a.ws, a.wp, {}};
    const bool spectral = optics.spectral > 0;
    if (a.inside) {
        const glm::dvec3 t = spectral ? glm::dvec3(std::exp(-uplift_coefficient(optics.absorption, a.wavelength) * a.length))
                                      : beer_lambert(optics.absorption, a.length);
        out.ws *= t;
        out.wp *= t;
    }
    const InterfaceIndices indices =
        spectral ? interface_indices(optics.outside, optics.index_at(a.wavelength)) : optics.groups[group].indices;
    out.split = split_at_interface(a.direction, a.geometric_normal, shading_normal(optics, a.interpolated_normal), out.ws, out.wp,
                                   indices, optics.mirror, optics.average);
    return out;
}

Transport::Transport(const Scene& scene, const ReferenceSettings& settings, const NormalMap* normal_map,
                     const std::vector<TriangleMesh>* meshes)
    : m_caster(scene, meshes, settings.geometry), m_settings(settings), m_spectral(settings.spectral),
      m_analytic(m_caster.single_sphere()), m_center(scene.sphere().center), m_radius(scene.sphere().radius) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) m_optics.emplace_back(scene, i, i == 0 ? normal_map : nullptr, m_spectral);
}

// Copies what the interfaces read from the lanes of the block's entries into the block.
void Transport::load(const Lanes& l, std::size_t n, Block& b) const {
    if (n > 0 && b.lane[n - 1] - b.lane[0] == n - 1) {  // consecutive lanes (every lane hit): plain copies
        const std::size_t k = b.lane[0];
        std::copy_n(l.dx.data() + k, n, b.dx), std::copy_n(l.dy.data() + k, n, b.dy), std::copy_n(l.dz.data() + k, n, b.dz);
        for (int c = 0; c < 3; ++c) std::copy_n(l.ws[c].data() + k, n, b.ws[c]), std::copy_n(l.wp[c].data() + k, n, b.wp[c]);
        std::copy_n(l.probability.data() + k, n, b.probability);
        std::copy_n(l.group.data() + k, n, b.group), std::copy_n(l.depth.data() + k, n, b.depth);
        return;
    }
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = b.lane[j];
        b.dx[j] = l.dx[k], b.dy[j] = l.dy[k], b.dz[j] = l.dz[k];
        for (int c = 0; c < 3; ++c) b.ws[c][j] = l.ws[c][k], b.wp[c][j] = l.wp[c][k];
        b.probability[j] = l.probability[k];
        b.group[j] = l.group[k];
        b.depth[j] = l.depth[k];
    }
}

// The first steps of interface_optics for the block's entries, each only when the scene has it:
// absorption along the segment just cast (inside the sphere), and the normal map's shading normals.
void Transport::prepare(const Lanes& l, std::size_t n, Block& b, const Optics& optics) const {
    if (m_spectral > 0) {
        prepare_spectral(l, n, b, optics);
        return;
    }
    if (optics.absorbing())
        for (std::size_t j = 0; j < n; ++j) {
            if (!l.inside[b.lane[j]]) continue;
            const glm::dvec3 a = beer_lambert(optics.absorption, b.t[j]);
            for (int c = 0; c < 3; ++c) {
                b.ws[c][j] *= a[c];
                b.wp[c][j] *= a[c];
            }
        }
    if (optics.normal_map)
        for (std::size_t j = 0; j < n; ++j) {
            const glm::dvec3 ns = shading_normal(optics, glm::dvec3(b.sx[j], b.sy[j], b.sz[j]));
            b.sx[j] = ns.x, b.sy[j] = ns.y, b.sz[j] = ns.z;
        }
}

// prepare() for the spectral reference: each entry's indices at its lane's wavelength (the glass's
// formula), absorption with the coefficient at that wavelength (uplift_coefficient), the normal map.
void Transport::prepare_spectral(const Lanes& l, std::size_t n, Block& b, const Optics& optics) const {
    for (std::size_t j = 0; j < n; ++j) {
        const double index = optics.index_at(l.wavelength[b.lane[j]]);
        b.sphere[j] = index;
        b.eta_enter[j] = optics.outside / index;
        b.eta_leave[j] = index / optics.outside;
    }
    if (optics.absorbing())
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t k = b.lane[j];
            if (!l.inside[k]) continue;
            const double a = std::exp(-uplift_coefficient(optics.absorption, l.wavelength[k]) * b.t[j]);
            for (int c = 0; c < 3; ++c) {
                b.ws[c][j] *= a;
                b.wp[c][j] *= a;
            }
        }
    if (optics.normal_map)
        for (std::size_t j = 0; j < n; ++j) {
            const glm::dvec3 ns = shading_normal(optics, glm::dvec3(b.sx[j], b.sy[j], b.sz[j]));
            b.sx[j] = ns.x, b.sy[j] = ns.y, b.sz[j] = ns.z;
        }
}

// What the loop over a block's interfaces reads besides the block, as a local copy (so that the
// loop's stores cannot alias it). The indices are per channel group, a column per field; entries
// past the scene's groups are never selected.
struct ScatterConstants {
    int max_depth;
    double min_weight;
    glm::dvec3 center;  // of the sphere
    double radius;
    double outside;     // the index around the sphere
    double sphere[kMaxGroups], eta_enter[kMaxGroups], eta_leave[kMaxGroups];
};

// Entry g < kMaxGroups of a per-group column, as a chain of selects (a vector blend at every
// width) rather than an indexed load, which would be a gather.
inline double group_value(const double (&column)[kMaxGroups], int g) {
    double v = column[0];
    for (std::size_t i = 1; i < kMaxGroups; ++i) v = g == static_cast<int>(i) ? column[i] : v;
    return v;
}

// split_at_interface for every entry of the block, in one loop without branches, which the
// compiler vectorises: both children are computed even where one will not be used, and flags are
// stored as 1.0 or 0.0. Besides the split, each entry's cut flags (below_cut, max_depth) and, for
// the analytic sphere, each child's next hit as RayCaster::cast finds it (chord_projection,
// sphere_point). kMirror and kAverage are template parameters: GCC does not vectorise the loop
// with a run-time flag among a lane's conditions. kPerLane (the spectral reference) reads each
// entry's indices from the block instead of its group's.
template <bool kMirror, bool kAverage, bool kPerLane = false>
[[gnu::always_inline]] inline void scatter_lanes(const ScatterConstants k, std::size_t n, Block& b) {
    for (std::size_t j = 0; j < n; ++j) {
        const glm::dvec3 d(b.dx[j], b.dy[j], b.dz[j]), ng(b.gx[j], b.gy[j], b.gz[j]), ns(b.sx[j], b.sy[j], b.sz[j]);
        const glm::dvec3 hit(b.px[j], b.py[j], b.pz[j]);
        const glm::dvec3 ws(b.ws[0][j], b.ws[1][j], b.ws[2][j]), wp(b.wp[0][j], b.wp[1][j], b.wp[2][j]);
        const double p = b.probability[j];
        b.live[j] = b.depth[j] < k.max_depth && !below_cut(ws, wp, p, k.min_weight) ? 1.0 : 0.0;
        const int g = b.group[j];
        const InterfaceIndices indices = kPerLane ? InterfaceIndices{k.outside, b.sphere[j], b.eta_enter[j], b.eta_leave[j]}
                                                  : InterfaceIndices{k.outside, group_value(k.sphere, g), group_value(k.eta_enter, g),
                                                                     group_value(k.eta_leave, g)};
        const InterfaceSplit s = split_at_interface(d, ng, ns, ws, wp, indices, kMirror, kAverage);
        b.tir[j] = s.transmits ? 0.0 : 1.0;
        for (int c = 0; c < 2; ++c) {
            for (int ch = 0; ch < 3; ++ch) b.cws[c][ch][j] = s.ws[c][ch], b.cwp[c][ch][j] = s.wp[c][ch];
            b.cdx[c][j] = s.direction[c].x, b.cdy[c][j] = s.direction[c].y, b.cdz[c][j] = s.direction[c].z;
            b.inside[c][j] = s.inside[c] ? 1.0 : 0.0;
            b.keep[c][j] = (c == 0 || s.transmits) && !below_cut(s.ws[c], s.wp[c], p, k.min_weight) ? 1.0 : 0.0;
            const double projection = chord_projection(k.center, hit, s.direction[c]);
            const double t = -2.0 * projection;
            const SpherePoint next = sphere_point(k.center, k.radius, hit, s.direction[c], t);
            b.escape[c][j] = projection < 0.0 ? 0.0 : 1.0;
            b.ct[c][j] = t;
            b.cpx[c][j] = next.position.x, b.cpy[c][j] = next.position.y, b.cpz[c][j] = next.position.z;
            b.cnx[c][j] = next.normal.x, b.cny[c][j] = next.normal.y, b.cnz[c][j] = next.normal.z;
        }
    }
}

// The loop compiled for SSE2, AVX2 and AVX-512, the widest the CPU has picked when the program
// loads (simd_clones.h); every version gives the same bits (see CMakeLists.txt for the flags).
GLASSBENCH_SIMD_CLONES_WIDE void scatter_glass(const ScatterConstants k, std::size_t n, Block& b) { scatter_lanes<false, false>(k, n, b); }
GLASSBENCH_SIMD_CLONES_WIDE void scatter_average(const ScatterConstants k, std::size_t n, Block& b) { scatter_lanes<false, true>(k, n, b); }
GLASSBENCH_SIMD_CLONES_WIDE void scatter_mirror(const ScatterConstants k, std::size_t n, Block& b) { scatter_lanes<true, false>(k, n, b); }
GLASSBENCH_SIMD_CLONES_WIDE void scatter_glass_spectral(const ScatterConstants k, std::size_t n, Block& b) { scatter_lanes<false, false, true>(k, n, b); }
GLASSBENCH_SIMD_CLONES_WIDE void scatter_average_spectral(const ScatterConstants k, std::size_t n, Block& b) { scatter_lanes<false, true, true>(k, n, b); }

GLASSBENCH_SIMD_CLONES_WIDE double multiply_add_as_scatter(double a, double b, double c) { return a * b + c; }

void Transport::scatter(std::size_t n, Block& b, const Optics& optics) const {
    ScatterConstants k{m_settings.max_depth, m_settings.min_weight, m_center, m_radius, optics.groups[0].indices.outside, {}, {}, {}};
    for (std::size_t g = 0; g < kMaxGroups; ++g) {  // spectral: every group's indices are per lane
        const InterfaceIndices& i = optics.groups[std::min(g, optics.groups.size() - 1)].indices;
        k.sphere[g] = i.sphere, k.eta_enter[g] = i.eta_enter, k.eta_leave[g] = i.eta_leave;
    }
    if (optics.mirror) scatter_mirror(k, n, b);
    else if (m_spectral > 0 && optics.average) scatter_average_spectral(k, n, b);
    else if (m_spectral > 0) scatter_glass_spectral(k, n, b);
    else if (optics.average) scatter_average(k, n, b);
    else scatter_glass(k, n, b);
}

void Transport::interfaces(const Lanes& l, std::size_t n, Block& b, std::size_t object) const {
    const Optics& optics = m_optics[object];
    load(l, n, b);
    prepare(l, n, b, optics);
    scatter(n, b, optics);
}

// Raw pointers to the columns of a generation being filled, fetched once per block: the compiler
// cannot keep a vector's data pointer in a register across stores that may alias it.
struct LaneColumns {
    double *dx, *dy, *dz, *ox, *oy, *oz, *t, *px, *py, *pz, *nx, *ny, *nz, *probability, *wavelength;
    double *ws[3], *wp[3];
    CounterRng* rng;
    int *leaving, *root, *group, *order, *depth, *inside, *from, *met;

    explicit LaneColumns(Lanes& l)
        : dx(l.dx.data()), dy(l.dy.data()), dz(l.dz.data()), ox(l.ox.data()), oy(l.oy.data()), oz(l.oz.data()),
          t(l.t.data()), px(l.px.data()), py(l.py.data()), pz(l.pz.data()), nx(l.nx.data()), ny(l.ny.data()),
          nz(l.nz.data()), probability(l.probability.data()), wavelength(l.wavelength.data()), ws{l.ws[0].data(), l.ws[1].data(), l.ws[2].data()},
          wp{l.wp[0].data(), l.wp[1].data(), l.wp[2].data()}, rng(l.rng.data()), leaving(l.leaving.data()),
          root(l.root.data()), group(l.group.data()), order(l.order.data()), depth(l.depth.data()), inside(l.inside.data()),
          from(l.from.data()), met(l.met.data()) {}
};

// Turns the block's interfaces into tails (cut branches), leaves and the next generation, entry
// by entry in order. Split mode keeps both children above the cut. Path mode picks reflection
// with probability q = (reflected estimator weight)/(total), the choice a Monte Carlo tracer makes
// with q = F, and divides by q: its expectation is the split tree. It cuts a path where the split
// tree would cut the same branch, so the expectation equals the split result including the cut.
// A child that escapes the analytic sphere is a leaf at once (what casting it would give:
// RayCaster::cast's closed form, the same bits); the others are lanes of the next generation.
template <bool path, bool analytic>
void Transport::emit(const Lanes& l, std::size_t n, const Block& b, std::size_t object, Lanes& next, std::vector<Leaf>& leaves,
                     TraceCounters& counters) const {
    const LaneColumns out(next);
    std::size_t count = next.count;
    // A ray arriving from outside at an object after leaving one meets it again: the one it left
    // (a non-convex shape's self-interaction) or another. Every child starts on `object`.
    const auto met = [&](std::size_t k) {
        if (l.inside[k] != 0 || l.from[k] < 0) return l.met[k];
        return l.met[k] | (static_cast<std::size_t>(l.from[k]) == object ? kMetSelf : kMetOther);
    };
    // Always inlined: GCC otherwise keeps it as a call per child in the loop below.
    const auto child = [&](std::size_t j, int c, const glm::dvec3& ws, const glm::dvec3& wp, double probability,
                           const CounterRng& rng) __attribute__((always_inline)) {
        const std::size_t k = b.lane[j];
        const int root = l.root[k];
        const int inside = b.inside[c][j] != 0.0 ? 1 : 0;
        if (analytic && b.escape[c][j] != 0.0) {
            ++counters.segments[static_cast<std::size_t>(root)];
            leaves.emplace_back(root, glm::dvec3(b.px[j], b.py[j], b.pz[j]), glm::dvec3(b.cdx[c][j], b.cdy[c][j], b.cdz[c][j]), ws,
                                wp, l.order[k] + inside, m_spectral > 0 ? l.group[k] : -1, l.wavelength[k], met(k));
            return;
        }
        const std::size_t i = count++;
        out.dx[i] = b.cdx[c][j], out.dy[i] = b.cdy[c][j], out.dz[i] = b.cdz[c][j];
        if (analytic) {
            out.t[i] = b.ct[c][j];
            out.px[i] = b.cpx[c][j], out.py[i] = b.cpy[c][j], out.pz[i] = b.cpz[c][j];
            out.nx[i] = b.cnx[c][j], out.ny[i] = b.cny[c][j], out.nz[i] = b.cnz[c][j];
        } else {
            out.ox[i] = b.px[j], out.oy[i] = b.py[j], out.oz[i] = b.pz[j];
            out.leaving[i] = b.primitive[j];
        }
        for (int ch = 0; ch < 3; ++ch) out.ws[ch][i] = ws[ch], out.wp[ch][i] = wp[ch];
        out.probability[i] = probability;
        if (path) out.rng[i] = rng;
        out.root[i] = root;
        out.group[i] = l.group[k];
        out.wavelength[i] = l.wavelength[k];
        out.order[i] = l.order[k] + inside;
        out.depth[i] = l.depth[k] + 1;
        out.inside[i] = inside;
        out.from[i] = static_cast<int>(object);
        out.met[i] = met(k);
    };
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = b.lane[j];
        glm::dvec3& tail = counters.tail[static_cast<std::size_t>(l.root[k])];
        if (b.live[j] == 0.0) {
            tail += 0.5 * (glm::dvec3(b.ws[0][j], b.ws[1][j], b.ws[2][j]) + glm::dvec3(b.wp[0][j], b.wp[1][j], b.wp[2][j]));
            continue;
        }
        const auto child_ws = [&](int c) { return glm::dvec3(b.cws[c][0][j], b.cws[c][1][j], b.cws[c][2][j]); };
        const auto child_wp = [&](int c) { return glm::dvec3(b.cwp[c][0][j], b.cwp[c][1][j], b.cwp[c][2][j]); };
        const bool tir = b.tir[j] != 0.0;
        if (path && !tir) {
            const double q = reflection_probability(child_ws(0), child_wp(0), child_ws(1), child_wp(1));
            CounterRng rng = l.rng[k];
            const int c = rng.next() < q ? 0 : 1;
            const double p = c == 0 ? q : 1.0 - q;
            const glm::dvec3 cs = child_ws(c) / p, cp = child_wp(c) / p;
            const double probability = b.probability[j] * p;
            if (below_cut(cs, cp, probability, m_settings.min_weight)) tail += 0.5 * (cs + cp);
            else child(j, c, cs, cp, probability, rng);
            continue;
        }
        for (int c = 0; c < (tir ? 1 : 2); ++c) {
            if (b.keep[c][j] != 0.0) child(j, c, child_ws(c), child_wp(c), b.probability[j], l.rng[k]);
            else tail += 0.5 * (child_ws(c) + child_wp(c));
        }
    }
    next.count = count;
}

// The interfaces of the block's n entries, whose hits (all on object `object`) are in b.
void Transport::process(const Lanes& l, std::size_t n, Block& b, std::size_t object, Lanes& next, std::vector<Leaf>& leaves,
                        TraceCounters& counters) const {
    interfaces(l, n, b, object);
    next.reserve(next.count + 2 * n);
    if (m_settings.mode == TransportMode::path) m_analytic ? emit<true, true>(l, n, b, object, next, leaves, counters) : emit<true, false>(l, n, b, object, next, leaves, counters);
    else m_analytic ? emit<false, true>(l, n, b, object, next, leaves, counters) : emit<false, false>(l, n, b, object, next, leaves, counters);
}

void Transport::process_objects(const Lanes& l, std::size_t n, Block& b, Block& scratch, Lanes& next, std::vector<Leaf>& leaves,
                                TraceCounters& counters) const {
    if (m_optics.size() == 1) {
        process(l, n, b, 0, next, leaves, counters);
        return;
    }
    const HitColumns from = b.hits(), to = scratch.hits();
    for (std::size_t object = 0; object < m_optics.size(); ++object) {
        std::size_t m = 0;
        for (std::size_t j = 0; j < n; ++j) {
            if (static_cast<std::size_t>(b.object[j]) != object) continue;
            scratch.lane[m] = b.lane[j];
            copy_hit(from, j, to, m++);
        }
        if (m > 0) process(l, m, scratch, object, next, leaves, counters);
    }
}

// Casts lanes begin..begin+n-1 into b, each counted as a segment of its camera ray: the hits are
// moved to the front of b (b.lane naming their lanes), the misses become leaves. Returns the hits.
std::size_t Transport::cast_block(const Lanes& l, std::size_t begin, std::size_t n, Block& b, std::vector<Leaf>& leaves,
                                  TraceCounters& counters) const {
    const HitColumns columns = b.hits();
    m_caster.cast(l.rays(begin), n, columns);
    std::size_t h = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = begin + j;
        ++counters.segments[static_cast<std::size_t>(l.root[k])];
        if (!b.hit[j]) {
            leaves.emplace_back(l.root[k], glm::dvec3(l.ox[k], l.oy[k], l.oz[k]), glm::dvec3(l.dx[k], l.dy[k], l.dz[k]),
                                glm::dvec3(l.ws[0][k], l.ws[1][k], l.ws[2][k]),
                                glm::dvec3(l.wp[0][k], l.wp[1][k], l.wp[2][k]), l.order[k], m_spectral > 0 ? l.group[k] : -1,
                                l.wavelength[k], l.met[k]);
            continue;
        }
        if (h != j) copy_hit(columns, j, columns, h);
        b.lane[h++] = k;
    }
    return h;
}

// The hits of lanes begin..begin+n-1 on the analytic sphere, found when they were queued: every
// lane hits (escaping children never become lanes), each counted as a segment of its camera ray.
void Transport::load_hits(const Lanes& l, std::size_t begin, std::size_t n, Block& b, TraceCounters& counters) const {
    for (std::size_t j = 0; j < n; ++j) {
        b.lane[j] = begin + j;
        b.hit[j] = 1;
        b.primitive[j] = 0;
        b.object[j] = 0;
        ++counters.segments[static_cast<std::size_t>(l.root[begin + j])];
    }
    std::copy_n(l.t.data() + begin, n, b.t);
    std::copy_n(l.px.data() + begin, n, b.px), std::copy_n(l.py.data() + begin, n, b.py), std::copy_n(l.pz.data() + begin, n, b.pz);
    std::copy_n(l.nx.data() + begin, n, b.gx), std::copy_n(l.ny.data() + begin, n, b.gy), std::copy_n(l.nz.data() + begin, n, b.gz);
    std::copy_n(l.nx.data() + begin, n, b.sx), std::copy_n(l.ny.data() + begin, n, b.sy), std::copy_n(l.nz.data() + begin, n, b.sz);
}

// Generation 0: the camera rays, cast once and shared by every channel group. Each hit starts one
// lane per group at the hit, whose interfaces give generation 1. The misses' leaves come first, so
// that leaves stay in generation order.
void Transport::start(const std::vector<Root>& roots, std::vector<Leaf>& leaves, TraceCounters& counters, TraceWorkspace& work) const {
    const std::size_t n = roots.size();
    Lanes& r = work.roots;
    r.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Ray& ray = roots[k].ray;
        r.ox[k] = ray.origin.x, r.oy[k] = ray.origin.y, r.oz[k] = ray.origin.z;
        r.dx[k] = ray.direction.x, r.dy[k] = ray.direction.y, r.dz[k] = ray.direction.z;
        r.leaving[k] = -1;
    }
    HitStore& hits = work.root_hits;
    hits.reserve(n);
    m_caster.cast(r.rays(0), n, hits.columns());
    Lanes& a = work.generations[0];
    a.count = 0;
    a.reserve(n * m_optics.front().groups.size());
    for (std::size_t k = 0; k < n; ++k) {
        const Ray& ray = roots[k].ray;
        if (!hits.hit[k]) {
            leaves.emplace_back(static_cast<int>(k), ray.origin, ray.direction, glm::dvec3(1.0), glm::dvec3(1.0), -1);
            continue;
        }
        counters.object[k] = hits.object[k];
        const std::vector<Optics::Group>& groups = m_optics.front().groups;  // every object's have the same masks
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const std::size_t i = a.count++;
            a.dx[i] = ray.direction.x, a.dy[i] = ray.direction.y, a.dz[i] = ray.direction.z;
            for (int c = 0; c < 3; ++c) a.ws[c][i] = a.wp[c][i] = groups[g].mask[c];
            a.probability[i] = 1.0;
            a.rng[i] = roots[k].rng.stream(g);
            a.root[i] = static_cast<int>(k);
            a.group[i] = static_cast<int>(g);
            a.wavelength[i] = m_spectral > 0 ? sample_wavelength(m_spectral, static_cast<int>(g), roots[k].wavelength_offset) : 0.0;
            a.order[i] = a.depth[i] = 0;
            a.inside[i] = 0;
            a.from[i] = -1;
            a.met[i] = 0;
        }
    }
    Block& b = work.block;
    for (std::size_t begin = 0; begin < a.count; begin += kBlock) {
        const std::size_t m = std::min(kBlock, a.count - begin);
        const HitColumns from = hits.columns(), to = b.hits();
        for (std::size_t j = 0; j < m; ++j) {  // each lane's camera ray hit
            b.lane[j] = begin + j;
            copy_hit(from, static_cast<std::size_t>(a.root[begin + j]), to, j);
        }
        process_objects(a, m, b, work.object_block, work.generations[1], leaves, counters);
    }
}

void Transport::trace(const std::vector<Root>& roots, std::vector<Leaf>& leaves, TraceCounters& counters, TraceWorkspace& work) const {
    const std::size_t n = roots.size();
    counters.segments.assign(n, 1);  // every camera ray is cast once
    counters.tail.assign(n, glm::dvec3(0.0));
    counters.object.assign(n, -1);
    work.generations[1].count = 0;
    start(roots, leaves, counters, work);
    for (int g = 1; work.generations[g].count > 0; g ^= 1) {
        const Lanes& l = work.generations[g];
        Lanes& next = work.generations[g ^ 1];
        next.count = 0;
        for (std::size_t begin = 0; begin < l.count; begin += kBlock) {
            const std::size_t m = std::min(kBlock, l.count - begin);
            std::size_t hits = m;
            if (m_analytic) load_hits(l, begin, m, work.block, counters);
            else hits = cast_block(l, begin, m, work.block, leaves, counters);
            process_objects(l, hits, work.block, work.object_block, next, leaves, counters);
        }
    }
}

}  // namespace glassbench::detail
