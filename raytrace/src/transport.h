// Internal: the light transport of the reference renderer. A batch of camera rays is traced breadth
// first, one generation of its ray trees at a time, held as columns (structure of arrays) so that
// every interface's arithmetic runs in loops the compiler vectorises. The split ray tree and the
// stochastic path share one interface rule and differ only in which children they keep.
// Depends on ray_caster.h, fresnel.h, normal_map.h.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/scene/camera.h"
#include "glassbench/scene/normal_map.h"
#include "glassbench/raytrace/fresnel.h"
#include "glassbench/raytrace/ray_caster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"

namespace glassbench::detail {

// Counter-based generator: the n-th number is a hash of (key, n), so a sample's numbers do not
// depend on what other threads drew (SplitMix64 finaliser, Steele, Lea & Flood, OOPSLA 2014).
class CounterRng {
public:
    CounterRng() = default;
    explicit CounterRng(std::uint64_t key) : m_key(key) {}
    double next();  // uniform in [0, 1), 53 random bits
    // An independent generator for sub-stream k (one per channel group of a sample).
    CounterRng stream(std::uint64_t k) const { return CounterRng(mix(m_key ^ mix(~k))); }
    static std::uint64_t mix(std::uint64_t z);

private:
    std::uint64_t m_key = 0;
    std::uint64_t m_counter = 0;
};

// At most one group of channels per colour channel (R, G, B): channels that share an index of
// refraction share their paths; with dispersion each index gets its own ray tree. The spectral
// reference has one group per wavelength of a camera sample instead (reference.spectral), each with
// its index per lane.
constexpr std::size_t kMaxGroups = 3;

// One object's optics as the transport applies them, from the scene.
struct Optics {
    struct Group {
        InterfaceIndices indices;  // the sphere's index for these channels, and the outside's
        glm::dvec3 mask;           // 1 for the channels traced with this index, else 0
    };
    bool mirror;                            // an ideal mirror: everything is reflected
    bool average;                           // unpolarised average at every interface (polarization
                                            // average, or a normal map)
    glm::dvec3 absorption;                  // Beer-Lambert coefficient per channel, per scene unit
    // Spectral reference: the index at a wavelength, from the material's Sellmeier terms (none: ior).
    int spectral = 0;                       // wavelengths per camera sample, 0 = RGB channels
    double ior = 1.0, outside = 1.0;        // the material's index (no formula) and the outside's
    int terms = 0;                          // Sellmeier terms, [0, kMaxSellmeierTerms]
    double sellmeier_b[kMaxSellmeierTerms] = {}, sellmeier_c[kMaxSellmeierTerms] = {};
    const NormalMap* normal_map;            // the caller's (RenderAssets), null for none
    double normal_strength;
    std::vector<Group> groups;              // at most kMaxGroups, in the order of the channels

