// Replays one fuzz target's corpus (tests/fuzz/corpus/<target>/: seeds and every crash ever found)
// through the target in the default test suite, so CI checks the findings stay fixed without clang.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::string> corpus_files() {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(GLASSBENCH_FUZZ_CORPUS))
        if (e.is_regular_file()) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    std::replace_if(name.begin(), name.end(), [](unsigned char c) { return !std::isalnum(c); }, '_');
    return name;
}

class Corpus : public testing::TestWithParam<std::string> {};

// The target aborts on a finding, which fails this test as a crash.
TEST_P(Corpus, InputIsHandledWithoutAFinding) {
    std::ifstream in(std::string(GLASSBENCH_FUZZ_CORPUS) + "/" + GetParam(), std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
}

INSTANTIATE_TEST_SUITE_P(Replay, Corpus, testing::ValuesIn(corpus_files()), test_name);

}  // namespace
