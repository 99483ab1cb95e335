// Fuzz target: the strict JSON reader (read_json_file) on arbitrary bytes.
#include "fuzz_support.h"
#include "glassbench/core/json_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = glassbench::fuzz::write_input(data, size, ".json");
    glassbench::fuzz::expect_clean_error([&] { glassbench::read_json_file(path); });
    return 0;
}
