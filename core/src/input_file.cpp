#include "glassbench/core/input_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "glassbench/core/error.h"

namespace glassbench {

namespace {

const char* file_type(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// Opened without waiting (O_NONBLOCK: opening a FIFO for reading would wait for a writer), then
// refused unless regular.
int open_regular(const std::string& path, const std::string& kind, std::uint64_t& size) {
    const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT) throw InputError(path + ": file does not exist");
        throw InputError(path + ": cannot open for reading: " + std::strerror(errno));
    }
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        const bool known = fstat(fd, &st) == 0;
        close(fd);
        throw InputError(path + ": is " + (known ? file_type(st.st_mode) : "unreadable") + ", not " + kind);
    }
    if (st.st_size == 0) {
        close(fd);
        throw InputError(path + ": file is empty");
    }
    size = static_cast<std::uint64_t>(st.st_size);
    return fd;
}

}  // namespace

std::uint64_t check_input_file(const std::string& path, const std::string& kind) {
    std::uint64_t size = 0;
    close(open_regular(path, kind, size));
    return size;
}

std::string read_input_file(const std::string& path, const std::string& kind, std::uint64_t max_bytes) {
    std::uint64_t size = 0;
    const int fd = open_regular(path, kind, size);
    if (size > max_bytes) {
        close(fd);
        throw InputError(path + ": file of " + std::to_string(size) + " bytes exceeds the limit of " +
                         std::to_string(max_bytes) + " bytes");
    }
    std::string bytes(static_cast<std::size_t>(size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            close(fd);
            throw InputError(path + ": cannot read: " + std::strerror(err));
        }
        if (n == 0) break;  // the file shrank while being read
        done += static_cast<std::size_t>(n);
    }
    close(fd);
    bytes.resize(done);
    return bytes;
}

std::string read_standard_input(const std::string& kind, std::uint64_t max_bytes) {
    if (isatty(STDIN_FILENO)) throw InputError("-: standard input is a terminal; pipe or redirect " + kind + " into it");
    std::string bytes;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw InputError(std::string("-: cannot read standard input: ") + std::strerror(errno));
        if (n == 0) break;
        bytes.append(buffer, static_cast<std::size_t>(n));
        if (bytes.size() > max_bytes)
            throw InputError("-: standard input exceeds the limit of " + std::to_string(max_bytes) + " bytes");
    }
    if (bytes.empty()) throw InputError("-: standard input is empty, not " + kind);
    return bytes;
}

std::uint64_t hash_input_file(const std::string& path, const std::string& kind) {
    std::uint64_t size = 0;
    const int fd = open_regular(path, kind, size);
    std::uint64_t h = 1469598103934665603ull;
    unsigned char buffer[1 << 16];
    for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            close(fd);
            throw InputError(path + ": cannot read: " + std::strerror(err));
        }
        for (ssize_t i = 0; i < n; ++i) h = (h ^ buffer[i]) * 1099511628211ull;
    }
    close(fd);
    return h;
}

}  // namespace glassbench
