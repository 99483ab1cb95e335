// Mesh objects: each file format reads the same solid, the closed-mesh rules catch what breaks a
// solid, the transform and the winding rule place it, the generated meshes are closed and are the
// shipped files, and the scene-level rules see overlaps, an eye inside and a mesh outside a finite
// environment. Bad files through the CLI are in tests/bad_inputs/cases/mesh_files.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/triangle_mesh.h"

namespace fs = std::filesystem;

namespace glassbench {
namespace {

// The unit cube [0, 1]^3, counter-clockwise seen from outside (1-based as in OBJ).
const std::vector<std::array<double, 3>> kCubeVertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const std::vector<std::array<unsigned, 3>> kCubeFaces = {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                                                         {4, 8, 7}, {4, 7, 3}, {1, 5, 8}, {1, 8, 4}, {2, 3, 7}, {2, 7, 6}};

class TempDir {
public:
    TempDir() {
        char tmpl[] = "/tmp/glassbench-mesh-XXXXXX";
        m_path = mkdtemp(tmpl);
    }
    ~TempDir() { fs::remove_all(m_path); }
    std::string file(const std::string& name, const std::string& text) const {
        const std::string p = m_path + "/" + name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
    const std::string& path() const { return m_path; }

private:
    std::string m_path;
};

std::string cube_obj(const std::vector<std::array<unsigned, 3>>& faces = kCubeFaces) {
    std::ostringstream s;
    for (const auto& v : kCubeVertices) s << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& f : faces) s << "f " << f[0] << " " << f[1] << " " << f[2] << "\n";
    return s.str();
}

std::string cube_ply() {
    std::ostringstream s;
    s << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : kCubeVertices) s << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& f : kCubeFaces) s << "3 " << f[0] - 1 << " " << f[1] - 1 << " " << f[2] - 1 << "\n";
    return s.str();
}

std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const auto byte = [&](std::size_t k) { return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u; };
        const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
        out += table[v >> 18 & 63], out += table[v >> 12 & 63];
        out += i + 1 < bytes.size() ? table[v >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

// A glTF 2.0 file with one node scaled by 2 (PreTransformVertices applies it): a cube of volume 8.
std::string cube_gltf() {
    std::string data;
    for (const auto& v : kCubeVertices)
        for (double c : v) {
            const float f = static_cast<float>(c);
            data.append(reinterpret_cast<const char*>(&f), sizeof f);
        }
    for (const auto& f : kCubeFaces)
        for (unsigned i : f) {
            const std::uint16_t k = static_cast<std::uint16_t>(i - 1);
            data.append(reinterpret_cast<const char*>(&k), sizeof k);
        }
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0, "scale": [2, 2, 2]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": 168, "uri": "data:application/octet-stream;base64,)" + base64(data) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96}, {"buffer": 0, "byteOffset": 96, "byteLength": 72}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}]})";
}

TEST(MeshFile, ObjPlyAndGltfReadTheSameClosedSolid) {
    const TempDir dir;
    // Volumes are exact: the cube's vertices are small integers, so the divergence sum has no rounding.
    const TriangleMesh obj = read_mesh_file(dir.file("cube.obj", cube_obj()));
    const TriangleMesh ply = read_mesh_file(dir.file("cube.ply", cube_ply()));
    const TriangleMesh gltf = read_mesh_file(dir.file("cube.gltf", cube_gltf()));
    for (const TriangleMesh* m : {&obj, &ply}) {
        EXPECT_EQ(m->triangles.size(), 12u);
        EXPECT_NO_THROW(check_closed_mesh(*m, "cube"));
        EXPECT_DOUBLE_EQ(enclosed_volume(*m), 1.0);
    }
    EXPECT_EQ(gltf.triangles.size(), 12u);
    EXPECT_NO_THROW(check_closed_mesh(gltf, "cube.gltf"));
    EXPECT_DOUBLE_EQ(enclosed_volume(gltf), 8.0);  // the node's scale of 2 is applied
}

