#include "glassbench/scene/mesh_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

namespace {

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Vertices joined by exact position: the topology of the solid, whatever normals or texture
// coordinates split them in the file.
struct PositionKey {
    std::array<std::uint64_t, 3> bits;
    bool operator==(const PositionKey& o) const { return bits == o.bits; }
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        return std::hash<std::uint64_t>()(k.bits[0] * 0x9e3779b97f4a7c15ull ^ k.bits[1] * 0xbf58476d1ce4e5b9ull ^ k.bits[2]);
    }
};
PositionKey key_of(const glm::dvec3& p) {
    PositionKey k{};
    for (int c = 0; c < 3; ++c) {
        const double v = p[c] == 0.0 ? 0.0 : p[c];  // -0 and +0 are one position
        std::memcpy(&k.bits[static_cast<std::size_t>(c)], &v, sizeof v);
    }
    return k;
}

// Position class of every vertex.
std::vector<unsigned> position_classes(const TriangleMesh& mesh, std::size_t& count) {
    std::unordered_map<PositionKey, unsigned, PositionHash> ids;
    ids.reserve(mesh.positions.size());
    std::vector<unsigned> cls(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        cls[v] = ids.emplace(key_of(mesh.positions[v]), static_cast<unsigned>(ids.size())).first->second;
    count = ids.size();
    return cls;
}

glm::dvec3 triangle_cross(const TriangleMesh& m, const std::array<unsigned, 3>& t) {
    return glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
}

void append_scene_meshes(const aiScene& scene, const std::string& path, TriangleMesh& out, bool& all_normals) {
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const auto base = static_cast<unsigned>(out.positions.size());
        all_normals = all_normals && mesh.HasNormals();
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            out.positions.emplace_back(p.x, p.y, p.z);
            if (!finite3(out.positions.back()))
                throw InputError(fmt::format("{}: vertex {} of mesh {} is not finite", path, v, m));
            if (mesh.HasNormals()) out.normals.emplace_back(mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines are not surfaces
            if (out.triangles.size() >= kMaxMeshTriangles)
                throw InputError(fmt::format("{}: more than {} triangles (the mesh size cap)", path, kMaxMeshTriangles));
            out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path) {
    const std::uint64_t bytes = check_input_file(path, "a mesh file");
    if (bytes > kMaxMeshFileBytes)
        throw InputError(fmt::format("{}: {} bytes exceeds the mesh file cap of {} bytes", path, bytes, kMaxMeshFileBytes));
    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Triangulate polygons, apply glTF/OBJ node transforms, drop points and lines, join vertices
    // equal in every attribute; assimp's own validation rejects inconsistent files.
    const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType |
                           aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
        throw InputError(fmt::format("{}: cannot read the mesh: {}", path, importer.GetErrorString()));
    TriangleMesh mesh;
    bool all_normals = true;
    append_scene_meshes(*scene, path, mesh, all_normals);
    if (mesh.triangles.empty()) throw InputError(path + ": holds no triangles");
    if (!all_normals) mesh.normals.clear();
    for (const glm::dvec3& n : mesh.normals)
        if (!finite3(n) || glm::length(n) == 0.0) {
            mesh.normals.clear();  // unusable normals are derived like missing ones
            break;
        }
    return mesh;
}

double enclosed_volume(const TriangleMesh& m) {
    double six_v = 0.0;
    for (const auto& t : m.triangles) six_v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]]));
    return six_v / 6.0;
}

void check_closed_mesh(const TriangleMesh& mesh, const std::string& where) {
    std::size_t classes = 0;
    const std::vector<unsigned> cls = position_classes(mesh, classes);
    std::size_t degenerate = 0;
    // Per undirected edge: how often it is run from its smaller class id to its larger, and back.
    std::unordered_map<std::uint64_t, std::array<unsigned, 2>> edges;
    edges.reserve(3 * mesh.triangles.size() / 2);
    for (const auto& t : mesh.triangles) {
        const unsigned a = cls[t[0]], b = cls[t[1]], c = cls[t[2]];
        if (a == b || b == c || a == c || glm::length(triangle_cross(mesh, t)) == 0.0) {
            ++degenerate;
            continue;
        }
        for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
            const std::uint64_t key = (std::uint64_t{std::min(u, v)} << 32) | std::max(u, v);
            ++edges[key][u < v ? 0 : 1];
        }
    }
    if (degenerate > 0) throw InputError(fmt::format("{}: {} degenerate triangle(s) (zero area or a repeated vertex)", where, degenerate));
    std::size_t open = 0, non_manifold = 0, flipped = 0;
    for (const auto& [key, runs] : edges) {
        const unsigned uses = runs[0] + runs[1];
        if (uses == 1) ++open;
        else if (uses > 2) ++non_manifold;
        else if (runs[0] != 1) ++flipped;
    }
    if (open > 0) throw InputError(fmt::format("{}: {} open edge(s) (used by one triangle): a refractive mesh must be closed", where, open));
    if (non_manifold > 0) throw InputError(fmt::format("{}: {} non-manifold edge(s) (shared by more than two triangles)", where, non_manifold));
    if (flipped > 0)
        throw InputError(fmt::format("{}: {} edge(s) run the same way by both triangles: the winding is inconsistent", where, flipped));
    if (!(std::abs(enclosed_volume(mesh)) > 0.0)) throw InputError(where + ": encloses no volume");
}

