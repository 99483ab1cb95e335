// The breadth-first transport against a plain recursive tracer, the oracle: the ray tree followed
// one branch at a time, depth first, with the scalar interface (interface_optics), the cut and the
// path choice the transport owns (below_cut, reflection_probability) and RayCaster's one-ray cast.
// The images of the regression scenes (courtyard glass, dispersion with absorption, a bubble with
// TIR, a mirror, a normal map, path mode, the mesh, the mesh with a normal map in path mode) must be
// bitwise equal: the two do the same floating-point operations, and the oracle adds each pixel's
// leaves in the transport's order (by generation, then depth first within one, which is the
// breadth-first order of one tree), so even the sums round alike.
#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "float_mode.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene_file.h"
#include "transport.h"

namespace glassbench {
namespace {

using detail::CounterRng;

// One camera ray's tree as the oracle finds it: each leaf and each cut branch with the generation
// of the ray that made it (0 for the camera ray).
struct OracleTree {
    struct Leaf {
        int generation;
        PathLeaf path;
    };
    struct Cut {
        int generation;
        glm::dvec3 weight;
    };
    std::vector<Leaf> leaves;
    std::vector<Cut> cuts;
    long long segments = 0;
    bool hit = false;
};

class RecursiveTracer {
public:
    RecursiveTracer(const Scene& scene, const NormalMap* normal_map)
        : m_settings(scene.reference), m_caster(scene.sphere(), scene.reference.geometry), m_optics(scene, normal_map) {}

    OracleTree trace(const Ray& ray, const CounterRng& rng) const {
        OracleTree tree;
        tree.segments = 1;
        const std::optional<SurfaceHit> hit = m_caster.cast(CastRay(ray.origin, ray.direction, -1));
        if (!hit) {
            tree.leaves.push_back({0, PathLeaf{ray.direction, glm::dvec3(1.0), glm::dvec3(1.0), -1, ray.origin}});
            return tree;
        }
        tree.hit = true;
        for (std::size_t g = 0; g < m_optics.groups.size(); ++g) {
            const glm::dvec3 mask = m_optics.groups[g].mask;
            arrive(ray.direction, *hit, Branch{mask, mask, 1.0, rng.stream(g), g, 0, 0, false}, 0, tree);
        }
        return tree;
    }

private:
    struct Branch {
        glm::dvec3 ws, wp;   // at the start of its segment
        double probability;  // of the path mode's choices so far
        CounterRng rng;
        std::size_t group;
        int order, depth;
        bool inside;         // its segment runs inside the sphere
    };

    // Branch b, a ray of generation `generation` along d, reaches the surface at hit.
    void arrive(const glm::dvec3& d, const SurfaceHit& hit, const Branch& b, int generation, OracleTree& tree) const {
        const detail::ArrivedSplit a = detail::interface_optics(
            m_optics, b.group, detail::Arrival{d, hit.t, b.inside, hit.geometric_normal, hit.shading_normal, b.ws, b.wp});
        if (b.depth >= m_settings.max_depth || detail::below_cut(a.ws, a.wp, b.probability, m_settings.min_weight)) {
            tree.cuts.push_back({generation, 0.5 * (a.ws + a.wp)});
            return;
        }
        const InterfaceSplit& s = a.split;
        if (m_settings.mode == TransportMode::path && s.transmits) {
            const double q = detail::reflection_probability(s.ws[0], s.wp[0], s.ws[1], s.wp[1]);
            CounterRng rng = b.rng;
            const int c = rng.next() < q ? 0 : 1;
            const double p = c == 0 ? q : 1.0 - q;
            follow(hit, s, c, s.ws[c] / p, s.wp[c] / p, b.probability * p, rng, b, generation, tree);
            return;
        }
        for (int c = 0; c < (s.transmits ? 2 : 1); ++c) follow(hit, s, c, s.ws[c], s.wp[c], b.probability, b.rng, b, generation, tree);
    }

    // Child c of the split at hit, with these weights, unless it is cut.
    void follow(const SurfaceHit& hit, const InterfaceSplit& s, int c, const glm::dvec3& ws, const glm::dvec3& wp, double probability,
                const CounterRng& rng, const Branch& parent, int generation, OracleTree& tree) const {
        if (detail::below_cut(ws, wp, probability, m_settings.min_weight)) {
            tree.cuts.push_back({generation, 0.5 * (ws + wp)});
            return;
        }
        ++tree.segments;
        const Branch child{ws, wp, probability, rng, parent.group, parent.order + (s.inside[c] ? 1 : 0), parent.depth + 1, s.inside[c]};
        const std::optional<SurfaceHit> next = m_caster.cast(CastRay(hit.position, s.direction[c], hit.primitive));
        if (!next) tree.leaves.push_back({generation + 1, PathLeaf{s.direction[c], ws, wp, child.order, hit.position}});
        else arrive(s.direction[c], *next, child, generation + 1, tree);
    }

