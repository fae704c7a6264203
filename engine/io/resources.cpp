// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/resources.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ofs {

namespace {

using json = nlohmann::json;

bool hasScenarios(const std::filesystem::path& dir) {
    std::error_code error;
    return !dir.empty() && std::filesystem::is_directory(dir / "scenarios", error);
}

struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
};

[[noreturn]] void cannotRead(const std::filesystem::path& file, const std::string& why) {
    throw FileReadError("cannot read " + file.string() + ": " + why);
}

// --- Bounded JSON ---------------------------------------------------------------------------

struct Place {
    std::size_t line = 1;
    std::size_t column = 1;
};

Place placeOf(std::string_view text, std::size_t offset) {
    Place place;
    offset = std::min(offset, text.size());
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++place.line;
            place.column = 1;
        } else {
            ++place.column;
        }
    }
    return place;
}

std::string placeText(Place place) {
    return "line " + std::to_string(place.line) + ", column " + std::to_string(place.column);
}

// Where the text first opens more than `maxDepth` arrays and objects: the parser has checked
// everything before that point, so strings there are well formed.
std::size_t offsetBeyondDepth(std::string_view text, std::size_t maxDepth) {
    std::size_t depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return text.size();
}

// nlohmann's own message without its "[json.exception.parse_error.101] " tag, and with the
// token it quotes ("last read: '…'") clipped: that token can be a whole unterminated string.
std::string syntaxMessage(const json::exception& e) {
    std::string message = e.what();
    if (const auto at = message.find("] "); at != std::string::npos) message.erase(0, at + 2);
    const std::string quote = "last read: '";
    if (const auto at = message.find(quote); at != std::string::npos) {
        const std::size_t start = at + quote.size();
        std::string token = message.substr(start);
        if (!token.empty() && token.back() == '\'') token.pop_back();
        for (char& c : token)
            if (static_cast<unsigned char>(c) >= 0x80) c = '?'; // may be a cut UTF-8 sequence
        message = message.substr(0, start) + clipText(token) + "'";
    }
    return message;
}

// Builds the document as nlohmann's own DOM parser does, with two differences: it refuses to
// open an array or object deeper than `maxDepth`, and it knows which field it is reading, so
// that a number out of range is named. The parser itself is not recursive; only the depth of
// the document it hands over could make later code (dump, the destructor) recurse deeply.
class BoundedBuilder {
public:
    BoundedBuilder(json& root, std::string_view text, std::size_t maxDepth)
        : root_(root), text_(text), maxDepth_(maxDepth) {}

    bool null() { return value(nullptr); }
    bool boolean(bool v) { return value(v); }
    bool number_integer(json::number_integer_t v) { return value(v); }
    bool number_unsigned(json::number_unsigned_t v) { return value(v); }
    bool number_float(json::number_float_t v, const json::string_t& /*text*/) { return value(v); }
    bool string(json::string_t& v) { return value(std::move(v)); }
    bool binary(json::binary_t& v) { return value(std::move(v)); }
    bool start_object(std::size_t /*size*/) { return open(json::object()); }
    bool start_array(std::size_t /*size*/) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(json::string_t& key) {
        frames_.back().key = key;
        return true;
    }
    bool parse_error(std::size_t position, const std::string& lastToken, const json::exception& e) {
        const std::size_t start = position >= lastToken.size() ? position - lastToken.size() : 0;
        if (e.id == kNumberOverflow)
            error_ = "number out of range at " + placeText(placeOf(text_, start)) +
                     (frames_.empty() ? std::string() : " (" + field() + ")") + ": " +
                     clipText(lastToken) + " does not fit a double";
        else
            error_ = syntaxMessage(e); // it says where itself
        return false;
    }

    // After sax_parse() failed: why.
    [[nodiscard]] std::string error() const {
        if (!tooDeep_) return error_;
        return "nesting too deep at " +
               placeText(placeOf(text_, offsetBeyondDepth(text_, maxDepth_))) + ": more than " +
               std::to_string(maxDepth_) + " levels of arrays and objects";
    }

private:
    struct Frame {
        json* container;
        std::string key; // objects: the member being read
    };