TEST(MeshFile, ClosedMeshRulesNameEachDefectAndItsCount) {
    const TempDir dir;
    const auto error_of = [&](const std::vector<std::array<unsigned, 3>>& faces) {
        try {
            check_closed_mesh(read_mesh_file(dir.file("bad.obj", cube_obj(faces))), "bad.obj");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    std::vector<std::array<unsigned, 3>> open(kCubeFaces.begin(), kCubeFaces.end() - 1);
    EXPECT_EQ(error_of(open), "bad.obj: 3 open edge(s) (used by one triangle): a refractive mesh must be closed");
    std::vector<std::array<unsigned, 3>> flipped = kCubeFaces;
    std::swap(flipped[0][1], flipped[0][2]);
    flipped[1] = {1, 3, 4};  // the whole bottom quad turned over keeps every edge shared, but not in opposite runs
    EXPECT_NE(error_of(flipped).find("the winding is inconsistent"), std::string::npos) << error_of(flipped);
    std::vector<std::array<unsigned, 3>> fin = kCubeFaces;
    fin.push_back({1, 2, 7});  // a fin through the cube: edge 1-2 now has three triangles
    fin.push_back({1, 7, 2});
    EXPECT_NE(error_of(fin).find("non-manifold edge(s)"), std::string::npos) << error_of(fin);
}

TEST(MeshFile, DegenerateTrianglesAreCounted) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 1, 3}, {3, 3, 1}};
    EXPECT_THROW(
        {
            try {
                check_closed_mesh(m, "m");
            } catch (const InputError& e) {
                EXPECT_STREQ(e.what(), "m: 2 degenerate triangle(s) (zero area or a repeated vertex)");
                throw;
            }
        },
        InputError);
}

TEST(MeshFile, UnreadableFilesAreInputErrors) {
    const TempDir dir;
    EXPECT_THROW(read_mesh_file(dir.path() + "/missing.obj"), InputError);
    EXPECT_THROW(read_mesh_file(dir.file("noise.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n")), InputError);
    EXPECT_THROW(read_mesh_file(dir.file("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")), InputError);
    EXPECT_THROW(read_mesh_file(dir.file("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n")), InputError);
}

TEST(PlaceMesh, TransformScalesRotatesTranslatesAndWindsOutward) {
    const TempDir dir;
    const TriangleMesh cube = read_mesh_file(dir.file("cube.obj", cube_obj()));
    MeshSettings s;
    s.transform.scale = glm::dvec3(2.0, 1.0, 0.5);
    s.transform.rotate_deg = glm::dvec3(30.0, 45.0, 60.0);
    s.transform.translate = glm::dvec3(5.0, -1.0, 2.0);
    const TriangleMesh placed = place_mesh(cube, s);
    // Rotation and translation keep the volume; the scale multiplies it by 2 x 1 x 0.5. The
    // rotation's rounding moves vertices by ulps: 1e-12 relative is far above that and far below
    // any wrong transform.
    EXPECT_NEAR(enclosed_volume(placed), 1.0, 1e-12);
    // Vertex (0, 0, 0) of the cube lands on the translation.
    bool origin_found = false;
    for (const glm::dvec3& p : placed.positions) origin_found = origin_found || glm::length(p - s.transform.translate) < 1e-12;
    EXPECT_TRUE(origin_found);
    // Turned inside out in the file, the cube is wound outward again.
    std::vector<std::array<unsigned, 3>> inward = kCubeFaces;
    for (auto& f : inward) std::swap(f[1], f[2]);
    const TriangleMesh turned = place_mesh(read_mesh_file(dir.file("inward.obj", cube_obj(inward))), MeshSettings{});
    EXPECT_DOUBLE_EQ(enclosed_volume(turned), 1.0);
    // Derived smooth normals point outward: away from the cube's centre at every vertex.
    for (std::size_t v = 0; v < turned.positions.size(); ++v)
        EXPECT_GT(glm::dot(turned.normals[v], turned.positions[v] - glm::dvec3(0.5)), 0.0);
}

TEST(PlaceMesh, FlatNormalsAreEachTrianglesPlane) {
    const TempDir dir;
    MeshSettings s;
    s.normals = MeshNormals::flat;
    const TriangleMesh flat = place_mesh(read_mesh_file(dir.file("cube.obj", cube_obj())), s);
    ASSERT_EQ(flat.positions.size(), 36u);
    for (const auto& t : flat.triangles) {
        const glm::dvec3 n = glm::normalize(glm::cross(flat.positions[t[1]] - flat.positions[t[0]], flat.positions[t[2]] - flat.positions[t[0]]));
        for (unsigned k : t) EXPECT_NEAR(glm::length(flat.normals[k] - n), 0.0, 1e-15);
    }
}

