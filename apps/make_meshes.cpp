// Writes the generated meshes of assets/meshes (docs/scene-format.md, "Shipped meshes"): the torus
// and the trefoil-knot tube of triangle_mesh.h as OBJ files. tests/scene/mesh_file_test.cpp checks
// that the shipped files are what this writes. Usage: make_meshes DIR
#include <cstdio>
#include <string>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/scene/triangle_mesh.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_meshes DIR\n");
        return 3;
    }
    try {
        const std::string dir = argv[1];
        for (const auto& [name, mesh] : glassbench::shipped_meshes()) glassbench::write_text_file(dir + "/" + name + ".obj", glassbench::obj_text(mesh));
    } catch (const glassbench::Error& e) {
        std::fprintf(stderr, "make_meshes: error: %s\n", e.what());
        return static_cast<int>(e.code());
    }
    return 0;
}