    // "planet.radius_km", "initial_state.position_km[2]": the value being read. An array's
    // element is the next one, or, in an array holding an open container, that container.
    [[nodiscard]] std::string field() const {
        std::string path;
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            if (f.container->is_array()) {
                const bool innermost = i + 1 == frames_.size();
                path += "[" + std::to_string(f.container->size() - (innermost ? 0 : 1)) + "]";
            } else {
                path += (path.empty() ? "" : ".") + f.key;
            }
        }
        return path;
    }

    json* place(json&& v) {
        if (frames_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& top = frames_.back();
        if (top.container->is_array()) {
            top.container->push_back(std::move(v));
            return &top.container->back();
        }
        json& slot = (*top.container)[top.key];
        slot = std::move(v);
        return &slot;
    }
    bool value(json&& v) {
        place(std::move(v));
        return true;
    }
    bool open(json&& container) {
        if (frames_.size() >= maxDepth_) {
            tooDeep_ = true;
            return false;
        }
        frames_.push_back(Frame{place(std::move(container)), {}});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return true;
    }

    static constexpr int kNumberOverflow = 406; // nlohmann's out_of_range.406

    json& root_;
    std::string_view text_;
    std::size_t maxDepth_;
    std::vector<Frame> frames_;
    bool tooDeep_ = false;
    std::string error_;
};

} // namespace

std::filesystem::path resourcesDir() {
    if (const char* env = std::getenv("OFS_RESOURCES_DIR"); env && *env) return env;
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        const std::filesystem::path installed =
            exe.parent_path() / ".." / "share" / "ofs" / "resources";
        if (hasScenarios(installed)) return installed.lexically_normal();
    }
    return std::filesystem::path(OFS_SOURCE_DIR) / "resources";
}

std::filesystem::path scenariosDir() {
    return resourcesDir() / "scenarios";
}

std::string byteSizeText(std::size_t bytes) {
    constexpr std::size_t kKiB = 1024;
    if (bytes >= kKiB * kKiB && bytes % (kKiB * kKiB) == 0)
        return std::to_string(bytes / (kKiB * kKiB)) + " MiB";
    if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
    return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

std::string specialFileKind(unsigned mode) {
    if (S_ISDIR(mode)) return "it is a directory";
    if (S_ISFIFO(mode)) return "it is a FIFO (a named pipe), not a regular file";
    if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "it is a device, not a regular file";
    return "it is not a regular file";
}

std::string readFileText(const std::filesystem::path& file, std::size_t maxBytes) {
    // O_NONBLOCK: opening a FIFO with no writer, or reading a file that never ends (/proc/kmsg),
    // must not wait forever. A regular file ignores the flag.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) cannotRead(file, std::strerror(errno));
    const FdCloser closer{fd};
    struct stat status {};
    if (::fstat(fd, &status) != 0) cannotRead(file, std::strerror(errno));
    if (!S_ISREG(status.st_mode)) cannotRead(file, specialFileKind(status.st_mode));
    if (static_cast<std::uint64_t>(status.st_size) > maxBytes)
        throw FileReadError(file.string() + " is larger than " + byteSizeText(maxBytes));
    std::string text;
    std::vector<char> chunk(64 * 1024);
    for (;;) {
        // One byte more than allowed tells a file of exactly `maxBytes` from a longer one (a
        // file in /proc says it is 0 bytes long and may have more).
        const std::size_t room = maxBytes - text.size() + 1;
        const ssize_t got = ::read(fd, chunk.data(), std::min(chunk.size(), room));
        if (got < 0 && errno == EINTR) continue;
        if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            cannotRead(file, "it has nothing to read yet (a file that waits for data)");
        if (got < 0) cannotRead(file, std::strerror(errno));
        if (got == 0) break;
        if (text.size() + static_cast<std::size_t>(got) > maxBytes)
            throw FileReadError(file.string() + " is larger than " + byteSizeText(maxBytes));
        text.append(chunk.data(), static_cast<std::size_t>(got));
    }
    return text;
}

json parseJsonText(std::string_view text, std::size_t maxDepth) {
    json document;
    BoundedBuilder builder(document, text, maxDepth);
    if (!json::sax_parse(text, &builder)) throw JsonTextError(builder.error());
    return document;
}

std::string clipText(std::string_view text, std::size_t maxBytes) {
    if (text.size() <= maxBytes) return std::string(text);
    std::size_t end = maxBytes;
    // Back to the start of a UTF-8 character: continuation bytes are 10xxxxxx.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80)
        --end;
    return std::string(text.substr(0, end)) + "…";
}

std::string jsonPreview(const json& value) {
    return clipText(value.dump(-1, ' ', false, json::error_handler_t::replace));
}

} // namespace ofs