TEST(GeneratedMeshes, AreClosedOutwardSolidsOfTheirAnalyticVolume) {
    const double pi = glm::pi<double>();
    for (const auto& [name, mesh] : shipped_meshes()) {
        SCOPED_TRACE(name);
        EXPECT_NO_THROW(check_closed_mesh(mesh, name));
        double agreement = 1.0;
        for (const auto& t : mesh.triangles) {
            const glm::dvec3 face = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
            agreement = std::min(agreement, glm::dot(glm::normalize(face), mesh.normals[t[0]]));
        }
        EXPECT_GT(agreement, 0.5);  // every face within 60 degrees of its corner's exact normal: outward
    }
    // A torus's volume is 2 pi^2 R r^2 (Pappus). An inscribed n-gon has (2 pi/n)^2/6 less area
    // than its circle: 0.64% for the 32-gon cross-section, 0.16% for the 64-gon around the axis;
    // 1.5% bounds the sum.
    const TriangleMesh torus = torus_mesh(0.7, 0.3, 64, 32);
    EXPECT_NEAR(enclosed_volume(torus) / (2.0 * pi * pi * 0.7 * 0.3 * 0.3), 1.0, 0.015);
    // The trefoil tube's volume is pi r^2 times the knot's length (Pappus for tubes without
    // self-contact); the length by 100,000 chords. The 24-gon cross-section loses (2 pi/24)^2/6 =
    // 1.1%: 2.5% bounds it with the polygon along the knot.
    double length = 0.0;
    const auto curve = [](double t) {
        return glm::dvec3(std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t), -std::sin(3.0 * t)) / 3.0;
    };
    for (int i = 0; i < 100000; ++i) length += glm::length(curve(2 * pi * (i + 1) / 100000) - curve(2 * pi * i / 100000));
    const TriangleMesh trefoil = trefoil_mesh(0.12, 256, 24);
    EXPECT_NEAR(enclosed_volume(trefoil) / (pi * 0.12 * 0.12 * length), 1.0, 0.025);
}

TEST(GeneratedMeshes, ShippedFilesAreWhatTheGeneratorWrites) {
    for (const auto& [name, mesh] : shipped_meshes()) {
        std::ifstream in(GLASSBENCH_SOURCE_DIR "/assets/meshes/" + name + ".obj", std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        EXPECT_TRUE(text.str() == obj_text(mesh)) << name << ".obj differs: run build/apps/make_meshes assets/meshes";
        const TriangleMesh read = read_mesh_file(GLASSBENCH_SOURCE_DIR "/assets/meshes/" + name + ".obj");
        EXPECT_EQ(read.triangles.size(), mesh.triangles.size()) << name;
        EXPECT_NO_THROW(check_closed_mesh(read, name));
    }
}

TEST(InsideMesh, ParityTellsInsideFromOutside) {
    const TriangleMesh torus = torus_mesh(0.7, 0.3, 64, 32);
    EXPECT_TRUE(inside_mesh(torus, glm::dvec3(0.7, 0.0, 0.0)));   // on the tube's centre circle
    EXPECT_FALSE(inside_mesh(torus, glm::dvec3(0.0, 0.0, 0.0)));  // in the hole
    EXPECT_FALSE(inside_mesh(torus, glm::dvec3(0.0, 2.0, 0.0)));
}

Scene torus_scene(const TempDir& dir) {
    dir.file("torus.obj", obj_text(torus_mesh(0.7, 0.3, 64, 32)));
    return parse_scene(nlohmann::json::parse(R"({"objects": [
        {"shape": "mesh", "file": "torus.obj"},
        {"shape": "sphere", "center": [3, 0, 0], "radius": 0.5}]})"),
                       "s.json", dir.path());
}

