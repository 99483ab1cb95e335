#include "glassbench/core/atomic_file.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "glassbench/core/error.h"

namespace fs = std::filesystem;

namespace glassbench {

namespace {

// Writes `size` bytes to `fd`; throws OutputError "<name>: cannot write: <reason>" (the system's
// reason, such as "No space left on device").
void write_bytes(int fd, const void* data, std::size_t size, const std::string& name) {
    const auto* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw OutputError(name + ": cannot write: " + std::strerror(n < 0 ? errno : ENOSPC));
        p += n;
        size -= static_cast<std::size_t>(n);
    }
}


// ---- Temporaries the signal handlers remove -------------------------------------------------
// A fixed table, so that the handler only reads memory that is never freed and calls unlink(2),
// which is async-signal-safe. state: 0 free, 1 being filled, 2 a live temporary.
constexpr int slot_count = 256;
struct Slot {
    std::atomic<int> state{0};
    char path[PATH_MAX];
};
Slot g_slots[slot_count];

constexpr int cleanup_signals[] = {SIGTERM, SIGINT, SIGHUP, SIGPIPE};

extern "C" void remove_temporaries_and_reraise(int sig) {
    for (auto& slot : g_slots)
        if (slot.state.load() == 2) unlink(slot.path);
    signal(sig, SIG_DFL);
    raise(sig);
}

// Installed once, and only over the default action: a signal the caller ignores (nohup) or
// handles itself stays so.
void install_signal_handlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int sig : cleanup_signals) {
            struct sigaction old {};
            if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
            struct sigaction act {};
            act.sa_handler = remove_temporaries_and_reraise;
            sigemptyset(&act.sa_mask);
            sigaction(sig, &act, nullptr);
        }
    });
}

int register_temporary(const std::string& path) {
    if (path.size() >= PATH_MAX) throw OutputError(path + ": path too long");
    install_signal_handlers();
    for (int i = 0; i < slot_count; ++i) {
        int expected = 0;
        if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
        g_slots[i].state.store(2);
        return i;
    }
    throw Error("more than " + std::to_string(slot_count) + " temporary files at once");
}

// ---- Leftovers of killed runs ----------------------------------------------------------------
// A temporary is named ".glassbench-HOST-PID-N.tmp". A process id names a process only on its own
// host and in its own PID namespace, so on shared storage (a sweep's shards on several nodes) a PID
// alone would let one node remove another node's live temporaries. HOST says where the PID counts:
// the host name and the PID namespace, and only this host's temporaries are judged.
constexpr char temp_prefix[] = ".glassbench-";
constexpr char temp_suffix[] = ".tmp";
// HOST is at most this long, so a temporary's name (prefix, HOST, two decimal numbers and the
// suffix: at most 12 + 48 + 1 + 10 + 1 + 10 + 4 = 86 bytes) stays far below NAME_MAX (255)
// whatever the output's own name.
constexpr std::size_t host_tag_limit = 48;

// The characters a host's part of the name keeps (what RFC 1123 host names hold, and '_').
bool plain_host_char(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

std::uint32_t fnv1a32(const std::string& text) {
    std::uint32_t h = 2166136261u;
    for (const unsigned char c : text) h = (h ^ c) * 16777619u;
    return h;
}

// The host name with only [A-Za-z0-9._-] kept, then "@" and the PID namespace's inode in hex where
// /proc says it. A name that needed changing or is too long becomes its first characters, "~" and
// a hash of the whole, so two hosts never share a tag. Empty if the host name is unknown.
std::string make_host_tag() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "";
    std::string host = name;
    std::string ns;
    char link[64] = {};
    if (const ssize_t n = readlink("/proc/self/ns/pid", link, sizeof link - 1); n > 0) {
        const std::string text(link, static_cast<std::size_t>(n));  // "pid:[4026531836]"
        const auto open = text.find('['), close = text.find(']');
        if (open != std::string::npos && close > open + 1) {
            char* end = nullptr;
            const unsigned long long inode = std::strtoull(text.c_str() + open + 1, &end, 10);
            if (end == text.c_str() + close) ns = fmt::format("@{:x}", inode);
        }
    }
    const bool plain = std::all_of(host.begin(), host.end(), plain_host_char);
    if (plain && host.size() + ns.size() <= host_tag_limit) return host + ns;
    std::string kept = host.substr(0, host_tag_limit - ns.size() - 9);  // 9: "~" and the 8 hex digits of the hash
    std::replace_if(kept.begin(), kept.end(), [](char c) { return !plain_host_char(c); }, '_');
    return fmt::format("{}~{:08x}{}", kept, fnv1a32(host), ns);
}

