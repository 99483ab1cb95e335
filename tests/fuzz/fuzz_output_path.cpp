// Fuzz target: the output writer's path handling. The bytes are a path under a scratch directory
// that holds a file, a directory, a FIFO, a link to each, a dangling link and a link loop; the
// writer must either write the path or throw a one-line glassbench::Error, leave no temporary
// behind, and never replace the FIFO or a link.
#include <filesystem>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "fuzz_support.h"
#include "glassbench/core/atomic_file.h"

namespace fs = std::filesystem;

namespace {

const std::string& scratch() {
    static const std::string dir = [] {
        const std::string d = (fs::temp_directory_path() / ("glassbench-fuzz-out-" + std::to_string(getpid()))).string();
        fs::remove_all(d);
        fs::create_directories(d + "/sub");
        mkfifo((d + "/fifo").c_str(), 0644);
        fs::create_symlink("sub", d + "/to_sub");
        fs::create_symlink("fifo", d + "/to_fifo");
        fs::create_symlink("missing/x", d + "/dangling");
        fs::create_symlink("loop_b", d + "/loop_a");
        fs::create_symlink("loop_a", d + "/loop_b");
        return d;
    }();
    return dir;
}

void check_invariants(const std::string& dir) {
    struct stat st {};
    if (lstat((dir + "/fifo").c_str(), &st) != 0 || !S_ISFIFO(st.st_mode)) glassbench::fuzz::finding("the FIFO was replaced", dir);
    for (const char* link : {"to_sub", "to_fifo", "dangling", "loop_a", "loop_b"})
        if (!fs::is_symlink(dir + "/" + link)) glassbench::fuzz::finding("a link was replaced", link);
    for (const auto& e : fs::recursive_directory_iterator(dir, fs::directory_options::none))
        if (e.path().filename().string().rfind(".glassbench-", 0) == 0)
            glassbench::fuzz::finding("a temporary file was left behind", e.path().string());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& dir = scratch();
    const std::string name(reinterpret_cast<const char*>(data), size);
    if (name.find("..") != std::string::npos || name.find('\0') != std::string::npos) return 0;  // stays inside the scratch directory
    glassbench::fuzz::expect_clean_error([&] { glassbench::write_text_file(dir + "/" + name, "x\n"); });
    // What was asked for is an output, not a temporary, whatever its name (".glassbench-x" is a
    // name a user may give): it is removed before the check, links and the FIFO never are.
    std::error_code ec;
    const fs::path asked(dir + "/" + name);  // as the writer got it (operator/ would drop dir for "/x")
    if (fs::is_regular_file(fs::symlink_status(asked, ec))) fs::remove(asked, ec);
    check_invariants(dir);
    return 0;
}
