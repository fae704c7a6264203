// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/progress.h"

#include "engine/io/resources.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ofs {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::string folderOf(const fs::path& file) {
    return file.parent_path().empty() ? std::string(".") : file.parent_path().string();
}

// The entry `id` into `record`: empty, or what is wrong with it.
std::string readEntry(const std::string& id, const json& entry, MissionRecord& record) {
    const std::string where = "missions." + clipText(id, 40);
    if (!entry.is_object()) return where + ": expected an object, got " + jsonPreview(entry);
    if (entry.contains("passed")) {
        if (!entry["passed"].is_boolean())
            return where + ".passed: expected true or false, got " + jsonPreview(entry["passed"]);
        record.passed = entry["passed"].get<bool>();
    }
    if (entry.contains("best")) {
        if (!entry["best"].is_object())
            return where + ".best: expected an object, got " + jsonPreview(entry["best"]);
        for (const auto& [name, value] : entry["best"].items()) {
            if (!value.is_number())
                return where + ".best." + clipText(name, 40) + ": expected a number, got " +
                       jsonPreview(value);
            record.best[name] = value.get<double>();
        }
    }
    return {};
}

// Holds progress.json.lock (flock) while alive; a separate file, since the progress file
// itself is replaced by every write.
class ProgressLock {
public:
    explicit ProgressLock(const fs::path& file) {
        const std::string path = file.string() + ".lock";
        fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0600);
        if (fd_ < 0) {
            error_ = "cannot open " + path + ": " + std::strerror(errno);
            return;
        }
        // Another run holds it for the few milliseconds of its write; a minute is a hung one.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            if (errno != EWOULDBLOCK && errno != EINTR) {
                error_ = "cannot lock " + path + ": " + std::strerror(errno);
                return;
            }
            if (std::chrono::steady_clock::now() > deadline) {
                error_ = "cannot lock " + path + ": another ofs-cli or the IDE holds it";
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        locked_ = true;
    }
    ~ProgressLock() {
        if (fd_ >= 0) ::close(fd_); // and the lock with it
    }
    ProgressLock(const ProgressLock&) = delete;
    ProgressLock& operator=(const ProgressLock&) = delete;
    [[nodiscard]] const std::string& error() const { return error_; }
    [[nodiscard]] bool locked() const { return locked_; }

private:
    int fd_ = -1;
    bool locked_ = false;
    std::string error_;
};

// Keeps the damaged file under a name of its own, progress.json.damaged-<time>[-N]: a hard
// link (the file itself stays until the new one replaces it), else a rename. Empty, or why not.
std::string keepAside(const fs::path& file, std::string& aside) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    ::localtime_r(&now, &local);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    for (int n = 0; n < 100; ++n) {
        aside = file.string() + ".damaged-" + stamp + (n ? "-" + std::to_string(n) : "");
        if (::link(file.c_str(), aside.c_str()) == 0) return {};
        if (errno == EEXIST) continue;
        // No hard links there: rename it, unless that name is taken.
        struct stat status {};
        if (::lstat(aside.c_str(), &status) == 0) continue;
        if (::rename(file.c_str(), aside.c_str()) == 0) return {};
        return std::strerror(errno);
    }
    return "too many damaged copies already";
}

} // namespace

fs::path progressFile() {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    if (xdg && *xdg) return fs::path(xdg) / "ofs" / "progress.json";
    const char* home = std::getenv("HOME");
    return fs::path(home && *home ? home : ".") / ".local" / "share" / "ofs" / "progress.json";
}

