// SPDX-License-Identifier: GPL-3.0-or-later
// The listing writer (vm/listing.h).
#include "vm/listing.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace ofs::vm {

namespace {

// The listing's rows of one file, an included file's rows after the include that read it.
class Lister {
public:
    explicit Lister(const Program& program) : program_(program) {
        const std::size_t files = program.includes.size() + 1;
        spanOfLine_.resize(files);
        prefixOfLine_.resize(files);
        for (std::size_t f = 0; f < files; ++f) {
            spanOfLine_[f].assign(program.linesOf(static_cast<int>(f)).size() + 1, nullptr);
            prefixOfLine_[f].resize(spanOfLine_[f].size());
        }
        for (const SourceSpan& span : program.spans)
            if (const SourceSpan** slot = at(spanOfLine_, span.file, span.line); slot && !*slot)
                *slot = &span;
        for (const auto& [name, symbol] : program.symbols) {
            std::string* prefix = at(prefixOfLine_, symbol.file, symbol.line);
            if (!prefix || !prefix->empty()) continue;
            char buffer[40];
            if (symbol.kind == Symbol::Kind::Label)
                std::snprintf(buffer, sizeof buffer, "%04llX",
                              static_cast<unsigned long long>(symbol.value));
            else
                std::snprintf(buffer, sizeof buffer, "      = %lld",
                              static_cast<long long>(symbol.value));
            *prefix = buffer;
        }
        for (std::size_t i = 0; i < program.inclusions.size(); ++i)
            if (firstRead_.emplace(program.inclusions[i].included, i).second)
                readAt_[{program.inclusions[i].file, program.inclusions[i].line}] =
                    program.inclusions[i].included;
    }

    std::string run() {
        file(0);
        return std::move(out_);
    }

private:
    static constexpr std::size_t kBytesPerLine = 10; // the longest instruction (fset) on one row

    template <typename T>
    static T* at(std::vector<std::vector<T>>& table, int file, int line) {
        if (file < 0 || static_cast<std::size_t>(file) >= table.size()) return nullptr;
        auto& lines = table[static_cast<std::size_t>(file)];
        if (line < 1 || static_cast<std::size_t>(line) >= lines.size()) return nullptr;
        return &lines[static_cast<std::size_t>(line)];
    }

    void file(int f) {
        const SourceLines& lines = program_.linesOf(f);
        for (std::size_t line = 1; line <= lines.size(); ++line) {
            const int l = static_cast<int>(line);
            row(f, l, lines[line - 1]);
            if (const auto it = readAt_.find({f, l}); it != readAt_.end()) file(it->second);
        }
    }

    void row(int f, int line, std::string_view text) {
        // With includes, each source line says where it is from.
        const std::string source = program_.includes.empty()
                                       ? std::string(text)
                                       : program_.fileNameOf(f, "program") + ":" +
                                             std::to_string(line) + "  " + std::string(text);
        const SourceSpan* span = *at(spanOfLine_, f, line);
        if (!span || span->address + span->size > program_.image.size()) {
            emit(*at(prefixOfLine_, f, line), source);
            return;
        }
        std::size_t done = std::min<std::size_t>(span->size, kBytesPerLine);
        emit(bytes(span->address, done), source);
        while (done < span->size) {
            const std::size_t count = std::min<std::size_t>(span->size - done, kBytesPerLine);
            emit(bytes(span->address + static_cast<std::uint32_t>(done), count), {});
            done += count;
        }
    }

    void emit(const std::string& left, std::string_view source) {
        std::string row = left;
        if (!source.empty()) {
            row.resize(std::max<std::size_t>(row.size(), 4 + 2 + 3 * kBytesPerLine + 1), ' ');
            row += source;
        }
        while (!row.empty() && row.back() == ' ')
            row.pop_back();
        out_ += row;
        out_ += '\n';
    }

    std::string bytes(std::uint32_t address, std::size_t count) const {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%04X  ", address);
        std::string row = buffer;
        for (std::size_t i = 0; i < count; ++i) {
            std::snprintf(buffer, sizeof buffer, "%02X ", program_.image[address + i]);
            row += buffer;
        }
        return row;
    }

    const Program& program_;
    std::vector<std::vector<const SourceSpan*>> spanOfLine_; // [file][line]
    std::vector<std::vector<std::string>> prefixOfLine_;     // a label's address, a constant
    std::map<int, std::size_t> firstRead_;                   // file -> its first inclusion
    std::map<std::pair<int, int>, int> readAt_;              // (file, line) -> file read there
    std::string out_;
};

} // namespace

std::string listing(const Program& program) {
    return Lister(program).run();
}

} // namespace ofs::vm
