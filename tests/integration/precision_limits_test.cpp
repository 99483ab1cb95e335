// The precision rules of validate.h (docs/scene-format.md, "Precision limits") are where both
// renderers still see the same sphere: at the largest scene extent they allow, the raster's and the
// reference's sphere cover the same pixels as they do at the origin.
#include <gtest/gtest.h>


#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/validate.h"

using namespace glassbench;

namespace {

// A unit sphere at `offset` along x, seen from 4 radii in front of it.
Scene offset_scene(double offset, double radius) {
    Scene s;
    s.camera.width = 64;
    s.camera.height = 64;
    s.camera.eye = {offset, 0.0, 4.0 * radius};
    s.camera.target = {offset, 0.0, 0.0};
    s.sphere().center = {offset, 0.0, 0.0};
    s.sphere().radius = radius;
    s.environment.kind = EnvironmentKind::procedural;
    s.environment.face_size = 64;
    s.reference.spp = 1;
    s.reference.max_depth = 8;
    return s;
}

double covered(const Image& image) {
    const int c = image.channel_index("coverage");
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) sum += image.at(x, y, c);
    return sum;
}

struct Coverage {
    double reference = 0.0, raster = 0.0;
};

Coverage coverage(const Scene& scene) {
    validate_scene(scene);
    const Environment env = Environment::load(scene);
    Coverage c;
    c.reference = covered(ReferenceRenderer(scene, env).render().image);
    c.raster = covered(render_raster(scene, env));
    return c;
}

}  // namespace

// Four pixels of the 1624 the sphere covers at 64 x 64: a one-pixel ring round the silhouette is
// about 140 pixels, so this is under 3% of one ring. At the limit the counts agree exactly; one
// decade beyond it (extent 1e5 radii) the raster already covers 8 pixels more.
constexpr double kPixelTolerance = 4.0;

TEST(PrecisionLimits, AtTheLargestExtentRatioBothRenderersSeeTheSameSphere) {
    const Coverage origin = coverage(offset_scene(0.0, 1.0));
    ASSERT_GT(origin.reference, 1000.0);
    // The extent is the centre's coordinate plus the radius: exactly kMaxExtentRatio radii.
    const Coverage far = coverage(offset_scene(kMaxExtentRatio - 1.0, 1.0));
    EXPECT_NEAR(far.reference, origin.reference, kPixelTolerance);
    EXPECT_NEAR(far.raster - far.reference, origin.raster - origin.reference, kPixelTolerance);
}

TEST(PrecisionLimits, AtTheLargestAndSmallestLengthsTheSceneRendersAsAtUnitScale) {
    const Coverage unit = coverage(offset_scene(0.0, 1.0));
    // The eye at 4 radii: the largest scale puts it at kMaxCoordinate, the smallest gives the
    // sphere the radius kMinLength.
    for (double radius : {kMaxCoordinate / 4.0, kMinLength}) {
        const Coverage c = coverage(offset_scene(0.0, radius));
        EXPECT_NEAR(c.reference, unit.reference, kPixelTolerance) << "radius " << radius;
        EXPECT_NEAR(c.raster, unit.raster, kPixelTolerance) << "radius " << radius;
    }
}

TEST(PrecisionLimits, AtTheNearestAllowedEyeBothRenderersCoverTheWholeFrame) {
    Scene s = offset_scene(0.0, 1.0);
    // Twice the least gap the rule allows (1/kMaxExtentRatio of the extent, about 1).
    s.camera.eye = {0.0, 0.0, 1.0 + 2.0 / kMaxExtentRatio};
    const Coverage c = coverage(s);
    EXPECT_EQ(c.reference, 64.0 * 64.0);
    EXPECT_EQ(c.raster, 64.0 * 64.0);
}
