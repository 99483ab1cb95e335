// Internal: the light transport of the reference renderer, one camera ray at a time. The split ray
// tree and the stochastic path share one interface rule (scatter), so the two modes differ only in
// which children they follow. Depends on ray_caster.h, fresnel.h, normal_map.h.
#pragma once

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
    static std::uint64_t mix(std::uint64_t z);

private:
    std::uint64_t m_key;
    std::uint64_t m_counter = 0;
};

// A branch of the ray tree: a ray about to be cast and what it carries.
struct Branch {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0};
    glm::dvec3 ws{0.0}, wp{0.0};  // estimator throughput, s and p (split mode: the tree throughput)
    glm::dvec3 ts{0.0}, tp{0.0};  // throughput in the split tree: the min_weight cut looks at this
    int order = 0;                // internal segments so far (including the one about to be cast)
    int depth = 0;                // interfaces met so far
    int leaving = -1;             // primitive the origin lies on
    bool inside = false;          // the segment about to be cast runs inside the sphere
};

// Receives every path that leaves to the environment.
class LeafSink {
public:
    virtual void leaf(const PathLeaf& leaf) = 0;

protected:
    ~LeafSink() = default;
};

struct TraceCounters {
    long long segments = 0;  // rays cast
    glm::dvec3 tail{0.0};    // estimator throughput of the cut branches
    bool hit = false;        // the primary ray hit the sphere
};

class Transport {
public:
    Transport(const Scene& scene, const ReferenceSettings& settings);

    const RayCaster& caster() const { return m_caster; }
    // Traces one camera ray; `stack` is scratch space reused between calls.
    void trace(const Ray& ray, CounterRng& rng, LeafSink& sink, TraceCounters& counters, std::vector<Branch>& stack) const;

private:
    struct Group {
        double ior;        // index of the sphere for these channels
        glm::dvec3 mask;   // 1 for the channels traced with this index
    };
    int scatter(const Branch& b, const SurfaceHit& h, double ior, Branch out[2]) const;
    void interface(const Branch& b, const SurfaceHit& h, double ior, CounterRng& rng, std::vector<Branch>& stack,
                   TraceCounters& counters) const;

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