    ReferenceSettings m_settings;
    RayCaster m_caster;
    detail::Optics m_optics;
};

// The oracle's image with the reference's channels, spp 1 (each pixel's camera ray through its
// centre, keyed as the renderer keys sample 0).
Image oracle_image(const Scene& scene, const Environment& env, const NormalMap* normal_map) {
    const RecursiveTracer tracer(scene, normal_map);
    const Camera camera(scene.camera);
    Image image(camera.width(), camera.height(), reference_channels());
    const detail::FlushDenormalsScope ftz;  // as the renderer's tasks run
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            OracleTree tree = tracer.trace(camera.ray(x + 0.5, y + 0.5), CounterRng(sample_key(scene.reference.seed, x, y, image.width, 0)));
            const auto by_generation = [](const auto& a, const auto& b) { return a.generation < b.generation; };
            std::stable_sort(tree.leaves.begin(), tree.leaves.end(), by_generation);
            std::stable_sort(tree.cuts.begin(), tree.cuts.end(), by_generation);
            glm::dvec3 total(0.0), tail(0.0), orders[4] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
            for (const OracleTree::Leaf& l : tree.leaves) {
                // The lookup the renderer makes, in its batch form (the same bits as in a batch).
                glm::vec3 seen;
                const glm::dvec3 direction = environment_direction(scene.environment, l.path.origin, l.path.direction);
                if (scene.reference.environment == EnvironmentLookup::source) env.source_radiance_many(&direction, 1, &seen);
                else env.radiance_many(std::array<glm::vec3, 1>{glm::vec3(direction)}.data(), 1, &seen);
                const glm::dvec3 radiance = l.path.weight() * glm::dvec3(seen);
                total += radiance;
                if (l.path.order >= 0) orders[std::min(l.path.order, 3)] += radiance;
            }
            for (const OracleTree::Cut& c : tree.cuts) tail += c.weight;
            const double values[6] = {total.x, total.y, total.z, tree.hit ? 1.0 : 0.0, static_cast<double>(tree.segments),
                                      detail::max_component(tail)};
            for (int k = 0; k < 6; ++k) image.at(x, y, k) = static_cast<float>(values[k]);
            for (int o = 0; o < 4; ++o)
                for (int k = 0; k < 3; ++k) image.at(x, y, image.channel_index("order0.R") + 3 * o + k) = static_cast<float>(orders[o][k]);
            image.at(x, y, image.channel_index("object_id")) = tree.hit ? 0.0f : -1.0f;  // the one sphere, or none
        }
    return image;
}

const Environment& courtyard() {
    static const Environment env = Environment::load(load_scene(GLASSBENCH_SOURCE_DIR "/assets/scenes/default.json"));
    return env;
}

// The default scene (courtyard glass, n = 1.52 in 1.0003) at 24x24, spp 1: ~4 000 segments.
Scene courtyard_scene() {
    Scene s = load_scene(GLASSBENCH_SOURCE_DIR "/assets/scenes/default.json");
    s.camera.width = s.camera.height = 24;
    s.reference.spp = 1;
    return s;
}

void expect_oracle_bits(const Scene& scene) {
    const std::optional<NormalMap> normal_map = load_normal_map(scene);
    const NormalMap* map = normal_map ? &*normal_map : nullptr;
    const Image want = oracle_image(scene, courtyard(), map);
    const Image got = ReferenceRenderer(scene, RenderAssets(courtyard(), map)).render().image;
    ASSERT_EQ(got.pixels.size(), want.pixels.size());
    int bad = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x)
            for (int c = 0; c < static_cast<int>(reference_channels().size()); ++c) {
                const float g = got.at(x, y, c), w = want.at(x, y, c);
                if (std::memcmp(&g, &w, sizeof g) == 0) continue;
                if (++bad <= 5)
                    ADD_FAILURE() << fmt::format("pixel ({}, {}) {}: transport {:a}, oracle {:a}", x, y, reference_channels()[c], g, w);
            }
    EXPECT_EQ(bad, 0);
}

// The regression scenes: the courtyard glass, changed by each case's edit.
struct RegressionScene {
    const char* name;
    void (*edit)(Scene&);
};

const RegressionScene kRegressionScenes[] = {
    {"CourtyardGlass", [](Scene&) {}},
    {"DispersionWithAbsorption",
     [](Scene& s) {
         s.material().dispersion = glm::dvec3(1.5143, 1.5187, 1.5224);  // BK7 at 656, 546, 486 nm
         s.material().absorption = glm::dvec3(0.4, 0.15, 0.05);
     }},
    {"BubbleWithTotalInternalReflection",
     [](Scene& s) {
         s.material().ior = 1.0;
         s.material().ior_outside = 1.33;
         s.reference.max_depth = 7;
     }},
    {"Mirror", [](Scene& s) { s.material().kind = MaterialKind::mirror; }},
    {"NormalMap", [](Scene& s) { s.material().normal_map.builtin = "bumps"; }},
    {"PathModeWithAbsorption",
     [](Scene& s) {
         s.reference.mode = TransportMode::path;
         s.material().absorption = glm::dvec3(0.2, 0.1, 0.0);
     }},
    {"MeshGeometry", [](Scene& s) { s.reference.geometry = GeometryMode::mesh; }},
    {"MeshWithNormalMapInPathMode",
     [](Scene& s) {
         s.reference.geometry = GeometryMode::mesh;
         s.reference.mode = TransportMode::path;
         s.material().normal_map.builtin = "bumps";
     }},
    {"NearbyEnvironmentOffCentre",
     [](Scene& s) {  // the courtyard on a sphere of radius 6 about a point beside the glass
         s.environment.distance = 6.0;
         s.environment.center = glm::dvec3(0.7, -0.4, 0.3);
     }},
    {"NearbyEnvironmentMesh",
     [](Scene& s) {
         s.environment.distance = 8.0;
         s.sphere().center = glm::dvec3(0.5, 0.0, 0.0);
         s.reference.geometry = GeometryMode::mesh;
     }},
};

void PrintTo(const RegressionScene& scene, std::ostream* os) { *os << scene.name; }

class RecursiveOracle : public testing::TestWithParam<RegressionScene> {};

TEST_P(RecursiveOracle, TransportImageHasTheOraclesBits) {
    Scene s = courtyard_scene();
    GetParam().edit(s);
    expect_oracle_bits(s);
}

INSTANTIATE_TEST_SUITE_P(RegressionScenes, RecursiveOracle, testing::ValuesIn(kRegressionScenes),
                         [](const testing::TestParamInfo<RegressionScene>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace glassbench
