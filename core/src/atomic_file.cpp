#include "glassbench/core/atomic_file.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include "glassbench/core/error.h"

namespace fs = std::filesystem;

namespace glassbench {

void check_output_path(const std::string& path) {
    if (path.empty()) throw OutputError("output path is empty");
    const fs::path p(path);
    std::error_code ec;
    if (fs::is_directory(p, ec)) throw OutputError(path + ": is a directory, not a file");
    fs::path dir = p.parent_path();
    if (dir.empty()) dir = ".";
    if (!fs::exists(dir, ec)) throw OutputError(path + ": directory " + dir.string() + " does not exist");
    if (!fs::is_directory(dir, ec)) throw OutputError(path + ": " + dir.string() + " is not a directory");
    if (access(dir.c_str(), W_OK) != 0) throw OutputError(path + ": directory " + dir.string() + " is not writable");
}

std::string temporary_path_for(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const fs::path p(path);
    const std::string name = "." + p.stem().string() + ".tmp" + std::to_string(getpid()) + "-" +
                             std::to_string(counter++) + p.extension().string();
    return (p.parent_path() / name).string();
}

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    check_output_path(path);
    const std::string tmp = temporary_path_for(path);
    try {
        write(tmp);
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw OutputError(path + ": cannot rename temporary file into place: " + ec.message());
    }
}

void write_text_file(const std::string& path, const std::string& text) {
    write_atomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw OutputError(path + ": cannot open for writing");
        out << text;
        out.close();
        if (!out) throw OutputError(path + ": write failed");
    });
}

}  // namespace glassbench
