// The mesh geometry mode: the mesh image converges to the analytic one as the tessellation is refined.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/environment.h"
#include "glassbench/raytrace/reference.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

double rms_rgb(const Image& a, const Image& b) {
    double sum = 0.0;
    for (std::size_t k = 0; k < a.pixels.size(); k += a.channels.size())
        for (int c = 0; c < 3; ++c) sum += std::pow(double(a.pixels[k + c]) - b.pixels[k + c], 2);
    return std::sqrt(sum / (3.0 * a.width * a.height));
}

TEST(MeshMode, ConvergesToTheAnalyticSphere) {
    Scene scene = test::small_scene(32, 32);
    const Environment env = Environment::load(scene);
    const Image analytic = ReferenceRenderer(scene, env).render().image;
    scene.reference.geometry = GeometryMode::mesh;
    double previous = 1e9;
    for (int segs : {16, 64, 256}) {
        scene.sphere().segments = segs;
        scene.sphere().rings = segs / 2;
        const double e = rms_rgb(ReferenceRenderer(scene, env).render().image, analytic);
        // Faceting error shrinks with the facet size: at least 2x per 4x refinement.
        EXPECT_LT(e, previous / 2.0) << segs;
        previous = e;
    }
    EXPECT_LT(previous, 0.01);  // 256 x 128: the silhouette and normals are within 0.1% of the radius
}

}  // namespace
}  // namespace glassbench
