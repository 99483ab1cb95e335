// Scenes of several objects and of meshes: light passes from one object to another (a glass sphere
// seen in a mirror sphere against the hand-traced closed form), a mesh object that is the UV sphere
// renders as the reference's mesh mode does, closed non-convex meshes keep the white furnace at any
// environment distance, the object_id channel names the first object hit, and images do not depend
// on the thread count.
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/triangle_mesh.h"
#include "transport.h"

namespace glassbench {
namespace {

ObjectSettings sphere_object(const glm::dvec3& center, double radius, MaterialKind kind, double ior) {
    ObjectSettings o;
    o.sphere.center = center;
    o.sphere.radius = radius;
    o.material.kind = kind;
    o.material.ior = ior;
    o.material.ior_outside = 1.0;
    return o;
}

ObjectSettings mesh_object(const char* file) {
    ObjectSettings o;
    o.shape = ShapeKind::mesh;
    o.mesh.file = file;
    o.material.ior = 1.5;
    o.material.ior_outside = 1.0;
    return o;
}

// A ray through glass (n = 1.5) at normal incidence, every branch on one axis: at normal incidence
// R = ((n - 1)/(n + 1))^2 = 0.04 for s and p alike, so what leaves along `forward` is
// T^2 (1 + R^2 + R^4 ...) = T^2 / (1 - R^2), and the rest leaves along `back`; no leaf goes elsewhere.
void expect_slab_split(const RayTree& tree, const glm::dvec3& forward, const glm::dvec3& back) {
    const double r = 0.04, t = 1.0 - r, ahead = t * t / (1.0 - r * r);
    glm::dvec3 along_forward(0.0), along_back(0.0);
    int other = 0;
    for (const PathLeaf& l : tree.leaves) {
        if (glm::dot(l.direction, forward) > 1.0 - 1e-12) along_forward += l.weight();
        else if (glm::dot(l.direction, back) > 1.0 - 1e-12) along_back += l.weight();
        else ++other;
    }
    EXPECT_EQ(other, 0);
    // The cut (min_weight 1e-7) drops at most the tail, which the tree reports; double rounding
    // along a dozen interfaces is ~1e-15.
    const double tail = detail::max_component(tree.tail);
    EXPECT_LE(tail, 1e-6);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(along_forward[c], ahead, tail + 1e-12);
        EXPECT_NEAR(along_back[c], 1.0 - ahead, tail + 1e-12);
    }
}

// A mirror sphere at the origin and a glass sphere (n = 1.5) centred on the ray the mirror reflects
// from P = (sin 45, 0, cos 45): a camera ray straight down onto P leaves along +x (r = d - 2 (d.n) n),
// meets the glass at normal incidence and passes along its axis. Every branch stays on that axis:
// what leaves the glass forward goes on along +x, what comes back meets the mirror at P again and
// leaves along +z (expect_slab_split).
Scene glass_seen_in_a_mirror() {
    Scene scene;
    scene.source = "<test>";
    const double s = std::sqrt(0.5);
    scene.objects = {sphere_object(glm::dvec3(0.0), 1.0, MaterialKind::mirror, 1.5),
                     sphere_object(glm::dvec3(3.0, 0.0, s), 0.5, MaterialKind::glass, 1.5)};
    scene.camera.eye = glm::dvec3(s, 0.0, 4.0);
    scene.camera.target = glm::dvec3(s, 0.0, 0.0);
    return scene;
}

TEST(Objects, GlassSeenInAMirrorSphereAsTheHandTracedRay) {
    const Scene scene = glass_seen_in_a_mirror();
    const double s = std::sqrt(0.5);
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    const RayTree tree = renderer.trace(Ray{glm::dvec3(s, 0.0, 4.0), glm::dvec3(0.0, 0.0, -1.0)});
    EXPECT_EQ(tree.object, 0);
    expect_slab_split(tree, glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1));
}

// The same UV sphere drawn as a mesh object and by the reference's mesh mode: both hold it as
// float triangles with interpolated normals, so the images agree to float rounding of the offsets
// (the mesh object's offset scale comes from its box, the mesh mode's from the sphere).
TEST(Objects, UvSphereAsAMeshObjectRendersAsMeshMode) {
    Scene scene;
    scene.source = "<test>";
    scene.camera.width = scene.camera.height = 32;
    scene.reference.spp = 1;
    scene.sphere().segments = 48;
    scene.sphere().rings = 24;
    const Environment env = Environment::load(scene);
    Scene mesh_mode = scene;
    mesh_mode.reference.geometry = GeometryMode::mesh;
    const Image want = ReferenceRenderer(mesh_mode, env).render().image;
    Scene as_object = scene;
    as_object.objects.front().shape = ShapeKind::mesh;
    as_object.objects.front().mesh.file = "uv_sphere.obj";
    const std::vector<TriangleMesh> meshes{uv_sphere_mesh(scene.sphere())};
    const Image got = ReferenceRenderer(as_object, RenderAssets(env, nullptr, &meshes)).render().image;
    double worst = 0.0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(got.at(x, y, c)) - want.at(x, y, c)));
    EXPECT_LE(worst, 1e-4);
}

