#include "transport.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "glassbench/fresnel.h"

namespace glassbench::detail {

namespace {

double max_component(const glm::dvec3& v) { return std::max(v.x, std::max(v.y, v.z)); }
double sum(const glm::dvec3& v) { return v.x + v.y + v.z; }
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

Transport::Transport(const Scene& scene, const ReferenceSettings& settings)
    : m_caster(scene.sphere, settings.geometry), m_settings(settings), m_kind(scene.material.kind),
      m_ior_outside(scene.material.ior_outside), m_absorption(scene.material.absorption),
      m_normal_map(load_normal_map(scene)), m_normal_strength(scene.material.normal_map.strength) {
    m_average = scene.material.polarization == Polarization::average || m_normal_map.has_value();
    // Channels that share an index share their paths; with dispersion each index gets its own tree.
    const glm::dvec3 ior = scene.channel_ior();
    for (int c = 0; c < 3; ++c) {
        auto it = std::find_if(m_groups.begin(), m_groups.end(), [&](const Group& g) { return g.ior == ior[c]; });
        if (it == m_groups.end())
            it = m_groups.insert(m_groups.end(), Group{ior[c], glm::dvec3(0.0), m_ior_outside / ior[c], ior[c] / m_ior_outside});
        it->mask[c] = 1.0;
    }
}

// The cut of the ray tree: the split tree's throughput (the estimator weight times the path mode's
// choice probability), averaged over the polarisations, below min_weight in every channel.
bool Transport::below_cut(const glm::dvec3& ws, const glm::dvec3& wp, double probability) const {
    return max_component(0.5 * (ws + wp)) * probability < m_settings.min_weight;
}

// The children of branch b arriving along in.d at hit h: the reflected branch and, unless the
// sphere is a mirror or the light is totally internally reflected, the transmitted one, weighted by
// the Fresnel reflectance R and transmittance 1 - R per polarisation. The (n_t/n_i)^2 radiance
// factors of the two refractions of a path cancel (camera and environment are both outside) and are
// left out.
int Transport::scatter(const Branch& b, const SurfaceHit& h, Incidence& in, Child out[2]) const {
    const bool entering = glm::dot(in.d, h.geometric_normal) < 0.0;
    glm::dvec3 ns = h.shading_normal;
    if (m_normal_map) {
        const SurfaceFrame frame = sphere_frame(ns);
        ns = perturb_normal(frame, glm::dvec3(m_normal_map->sample(frame.u, frame.v)), m_normal_strength);
    }
    in.n = entering ? ns : -ns;  // faces the incident side
    in.cos_i = -glm::dot(in.d, in.n);
    if (in.cos_i < 0.0) {  // a shading normal turned away from the ray: use the side the ray comes from
        in.n = -in.n;
        in.cos_i = -in.cos_i;
    }
    if (m_kind == MaterialKind::mirror) {
        out[0] = Child{b.ws, b.wp, b.probability, true};
        return 1;
    }
    const Group& g = m_groups[static_cast<std::size_t>(b.group)];
    const double n_i = entering ? m_ior_outside : g.ior, n_t = entering ? g.ior : m_ior_outside;
    in.eta = entering ? g.eta_enter : g.eta_leave;
    FresnelTerms f = fresnel_dielectric(in.cos_i, n_i, n_t, in.eta);
    if (m_average) f.rs = f.rp = f.average();
    out[0] = Child{b.ws * f.rs, b.wp * f.rp, b.probability, true};
    if (f.tir) return 1;
    in.cos_t = f.cos_t;
    out[1] = Child{b.ws * (1.0 - f.rs), b.wp * (1.0 - f.rp), b.probability, false};
    return 2;
}

// Queues child c of branch b at hit h in the next generation, unless its throughput is below the
// cut-off; only then is its direction computed.
void Transport::queue_child(const Branch& b, const SurfaceHit& h, const Incidence& in, const Child& c, const CounterRng& rng,
                            Generation& next, glm::dvec3& tail) const {
    if (below_cut(c.ws, c.wp, c.probability)) {
        tail += 0.5 * (c.ws + c.wp);
        return;
    }
    const glm::dvec3 dir = c.reflected ? reflect_direction(in.d, in.n) : refract_direction(in.d, in.n, in.eta, in.cos_i, in.cos_t);
    const bool inside = glm::dot(dir, h.geometric_normal) < 0.0;
    next.rays.emplace_back(h.position, dir, h.primitive);
    next.branches.emplace_back(c.ws, c.wp, c.probability, rng, b.root, b.group, b.order + (inside ? 1 : 0), b.depth + 1, inside);
}

// Splits (split mode) or samples (path mode) at one interface and queues the surviving children.
// Path mode picks reflection with probability q = (reflected estimator weight)/(total), the choice
// a Monte Carlo tracer makes with q = F, and divides by q: its expectation is the split tree. It cuts
// a path where the split tree would cut the same branch, so the expectation equals the split result
// including the truncation.
void Transport::interface(const glm::dvec3& d, const Branch& b, const SurfaceHit& h, Generation& next, glm::dvec3& tail) const {
    // Absorption along the segment may have taken the branch below the cut-off (or to 0, where path
    // mode's choice probability would be 0/0).
    if (b.depth >= m_settings.max_depth || below_cut(b.ws, b.wp, b.probability)) {
        tail += 0.5 * (b.ws + b.wp);
        return;
    }
    Incidence in{d, glm::dvec3(0.0), 0.0, 0.0, 0.0};
    Child children[2];
    const int n = scatter(b, h, in, children);
    if (m_settings.mode == TransportMode::path && n == 2) {
        const double reflected = sum(children[0].ws + children[0].wp);
        const double q = reflected / (reflected + sum(children[1].ws + children[1].wp));
        CounterRng rng = b.rng;
        const bool pick_reflection = rng.next() < q;
        Child& c = children[pick_reflection ? 0 : 1];
        const double p = pick_reflection ? q : 1.0 - q;
        c.ws /= p;
        c.wp /= p;
        c.probability *= p;
        queue_child(b, h, in, c, rng, next, tail);
        return;
    }
    for (int k = 0; k < n; ++k) queue_child(b, h, in, children[k], b.rng, next, tail);
}

// Casts every ray of work.current into work.hits.
void Transport::cast_generation(TraceWorkspace& work) const {
    work.hits.resize(work.current.size());
    m_caster.cast(work.current.rays.data(), work.current.size(), work.hits.data());
}

void Transport::trace(const std::vector<Root>& roots, std::vector<Leaf>& leaves, TraceCounters& counters, TraceWorkspace& work) const {
    const std::size_t n = roots.size();
    counters.segments.assign(n, 0);
    counters.tail.assign(n, glm::dvec3(0.0));
    counters.hit.assign(n, 0);
    // Generation 0: the camera rays, shared by every channel group.
    work.current.clear();
    for (const Root& r : roots) work.current.rays.emplace_back(r.ray.origin, r.ray.direction, -1);
    cast_generation(work);
    work.next.clear();
    for (std::size_t k = 0; k < n; ++k) {
        ++counters.segments[k];
        if (!work.hits[k]) {
            leaves.emplace_back(static_cast<int>(k), roots[k].ray.direction, glm::dvec3(1.0), glm::dvec3(1.0), -1);
            continue;
        }
        counters.hit[k] = 1;
        for (std::size_t g = 0; g < m_groups.size(); ++g) {
            Branch b;
            b.ws = b.wp = m_groups[g].mask;
            b.rng = roots[k].rng.stream(g);
            b.root = static_cast<int>(k);
            b.group = static_cast<int>(g);
            interface(roots[k].ray.direction, b, *work.hits[k], work.next, counters.tail[k]);
        }
    }
    const bool absorbing = max_component(m_absorption) > 0.0;
    while (work.next.size() > 0) {
        std::swap(work.current, work.next);
        cast_generation(work);
        work.next.clear();
        for (std::size_t i = 0; i < work.current.size(); ++i) {
            Branch& b = work.current.branches[i];
            const glm::dvec3& d = work.current.rays[i].direction;
            ++counters.segments[static_cast<std::size_t>(b.root)];
            const std::optional<SurfaceHit>& h = work.hits[i];
            if (!h) {
                leaves.emplace_back(b.root, d, b.ws, b.wp, b.order);
                continue;
            }
            if (b.inside && absorbing) {  // Beer-Lambert: exp(-sigma * length) per channel
                const glm::dvec3 a(std::exp(-m_absorption.x * h->t), std::exp(-m_absorption.y * h->t),
                                   std::exp(-m_absorption.z * h->t));
                b.ws *= a;
                b.wp *= a;
            }
            interface(d, b, *h, work.next, counters.tail[static_cast<std::size_t>(b.root)]);
        }
    }
}

}  // namespace glassbench::detail