    // Object `object`'s material, with the channel groups of the whole scene (channel_groups).
    Optics(const Scene& scene, std::size_t object, const NormalMap* normal_map, int spectral);
    Optics(const Scene& scene, std::size_t object, const NormalMap* normal_map)
        : Optics(scene, object, normal_map, scene.reference.spectral) {}
    // The first object's (the one object of a one-sphere scene).
    Optics(const Scene& scene, const NormalMap* normal_map) : Optics(scene, 0, normal_map) {}
    bool absorbing() const;                 // some channel absorbs
    // The object's index at a vacuum wavelength in nm: n^2 = 1 + sum b l^2 / (l^2 - c) (glass.h's
    // glass_index, the same bits), or ior for a material without a formula.
    double index_at(double wavelength_nm) const {
        if (terms == 0) return ior;
        const double l2 = (wavelength_nm * 1e-3) * (wavelength_nm * 1e-3);
        double n2 = 1.0;
        for (int i = 0; i < terms; ++i) n2 += sellmeier_b[i] * l2 / (l2 - sellmeier_c[i]);
        return std::sqrt(n2);
    }
};

// The channel groups of a scene, as masks in the order of their first channel: channels share a
// group (and their paths) when every object has one index of refraction for them.
std::vector<glm::dvec3> channel_groups(const Scene& scene);

// Transmittance exp(-sigma * length) per channel of a homogeneous absorbing medium (Beer-Lambert).
glm::dvec3 beer_lambert(const glm::dvec3& sigma, double length);

// The shading normal at a point of the sphere whose interpolated normal is n: n itself, or n
// perturbed by the normal map at n's UV (sphere_frame, perturb_normal).
glm::dvec3 shading_normal(const Optics& optics, const glm::dvec3& n);

// Light arriving at the sphere's surface at the end of a segment.
struct Arrival {
    glm::dvec3 direction;        // unit
    double length;               // of the segment just travelled
    bool inside;                 // the segment ran inside the sphere
    glm::dvec3 geometric_normal, interpolated_normal;  // at the hit, unit, outward
    glm::dvec3 ws, wp;           // s and p weights per channel at the start of the segment
    double wavelength = 0.0;     // spectral reference: the path's wavelength, nm (RGB: unused)
};
struct ArrivedSplit {
    glm::dvec3 ws, wp;           // the weights that arrive (after absorption)
    InterfaceSplit split;        // what the interface makes of them
};

// One interface's physics for channel group `group`, stated for one ray: Beer-Lambert absorption
// along the segment if it ran inside, the normal-mapped shading normal, then split_at_interface
// (Fresnel per polarisation, Snell, TIR). Spectral optics take the index and the absorption
// coefficient at the arrival's wavelength instead of the group's. The transport's block loops (prepare, then the vectorised
// scatter) apply the same functions to many interfaces at once and give the same bits
// (tests/raytrace/interface_test.cpp).
ArrivedSplit interface_optics(const Optics& optics, std::size_t group, const Arrival& a);

inline double max_component(const glm::dvec3& v) { return std::max(v.x, std::max(v.y, v.z)); }

// The cut of the ray tree: the split tree's throughput (the estimator weight times the path mode's
// choice probability), averaged over the polarisations, below min_weight in every channel.
inline bool below_cut(const glm::dvec3& ws, const glm::dvec3& wp, double probability, double min_weight) {
    return max_component(0.5 * (ws + wp)) * probability < min_weight;
}

// Path mode's probability of following the reflected child, whose estimator weights are (rs, rp),
// rather than the transmitted one, (ts, tp): its share of their summed weight, the choice a Monte
// Carlo tracer makes with probability F.
inline double reflection_probability(const glm::dvec3& rs, const glm::dvec3& rp, const glm::dvec3& ts, const glm::dvec3& tp) {
    const glm::dvec3 r = rs + rp, t = ts + tp;
    const double reflected = r.x + r.y + r.z;
    return reflected / (reflected + (t.x + t.y + t.z));
}

// a * b + c, compiled as the scatter loop is (the same flags and clones, the same one picked at
// load): fused into one rounding if the clones contract, which would break their bitwise agreement
// with the scalar code.
double multiply_add_as_scatter(double a, double b, double c);

// One generation of the ray trees as columns: lane k is a branch about to cast its ray.
struct Lanes {
    std::size_t count = 0;
    std::vector<double> dx, dy, dz;                // the ray's unit direction
    std::vector<double> ox, oy, oz;                // its origin (mesh mode, and camera rays)
    std::vector<int> leaving;                      // primitive the origin lies on, or -1 (CastRay::leaving)
    std::vector<double> t, px, py, pz, nx, ny, nz; // analytic sphere: the hit the ray makes (distance,
                                                   // position, normal), found with its direction in scatter
    std::array<std::vector<double>, 3> ws, wp;     // estimator throughput per channel, s and p
                                                   // (split mode: the tree's throughput)
    std::vector<double> probability;               // product of the path mode's choice probabilities
                                                   // (split mode: 1); the tree's throughput is w * probability
    std::vector<CounterRng> rng;                   // path mode's generator for this path (split mode: not kept)
    std::vector<int> root;                         // index of the camera ray in its batch
    std::vector<int> group;                        // index of the channel group (one index of refraction);
                                                   // spectral: of the camera sample's wavelength
    std::vector<double> wavelength;                // spectral: that wavelength, nm (RGB: 0)
    std::vector<int> order;                        // internal segments so far (including the one about to be cast)
    std::vector<int> depth;                        // interfaces met so far
    std::vector<int> inside;                       // 1 if the segment about to be cast runs inside the sphere
                                                   // (int, not char: a char store aliases every column pointer)
    std::vector<int> from;                         // the object the segment starts on, -1 for a camera ray
    std::vector<int> met;                          // PathLeaf::met of the path so far

