// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/output_file.h"

#include "app/cli.h"
#include "app/printable.h"
#include "vm/assembler.h"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sys/stat.h>
#include <unistd.h>

namespace ofs::cli {

namespace fs = std::filesystem;

namespace {

// ---- Temporary files an interrupted run must remove --------------------------------------
// A signal handler may only touch what is async-signal-safe: fixed buffers and unlink().

constexpr int kPendingSlots = 8;
// Every signal whose default action ends the process, but the faults (SIGSEGV, SIGBUS, …,
// which a sanitizer reports) and SIGKILL, which nothing can catch.
constexpr int kCleanupSignals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGPIPE, SIGQUIT,   SIGUSR1, SIGUSR2,
                                   SIGALRM, SIGXCPU, SIGXFSZ, SIGPROF, SIGVTALRM, SIGABRT};

struct PendingTemp {
    char path[PATH_MAX];
    volatile std::sig_atomic_t used;
};
PendingTemp gPending[kPendingSlots];

extern "C" void removePendingTemps(int signal) {
    for (PendingTemp& pending : gPending)
        if (pending.used) ::unlink(pending.path);
    // SA_RESETHAND restored the default action, and the signal is blocked until this handler
    // returns: the process then ends of it, as whoever sent it expects.
    ::raise(signal);
}

void installCleanup() {
    static bool installed = false;
    if (installed) return;
    installed = true;
    struct sigaction action {};
    action.sa_handler = removePendingTemps;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    for (int s : kCleanupSignals)
        sigaddset(&action.sa_mask, s);
    for (int s : kCleanupSignals) {
        struct sigaction old {};
        ::sigaction(s, nullptr, &old);
        // Ignored (nohup) stays ignored; a handler of someone else's stays theirs.
        if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
        ::sigaction(s, &action, nullptr);
    }
}

// Holds the cleanup signals off while a temporary file and its slot change together.
class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        for (int s : kCleanupSignals)
            sigaddset(&set, s);
        ::sigprocmask(SIG_BLOCK, &set, &previous_);
    }
    ~SignalsHeld() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t previous_;
};

int registerTemp(const std::string& path) {
    if (path.size() >= PATH_MAX) return -1;
    for (int i = 0; i < kPendingSlots; ++i) {
        if (gPending[i].used) continue;
        std::memcpy(gPending[i].path, path.c_str(), path.size() + 1);
        gPending[i].used = 1;
        return i;
    }
    return -1;
}

void unregisterTemp(int slot) {
    if (slot >= 0) gPending[slot].used = 0;
}

// ---- Where the bytes of an output go ---------------------------------------------------------

struct Target {
    std::string path;    // the final target of any symlinks
    bool exists = false; // then `status` is its stat()
    bool direct = false; // written in place: no temporary file, no rename
    struct stat status {};
};

bool isSystemPath(const fs::path& path) {
    std::error_code error;
    const std::string absolute = fs::absolute(path, error).lexically_normal().string();
    return absolute.starts_with("/dev/") || absolute.starts_with("/proc/");
}

