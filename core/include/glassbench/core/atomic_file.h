// Output files, one writer for every command: a command stages its outputs in hidden temporary
// files and commits them together, so a failed run leaves none of them (and every previous version
// intact). A path that is a symbolic link is written at the link's target (the link stays); a special
// file (terminal, pipe, FIFO, /dev/null, /dev/stdout) is written through, never replaced; the path
// "-" is standard output, written through in the same way. Temporary
// files are removed on SIGTERM, SIGINT, SIGHUP and SIGPIPE, and a killed run's leftovers are removed
// by the next write of the same host into the same directory. Rules in docs/cli.md ("Outputs"). Depends on the
// standard library only.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace glassbench {

// True for "-", the output path that means standard output (a file named "-" is "./-"). Commands
// print their usual stdout lines on stderr when an output takes stdout, so it holds only that output.
bool is_standard_output(const std::string& path);

// Throws OutputError if `path` cannot be an output: empty, a directory, a block device, a FIFO no
// one reads, or (for a file to be created) a directory that does not exist or is not writable.
// Call for every output before doing expensive work.
void check_output_path(const std::string& path);

// Throws OutputError if an output is the same file as one of the inputs (after links), so that no
// run overwrites what it reads (compare --json REF).
void check_outputs_are_not_inputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

// The part of a temporary's name that says where its process id counts: this host's name (only
// [A-Za-z0-9._-], at most 48 characters, a hash standing in for the rest) and its PID namespace.
// Stale temporaries are judged only when their name carries this tag (docs/cli.md, "Outputs");
// empty when the host name cannot be read, and then none are judged.
const std::string& temporary_host_tag();
// The name ".glassbench-HOST-PID-N.tmp" of this host's temporary number `counter` of process `pid`.
std::string temporary_name(long pid, unsigned counter);

// A hidden temporary file (a short name, whatever the length of `beside`'s name) in the directory of
// `beside`, or in the system's temporary directory if `beside` is empty. It is created empty, removed
// by the destructor unless released, and removed by the signal handlers above.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& beside = "");
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::string& path() const { return m_path; }
    // The file is no longer removed by this object or the signal handlers (it has been renamed).
    void release();

private:
    std::string m_path;
    int m_slot = -1;
};

// The outputs of one command. Each add() checks the path and hands out the temporary its bytes
// go to; commit() moves every temporary into place; outputs not committed are removed.
class OutputBatch {
public:
    OutputBatch();
    ~OutputBatch();
    OutputBatch(const OutputBatch&) = delete;
    OutputBatch& operator=(const OutputBatch&) = delete;

    // The temporary file to write `path`'s bytes to.
    std::string add(const std::string& path);
    // Stages `text` as the bytes of `path`; returns the temporary holding them.
    std::string add_text(const std::string& path, const std::string& text);
    // Renames the temporaries of files onto their targets and copies the others' bytes into their
    // special files. Throws OutputError naming the output that failed.
    void commit();

private:
    struct Staged;
    std::vector<std::unique_ptr<Staged>> m_staged;
};

// A directory a run creates for its outputs: made (with missing parents) by the constructor and,
// unless keep() is called once the run succeeded, removed with everything in it by the destructor,
// so a failed run leaves no empty or half-filled directory. A directory that already existed is
// left alone.
class CreatedDirectory {
public:
    explicit CreatedDirectory(const std::string& path);
    ~CreatedDirectory();
    CreatedDirectory(const CreatedDirectory&) = delete;
    CreatedDirectory& operator=(const CreatedDirectory&) = delete;
    void keep() { m_created.clear(); }

private:
    std::string m_created;  // the topmost directory this object created, or empty
};

// Throws OutputError unless `dir` can hold a command's outputs: an existing writable directory, or
// a missing one whose nearest existing ancestor is a writable directory (CreatedDirectory makes it).
// Call before any work, like check_output_path.
void check_output_directory(const std::string& dir);

// Writes a text file atomically.
void write_text_file(const std::string& path, const std::string& text);

// The bytes of an output that is appended to: a regular file's (after links), or empty for a file
// not there yet and for a special file (which is written through, never read).
std::string existing_output_text(const std::string& path);

}  // namespace glassbench