// The process id in a temporary's name ".glassbench-HOST-PID-N.tmp" when HOST is this host's tag,
// or -1 for any other name (another host's temporary, or not a temporary).
long temporary_owner(const std::string& name) {
    const std::string& host = temporary_host_tag();
    const std::string head = temp_prefix + host + "-";
    if (host.empty() || name.compare(0, head.size(), head) != 0) return -1;
    const char* digits = name.c_str() + head.size();
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end == digits || pid <= 0 || *end != '-') return -1;
    const char* counter = end + 1;
    std::strtoul(counter, &end, 10);
    return end != counter && std::strcmp(end, temp_suffix) == 0 ? pid : -1;
}

// Removes this host's temporaries of processes that no longer exist (killed by SIGKILL, or by a
// power cut); once per directory and process. Other hosts' temporaries stay: their own host's next
// run into the directory judges them.
void remove_stale_temporaries(const std::string& dir) {
    static std::mutex mutex;
    static std::set<std::string> done;
    const std::lock_guard<std::mutex> lock(mutex);
    if (!done.insert(dir).second) return;
    DIR* d = opendir(dir.c_str());
    if (!d) return;
    while (const dirent* e = readdir(d)) {
        const long pid = temporary_owner(e->d_name);
        if (pid > 0 && pid != getpid() && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
            unlinkat(dirfd(d), e->d_name, 0);
    }
    closedir(d);
}

// ---- Where an output's bytes go --------------------------------------------------------------
enum class Kind {
    file,         // a regular file (or none yet): replaced by renaming a temporary onto it
    through,      // a special file: opened and written, never replaced
    own_fd,       // one of this process's descriptors (/dev/stdout, /proc/self/fd/N): written to it
};

struct Target {
    Kind kind = Kind::file;
    std::string path;  // the final target after symbolic links
    int fd = -1;       // Kind::own_fd
    bool via_link = false;  // a symbolic link was followed (messages then name the target's directory)
};

// N for /proc/self/fd/N and /proc/<this pid>/fd/N (where /dev/stdout and /dev/fd/N lead).
int own_fd_number(const std::string& path) {
    for (const std::string& prefix : {std::string("/proc/self/fd/"), "/proc/" + std::to_string(getpid()) + "/fd/"}) {
        if (path.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string n = path.substr(prefix.size());
        if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos) return -1;
        return std::stoi(n);
    }
    return -1;
}

// The path with its directory resolved (so /dev/fd/1 reads /proc/<pid>/fd/1), the name kept.
std::string with_canonical_directory(const std::string& path) {
    const fs::path p(path);
    std::error_code ec;
    const fs::path dir = fs::canonical(p.parent_path().empty() ? fs::path(".") : p.parent_path(), ec);
    return ec || p.filename().empty() ? path : (dir / p.filename()).string();
}

Target resolve(const std::string& given) {
    if (is_standard_output(given)) return {Kind::own_fd, given, STDOUT_FILENO, false};
    std::string p = given;
    for (int hop = 0; hop < 40; ++hop) {
        p = with_canonical_directory(p);
        const bool via_link = hop > 0;
        if (const int n = own_fd_number(p); n >= 0) return {Kind::own_fd, p, n, via_link};
        struct stat st {};
        if (lstat(p.c_str(), &st) != 0) return {Kind::file, p, -1, via_link};
        if (!S_ISLNK(st.st_mode)) {
            if (S_ISDIR(st.st_mode)) throw OutputError(given + ": is a directory, not a file");
            if (S_ISBLK(st.st_mode)) throw OutputError(given + ": is a block device; glassbench does not write to devices of that kind");
            return {S_ISREG(st.st_mode) ? Kind::file : Kind::through, p, -1, via_link};
        }
        std::error_code ec;
        const fs::path link = fs::read_symlink(p, ec);
        if (ec) throw OutputError(given + ": cannot read symbolic link " + p + ": " + ec.message());
        p = link.is_absolute() ? link.string() : (fs::path(p).parent_path() / link).string();
    }
    throw OutputError(given + ": too many levels of symbolic links");
}

void check_target(const std::string& given, const Target& t) {
    if (t.kind == Kind::own_fd) {
        const int flags = fcntl(t.fd, F_GETFL);
        if (flags < 0 || (flags & O_ACCMODE) == O_RDONLY)
            throw OutputError(given + ": file descriptor " + std::to_string(t.fd) + " is not open for writing");
        return;
    }
    if (t.kind == Kind::through) {
        if (access(t.path.c_str(), W_OK) != 0) throw OutputError(given + ": " + t.path + " is not writable");
        return;
    }
    fs::path dir = fs::path(t.via_link ? t.path : given).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw OutputError(given + ": directory " + dir.string() + " does not exist");
    if (!fs::is_directory(dir, ec)) throw OutputError(given + ": " + dir.string() + " is not a directory");
    if (access(dir.c_str(), W_OK) != 0) throw OutputError(given + ": directory " + dir.string() + " is not writable");
}

// Opens a special file for writing without waiting: a FIFO no one reads fails (ENXIO) instead of
// blocking for ever.
int open_through(const std::string& given, const Target& t) {
    if (t.kind == Kind::own_fd) return t.fd;
    const int fd = open(t.path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENXIO) throw OutputError(given + ": no process is reading this FIFO");
        throw OutputError(given + ": cannot open for writing: " + std::strerror(errno));
    }
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
}

