// The output writer and input opener as a library: a batch lands whole or not at all, a write
// failure names the output and the system's reason, a signal removes the temporaries, a killed
// run's leftovers are removed by the next write, and the byte budget refuses before allocating.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/core/memory_budget.h"
#include "run_binary.h"

using namespace glassbench;
using namespace glassbench::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Runs `body` in a child process and returns its wait status.
template <class F>
int in_child(F body) {
    const pid_t pid = fork();
    if (pid == 0) {
        body();
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

// A process id that named a child of this process, which has exited and been reaped.
pid_t dead_pid() {
    const pid_t dead = fork();
    if (dead == 0) _exit(0);
    waitpid(dead, nullptr, 0);
    return dead;
}

}  // namespace

// RLIMIT_FSIZE stands in for a full disk: the second output's write fails (EFBIG) after the first
// was staged, so neither may appear.
TEST(OutputWriter, FailedSecondOutputLeavesNeither) {
    const std::string dir = make_temp_dir("writer");
    const int status = in_child([&] {
        signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        setrlimit(RLIMIT_FSIZE, &limit);
        try {
            OutputBatch batch;
            batch.add_text(dir + "/small.txt", "fits\n");
            batch.add_text(dir + "/big.txt", std::string(1 << 16, 'x'));
            batch.commit();
        } catch (const OutputError& e) {
            const std::string what = e.what();
            _exit(what.rfind(dir + "/big.txt: cannot write: File too large", 0) == 0 ? 3 : 4);
        }
        _exit(5);
    });
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << "the write must fail naming big.txt and the system's reason";
    EXPECT_EQ(entries(dir), std::vector<std::string>{}) << "no output and no temporary may remain";
    fs::remove_all(dir);
}

TEST(OutputWriter, CommittedBatchReplacesPreviousVersions) {
    const std::string dir = make_temp_dir("writer");
    write_file(dir + "/a.txt", "old a\n");
    OutputBatch batch;
    batch.add_text(dir + "/a.txt", "new a\n");
    batch.add_text(dir + "/b.txt", "new b\n");
    EXPECT_EQ(read_file(dir + "/a.txt"), "old a\n") << "nothing lands before commit";
    batch.commit();
    EXPECT_EQ(read_file(dir + "/a.txt"), "new a\n");
    EXPECT_EQ(read_file(dir + "/b.txt"), "new b\n");
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
    fs::remove_all(dir);
}

// For each of the signals a user or a supervisor sends, the child dies of it (the handler
// re-raises) and its temporary is gone.
TEST(OutputWriter, SignalsRemoveTemporaries) {
    for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
        const std::string dir = make_temp_dir("writer");
        const int status = in_child([&] {
            OutputBatch batch;
            batch.add_text(dir + "/out.txt", "staged\n");
            raise(sig);
        });
        ASSERT_TRUE(WIFSIGNALED(status)) << sig;
        EXPECT_EQ(WTERMSIG(status), sig);
        EXPECT_EQ(entries(dir), std::vector<std::string>{}) << "signal " << sig;
        fs::remove_all(dir);
    }
}

// SIGKILL cannot be caught: the next write into the directory removes what the dead process
// left, and keeps a live process's temporary.
TEST(OutputWriter, StaleTemporariesOfDeadProcessesAreRemoved) {
    const std::string dir = make_temp_dir("writer");
    const std::string stale = temporary_name(dead_pid(), 0);
    const std::string live = temporary_name(1, 0);  // pid 1 always exists
    write_file(dir + "/" + stale, "left by a killed run");
    write_file(dir + "/" + live, "another run's");
    write_text_file(dir + "/out.txt", "x\n");
    EXPECT_EQ(entries(dir), (std::vector<std::string>{live, "out.txt"}));
    fs::remove_all(dir);
}

// On shared storage a process id says nothing about another node's processes: a temporary named
// by another host survives this host's cleanup even with a PID dead here, and so does one without a
// host (it cannot be judged); this host's own, with the same dead PID, is removed.
TEST(OutputWriter, OtherHostsTemporariesAreLeftAlone) {
    ASSERT_FALSE(temporary_host_tag().empty()) << "this host's name must be readable for the cleanup to run";
    const std::string dir = make_temp_dir("writer");
    const pid_t dead = dead_pid();
    const std::string ours = temporary_name(dead, 7);
    const std::string other = ".glassbench-" + temporary_host_tag() + "x-" + std::to_string(dead) + "-7.tmp";
    const std::string node = ".glassbench-node-17@effffffb-" + std::to_string(dead) + "-7.tmp";
    const std::string hostless = ".glassbench-" + std::to_string(dead) + "-7.tmp";
    for (const std::string& name : {ours, other, node, hostless}) write_file(dir + "/" + name, "staged");
    write_text_file(dir + "/out.txt", "x\n");
    std::vector<std::string> expected{other, node, hostless, "out.txt"};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(entries(dir), expected);
    fs::remove_all(dir);
}

// The host's part of the name is bounded and plain, so the temporary's name fits NAME_MAX beside
// any output and cannot be taken for another host's.
TEST(OutputWriter, TemporaryNamesCarryABoundedPlainHostTag) {
    const std::string& tag = temporary_host_tag();
    EXPECT_LE(tag.size(), 48u);
    EXPECT_EQ(tag.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-~@"), std::string::npos) << tag;
    const std::string name = temporary_name(4194304, 4294967295u);  // the largest pid_max and counter
    EXPECT_LE(name.size(), 100u) << name;
    EXPECT_EQ(name.rfind(".glassbench-" + tag + "-4194304-4294967295.tmp", 0), 0u) << name;
}

// 64x64x3 floats are 49152 bytes: a budget of 1 KiB refuses the image before decoding it.
TEST(MemoryBudget, RefusesAnImageLargerThanTheBudgetBeforeReading) {
    const std::string dir = make_temp_dir("writer");
    write_exr(dir + "/img.exr", Image(64, 64, {"R", "G", "B"}));
    setenv("GLASSBENCH_MEMORY_BUDGET", "1K", 1);
    try {
        read_image(dir + "/img.exr");
        ADD_FAILURE() << "read an image over the budget";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("needs 49152 bytes, more than the memory budget of 1024 bytes"),
                  std::string::npos)
            << e.what();
    }
    unsetenv("GLASSBENCH_MEMORY_BUDGET");
    EXPECT_EQ(read_image(dir + "/img.exr").width, 64);
    fs::remove_all(dir);
}

TEST(ErrorMessages, ControlCharactersAndNulAreEscaped) {
    const Error e(std::string("a\nb\0c\x1b", 6));
    EXPECT_EQ(std::string(e.what()), "a\\nb\\0c\\x1b");
}