namespace {

glm::dmat4 object_to_world(const MeshTransform& t) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), t.translate);
    m = glm::rotate(m, glm::radians(t.rotate_deg.z), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(t.rotate_deg.y), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(t.rotate_deg.x), glm::dvec3(1, 0, 0));
    return glm::scale(m, t.scale);
}

// Angle-weighted vertex normals over the faces around each position (one normal per position).
TriangleMesh smooth_by_position(const TriangleMesh& m) {
    std::size_t classes = 0;
    const std::vector<unsigned> cls = position_classes(m, classes);
    TriangleMesh out;
    out.positions.resize(classes);
    out.normals.assign(classes, glm::dvec3(0.0));
    for (std::size_t v = 0; v < m.positions.size(); ++v) out.positions[cls[v]] = m.positions[v];
    for (const auto& t : m.triangles) {
        const std::array<unsigned, 3> c{cls[t[0]], cls[t[1]], cls[t[2]]};
        const glm::dvec3 n = glm::normalize(triangle_cross(m, t));
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 e1 = glm::normalize(m.positions[t[(k + 1) % 3]] - m.positions[t[k]]);
            const glm::dvec3 e2 = glm::normalize(m.positions[t[(k + 2) % 3]] - m.positions[t[k]]);
            out.normals[c[k]] += std::acos(std::clamp(glm::dot(e1, e2), -1.0, 1.0)) * n;
        }
        out.triangles.push_back(c);
    }
    for (glm::dvec3& n : out.normals) n = glm::normalize(n);
    return out;
}

TriangleMesh flat(const TriangleMesh& m) {
    TriangleMesh out;
    for (const auto& t : m.triangles) {
        const glm::dvec3 n = glm::normalize(triangle_cross(m, t));
        const auto base = static_cast<unsigned>(out.positions.size());
        for (int k = 0; k < 3; ++k) out.positions.push_back(m.positions[t[k]]), out.normals.push_back(n);
        out.triangles.push_back({base, base + 1, base + 2});
    }
    return out;
}

}  // namespace

TriangleMesh place_mesh(const TriangleMesh& file_mesh, const MeshSettings& settings) {
    const glm::dmat4 m = object_to_world(settings.transform);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(m)));
    TriangleMesh w = file_mesh;
    for (glm::dvec3& p : w.positions) p = glm::dvec3(m * glm::dvec4(p, 1.0));
    for (glm::dvec3& n : w.normals) n = glm::normalize(normal_matrix * n);
    if (enclosed_volume(w) < 0.0)  // wound inward in the file: turn every triangle over
        for (auto& t : w.triangles) std::swap(t[1], t[2]);
    if (settings.normals == MeshNormals::flat) return flat(w);
    if (w.normals.empty()) return smooth_by_position(w);
    // The file's normals point the way its faces do, outward or not: follow the outward faces.
    double agreement = 0.0;
    for (const auto& t : w.triangles) agreement += glm::dot(w.normals[t[0]] + w.normals[t[1]] + w.normals[t[2]], triangle_cross(w, t));
    if (agreement < 0.0)
        for (glm::dvec3& n : w.normals) n = -n;
    return w;
}

TriangleMesh load_object_mesh(const Scene& scene, std::size_t i) {
    const MeshSettings& settings = scene.objects.at(i).mesh;
    const std::string path = resolve_path(scene, settings.file);
    const TriangleMesh file_mesh = read_mesh_file(path);
    check_closed_mesh(file_mesh, path);
    return place_mesh(file_mesh, settings);
}

bool inside_mesh(const TriangleMesh& mesh, const glm::dvec3& point) {
    // A direction along no axis or diagonal, so that rays from grid-aligned points rarely graze an edge.
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.5773502691896258, 0.6180339887498949, 0.5306246859952543));
    int crossings = 0;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 &p0 = mesh.positions[t[0]], e1 = mesh.positions[t[1]] - p0, e2 = mesh.positions[t[2]] - p0;
        const glm::dvec3 pv = glm::cross(d, e2);
        const double det = glm::dot(e1, pv);
        if (det == 0.0) continue;
        const glm::dvec3 tv = point - p0, qv = glm::cross(tv, e1);
        const double u = glm::dot(tv, pv) / det, v = glm::dot(d, qv) / det, s = glm::dot(e2, qv) / det;
        crossings += u >= 0.0 && v >= 0.0 && u + v <= 1.0 && s > 0.0 ? 1 : 0;
    }
    return crossings % 2 == 1;
}

namespace {

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 2005, §5.1.5).
glm::dvec3 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
    bool overlaps(const Box& o) const {
        return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z && o.lo.z <= hi.z;
    }
    bool holds(const glm::dvec3& p) const {
        return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
    }
};