std::string folderOf(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

// Follows symlinks to the file they finally name (which need not exist yet). Stops at /dev and
// /proc, whose links (/dev/stdout, /proc/self/fd/1) name open files, not places to rename to.
std::optional<Target> resolveTarget(const std::string& path, std::string& error) {
    fs::path current = path;
    for (int hop = 0; hop < 40; ++hop) {
        Target target;
        target.path = current.string();
        if (isSystemPath(current)) {
            target.direct = true;
            target.exists = ::stat(target.path.c_str(), &target.status) == 0;
            return target;
        }
        if (::lstat(target.path.c_str(), &target.status) != 0) {
            if (errno == ENOENT) return target;
            error = std::strerror(errno);
            return std::nullopt;
        }
        if (!S_ISLNK(target.status.st_mode)) {
            target.exists = true;
            target.direct = !S_ISREG(target.status.st_mode);
            return target;
        }
        std::error_code linkError;
        const fs::path link = fs::read_symlink(current, linkError);
        if (linkError) {
            error = linkError.message();
            return std::nullopt;
        }
        current = link.is_absolute() ? link : current.parent_path() / link;
    }
    error = std::strerror(ELOOP);
    return std::nullopt;
}

// Empty when `target` can be written; otherwise why not.
std::string writeProblem(const Target& target) {
    if (target.exists && S_ISDIR(target.status.st_mode)) return "it is a directory";
    if (target.exists && ::access(target.path.c_str(), W_OK) != 0) return std::strerror(errno);
    if (target.exists && target.direct) return {};
    const std::string folder = folderOf(target.path);
    struct stat status {};
    if (::stat(folder.c_str(), &status) != 0)
        return "folder " + folder + ": " + std::strerror(errno);
    if (!S_ISDIR(status.st_mode)) return folder + " is not a folder";
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        return "folder " + folder + ": " + std::strerror(errno);
    return {};
}

// The same file: by device and inode when it exists, else by its absolute, normal path.
struct FileKey {
    bool byInode = false;
    dev_t device = 0;
    ino_t inode = 0;
    std::string path;
    bool operator==(const FileKey&) const = default;
};

std::optional<FileKey> existingKey(const std::string& path) {
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0) return std::nullopt;
    return FileKey{true, status.st_dev, status.st_ino, {}};
}

FileKey outputKey(const Target& target) {
    if (target.exists) return {true, target.status.st_dev, target.status.st_ino, {}};
    std::error_code error;
    fs::path normal = fs::weakly_canonical(fs::absolute(target.path, error), error);
    if (error) normal = fs::absolute(target.path, error).lexically_normal();
    return {false, 0, 0, normal.string()};
}

void sayCannotWrite(const std::string& path, const std::string& why) {
    std::cerr << "ofs-cli: cannot write " << printable(path) << ": " << printable(why) << "\n";
}

int cannotWrite(const std::string& path, const std::string& why) {
    sayCannotWrite(path, why);
    return kFileError;
}

bool failed(const std::string& path, const std::string& why) {
    sayCannotWrite(path, why);
    return false;
}

int refuse(const std::string& message) {
    std::cerr << "ofs-cli: " << printable(message) << "\n";
    return kUsage;
}

mode_t newFileMode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

// The temporary file's name: beside the target, unique (mkstemp's six letters).
std::string tempTemplate(const std::string& target) {
    const std::string name = fs::path(target).filename().string();
    if (name.size() + 11 <= NAME_MAX) return target + ".ofs-XXXXXX";
    return folderOf(target) + "/.ofs-XXXXXX";
}

bool writeAll(int fd, const char* data, std::size_t size, int& error) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = n < 0 ? errno : EIO;
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

// Makes the rename itself durable; a folder that cannot be synced is no error.
void syncFolder(const std::string& path) {
    const int fd = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

} // namespace

// ---- OutputCheck -------------------------------------------------------------------------------

void OutputCheck::input(std::string path) {
    inputs_.push_back(std::move(path));
}

void OutputCheck::inputs(const vm::Program& program) {
    for (const vm::SourceFile& file : program.includes)
        inputs_.push_back(file.path);
}

void OutputCheck::output(std::string option, std::string path) {
    outputs_.push_back({std::move(option), std::move(path)});
}

int OutputCheck::check() const {
    std::vector<FileKey> inputKeys;
    for (const std::string& path : inputs_)
        if (auto key = existingKey(path)) inputKeys.push_back(*key);
    const Output* onStdout = nullptr;
    std::vector<std::pair<FileKey, const Output*>> files;
    for (const Output& out : outputs_) {
        if (out.path.empty()) continue;
        if (out.path == "-") {
            if (onStdout)
                return refuse(onStdout->option + " and " + out.option +
                              " both write to standard output (-): give one of them a file");
            onStdout = &out;
            continue;
        }
        std::string error;
        const std::optional<Target> target = resolveTarget(out.path, error);
        if (!target) return cannotWrite(out.path, error);
        if (std::string problem = writeProblem(*target); !problem.empty())
            return cannotWrite(out.path, problem);
        const FileKey key = outputKey(*target);
        for (const FileKey& input : inputKeys)
            if (key == input)
                return refuse(out.option + " " + out.path +
                              ": refusing to write over an input of this command");
        if (target->direct) continue; // /dev/null twice is harmless
        for (const auto& [other, owner] : files)
            if (key == other)
                return refuse(owner->option + " and " + out.option + " both write " + out.path +
                              ": give each its own file");
        files.emplace_back(key, &out);
    }
    return kOk;
}