void copy_into(const std::string& from, int to, const std::string& given) {
    const int in = open(from.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) throw OutputError(given + ": cannot read back the staged output: " + std::strerror(errno));
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = read(in, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        try {
            write_bytes(to, buffer, static_cast<std::size_t>(n), given);
        } catch (...) {
            close(in);
            throw;
        }
    }
    close(in);
}

}  // namespace

// ---- TemporaryFile ----------------------------------------------------------------------------

const std::string& temporary_host_tag() {
    static const std::string tag = make_host_tag();
    return tag;
}

std::string temporary_name(long pid, unsigned counter) {
    const std::string& host = temporary_host_tag();
    return fmt::format("{}{}-{}-{}{}", temp_prefix, host.empty() ? "unknown" : host, pid, counter, temp_suffix);
}

TemporaryFile::TemporaryFile(const std::string& beside) {
    static std::atomic<unsigned> counter{0};
    fs::path dir = beside.empty() ? fs::temp_directory_path() : fs::path(beside).parent_path();
    if (dir.empty()) dir = ".";
    remove_stale_temporaries(dir.string());
    for (int attempt = 0;; ++attempt) {
        const std::string name = temporary_name(getpid(), counter++);
        m_path = (dir / name).string();
        m_slot = register_temporary(m_path);
        const int fd = open(m_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            close(fd);
            return;
        }
        const int err = errno;
        g_slots[m_slot].state.store(0);
        m_slot = -1;
        if (err != EEXIST || attempt > 100)
            throw OutputError((beside.empty() ? dir.string() : beside) + ": cannot create a temporary file: " + std::strerror(err));
    }
}

TemporaryFile::~TemporaryFile() {
    if (m_slot < 0) return;
    unlink(m_path.c_str());
    g_slots[m_slot].state.store(0);
}

void TemporaryFile::release() {
    if (m_slot >= 0) g_slots[m_slot].state.store(0);
    m_slot = -1;
}

// ---- OutputBatch ------------------------------------------------------------------------------

struct OutputBatch::Staged {
    std::string given;
    Target target;
    TemporaryFile temporary;
    Staged(std::string g, Target t)
        : given(std::move(g)), target(std::move(t)), temporary(target.kind == Kind::file ? target.path : "") {}
};

OutputBatch::OutputBatch() = default;
OutputBatch::~OutputBatch() = default;

std::string OutputBatch::add(const std::string& path) {
    check_output_path(path);
    for (const auto& s : m_staged)
        if (s->given == path) throw OutputError(path + ": given twice as an output");
    m_staged.push_back(std::make_unique<Staged>(path, resolve(path)));
    return m_staged.back()->temporary.path();
}

