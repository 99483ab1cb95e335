// The precision rules of validate.h (docs/scene-format.md, "Precision limits") are where both
// renderers still see the same sphere: at the largest scene extent they allow, the raster's and the
// reference's sphere cover the same pixels as they do at the origin.
#include <gtest/gtest.h>


#include <cmath>

#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"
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

namespace {

// A torus about +Y (major 0.7, minor 0.3: its box's half-diagonal, the bounding sphere the raster
// used to take the near plane from, is 1.45) and a glass ball of radius 0.35 below its hole, seen
// from 1.17 from the torus's centre: inside that bounding sphere, 0.70 from the tube. The 90-degree
// frame holds the tube's nearest point (37 degrees off the axis), so a near plane beyond its view
// depth would cut it away; the ball, seen through the hole, has the depth test decide between it
// and the tube's inner side.
struct TorusScene {
    Scene scene;
    std::vector<TriangleMesh> meshes;
};

TorusScene torus_with_eye_inside_its_bounding_sphere() {
    TorusScene t;
    Scene& s = t.scene;
    s.camera.width = 96;
    s.camera.height = 96;
    s.camera.fov_y = 90.0;
    s.camera.eye = {0.0, 1.0, 0.6};
    s.camera.target = {0.0, 0.0, 0.0};
    s.environment.kind = EnvironmentKind::procedural;
    s.environment.face_size = 64;
    s.reference.spp = 1;
    s.reference.sampling = PixelSampling::grid;  // the pixel centre, as the raster samples without MSAA
    s.reference.max_depth = 8;
    s.raster.method = "fresnel-exact";
    s.raster.geometry = GeometryMode::mesh;
    s.raster.msaa = 1;
    ObjectSettings torus;
    torus.shape = ShapeKind::mesh;
    torus.mesh.file = "torus (generated)";
    ObjectSettings ball;
    ball.sphere.center = {0.0, -1.0, -0.6};
    ball.sphere.radius = 0.35;
    s.objects = {torus, ball};
    s.objects_listed = true;
    t.meshes = {place_mesh(torus_mesh(0.7, 0.3, 128, 64), torus.mesh), TriangleMesh{}};
    return t;
}

}  // namespace

TEST(PrecisionLimits, AnEyeInsideAMeshsBoundingSphereSeesTheMeshAsTheReferenceDoes) {
    const TorusScene t = torus_with_eye_inside_its_bounding_sphere();
    const Scene& s = t.scene;
    validate_scene(s);
    check_scene_geometry(s, t.meshes);  // the depth rule passes: 0.70 is far above its limit
    const glm::dvec3 eye = orbited_eye(s.camera);
    const MeshBounds box = mesh_bounds(t.meshes[0]);
    ASSERT_LT(glm::length(eye - box.centre()), glm::length(box.half_extent())) << "the eye must be inside the bounding sphere";
    ASSERT_FALSE(inside_mesh(t.meshes[0], eye));
    const Environment env = Environment::load(s);
    const RenderAssets assets(env, nullptr, &t.meshes);
    const Image reference = ReferenceRenderer(s, assets).render().image;
    const Image raster = render_raster(s, assets);
    const int rc = reference.channel_index("coverage"), tc = raster.channel_index("coverage"), id = reference.channel_index("object_id");
    std::size_t mismatched = 0, edges = 0, torus = 0, ball = 0;
    for (int y = 0; y < s.camera.height; ++y)
        for (int x = 0; x < s.camera.width; ++x) {
            const bool covered = reference.at(x, y, rc) > 0.5f;
            mismatched += covered != (raster.at(x, y, tc) > 0.5f) ? 1 : 0;
            torus += covered && reference.at(x, y, id) == 0.0f ? 1 : 0;
            ball += covered && reference.at(x, y, id) == 1.0f ? 1 : 0;
            if (x + 1 < s.camera.width && y + 1 < s.camera.height)
                edges += covered != (reference.at(x + 1, y, rc) > 0.5f) || covered != (reference.at(x, y + 1, rc) > 0.5f) ? 1 : 0;
        }
    RecordProperty("torus_pixels", std::to_string(torus));
    RecordProperty("ball_pixels", std::to_string(ball));
    RecordProperty("silhouette_pixels", std::to_string(edges));
    RecordProperty("coverage_mismatches", std::to_string(mismatched));
    EXPECT_GT(torus, 2000u);  // both objects in the frame, the torus's near side included
    EXPECT_GT(ball, 50u);
    // Both sample each pixel's centre on the same triangles; they can differ only where a centre
    // lies within the raster's sub-pixel snapping (llvmpipe: 1/256 pixel) of an edge, a few of
    // the silhouette's pixels. A clipped near side would miss hundreds.
    EXPECT_LE(mismatched, edges / 50 + 2) << "of " << edges << " silhouette pixels";
}