    void reserve(std::size_t n);  // every column holds at least n lanes (never shrinks)
    RayColumns rays(std::size_t begin) const;
};

// Lanes scattered together: small enough that a block's columns stay in L1.
constexpr std::size_t kBlock = 64;

// Hits as columns, one per camera ray of a batch.
struct HitStore {
    std::vector<char> hit;
    std::vector<double> t, px, py, pz, gx, gy, gz, sx, sy, sz;
    std::vector<int> primitive, object;

    void reserve(std::size_t n);  // every column holds at least n hits (never shrinks)
    HitColumns columns();
};

// One block of lanes at their interfaces, as fixed columns of one object (so that the compiler
// sees that none overlaps another and vectorises the loops over them): the incident rays and
// weights, the hits, and what the interfaces give. Only lanes that hit are in a block, lane[j]
// being entry j's lane. Child 0 is the reflected branch, child 1 the transmitted one (absent under
// total internal reflection and on a mirror).
struct Block {
    std::size_t lane[kBlock];
    double dx[kBlock], dy[kBlock], dz[kBlock];  // incident direction
    double ws[3][kBlock], wp[3][kBlock];        // incident weights (after absorption along the segment)
    double probability[kBlock];
    int group[kBlock], depth[kBlock];
    char hit[kBlock];                          // the hit (HitColumns of these arrays)
    double t[kBlock], px[kBlock], py[kBlock], pz[kBlock], gx[kBlock], gy[kBlock], gz[kBlock];
    double sx[kBlock], sy[kBlock], sz[kBlock];
    int primitive[kBlock], object[kBlock];
    double sphere[kBlock], eta_enter[kBlock], eta_leave[kBlock];  // spectral: each entry's indices (prepare)
    // Flags are 1.0 or 0.0: GCC vectorises a loop at SSE2 only if its flags are as wide as its values.
    double live[kBlock];                        // within max_depth and above the cut (else all tail)
    double tir[kBlock];                         // no transmitted child
    double cws[2][3][kBlock], cwp[2][3][kBlock];  // each child's weights per channel
    double cdx[2][kBlock], cdy[2][kBlock], cdz[2][kBlock];  // each child's direction
    double inside[2][kBlock];                   // the child's segment runs inside the sphere
    double keep[2][kBlock];                     // the child exists and is above the cut, unscaled
    double escape[2][kBlock];                   // analytic sphere: the child leaves it for good
    double ct[2][kBlock];                       // analytic sphere: where the child hits it (if it does not
    double cpx[2][kBlock], cpy[2][kBlock], cpz[2][kBlock];  // escape): distance, position, normal
    double cnx[2][kBlock], cny[2][kBlock], cnz[2][kBlock];

    HitColumns hits();
};

// A path that leaves to the environment, with the index of its camera ray in the batch.
struct Leaf {
    int root;
    PathLeaf path;