std::string OutputBatch::add_text(const std::string& path, const std::string& text) {
    const std::string tmp = add(path);
    const int fd = open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
    try {
        write_bytes(fd, text.data(), text.size(), path);
    } catch (...) {
        close(fd);
        throw;
    }
    if (close(fd) != 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
    return tmp;
}

// Special files are opened first (the step that can fail: a FIFO without a reader), then files
// are renamed, then the special files get their bytes.
void OutputBatch::commit() {
    std::vector<int> fds(m_staged.size(), -1);
    const auto close_opened = [&] {
        for (std::size_t i = 0; i < fds.size(); ++i)
            if (fds[i] >= 0 && m_staged[i]->target.kind == Kind::through) close(fds[i]);
    };
    try {
        for (std::size_t i = 0; i < m_staged.size(); ++i)
            if (m_staged[i]->target.kind != Kind::file) fds[i] = open_through(m_staged[i]->given, m_staged[i]->target);
        for (auto& s : m_staged) {
            if (s->target.kind != Kind::file) continue;
            struct stat st {};
            if (stat(s->target.path.c_str(), &st) == 0) chmod(s->temporary.path().c_str(), st.st_mode & 07777);
            if (rename(s->temporary.path().c_str(), s->target.path.c_str()) != 0)
                throw OutputError(s->given + ": cannot move the output into place: " + std::strerror(errno));
            s->temporary.release();
        }
        for (std::size_t i = 0; i < m_staged.size(); ++i)
            if (fds[i] >= 0) copy_into(m_staged[i]->temporary.path(), fds[i], m_staged[i]->given);
    } catch (...) {
        close_opened();
        throw;
    }
    close_opened();
    m_staged.clear();
}

// ---- CreatedDirectory -------------------------------------------------------------------------

CreatedDirectory::CreatedDirectory(const std::string& path) {
    std::error_code ec;
    fs::path top;
    for (fs::path p = fs::absolute(path).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        top = p;
        if (p == p.parent_path()) break;
    }
    fs::create_directories(path, ec);
    if (ec) throw OutputError(path + ": cannot create the directory: " + ec.message());
    m_created = top.string();
}

CreatedDirectory::~CreatedDirectory() {
    if (m_created.empty()) return;
    std::error_code ec;
    fs::remove_all(m_created, ec);
}

// ---- Single outputs ----------------------------------------------------------------------------

bool is_standard_output(const std::string& path) { return path == "-"; }

void check_output_directory(const std::string& dir) {
    if (dir.empty()) throw OutputError("output directory is empty");
    if (is_standard_output(dir)) throw OutputError("-: an output directory cannot be standard output");
    std::error_code ec;
    fs::path p = fs::absolute(dir).lexically_normal();
    while (!fs::exists(p, ec) && p != p.parent_path()) p = p.parent_path();
    if (!fs::is_directory(p, ec)) throw OutputError(dir + ": " + p.string() + " is not a directory");
    if (access(p.c_str(), W_OK) != 0) throw OutputError(dir + ": directory " + p.string() + " is not writable");
}

void check_output_path(const std::string& path) {
    if (path.empty()) throw OutputError("output path is empty");
    check_target(path, resolve(path));
}

void check_outputs_are_not_inputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
    for (const auto& out : outputs)
        for (const auto& in : inputs) {
            std::error_code ec;
            if (!out.empty() && !in.empty() && fs::equivalent(out, in, ec) && !ec)
                throw OutputError(out + ": is also the input " + in + "; refusing to overwrite an input");
        }
}

void write_text_file(const std::string& path, const std::string& text) {
    OutputBatch batch;
    batch.add_text(path, text);
    batch.commit();
}

std::string existing_output_text(const std::string& path) {
    const Target t = resolve(path);
    if (t.kind != Kind::file) return {};
    const int fd = open(t.path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT) return {};
        throw OutputError(path + ": cannot read the existing file: " + std::strerror(errno));
    }
    std::string text;
    char buffer[1 << 16];
    for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            close(fd);
            throw OutputError(path + ": cannot read the existing file: " + std::strerror(errno));
        }
        text.append(buffer, static_cast<std::size_t>(n));
    }
    close(fd);
    return text;
}


}  // namespace glassbench
