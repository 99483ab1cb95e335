// The output writer seen from the command line: special files are written through and survive
// (CI runs as root, where replacing /dev/null would succeed), links keep pointing where they did
// and their targets get the bytes, a FIFO without a reader fails instead of blocking.
#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "glassbench/core/image.h"
#include "run_binary.h"

using namespace glassbench;
using namespace glassbench::test;
namespace fs = std::filesystem;

namespace {

// Two 4x4 RGB images that differ, so compare has something to report.
std::pair<std::string, std::string> image_pair(const std::string& dir) {
    Image a(4, 4, {"R", "G", "B"}), b(4, 4, {"R", "G", "B"});
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        a.pixels[i] = 0.25f;
        b.pixels[i] = 0.5f;
    }
    write_exr(dir + "/a.exr", a);
    write_exr(dir + "/b.exr", b);
    return {dir + "/a.exr", dir + "/b.exr"};
}

}  // namespace

TEST(OutputCli, DevNullStaysACharacterDevice) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    const RunResult r = run_glassbench({"compare", a, b, "--json", "/dev/null"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    struct stat st {};
    ASSERT_EQ(stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced by a regular file";
    fs::remove_all(dir);
}

TEST(OutputCli, DevStdoutReceivesTheCsv) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    const RunResult r = run_glassbench({"compare", a, b, "--csv", "/dev/stdout"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("reference,test,flip,region", 0), 0u) << r.out;
    // "-" is stdout too, and then stdout holds only the CSV: its header, then one row per region,
    // each naming the two inputs (the table goes to stderr).
    const RunResult dash = run_glassbench({"compare", a, b, "--csv", "-"});
    ASSERT_EQ(dash.exit_code, 0) << dash.err;
    EXPECT_EQ(dash.out.rfind("reference,test,flip,region", 0), 0u) << dash.out;
    std::size_t rows = 0;
    for (std::size_t at = dash.out.find('\n') + 1; at < dash.out.size(); at = dash.out.find('\n', at) + 1, ++rows)
        EXPECT_EQ(dash.out.compare(at, a.size() + b.size() + 2, a + "," + b + ","), 0) << dash.out.substr(at, 80);
    EXPECT_GE(rows, 1u);
    fs::remove_all(dir);
}

TEST(OutputCli, LinkToOwnStdoutIsWrittenThroughAndStaysALink) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    fs::create_symlink("/proc/self/fd/1", dir + "/out.json");
    const RunResult r = run_glassbench({"compare", a, b, "--json", dir + "/out.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"reference\""), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_symlink(dir + "/out.json"));
    fs::remove_all(dir);
}

TEST(OutputCli, LinkToAFileKeepsTheLinkAndReplacesTheTarget) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    fs::create_directories(dir + "/real");
    write_file(dir + "/real/out.json", "old\n");
    fs::create_symlink("real/out.json", dir + "/out.json");
    const RunResult r = run_glassbench({"compare", a, b, "--json", dir + "/out.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir + "/out.json"));
    EXPECT_NE(read_file(dir + "/real/out.json").find("\"reference\""), std::string::npos);
    fs::remove_all(dir);
}

TEST(OutputCli, DanglingLinkCreatesItsTarget) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    fs::create_symlink("made.json", dir + "/out.json");
    const RunResult r = run_glassbench({"compare", a, b, "--json", dir + "/out.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir + "/out.json"));
    EXPECT_NE(read_file(dir + "/made.json").find("\"reference\""), std::string::npos);
    fs::remove_all(dir);
}

// Without a reader, opening a FIFO for writing would wait for ever; the writer fails instead.
TEST(OutputCli, FifoWithoutReaderFailsWithExitCode5) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    ASSERT_EQ(mkfifo((dir + "/rows.csv").c_str(), 0644), 0);
    const RunResult r = run_glassbench({"compare", a, b, "--csv", dir + "/rows.csv"});
    EXPECT_EQ(r.exit_code, 5) << r.err;
    EXPECT_NE(r.err.find("rows.csv: no process is reading this FIFO"), std::string::npos) << r.err;
    struct stat st {};
    ASSERT_EQ(lstat((dir + "/rows.csv").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    fs::remove_all(dir);
}

// A 249-character name is legal (NAME_MAX is 255); the temporary beside it must be too.
TEST(OutputCli, LongFileNameIsWritten) {
    const std::string dir = make_temp_dir("outcli");
    const auto [a, b] = image_pair(dir);
    const std::string name = dir + "/" + std::string(244, 'n') + ".json";
    const RunResult r = run_glassbench({"compare", a, b, "--json", name});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_regular_file(name));
    fs::remove_all(dir);
}

TEST(OutputCli, DashSendsTheJsonToStdoutAndTheTableToStderr) {
    const std::string dir = make_temp_dir("habits");
    const auto [a, b] = image_pair(dir);
    const bool dash_before = fs::exists("-");
    const RunResult r = run_glassbench({"compare", a, b, "--json", "-"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out);  // throws (fails the test) unless stdout is the JSON alone
    EXPECT_TRUE(doc.contains("reference")) << r.out;
    EXPECT_NE(r.err.find("region"), std::string::npos) << "the table moves to stderr:\n" << r.err;
    EXPECT_EQ(fs::exists("-"), dash_before) << "a file named '-' was created";
    fs::remove_all(dir);
}

// With --format naming the encoding an image goes to standard output: stdout holds the file's bytes
// alone (the path line is not printed), they decode to the render, and no file named '-' appears.
TEST(OutputCli, DashWithAFormatSendsTheImageToStdout) {
    const std::string dir = make_temp_dir("image_stdout");
    write_file(dir + "/scene.json", R"({"camera": {"width": 8, "height": 8}, "environment": {"procedural": "sky", "face_size": 8}})");
    const bool dash_before = fs::exists("-");
    for (const char* format : {"png", "exr"}) {
        const RunResult r = run_glassbench({"raster", "--scene", dir + "/scene.json", "-o", "-", "--format", format});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const std::string path = dir + "/from_stdout." + format;
        write_file(path, r.out);
        const Image image = read_image(path);
        EXPECT_EQ(image.width, 8) << format;
        EXPECT_EQ(image.height, 8) << format;
    }
    EXPECT_EQ(fs::exists("-"), dash_before) << "a file named '-' was created";
    fs::remove_all(dir);
}
