// Internals of the sweep runner shared by the built-in experiments (budget, fit, stability):
// the scenes' assets cached per settings, the cached truth reference, timed approximations, and the
// comparison against the truth. Depends on the raytrace, raster and compare libraries.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/compare/comparison.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/scene/assets.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/image.h"
#include "glassbench/scene/scene.h"

namespace glassbench::sweep_detail {

// Assets are loaded once and shared by every point that names the same ones: an environment by
// every point with the same environment settings, a normal map by every point with the same map, a
// user shader by every point naming the same file.
class AssetCache {
public:
    // `note` receives each environment's notes when it is first loaded (null: dropped).
    explicit AssetCache(NoteSink note = {}) : m_note(std::move(note)) {}
    RenderAssets get(const Scene& scene);

private:
    std::map<std::string, std::unique_ptr<Environment>> m_envs;
    std::map<std::string, std::unique_ptr<NormalMap>> m_normal_maps;
    std::map<std::string, std::unique_ptr<std::vector<TriangleMesh>>> m_meshes;
    std::map<std::string, std::unique_ptr<UserShader>> m_user_shaders;
    NoteSink m_note;
    const std::vector<TriangleMesh>* meshes(const Scene& scene, const nlohmann::json& file, const std::string& base_dir);
    const UserShader* user_shader(const Scene& scene);
};

struct Rendered {
    Image image;
    double ms = 0.0;           // median frame time (raster) or render time (reference)
    double first_ms = 0.0;     // raster: the first frame, which includes shader compilation
};

// Builds the environment's cube map before a renderer that samples it starts (`raster`: every
// raster method does; the reference only with reference.environment "cube"), so that the
// conversion reports to a fresh callback from `progress` (EvaluationProgress::environment) rather
// than running unseen inside the renderer. A cube already built returns at once.
void build_sampled_cube(const Scene& scene, bool raster, const RenderAssets& assets, const std::function<CubeProgress()>& progress);

// The ground truth of a scene, rendered once per reference_cache_key and kept in
// out_dir/ref/<key>.exr (every reference channel, per-order layers included) with its render
// time beside it; rel_path receives "ref/<key>.exr". A conversion it needs reports to cube_progress.
Rendered truth_image(const Scene& truth, const RenderAssets& assets, const std::string& out_dir, std::string& rel_path,
                     const std::function<CubeProgress()>& cube_progress = {});

// The scene's approximation: its raster method (first frame timed apart, then the median of
// `frames`), or the reference at the scene's own settings for the "reference" pseudo-method.
Rendered approximation(const Scene& scene, const RenderAssets& assets, int frames, const std::function<CubeProgress()>& cube_progress = {});

// Colour and coverage of `approx` against `truth`, NaN/Inf pixels excluded, with the given
// "fraction over" thresholds; the paths only label the inputs.
Comparison compare_to_truth(const Image& truth, const Image& approx, const std::string& truth_path,
                            const std::string& approx_path, const std::vector<double>& thresholds);

// Throws InputError "<option>: ..." if `spp` is not a valid reference sample count.
void check_truth_spp(int spp, const std::string& option);

// {"nan", "inf", "undefined", and for raster images "tir", "fresnel_clamped"}: pixel counts.
nlohmann::ordered_json counts_json(const Image& image);

}  // namespace glassbench::sweep_detail