Box bounds(const ObjectSettings& o, const TriangleMesh& m) {
    if (o.shape == ShapeKind::sphere) return Box{o.sphere.center - o.sphere.radius, o.sphere.center + o.sphere.radius};
    const MeshBounds b = mesh_bounds(m);
    return Box{b.lo, b.hi};
}

void check_pair(const Scene& s, const std::vector<TriangleMesh>& meshes, const std::vector<Box>& boxes, std::size_t i, std::size_t j) {
    const ObjectSettings &a = s.objects[i], &b = s.objects[j];
    if (a.shape == ShapeKind::sphere && b.shape == ShapeKind::sphere) return;  // validate_scene's
    if (!boxes[i].overlaps(boxes[j])) return;
    const auto fail = [&](const std::string& why) { throw InputError(fmt::format("{}: objects[{}]: {} objects[{}]", s.source, j, why, i)); };
    if (a.shape == ShapeKind::mesh && b.shape == ShapeKind::mesh)
        fail("is a mesh whose bounding box overlaps that of (meshes are kept apart by their boxes)");
    const std::size_t sphere = a.shape == ShapeKind::sphere ? i : j, mesh = sphere == i ? j : i;
    const SphereSettings& ball = s.objects[sphere].sphere;
    if (distance_to_mesh(meshes[mesh], ball.center) <= ball.radius * (1.0 + 1e-9)) fail("overlaps");
    if (inside_mesh(meshes[mesh], ball.center)) fail(sphere == j ? "lies inside" : "encloses");
}

// validate.h's precision limits again, now with every mesh's bounds (its box, the eye's distance
// to its triangles) and its triangle count.
void check_mesh_precision(const Scene& s, const std::vector<TriangleMesh>& meshes) {
    long long triangles = 0;
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        if (s.objects[i].shape == ShapeKind::mesh) triangles += static_cast<long long>(meshes[i].triangles.size());
    check_precision(s, object_bounds(s, &meshes, orbited_eye(s.camera)), triangles);
}

}  // namespace

void check_scene_geometry(const Scene& s, const std::vector<TriangleMesh>& meshes) {
    if (meshes.size() != s.objects.size()) throw Error("check_scene_geometry: one mesh slot per object is needed");
    std::vector<Box> boxes;
    for (std::size_t i = 0; i < s.objects.size(); ++i) boxes.push_back(bounds(s.objects[i], meshes[i]));
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        for (std::size_t j = i + 1; j < s.objects.size(); ++j) check_pair(s, meshes, boxes, i, j);
    const glm::dvec3 eye = orbited_eye(s.camera);
    const EnvironmentSettings& e = s.environment;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        if (s.objects[i].shape != ShapeKind::mesh) continue;
        if (boxes[i].holds(eye) && inside_mesh(meshes[i], eye))
            throw InputError(fmt::format("{}: camera.eye: is inside objects[{}] ({})", s.source, i, s.objects[i].mesh.file));
        if (!e.finite()) continue;
        double reach = 0.0;
        for (const glm::dvec3& p : meshes[i].positions) reach = std::max(reach, glm::length(p - e.center));
        if (!(reach < e.distance))
            throw InputError(fmt::format("{}: objects[{}]: must lie inside the environment's sphere (reaches {} from its centre, radius {})",
                                         s.source, i, reach, e.distance));
    }
    check_mesh_precision(s, meshes);
}

double distance_to_mesh(const TriangleMesh& m, const glm::dvec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : m.triangles)
        best = std::min(best, glm::length(p - closest_on_triangle(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]])));
    return best;
}

std::vector<ObjectBounds> object_bounds(const Scene& s, const std::vector<TriangleMesh>* meshes, const glm::dvec3& eye) {
    std::vector<ObjectBounds> all(s.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const ObjectSettings& o = s.objects[i];
        if (o.shape == ShapeKind::sphere) {
            const SphereSettings& ball = o.sphere;
            const glm::dvec3 reach = glm::abs(ball.center) + ball.radius;
            const double d = glm::length(eye - ball.center);
            all[i] = ObjectBounds{true, std::max({reach.x, reach.y, reach.z}), ball.radius, d - ball.radius, d + ball.radius};
            continue;
        }
        if (!meshes || meshes->size() <= i || (*meshes)[i].triangles.empty()) continue;  // not loaded yet
        const TriangleMesh& m = (*meshes)[i];
        const MeshBounds box = mesh_bounds(m);
        const glm::dvec3 reach = glm::max(glm::abs(box.lo), glm::abs(box.hi));
        double farthest = 0.0;
        for (const glm::dvec3& p : m.positions) farthest = std::max(farthest, glm::length(p - eye));
        all[i] = ObjectBounds{true, std::max({reach.x, reach.y, reach.z}), glm::length(box.half_extent()), distance_to_mesh(m, eye), farthest};
    }
    return all;
}

}  // namespace glassbench
