// Fuzz target: scene files (load_scene = read_json_file + parse_scene) on arbitrary bytes. A scene
// that loads must also survive the round trip parse_scene(scene_to_json(scene)) unchanged in JSON.
#include "fuzz_support.h"
#include "glassbench/scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace glassbench;
    const std::string path = fuzz::write_input(data, size, ".json");
    fuzz::expect_clean_error([&] {
        const Scene scene = load_scene(path);
        const nlohmann::json once = scene_to_json(scene);
        try {
            if (scene_to_json(parse_scene(once, "<round trip>", scene.base_dir)) != once)
                fuzz::finding("scene_to_json/parse_scene round trip changed the scene", once.dump());
        } catch (const Error& e) {
            fuzz::finding("a loaded scene does not parse again after scene_to_json", e.what());
        }
    });
    return 0;
}