// Closed meshes conserve energy like the sphere: under a constant environment every pixel is 1
// up to the tail the cut reports, for the non-convex torus (light re-enters it) and the trefoil,
// beside a glass sphere, with the environment infinitely far or on a sphere of radius 4.
TEST(Objects, WhiteFurnaceHoldsForNonConvexMeshesBesideASphere) {
    for (const double distance : {std::numeric_limits<double>::infinity(), 4.0}) {
        Scene scene;
        scene.source = "<test>";
        scene.camera.width = scene.camera.height = 48;
        scene.camera.eye = glm::dvec3(0.0, 1.5, 3.5);
        scene.reference.spp = 4;
        scene.environment.kind = EnvironmentKind::constant;
        scene.environment.constant = glm::dvec3(1.0);
        scene.environment.distance = distance;
        scene.objects = {mesh_object("torus.obj"), mesh_object("trefoil.obj"),
                         sphere_object(glm::dvec3(0.0, 0.0, 1.2), 0.3, MaterialKind::glass, 1.33)};
        scene.objects[0].mesh.transform.translate = glm::dvec3(-1.1, 0.0, 0.0);
        scene.objects[1].mesh.transform.translate = glm::dvec3(1.2, 0.0, 0.0);
        scene.objects[1].mesh.transform.scale = glm::dvec3(0.7);
        std::vector<TriangleMesh> meshes(3);
        meshes[0] = place_mesh(torus_mesh(0.7, 0.3, 64, 32), scene.objects[0].mesh);
        meshes[1] = place_mesh(trefoil_mesh(0.12, 256, 24), scene.objects[1].mesh);
        check_scene_geometry(scene, meshes);
        const Environment env = Environment::load(scene);
        const ReferenceImage out = ReferenceRenderer(scene, RenderAssets(env, nullptr, &meshes)).render();
        double worst = 0.0;
        int covered = 0;
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 48; ++x) {
                covered += out.image.at(x, y, 3) > 0.0f;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(out.image.at(x, y, c)) - 1.0));
            }
        EXPECT_GT(covered, 300) << distance;  // the objects are in view
        // float image values round at 6e-8; the cut loses at most the reported tail (<= 1e-5 here).
        EXPECT_LE(worst, out.stats.max_tail + 1e-6) << distance;
        EXPECT_LE(out.stats.max_tail, 1e-5) << distance;
    }
}

// A glass plate 2 x 2 and 1e-4 thick (a box of 12 triangles): a ray at normal incidence through
// its middle leaves forward with T^2 / (1 - R^2) and backward with the rest (expect_slab_split).
// The plate is 100 times thicker than the offset off a leaving triangle (1e-6 of the mesh's
// extent), so a self-hit or a missed exit would break these sums.
TEST(Objects, ThinPlateTransmitsAsTheParallelSlabFormula) {
    TriangleMesh plate;
    for (int k = 0; k < 8; ++k) plate.positions.emplace_back(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 5e-5 : -5e-5);
    // Each face of the box, counter-clockwise from outside (vertex k has x, y, z from its bits).
    plate.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    MeshSettings flat;
    flat.normals = MeshNormals::flat;
    const std::vector<TriangleMesh> meshes{place_mesh(plate, flat)};
    ASSERT_GT(enclosed_volume(plate), 0.0);  // the table above winds outward
    Scene scene;
    scene.source = "<test>";
    scene.objects = {mesh_object("plate.obj")};
    scene.objects[0].mesh.normals = MeshNormals::flat;
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, RenderAssets(env, nullptr, &meshes));
    const RayTree tree = renderer.trace(Ray{glm::dvec3(0.1, 0.2, 4.0), glm::dvec3(0.0, 0.0, -1.0)});
    expect_slab_split(tree, glm::dvec3(0, 0, -1), glm::dvec3(0, 0, 1));
}

