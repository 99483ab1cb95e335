// Fuzz target: NormalMap::from_image on arbitrary bytes (EXR, PNG or HDR by magic bytes). A map
// that loads must hold only unit normals with z > 0.
#include <cmath>

#include <glm/geometric.hpp>

#include "fuzz_support.h"
#include "glassbench/scene/normal_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace glassbench;
    const std::string path = fuzz::write_input(data, size, fuzz::image_extension(data, size));
    fuzz::expect_clean_error([&] {
        const NormalMap map = NormalMap::from_image(path);
        for (int j = 0; j < map.height(); ++j)
            for (int i = 0; i < map.width(); ++i) {
                const glm::vec3 m = map.texel(i, j);
                if (!(m.z > 0.0f) || std::abs(glm::length(m) - 1.0f) > 1e-5f)
                    fuzz::finding("normal map texel is not a unit normal with z > 0", path);
            }
    });
    return 0;
}
