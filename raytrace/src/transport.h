// Internal: the light transport of the reference renderer, one camera ray at a time. The split ray
// tree and the stochastic path share one interface rule (scatter), so the two modes differ only in
// which children they follow. Depends on ray_caster.h, fresnel.h, normal_map.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/camera.h"
#include "glassbench/normal_map.h"
#include "glassbench/ray_caster.h"
#include "glassbench/reference.h"
#include "glassbench/scene.h"

namespace glassbench::detail {

// Counter-based generator: the n-th number is a hash of (key, n), so a sample's numbers do not
// depend on what other threads drew (SplitMix64 finaliser, Steele, Lea & Flood, OOPSLA 2014).
class CounterRng {
public:
    explicit CounterRng(std::uint64_t key) : m_key(key) {}
    double next();  // uniform in [0, 1), 53 random bits
    // An independent generator for sub-stream k (one per channel group of a sample).
    CounterRng stream(std::uint64_t k) const { return CounterRng(mix(m_key ^ mix(~k))); }
    static std::uint64_t mix(std::uint64_t z);

private:
    std::uint64_t m_key;
    std::uint64_t m_counter = 0;
};

// A branch of the ray tree: what it carries besides the ray it is about to cast (which sits at the
// same index of its Generation's rays, ready to be cast without a copy).
struct Branch {
    glm::dvec3 ws{0.0}, wp{0.0};  // estimator throughput, s and p (split mode: the tree throughput)
    double probability = 1.0;     // product of the path mode's choice probabilities (split mode: 1);
                                  // the split tree's throughput is w * probability, which the cut uses
    CounterRng rng{0};            // path mode's generator for this path (split mode: unused)
    int root = 0;                 // index of the camera ray in its batch
    int group = 0;                // index of the channel group (one index of refraction)
    int order = 0;                // internal segments so far (including the one about to be cast)
    int depth = 0;                // interfaces met so far
    bool inside = false;          // the segment about to be cast runs inside the sphere

    Branch() = default;
    Branch(const glm::dvec3& ws_, const glm::dvec3& wp_, double probability_, const CounterRng& rng_, int root_, int group_,
           int order_, int depth_, bool inside_)
        : ws(ws_), wp(wp_), probability(probability_), rng(rng_), root(root_), group(group_), order(order_), depth(depth_),
          inside(inside_) {}
};

// Rays, branches, leaves and hits are constructed in place (emplace_back with a constructor): a
// temporary's narrow stores read back by a wide copy stall store-to-load forwarding, and a
// value-initialised element is cleared with `rep stos` before it is filled (perf annotate put
// the hottest instructions of queueing, leaf writing and casting on both).

// One generation of the ray trees: branches[k] is about to cast rays[k].
struct Generation {
    std::vector<CastRay> rays;
    std::vector<Branch> branches;
    std::size_t size() const { return rays.size(); }
    void clear() {
        rays.clear();
        branches.clear();
    }
};

// A camera ray of a batch and its sample's generator (already advanced past the pixel jitter).
struct Root {
    Ray ray;
    CounterRng rng{0};
};

// A path that leaves to the environment, with the index of its camera ray in the batch.
struct Leaf {
    int root;
    PathLeaf path;

    Leaf(int root_, const glm::dvec3& direction, const glm::dvec3& ws, const glm::dvec3& wp, int order)
        : root(root_), path{direction, ws, wp, order} {}
};

// Per camera ray of a batch: what tracing it cost and cut.
struct TraceCounters {
    std::vector<long long> segments;  // rays cast
    std::vector<glm::dvec3> tail;     // estimator throughput of the cut branches
    std::vector<char> hit;            // the primary ray hit the sphere
};

// Scratch space reused between batches.
struct TraceWorkspace {
    Generation current, next;
    std::vector<std::optional<SurfaceHit>> hits;
};

class Transport {
public:
    Transport(const Scene& scene, const ReferenceSettings& settings);

    const RayCaster& caster() const { return m_caster; }
    // Traces a batch of camera rays breadth first: every branch of one generation of the ray trees
    // is cast together, in Embree packets. Leaves are appended in a fixed order (by generation,
    // then by camera ray), so results are independent of threads and timing.
    void trace(const std::vector<Root>& roots, std::vector<Leaf>& leaves, TraceCounters& counters, TraceWorkspace& work) const;

private:
    struct Group {
        double ior;        // index of the sphere for these channels
        glm::dvec3 mask;   // 1 for the channels traced with this index
        double eta_enter;  // ior_outside / ior, divided once rather than twice per interface
        double eta_leave;  // ior / ior_outside
    };
    // What the children of one interface share: the incident direction d, the shading normal n
    // facing the incident side, cos_i = -d.n, eta = n_i / n_t and Fresnel's cos_t.
    struct Incidence {
        glm::dvec3 d, n;
        double cos_i, eta, cos_t;
    };
    // A child before it is queued: its weights, and which of the two directions it takes (computed
    // only for children that survive the cut).
    struct Child {
        glm::dvec3 ws, wp;
        double probability;
        bool reflected;
    };
    bool below_cut(const glm::dvec3& ws, const glm::dvec3& wp, double probability) const;
    int scatter(const Branch& b, const SurfaceHit& h, Incidence& in, Child out[2]) const;
    void interface(const glm::dvec3& d, const Branch& b, const SurfaceHit& h, Generation& next, glm::dvec3& tail) const;
    void queue_child(const Branch& b, const SurfaceHit& h, const Incidence& in, const Child& c, const CounterRng& rng,
                     Generation& next, glm::dvec3& tail) const;
    void cast_generation(TraceWorkspace& work) const;

    RayCaster m_caster;
    ReferenceSettings m_settings;
    MaterialKind m_kind;
    double m_ior_outside;
    glm::dvec3 m_absorption;
    bool m_average;  // unpolarised average at every interface (polarization average, or a normal map)
    std::optional<NormalMap> m_normal_map;
    double m_normal_strength;
    std::vector<Group> m_groups;
};

}  // namespace glassbench::detail
