// Reference renderer, the ground truth: the scene's glass and mirror objects (spheres, closed
// meshes) under an environment infinitely distant or painted on a sphere around them. Every
// interface splits with exact s and p Fresnel weights (TIR, dispersion, absorption, normal maps),
// or one path per channel is sampled with the same expectation; light passes from object to object;
// the leaving rays read the environment as given (or the raster's cube map).
// Depends on ray_caster.h, fresnel.h and the scene library.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/scene/assets.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/image.h"
#include "glassbench/raytrace/ray_caster.h"
#include "glassbench/scene/scene.h"

namespace glassbench {

inline constexpr int kMetSelf = 1;   // PathLeaf::met bits
inline constexpr int kMetOther = 2;

// One path of the ray tree that leaves to the environment.
struct PathLeaf {
    glm::dvec3 direction{0.0};  // unit world direction in which the path leaves
    glm::dvec3 weight_s{0.0};   // s-polarised throughput per channel (R, G, B), in [0, 1] in split mode
    glm::dvec3 weight_p{0.0};   // p-polarised throughput per channel
    int order = -1;             // internal segments: 0 external reflection, 1 TT, 2 TRT, ...; -1 primary miss
    glm::dvec3 origin{0.0};     // where it leaves: the last surface point, or the eye for a primary miss
                                // (a finite environment is looked up where the ray meets its sphere)
    int band = -1;              // spectral reference: which of the camera sample's wavelengths the path
                                // carries (its throughput is then the same in all three channels); -1: RGB
    double wavelength = 0.0;    // that wavelength, nm (0: RGB)
    // Whether the path met an object again after leaving one, seen from outside (bits): kMetSelf,
    // the object it had just left (self-reflection or self-refraction of a non-convex shape);
    // kMetOther, another object (inter-object light). 0: it left no object to meet another.
    int met = 0;
    // Radiance weight for unpolarised incident light.
    glm::dvec3 weight() const { return 0.5 * (weight_s + weight_p); }
};

struct RayTree {
    std::vector<PathLeaf> leaves;  // every path that reached the environment
    glm::dvec3 tail{0.0};          // throughput of the branches cut by min_weight or max_depth, per channel
                                   // (spectral: summed over the wavelengths, as the leaves' weights are)
    long long segments = 0;        // rays cast (primary and secondary)
    bool hit = false;              // the primary ray hit an object
    int object = -1;               // the object it hit first, or -1
};

struct RenderOptions {
    int threads = 0;  // worker threads, 0 = as many as TBB allows
    // Called after each finished tile with (tiles done, tiles in total), from a worker thread but
    // never concurrently. May be empty.
    std::function<void(int done, int total)> progress;
};

struct RenderStats {
    long long rays = 0;                // rays cast over the image (primary and secondary)
    long long samples = 0;             // camera samples (pixels x spp)
    double render_seconds = 0.0;       // wall time of tracing and shading
    double max_tail = 0.0;             // largest per-pixel mean throughput of the cut branches
    double tail_radiance_bound = 0.0;  // max_tail x the brightest environment texel: bounds any pixel's skipped radiance
};

struct ReferenceImage {
    Image image;  // channels as reference_channels()
    RenderStats stats;
};

// Channels of a reference image: R, G, B (linear total, background included), coverage (fraction
// of the pixel's samples that hit an object), rays (rays cast for the pixel), tail (mean cut
// throughput, the largest channel), then order0.R/G/B (external reflection), order1.* (TT),
// order2.* (TRT), order3plus.* (three or more internal segments, counted over every object a path
// passes through), object_id (the object most of the pixel's samples hit first, -1 for none), then
// self_interaction.R/G/B (the radiance of paths that met again, from outside, the object they had
// just left: a non-convex shape seen in or through itself) and inter_object.R/G/B (paths that met
// another object after leaving one); a path with both is in both, and neither layer is in the total's
// partition (PathLeaf::met).
const std::vector<std::string>& reference_channels();

// The counter-based RNG key of sample `sample` of pixel (x, y): a pure function of its arguments,
// so every image is the same whatever the thread count or tile order.
std::uint64_t sample_key(std::uint64_t seed, int x, int y, int width, int sample);

class ReferenceRenderer {
public:
    // Uses scene.reference for the settings. Keeps pointers to the assets (the environment, the
    // first object's normal map, the mesh objects' triangles), which must outlive the renderer. Throws InputError (validate_scene)
    // for values the physics cannot take, Error if the assets do not match the scene
    // (check_render_assets), BackendError if Embree fails.
    ReferenceRenderer(const Scene& scene, const RenderAssets& assets);
    ~ReferenceRenderer();
    ReferenceRenderer(ReferenceRenderer&&) noexcept;

    const ReferenceSettings& settings() const;
    const Camera& camera() const;
    const RayCaster& caster() const;
    double build_seconds() const;  // Embree scene build and normal-map set-up in the constructor

    // The ray tree of one camera ray. Split mode: every branch; path mode: one sampled path per
    // group of channels sharing an index, drawn from the counter-based RNG keyed by path_key. With
    // reference.spectral N, one tree per wavelength sample_wavelength(N, k, 0.5).
    RayTree trace(const Ray& ray, std::uint64_t path_key = 0) const;
    // Sum over the leaves of weight x environment radiance (reference.environment's lookup); with
    // reference.spectral, each leaf of band k weighted by sample_weights(N, 0.5)[k] (spectrum.h), the
    // offset trace() gives its camera ray.
    glm::dvec3 radiance(const RayTree& tree) const;

    ReferenceImage render(const RenderOptions& options = {}) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace glassbench
