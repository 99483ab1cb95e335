#include "glassbench/experiments/fit.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/experiments/charts.h"
#include "glassbench/core/error.h"
#include "glassbench/experiments/minimize.h"
#include "glassbench/raster/raster.h"
#include "glassbench/experiments/sweep.h"
#include "sweep_detail.h"

namespace glassbench {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// The objective: one frame of the renderer with the given parameters against the target.
class FresnelObjective {
public:
    FresnelObjective(const Scene& scene, const RenderAssets& assets, const Image& target)
        : m_raster(scene, assets), m_target(target) {}

    double operator()(const FresnelApprox& approx) {
        m_raster.set_fresnel_approx(approx);
        const Comparison c = sweep_detail::compare_to_truth(m_target, m_raster.render(), "target", "fresnel", {});
        const double e = c.quantity("object", "abs.mean");
        return std::isfinite(e) ? e : kPenalty;
    }

    // Returned outside the domain (power < 0) and for a frame with no finite error.
    static constexpr double kPenalty = 1e30;

private:
    RasterRenderer m_raster;
    const Image& m_target;
};

ojson approx_json(const FresnelApprox& a) { return ojson{{"bias", a.bias}, {"scale", a.scale}, {"power", a.power}}; }

void check_options(const Scene& scene, const FitOptions& o) {
    if (scene.material().kind != MaterialKind::glass)
        throw InputError(scene.source + ": material.kind: the Fresnel fit needs glass (a mirror has no Fresnel mix)");
    if (o.iors.empty()) throw InputError("fit: --ior: give at least one index");
    for (double n : o.iors)
        if (!(n > 0) || !std::isfinite(n)) throw InputError(fmt::format("fit: --ior: {} is not a positive index", n));
    sweep_detail::check_truth_spp(o.truth_spp, "fit: --truth-spp");
    if (o.max_evaluations < 4) throw InputError(fmt::format("fit: --evaluations must be >= 4, got {}", o.max_evaluations));
}

void write_fit_chart(const ojson& table, const std::string& out_dir) {
    std::vector<ChartSeries> series{{"seed (0, 1, 5)", {}, true}, {"Schlick (R0, 1-R0, 5)", {}, true}, {"fitted", {}, true}};
    for (const auto& row : table) {
        const double ior = row["ior"];
        series[0].points.push_back({ior, row["seed"]["error"].get<double>()});
        series[1].points.push_back({ior, row["schlick"]["error"].get<double>()});
        series[2].points.push_back({ior, row["fit"]["error"].get<double>()});
    }
    Chart chart = error_vs_ior_chart(std::move(series), {}, "object mean |error| (linear radiance)");
    chart.options.title = "Empirical Fresnel: seed, Schlick and fitted parameters";
    chart.options.x_label = "material.ior";
    fs::create_directories(out_dir + "/charts");
    write_chart(chart, out_dir + "/charts/06_fresnel_fit");
}

}  // namespace

FresnelApprox schlick_fresnel(double ior, double ior_outside) {
    const double r = (ior_outside - ior) / (ior_outside + ior);
    return {r * r, 1.0 - r * r, 5.0};
}

FresnelFit fit_fresnel_approx(const Scene& scene, const RenderAssets& assets, const Image& target,
                              const FresnelApprox& start, int max_evaluations) {
    Scene s = scene;
    s.raster.method = "fresnel";
    FresnelObjective objective(s, assets, target);
    const auto f = [&](const std::vector<double>& x) {
        return x[2] < 0 ? FresnelObjective::kPenalty : objective({x[0], x[1], x[2]});
    };
    MinimizeOptions options;
    options.max_evaluations = max_evaluations;
    options.tolerance = 1e-7;  // errors are ~1e-3..1e-1; 1e-7 is below one 8-bit level over the object
    // Steps: bias and scale live in [0, 1], the power in ~[1, 10].
    const MinimizeResult r = nelder_mead(f, {start.bias, start.scale, start.power}, {0.05, 0.2, 1.0}, options);
    return {{r.x[0], r.x[1], r.x[2]}, r.value, r.evaluations};
}

ojson run_fit(const Scene& scene, const FitOptions& options) {
    if (!fs::is_directory(options.out_dir)) throw OutputError(options.out_dir + ": output directory does not exist");
    check_options(scene, options);
    const std::string work = options.out_dir + "/fit";  // the references, apart from a sweep's in out_dir
    fs::create_directories(work + "/ref");
    sweep_detail::AssetCache assets_cache(options.note);
    ojson table = ojson::array();
    for (double ior : options.iors) {
        Scene s = scene;
        s.material().ior = ior;
        s.material().dispersion.reset();  // the seed's fresnel program takes one index
        s.raster.method = "fresnel";
        Scene truth = s;
        truth.reference.spp = options.truth_spp;
        truth.reference.geometry = GeometryMode::analytic;
        const RenderAssets assets = assets_cache.get(s);
        std::string truth_rel;
        const Image target = sweep_detail::truth_image(truth, assets, work, truth_rel, options.progress.environment).image;
        sweep_detail::build_sampled_cube(s, true, assets, options.progress.environment);
        const FresnelApprox seed{}, schlick = schlick_fresnel(ior, s.material().ior_outside);
        FresnelObjective objective(s, assets, target);
        const double seed_error = objective(seed), schlick_error = objective(schlick);
        // Starting from the better of the two, the simplex never returns worse than both.
        const FresnelFit fit = fit_fresnel_approx(s, assets, target, seed_error < schlick_error ? seed : schlick,
                                                  options.max_evaluations);
        table.push_back({{"ior", ior},
                         {"seed", {{"params", approx_json(seed)}, {"error", seed_error}}},
                         {"schlick", {{"params", approx_json(schlick)}, {"error", schlick_error}}},
                         {"fit", {{"params", approx_json(fit.params)}, {"error", fit.error}, {"evaluations", fit.evaluations}}},
                         {"improvement_over_seed", seed_error / fit.error},
                         {"reference", "fit/" + truth_rel}});
        if (options.progress.points) options.progress.points(table.size(), options.iors.size(), fmt::format("ior {}", ior));
    }
    const ojson fit{{"scene", scene.source},
                    {"metric", "object region mean |error| of linear R, G, B (stats.object.abs.mean)"},
                    {"truth_spp", options.truth_spp},
                    {"fits", table}};
    write_fit_chart(table, options.out_dir);
    write_text_file(options.out_dir + "/fit.json", fit.dump(2) + "\n");
    return fit;
}

}  // namespace glassbench