TEST(Objects, ObjectIdNamesTheFirstObjectHitAndImagesIgnoreThreads) {
    Scene scene;
    scene.source = "<test>";
    scene.camera.width = scene.camera.height = 32;
    scene.camera.eye = glm::dvec3(0.0, 0.0, 6.0);
    scene.objects = {sphere_object(glm::dvec3(-1.2, 0.0, 0.0), 1.0, MaterialKind::glass, 1.5),
                     sphere_object(glm::dvec3(1.2, 0.0, 0.0), 1.0, MaterialKind::mirror, 1.5)};
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    RenderOptions one;
    one.threads = 1;
    const Image a = renderer.render(one).image, b = renderer.render().image;
    EXPECT_EQ(a.pixels, b.pixels);
    const int id = a.channel_index("object_id");
    ASSERT_GE(id, 0);
    EXPECT_EQ(a.at(8, 16, id), 0.0f);    // left of centre: the glass
    EXPECT_EQ(a.at(23, 16, id), 1.0f);   // right: the mirror
    EXPECT_EQ(a.at(16, 1, id), -1.0f);   // above both, between them: the environment
    // The mirror shows the glass: its pixels facing the glass carry light that went through it
    // (order >= 1) though the mirror alone has none.
    double through_glass = 0.0;
    for (int y = 12; y < 20; ++y) through_glass += a.at(19, y, a.channel_index("order1.G")) + a.at(19, y, a.channel_index("order2.G"));
    EXPECT_GT(through_glass, 0.0);
}

// Every path of the hand-traced ray above leaves the mirror for the glass (and some come back to
// the mirror): all of them met another object after leaving one, none met the object it left.
TEST(Objects, PathsThroughTheNeighbourAreMarkedInterObjectAndNeverSelf) {
    const Scene scene = glass_seen_in_a_mirror();
    const double s = std::sqrt(0.5);
    const Environment env = Environment::load(scene);
    const RayTree tree = ReferenceRenderer(scene, env).trace(Ray{glm::dvec3(s, 0.0, 4.0), glm::dvec3(0.0, 0.0, -1.0)});
    ASSERT_FALSE(tree.leaves.empty());
    for (const PathLeaf& l : tree.leaves) EXPECT_EQ(l.met, kMetOther) << l.order;
    // A ray that misses the glass after the mirror (straight down onto the mirror's top) met nothing.
    const RayTree alone = ReferenceRenderer(scene, env).trace(Ray{glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(0.0, 0.0, -1.0)});
    ASSERT_EQ(alone.leaves.size(), 1u);
    EXPECT_EQ(alone.leaves.front().met, 0);
}

// The met layers in images: the convex UV-sphere mesh (a convex polyhedron) never meets itself; the
// non-convex mirror torus does where one side of the ring shows the other; each layer is a part of
// the total (a subset of the paths), so it never exceeds it beyond float rounding.
TEST(Objects, SelfInteractionLayerIsEmptyForAConvexMeshAndNotForTheTorus) {
    const auto render = [](const TriangleMesh& mesh, const glm::dvec3& rotate_deg) {
        Scene scene;
        scene.source = "<test>";
        scene.camera.width = scene.camera.height = 48;
        scene.camera.eye = glm::dvec3(0.0, 0.0, 3.5);
        scene.reference.spp = 1;
        scene.objects = {mesh_object("m.obj")};
        scene.objects[0].material.kind = MaterialKind::mirror;
        scene.objects[0].mesh.transform.rotate_deg = rotate_deg;
        const std::vector<TriangleMesh> meshes{place_mesh(mesh, scene.objects[0].mesh)};
        const Environment env = Environment::load(scene);
        return ReferenceRenderer(scene, RenderAssets(env, nullptr, &meshes)).render().image;
    };
    SphereSettings ball;
    ball.segments = 64;
    ball.rings = 32;
    const Image convex = render(uv_sphere_mesh(ball), glm::dvec3(0.0));
    const Image torus = render(torus_mesh(0.7, 0.3, 96, 48), glm::dvec3(60.0, 0.0, 0.0));
    const auto sum = [](const Image& im, const char* channel) {
        double total = 0.0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) total += im.at(x, y, im.channel_index(channel));
        return total;
    };
    EXPECT_EQ(sum(convex, "self_interaction.G"), 0.0);
    EXPECT_EQ(sum(convex, "inter_object.G"), 0.0);
    EXPECT_GT(sum(torus, "self_interaction.G"), 0.0);
    EXPECT_EQ(sum(torus, "inter_object.G"), 0.0);  // one object: nothing else to meet
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x)
            for (const char* c : {"R", "G", "B"})
                EXPECT_LE(torus.at(x, y, torus.channel_index(std::string("self_interaction.") + c)),
                          torus.at(x, y, torus.channel_index(c)) * (1.0f + 1e-6f));
}

}  // namespace
}  // namespace glassbench