// ---- OutputFile --------------------------------------------------------------------------------

struct OutputFile::State {
    std::string path; // as the user gave it, for messages
    bool toStdout = false;
    Target target;
    std::string temp; // empty when written directly
    int fd = -1;
    int slot = -1;
    std::string buffer;
    int error = 0; // the first write error
    bool committed = false;

    void flush() {
        if (fd >= 0 && error == 0 && !buffer.empty())
            writeAll(fd, buffer.data(), buffer.size(), error);
        buffer.clear();
    }
    void discard() {
        if (fd >= 0) ::close(fd);
        fd = -1;
        if (temp.empty()) return;
        SignalsHeld held;
        ::unlink(temp.c_str());
        unregisterTemp(slot);
        slot = -1;
    }
};

OutputFile::OutputFile(std::string path) : state_(std::make_unique<State>()) {
    state_->path = std::move(path);
    state_->toStdout = state_->path == "-";
}

OutputFile::~OutputFile() {
    if (!state_->committed) state_->discard();
}

bool OutputFile::open() {
    State& s = *state_;
    if (s.toStdout) return true;
    std::string error;
    std::optional<Target> target = resolveTarget(s.path, error);
    if (!target) return failed(s.path, error);
    if (target->exists && S_ISDIR(target->status.st_mode))
        return failed(s.path, "it is a directory");
    s.target = *target;
    if (s.target.direct) {
        s.fd = ::open(s.target.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        return s.fd >= 0 || failed(s.path, std::strerror(errno));
    }
    installCleanup();
    std::string name = tempTemplate(s.target.path);
    {
        SignalsHeld held;
        s.fd = ::mkstemp(name.data());
        if (s.fd >= 0) {
            s.temp = name;
            s.slot = registerTemp(name);
        }
    }
    if (s.fd < 0) return failed(s.path, std::strerror(errno));
    const mode_t mode = s.target.exists ? (s.target.status.st_mode & 07777) : newFileMode();
    ::fchmod(s.fd, mode);
    return true;
}

void OutputFile::write(std::string_view data) {
    State& s = *state_;
    if (s.toStdout) {
        std::cout.write(data.data(), static_cast<std::streamsize>(data.size()));
        return;
    }
    s.buffer.append(data);
    if (s.buffer.size() >= (1u << 16)) s.flush();
}

bool OutputFile::commit() {
    State& s = *state_;
    if (s.toStdout) {
        std::cout.flush();
        return std::cout || failed("standard output", std::strerror(errno));
    }
    if (s.fd < 0) return failed(s.path, "not open");
    s.flush();
    if (s.error == 0 && !s.target.direct && ::fsync(s.fd) != 0) s.error = errno;
    if (::close(s.fd) != 0 && s.error == 0) s.error = errno;
    s.fd = -1;
    if (s.error == 0 && !s.target.direct) {
        SignalsHeld held;
        if (::rename(s.temp.c_str(), s.target.path.c_str()) != 0) {
            s.error = errno;
        } else {
            unregisterTemp(s.slot);
            s.slot = -1;
            s.temp.clear();
        }
    }
    if (s.error != 0) {
        s.discard();
        return failed(s.path, std::strerror(s.error));
    }
    if (!s.target.direct) syncFolder(s.target.path);
    s.committed = true;
    return true;
}

bool writeOutput(const std::string& path, std::string_view data) {
    OutputFile file(path);
    if (!file.open()) return false;
    file.write(data);
    return file.commit();
}

} // namespace ofs::cli