    Leaf(int root_, const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& ws, const glm::dvec3& wp, int order,
         int band = -1, double wavelength = 0.0, int met = 0)
        : root(root_), path{direction, ws, wp, order, origin, band, wavelength, met} {}
};

// Per camera ray of a batch: what tracing it cost and cut.
struct TraceCounters {
    std::vector<long long> segments;  // rays cast
    std::vector<glm::dvec3> tail;     // estimator throughput of the cut branches
    std::vector<int> object;          // the object the primary ray hit first, or -1
};

// Scratch space reused between batches.
struct TraceWorkspace {
    Lanes roots;                 // the camera rays (ray columns only)
    Lanes generations[2];        // the generation being cast and the next, alternating
    HitStore root_hits;          // the camera rays' hits
    Block block;                 // the block of lanes being scattered
    Block object_block;          // several objects: the entries of block that hit one of them
};

// A camera ray of a batch and its sample's generator (already advanced past the pixel jitter).
struct Root {
    Ray ray;
    CounterRng rng{0};
    double wavelength_offset = 0.5;  // spectral: the offset of the sample's wavelengths (sample_wavelength)
};

class Transport {
public:
    // `meshes`: the mesh objects' placed triangles (RenderAssets::meshes), null when there are none.
    Transport(const Scene& scene, const ReferenceSettings& settings, const NormalMap* normal_map,
              const std::vector<TriangleMesh>* meshes = nullptr);

    const RayCaster& caster() const { return m_caster; }
    const Optics& optics(std::size_t object = 0) const { return m_optics[object]; }
    // Traces a batch of camera rays breadth first: every branch of one generation of the ray trees
    // is cast together. Leaves are appended in a fixed order (by generation, then by camera ray),
    // so results are independent of threads and timing.
    void trace(const std::vector<Root>& roots, std::vector<Leaf>& leaves, TraceCounters& counters, TraceWorkspace& work) const;
    // The interfaces of the block's n entries (lanes b.lane[j] of l, hits in b, all on object
    // `object`): their arriving weights, both children and the cut flags, into b (interface_optics
    // for many at once).
    void interfaces(const Lanes& l, std::size_t n, Block& b, std::size_t object = 0) const;

private:
    void start(const std::vector<Root>& roots, std::vector<Leaf>& leaves, TraceCounters& counters, TraceWorkspace& work) const;
    std::size_t cast_block(const Lanes& lanes, std::size_t begin, std::size_t n, Block& b, std::vector<Leaf>& leaves,
                           TraceCounters& counters) const;
    void load_hits(const Lanes& lanes, std::size_t begin, std::size_t n, Block& b, TraceCounters& counters) const;
    void load(const Lanes& lanes, std::size_t n, Block& b) const;
    void prepare(const Lanes& lanes, std::size_t n, Block& b, const Optics& optics) const;
    void prepare_spectral(const Lanes& lanes, std::size_t n, Block& b, const Optics& optics) const;
    void scatter(std::size_t n, Block& b, const Optics& optics) const;
    // path and analytic are template parameters: compiled with them as run-time flags, the loop's
    // branches mispredict about six times as often (callgrind's branch simulation).
    template <bool path, bool analytic>
    void emit(const Lanes& lanes, std::size_t n, const Block& b, std::size_t object, Lanes& next, std::vector<Leaf>& leaves,
              TraceCounters& counters) const;
    void process(const Lanes& lanes, std::size_t n, Block& b, std::size_t object, Lanes& next, std::vector<Leaf>& leaves,
                 TraceCounters& counters) const;
    // process() for a block whose entries may hit different objects: each object's entries in turn,
    // gathered into `scratch`.
    void process_objects(const Lanes& lanes, std::size_t n, Block& b, Block& scratch, Lanes& next, std::vector<Leaf>& leaves,
                         TraceCounters& counters) const;

    RayCaster m_caster;
    ReferenceSettings m_settings;
    std::vector<Optics> m_optics;  // per object
    int m_spectral;    // reference.spectral: wavelengths per camera sample, 0 = RGB
    bool m_analytic;   // one analytic sphere alone: an escaping child is a leaf at once, and the others'
                       // hits are found in scatter (chord_projection, sphere_point)
    glm::dvec3 m_center;
    double m_radius;
};

}  // namespace glassbench::detail