std::string geometry_error(const Scene& s) {
    std::vector<TriangleMesh> meshes(s.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        if (s.objects[i].shape == ShapeKind::mesh) meshes[i] = load_object_mesh(s, i);
    try {
        check_scene_geometry(s, meshes);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(SceneGeometry, RefusesOverlapsAnEyeInsideAndAMeshBeyondTheEnvironment) {
    const TempDir dir;
    Scene s = torus_scene(dir);
    EXPECT_EQ(geometry_error(s), "no error");
    s.objects[1].sphere.center = glm::dvec3(1.1, 0.0, 0.0);  // 0.1 from the tube's outer wall
    EXPECT_EQ(geometry_error(s), "s.json: objects[1]: overlaps objects[0]");
    s.objects[1].sphere.center = glm::dvec3(0.0, 0.0, 0.0);   // in the hole, 0.4 from the tube: fits
    s.objects[1].sphere.radius = 0.35;
    EXPECT_EQ(geometry_error(s), "no error");
    s.objects[1].sphere.center = glm::dvec3(0.7, 0.0, 0.0);   // inside the tube
    s.objects[1].sphere.radius = 0.1;
    EXPECT_EQ(geometry_error(s), "s.json: objects[1]: lies inside objects[0]");
    s = torus_scene(dir);
    s.camera.eye = glm::dvec3(0.7, 0.0, 0.0);
    EXPECT_EQ(geometry_error(s), "s.json: camera.eye: is inside objects[0] (torus.obj)");
    s = torus_scene(dir);
    s.objects.push_back(s.objects[0]);
    s.objects[2].mesh.transform.translate = glm::dvec3(0.0, 0.5, 0.0);
    EXPECT_NE(geometry_error(s).find("objects[2]: is a mesh whose bounding box overlaps"), std::string::npos);
    s = torus_scene(dir);
    s.environment.distance = 0.9;
    s.camera.eye = glm::dvec3(0.0, 0.0, 0.0);
    s.objects.pop_back();
    EXPECT_NE(geometry_error(s).find("objects[0]: must lie inside the environment's sphere"), std::string::npos) << geometry_error(s);
}


// The eye's gap to a mesh is the distance to its nearest triangle, not its bounding sphere's: from
// inside the torus's bounding sphere (radius 1.45) the gap is the tube's, sqrt((0.6 - 0.7)^2 + 1^2)
// - 0.3 = 0.705 from the eye at radius 0.6, height 1. The triangles depart from the true surface by
// at most their sagitta, 0.3 (1 - cos(pi/64)) + 1.0 (1 - cos(pi/128)) = 6.6e-4 (inside it where it
// is convex, outside where it is saddle-shaped, as at the tube's top towards the hole): the gap is
// the true one within that.
TEST(ObjectBounds, AMeshsEyeGapIsTheDistanceToItsNearestTriangle) {
    Scene s;
    s.objects.front().shape = ShapeKind::mesh;
    const std::vector<TriangleMesh> meshes{torus_mesh(0.7, 0.3, 128, 64)};
    const glm::dvec3 eye{0.0, 1.0, 0.6};
    const ObjectBounds b = object_bounds(s, &meshes, eye).front();
    ASSERT_TRUE(b.known);
    constexpr double kSagitta = 6.6e-4;
    EXPECT_NEAR(b.eye_gap, std::sqrt(0.01 + 1.0) - 0.3, kSagitta);
    EXPECT_NEAR(b.size, std::sqrt(1.0 + 0.09 + 1.0), 1e-9);  // the box's half-diagonal
    // The farthest point: the far side of the tube, its centre circle's point (0, 0, -0.7) plus the
    // tube's radius, sqrt(1 + 1.3^2) + 0.3 from the eye; a vertex reaches it within the sagitta.
    const double farthest = std::sqrt(1.0 + 1.3 * 1.3) + 0.3;
    EXPECT_LE(b.eye_reach, farthest + 1e-12);
    EXPECT_GE(b.eye_reach, farthest - kSagitta);
    const DepthPlanes planes = depth_planes({b}, 40.0, 1.0);
    EXPECT_DOUBLE_EQ(planes.near_plane, near_plane_factor(40.0, 1.0) * b.eye_gap);
    EXPECT_DOUBLE_EQ(planes.far_plane, 2.0 * b.eye_reach);
}

// near_plane_factor's angle is the camera's own: a point at distance g along the ray through an
// image corner has view depth g cos(theta), and the factor is kNearFraction cos(theta), so the near
// plane lies at exactly kNearFraction of the nearest depth a visible point at distance g can have;
// the ray through the image centre has the whole g.
TEST(DepthPlanes, TheNearPlaneIsAFractionOfTheLeastViewDepthOfAVisiblePointAtTheGap) {
    for (const auto& [fov, width, height] : {std::tuple{40.0, 64, 64}, std::tuple{90.0, 128, 64}, std::tuple{150.0, 32, 96}}) {
        CameraSettings settings;
        settings.fov_y = fov;
        settings.width = width;
        settings.height = height;
        const Camera camera(settings);
        const double g = 0.37, factor = near_plane_factor(fov, static_cast<double>(width) / height);
        const auto view_depth = [&](double x, double y) {
            const Ray r = camera.ray(x, y);
            return -(camera.view() * glm::dvec4(r.origin + g * r.direction, 1.0)).z;
        };
        for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{double(width), 0.0}, std::pair{0.0, double(height)}})
            EXPECT_NEAR(kNearFraction * view_depth(x, y), factor * g, 1e-12) << fov << " " << x << " " << y;
        EXPECT_NEAR(view_depth(0.5 * width, 0.5 * height), g, 1e-12);
    }
}

}  // namespace
}  // namespace glassbench