ProgressRead loadProgress(const fs::path& file) {
    ProgressRead out;
    struct stat status {};
    if (::stat(file.c_str(), &status) != 0) {
        if (errno != ENOENT)
            out.problem = "cannot read " + file.string() + ": " + std::strerror(errno);
        return out; // missing: no progress yet
    }
    if (S_ISREG(status.st_mode) && static_cast<std::uint64_t>(status.st_size) > kMaxProgressBytes) {
        out.problem = file.string() + " is larger than " + byteSizeText(kMaxProgressBytes);
        out.damaged = true;
        return out;
    }
    std::string text;
    try {
        text = readFileText(file, kMaxProgressBytes);
    } catch (const FileReadError& e) {
        out.problem = e.what();
        return out;
    }
    out.damaged = true; // until read whole
    json doc;
    try {
        doc = parseJsonText(text, 8);
    } catch (const JsonTextError& e) {
        out.problem = file.string() + ": invalid JSON: " + e.what();
        return out;
    }
    if (!doc.is_object() || !doc.contains("missions") || !doc["missions"].is_object()) {
        out.problem = file.string() + ": expected {\"missions\": {…}}";
        return out;
    }
    for (const auto& [id, entry] : doc["missions"].items()) {
        MissionRecord record;
        if (std::string why = readEntry(id, entry, record); !why.empty()) {
            if (out.problem.empty()) out.problem = file.string() + ": " + why;
            continue; // the others are still read
        }
        out.missions[id] = record;
    }
    out.damaged = !out.problem.empty();
    return out;
}

std::map<std::string, MissionRecord> readProgress(const fs::path& file) {
    return loadProgress(file).missions;
}

std::string writeFileAtomically(const fs::path& file, std::string_view text) {
    std::string temp = file.string() + ".XXXXXX";
    const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
    if (fd < 0)
        return "cannot create a temporary file in " + folderOf(file) + ": " + std::strerror(errno);
    const auto fail = [&](int error) {
        ::unlink(temp.c_str());
        return std::string(std::strerror(error));
    };
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0644 & ~mask);
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : EIO;
            ::close(fd);
            return fail(error);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        return fail(error);
    }
    if (::close(fd) != 0) return fail(errno);
    if (::rename(temp.c_str(), file.c_str()) != 0) return fail(errno);
    if (const int dir = ::open(folderOf(file).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return {};
}

PassRecorded recordPass(const Mission& mission, const std::vector<std::optional<double>>& scores,
                        const fs::path& file, const ProgressWriter& write) {
    PassRecorded result;
    const auto cannot = [&](const std::string& why) {
        result.error = "cannot write " + file.string() + ": " + why + "; the pass is not kept";
        return result;
    };
    std::error_code error;
    fs::create_directories(file.parent_path(), error);
    const ProgressLock lock(file);
    if (!lock.locked()) return cannot(lock.error());
    ProgressRead read = loadProgress(file);
    if (!read.problem.empty() && !read.damaged) return cannot(read.problem);
    if (read.damaged) {
        std::string aside;
        if (std::string why = keepAside(file, aside); !why.empty())
            return cannot(read.problem + "; it could not be kept aside: " + why);
        result.notice = read.problem + "; the damaged file is kept as " + aside +
                        ", and a new one holds what could be read and this pass";
    }
    std::map<std::string, MissionRecord>& all = read.missions;
    MissionRecord& record = all[mission.id];
    record.passed = true;
    for (std::size_t i = 0; i < mission.scores.size() && i < scores.size(); ++i) {
        if (!scores[i]) continue;
        const std::string name(scoreMeasureName(mission.scores[i].measure));
        const auto old = record.best.find(name);
        const bool better = old == record.best.end() ||
                            (mission.scores[i].higherIsBetter ? *scores[i] > old->second
                                                              : *scores[i] < old->second);
        if (better) record.best[name] = *scores[i];
    }
    json missions = json::object();
    for (const auto& [id, r] : all) {
        json best = json::object();
        for (const auto& [name, value] : r.best)
            best[name] = value;
        missions[id] = {{"passed", r.passed}, {"best", best}};
    }
    std::string text;
    try {
        text = json{{"missions", missions}}.dump(1) + "\n";
    } catch (const json::exception& e) {
        return cannot(e.what()); // a key that is not UTF-8
    }
    if (std::string why = write(file, text); !why.empty()) return cannot(why);
    return result;
}

} // namespace ofs
