// The assembler: pass 1 splits every line into a statement, sizes it and places it (labels get
// their addresses, `org` moves the location counter); pass 2 resolves names and encodes. Both
// passes keep going after an error so that the user sees every problem at once.
#include "vm/assembler.h"

#include "vm/assembler_text.h"
#include "vm/isa.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace ofs::vm {

namespace {

using namespace text;

struct Token {
    std::string_view text;
    int column = 0;    // 1-based
    int endColumn = 0; // one past the last character
};

enum class StatementKind { Empty, Instruction, Db, Dw, Dd, Byte, Equ, Org, Include, Invalid };

struct Directive {
    std::string_view name;
    StatementKind kind;
};

// `byte` is our extension: the only way to write a lone arbitrary byte, which the disassembler
// needs to reproduce any image exactly (db always appends a zero).
constexpr Directive kDirectives[] = {
    {"db", StatementKind::Db},           {"dw", StatementKind::Dw},   {"dd", StatementKind::Dd},
    {"byte", StatementKind::Byte},       {"equ", StatementKind::Equ}, {"org", StatementKind::Org},
    {"include", StatementKind::Include},
};

std::vector<std::string> splitLines(std::string_view source) {
    std::vector<std::string> lines;
    // Exactly: growing by doubling would hold up to three times the table while it moves.
    lines.reserve(static_cast<std::size_t>(std::count(source.begin(), source.end(), '\n')) + 1);
    std::size_t start = 0;
    while (start < source.size()) {
        std::size_t end = source.find('\n', start);
        if (end == std::string_view::npos) end = source.size();
        std::string_view line = source.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.emplace_back(line);
        start = end + 1;
    }
    return lines;
}

// Where a line of the assembled text comes from. Inside the assembler a line is numbered
// across all files in the order they are read (so that sorting diagnostics sorts them as the
// program reads); finish() turns every number back into a file and its own line.
struct LineRef {
    int file = 0;
    int line = 0;
};

struct Statement {
    int line = 0;
    std::vector<Token> labels;
    StatementKind kind = StatementKind::Empty;
    Token word; // the mnemonic or directive as written
    const InstructionInfo* info = nullptr;
    std::vector<Token> operands;
    std::string data; // db's bytes, without the terminating zero; include's path
    int column = 0;
    int endColumn = 0;
    std::int64_t address = 0;
    std::int64_t size = 0;
    bool emits = false;  // placed in memory without overlap
    bool broken = false; // a syntax error is already reported; encode zeros, say nothing more
};

struct Entry {
    Symbol symbol;
    bool resolved = false;
    bool used = false;
    bool visiting = false;
    Token valueToken; // equ's value, while unresolved
    int valueLine = 0;
};

// How an integer operand is range-checked and what to suggest when it is not an integer.
constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();

struct IntegerContext {
    std::int64_t min = kMinImm32;
    std::int64_t max = kMaxImm32;
    const char* floatHint = nullptr;
};

bool isTerminator(const InstructionInfo* info) {
    return info && (info->opcode == Opcode::Halt || info->opcode == Opcode::Jmp ||
                    info->opcode == Opcode::Jmpr || info->opcode == Opcode::Ret);
}

std::string quoted(std::string_view s) {
    return "'" + std::string(s) + "'";
}

// Role names for operands ("rD, rS"), read from the table's description so they never drift;
// instructions whose description names no registers (cmp) get rA, rB.
std::string operandName(const InstructionInfo& info, int index) {
    const OperandKind kind = info.operands[static_cast<std::size_t>(index)];
    switch (kind) {
    case OperandKind::Imm32:
        return "imm32";
    case OperandKind::Float64:
        return "double";
    case OperandKind::Address:
        return "label";
    case OperandKind::IntReg:
    case OperandKind::FloatReg:
        break;
    }
    std::vector<std::string> roles;
    const std::string_view d = info.description;
    for (std::size_t i = 0; i + 1 < d.size(); ++i) {
        const bool startsWord = i == 0 || !std::isalnum(static_cast<unsigned char>(d[i - 1]));
        const bool endsWord =
            i + 2 >= d.size() || !std::isalnum(static_cast<unsigned char>(d[i + 2]));
        if (startsWord && endsWord && (d[i] == 'r' || d[i] == 'f') && d[i + 1] >= 'A' &&
            d[i + 1] <= 'Z') {
            std::string role(d.substr(i, 2));
            if (std::find(roles.begin(), roles.end(), role) == roles.end()) roles.push_back(role);
        }
    }
    int registerIndex = 0;
    for (int i = 0; i < index; ++i)
        if (info.operands[static_cast<std::size_t>(i)] == OperandKind::IntReg ||
            info.operands[static_cast<std::size_t>(i)] == OperandKind::FloatReg)
            ++registerIndex;
    const char letter = kind == OperandKind::IntReg ? 'r' : 'f';
    if (registerIndex < static_cast<int>(roles.size()) && roles[registerIndex][0] == letter)
        return roles[registerIndex];
    return std::string{letter, static_cast<char>('A' + index)};
}

std::string signature(const InstructionInfo& info) {
    std::string out;
    for (int i = 0; i < info.operandCount; ++i) {
        if (i) out += ", ";
        out += operandName(info, i);
    }
    return out;
}

std::string didYouMean(const std::vector<std::string>& names) {
    if (names.empty()) return {};
    std::string out = "did you mean ";
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i) out += i + 1 == names.size() ? " or " : ", ";
        out += quoted(names[i]);
    }
    return out + "?";
}

class Assembler {
public:
    Assembler(std::string_view source, const AssembleOptions& options) : options_(options) {
        program_.lines = splitLines(source);
        program_.fileName = options.fileName;
    }

    Program run() {
        owner_.assign(kMemorySize, 0);
        std::vector<int> chain{0};
        readFile(0, chain);
        resolveConstants();
        std::int64_t imageSize = 0;
        for (const Statement& st : statements_)
            if (st.emits) imageSize = std::max(imageSize, st.address + st.size);
        program_.image.assign(static_cast<std::size_t>(imageSize), 0);
        for (Statement& st : statements_)
            encode(st);
        reportUnusedLabels();
        finish();
        return std::move(program_);
    }

private:
    // ---- diagnostics -------------------------------------------------------------------------

    void report(Diagnostic::Severity severity, int line, int column, int endColumn,
                std::string message, std::string hint = {}) {
        if (full()) {
            if (omitted_++ == 0) firstOmitted_ = {line, column};
            omittedErrors_ = omittedErrors_ || severity == Diagnostic::Severity::Error;
            return;
        }
        Diagnostic d;
        d.severity = severity;
        d.line = line;
        d.column = column;
        d.endColumn = std::max(endColumn, column + 1);
        d.message = std::move(message);
        d.hint = std::move(hint);
        program_.diagnostics.push_back(std::move(d));
    }
    // kMaxDiagnostics are kept; the rest are counted, and told in one last diagnostic.
    bool full() const { return program_.diagnostics.size() >= kMaxDiagnostics; }
    void reportOmitted() {
        if (omitted_ == 0) return;
        Diagnostic d;
        d.severity = omittedErrors_ ? Diagnostic::Severity::Error : Diagnostic::Severity::Warning;
        d.line = firstOmitted_.first;
        d.column = firstOmitted_.second;
        d.endColumn = d.column + 1;
        d.message = "too many errors and warnings: " + std::to_string(omitted_) +
                    " more from here on are not shown";
        d.hint = "fix the first ones and assemble again";
        program_.diagnostics.push_back(std::move(d));
    }

    void error(int line, const Token& at, std::string message, std::string hint = {}) {
        report(Diagnostic::Severity::Error, line, at.column, at.endColumn, std::move(message),
               std::move(hint));
    }
    void warning(int line, const Token& at, std::string message, std::string hint = {}) {
        report(Diagnostic::Severity::Warning, line, at.column, at.endColumn, std::move(message),
               std::move(hint));
    }

    // "line 7", or "line 7 of lib/math.asm" for an included line: a line named in a message.
    std::string lineText(int line) const {
        const LineRef ref = refOf(line);
        std::string out = "line " + std::to_string(ref.line);
        if (ref.file != 0) out += " of " + fileName(ref.file);
        return out;
    }
    std::string fileName(int file) const { return program_.fileNameOf(file, "the program"); }
    int fileOfLine(int line) const { return refOf(line).file; }

    // The file and line of line `line` (numbered across all files): a run a file's stretch of
    // lines read without an include between, so that a line costs no memory of its own.
    LineRef refOf(int line) const {
        const auto run = std::upper_bound(runs_.begin(), runs_.end(), line,
                                          [](int l, const LineRun& r) { return l < r.first; });
        if (run == runs_.begin()) return {};
        const LineRun& r = *(run - 1);
        return LineRef{r.file, r.firstLocal + (line - r.first)};
    }

    // ---- includes ----------------------------------------------------------------------------

    // Reads file `file` statement by statement, an include's file in its place. `chain` is the
    // files being read, the program first: what a cycle and the depth are told by.
    void readFile(int file, std::vector<int>& chain) {
        // Looked up again each time: an include adds files, which may move the lists (the lines'
        // own characters stay where they are, so the statements' tokens do too).
        bool runOpen = false;
        for (std::size_t i = 0; i < program_.linesOf(file).size(); ++i) {
            const int line = ++lineCount_;
            if (!runOpen) runs_.push_back(LineRun{line, file, static_cast<int>(i) + 1});
            runOpen = true;
            Statement st = parseLine(program_.linesOf(file)[i], line);
            placeStatement(st);
            if (st.kind == StatementKind::Include && !st.broken) {
                include(st, file, static_cast<int>(i) + 1, chain);
                runOpen = false;
            } else if (keep(st)) {
                statements_.push_back(std::move(st));
            }
        }
    }

    // Whether pass 2 needs the statement: one that emits bytes, or may say something about its
    // operands. Once the memory is full (or the diagnostics are), a statement that does not
    // emit has nothing left to say that would be shown, so a 16 MiB file keeps at most what
    // fits in the memory (not a statement a line).
    bool keep(const Statement& st) const {
        switch (st.kind) {
        case StatementKind::Instruction:
        case StatementKind::Db:
        case StatementKind::Dw:
        case StatementKind::Dd:
        case StatementKind::Byte:
            return st.emits || (!memoryFull_ && !full());
        default:
            return false;
        }
    }

    std::string identityOf(int file) const {
        if (file == 0)
            return options_.fileIdentity.empty() ? options_.fileName : options_.fileIdentity;
        return identities_[static_cast<std::size_t>(file) - 1];
    }

    std::string chainText(const std::vector<int>& chain, const std::string& last) const {
        std::string out;
        const std::size_t n = chain.size();
        for (std::size_t i = 0; i < n; ++i) {
            if (n > 8 && i == 3) {
                out += " -> ... (" + std::to_string(n - 6) + " more)";
                i = n - 3;
            }
            out += (i ? " -> " : "") + fileName(chain[i]);
        }
        return out + " -> " + last;
    }

    void include(const Statement& st, int file, int localLine, std::vector<int>& chain) {
        const Token& at = st.operands.front();
        const std::string& name = st.data;
        const std::string what = "cannot include \"" + name + "\": ";
        if (static_cast<int>(chain.size()) >= kMaxIncludeDepth) {
            error(st.line, at,
                  what + "includes nest more than " + std::to_string(kMaxIncludeDepth) +
                      " files deep (" + chainText(chain, name) + ")",
                  "is there a cycle through files that differ only by name?");
            return;
        }
        if (!options_.resolver) {
            error(st.line, at, what + "this program has no include lookup",
                  "save the program to a file first");
            return;
        }
        IncludeLookup found = options_.resolver(name, program_.fileNameOf(file));
        if (!found.found) {
            error(st.line, at, what + found.error);
            return;
        }
        const std::string identity = found.identity.empty() ? found.path : found.identity;
        for (const int open : chain)
            if (identityOf(open) == identity) {
                error(st.line, at,
                      open == file ? what + "a file cannot include itself"
                                   : what + "include cycle: " + chainText(chain, found.path),
                      "a file that includes another must not be included by it");
                return;
            }
        for (std::size_t k = 0; k < identities_.size(); ++k)
            if (identities_[k] == identity) { // once per file: the second include adds nothing
                program_.inclusions.push_back(
                    Inclusion{file, localLine, name, static_cast<int>(k) + 1});
                return;
            }
        if (found.text.find('\0') != std::string::npos) {
            error(st.line, at, what + found.path + " is not a text file (it holds NUL bytes)");
            return;
        }
        if (static_cast<int>(identities_.size()) >= kMaxIncludedFiles) {
            error(st.line, at,
                  what + "a program may include at most " + std::to_string(kMaxIncludedFiles) +
                      " files");
            return;
        }
        program_.includes.push_back(SourceFile{found.path, splitLines(found.text)});
        identities_.push_back(identity);
        const int index = static_cast<int>(program_.includes.size());
        program_.inclusions.push_back(Inclusion{file, localLine, name, index});
        chain.push_back(index);
        readFile(index, chain);
        chain.pop_back();
    }

    // ---- pass 1: lexing ----------------------------------------------------------------------

    Statement parseLine(std::string_view s, int lineNumber) {
        Statement st;
        st.line = lineNumber;
        const std::size_t n = s.size();
        std::size_t pos = 0;
        const auto col = [](std::size_t p) { return static_cast<int>(p) + 1; };
        const auto skip = [&] {
            while (pos < n && isBlank(s[pos]))
                ++pos;
        };
        const auto isStop = [](char c) {
            return isBlank(c) || c == ';' || c == ':' || c == ',' || c == '"';
        };

        skip();
        while (true) {
            if (pos >= n || s[pos] == ';') return st;
            const std::size_t start = pos;
            while (pos < n && !isStop(s[pos]))
                ++pos;
            if (pos == start) {
                const Token stray{s.substr(pos, 1), col(pos), col(pos + 1)};
                error(lineNumber, stray, "unexpected " + quoted(stray.text));
                st.kind = StatementKind::Invalid;
                return st;
            }
            const Token word{s.substr(start, pos - start), col(start), col(pos)};
            if (pos < n && s[pos] == ':') {
                ++pos;
                if (isLabelName(word.text))
                    st.labels.push_back(word);
                else
                    error(lineNumber, word, "invalid label name " + quoted(word.text),
                          "a label is letters, digits, '_' and '.', not starting with a digit");
                skip();
                continue;
            }
            st.word = word;
            break;
        }
        st.column = st.word.column;
        st.endColumn = st.word.endColumn;
        classify(st);

        if (st.kind == StatementKind::Db) {
            parseDbText(s, pos, st);
            return st;
        }
        if (st.kind == StatementKind::Include) {
            parseIncludePath(s, pos, st);
            return st;
        }
        std::size_t end = s.find(';', pos);
        if (end == std::string_view::npos) end = n;
        while (end > pos && isBlank(s[end - 1]))
            --end;
        if (end > pos) st.endColumn = col(end);
        if (st.kind == StatementKind::Invalid) {
            reportUnknownWord(st, trim(s.substr(pos, end - pos)));
            return st;
        }
        splitOperands(s, pos, end, st);
        return st;
    }

    void classify(Statement& st) {
        const std::string lower = toLower(st.word.text);
        for (const Directive& d : kDirectives)
            if (lower == d.name) {
                st.kind = d.kind;
                return;
            }
        if (const InstructionInfo* info = instructionByMnemonic(lower)) {
            st.kind = StatementKind::Instruction;
            st.info = info;
            return;
        }
        st.kind = StatementKind::Invalid;
    }

    void reportUnknownWord(const Statement& st, std::string_view rest) {
        if (full()) { // not shown: no hint to look for
            error(st.line, st.word, {});
            return;
        }
        const std::string lower = toLower(st.word.text);
        // The nearest mnemonic or directive; on a tie the longer common prefix wins (vxnz: vxor,
        // not vand), then table order.
        std::string best;
        int bestDistance = 1 << 30;
        int bestPrefix = -1;
        const auto consider = [&](std::string_view candidate) {
            const int distance = editDistance(lower, candidate);
            const int prefix = commonPrefix(lower, candidate);
            if (distance < bestDistance || (distance == bestDistance && prefix > bestPrefix)) {
                best = candidate;
                bestDistance = distance;
                bestPrefix = prefix;
            }
        };
        for (const InstructionInfo& info : instructions())
            consider(info.mnemonic);
        for (const Directive& d : kDirectives)
            consider(d.name);
        const bool directiveLike = !lower.empty() && lower.front() == '.';
        const std::string candidate = directiveLike ? lower.substr(1) : lower;
        std::string hint;
        if (directiveLike) {
            for (const Directive& d : kDirectives)
                if (candidate == d.name) best = d.name, bestDistance = 1;
        }
        if (closeEnough(bestDistance, lower)) {
            hint = didYouMean({best});
        } else if (isLabelName(st.word.text)) {
            const std::string_view next = rest.substr(0, rest.find_first_of(" \t,"));
            if (rest.empty() || instructionByMnemonic(next))
                hint = "a label needs a ':' after it: '" + std::string(st.word.text) + ":'";
        }
        error(st.line, st.word,
              std::string(directiveLike ? "unknown directive " : "unknown instruction ") +
                  quoted(st.word.text),
              hint);
    }

    void splitOperands(std::string_view s, std::size_t pos, std::size_t end, Statement& st) {
        while (pos < end && isBlank(s[pos]))
            ++pos;
        if (pos >= end) return;
        const auto col = [](std::size_t p) { return static_cast<int>(p) + 1; };
        std::size_t p = pos;
        while (true) {
            std::size_t comma = s.find(',', p);
            if (comma == std::string_view::npos || comma > end) comma = end;
            std::size_t a = p, b = comma;
            while (a < b && isBlank(s[a]))
                ++a;
            while (b > a && isBlank(s[b - 1]))
                --b;
            if (a == b) {
                error(st.line, Token{{}, col(a == end ? end : a), col(a) + 1}, "missing operand");
                st.broken = true;
            } else {
                std::size_t blank = a;
                while (blank < b && !isBlank(s[blank]))
                    ++blank;
                if (blank < b) {
                    std::size_t next = blank;
                    while (isBlank(s[next]))
                        ++next;
                    std::size_t nextEnd = next;
                    while (nextEnd < b && !isBlank(s[nextEnd]))
                        ++nextEnd;
                    error(st.line, Token{s.substr(next, nextEnd - next), col(next), col(nextEnd)},
                          "missing ',' before " + quoted(s.substr(next, nextEnd - next)));
                    st.broken = true;
                    b = blank;
                }
                st.operands.push_back(Token{s.substr(a, b - a), col(a), col(b)});
            }
            if (comma >= end) break;
            p = comma + 1;
        }
    }

    void parseDbText(std::string_view s, std::size_t pos, Statement& st) {
        const std::size_t n = s.size();
        const auto col = [](std::size_t p) { return static_cast<int>(p) + 1; };
        while (pos < n && isBlank(s[pos]))
            ++pos;
        if (pos >= n || s[pos] != '"') {
            // The original form: the rest of the line, trimmed, up to a comment.
            std::size_t end = s.find(';', pos);
            if (end == std::string_view::npos) end = n;
            while (end > pos && isBlank(s[end - 1]))
                --end;
            st.data = std::string(s.substr(pos, end - pos));
            if (end > pos) st.endColumn = col(end);
            return;
        }
        const std::size_t open = pos;
        std::size_t q = open + 1;
        bool closed = false;
        while (q < n) {
            const char c = s[q];
            if (c == '"') {
                closed = true;
                ++q;
                break;
            }
            if (c != '\\') {
                st.data += c;
                ++q;
                continue;
            }
            if (q + 1 >= n) break;
            const char e = s[q + 1];
            std::size_t length = 2;
            switch (e) {
            case 'n':
                st.data += '\n';
                break;
            case 't':
                st.data += '\t';
                break;
            case 'r':
                st.data += '\r';
                break;
            case '0':
                st.data += '\0';
                break;
            case '\\':
                st.data += '\\';
                break;
            case '"':
                st.data += '"';
                break;
            case '\'':
                st.data += '\'';
                break;
            case 'x': {
                const auto hex = [&](std::size_t i) {
                    return i < n && std::isxdigit(static_cast<unsigned char>(s[i]));
                };
                if (hex(q + 2) && hex(q + 3)) {
                    st.data +=
                        static_cast<char>(std::stoi(std::string(s.substr(q + 2, 2)), nullptr, 16));
                    length = 4;
                } else {
                    error(st.line, Token{s.substr(q, 2), col(q), col(q + 2)},
                          "'\\x' needs two hex digits", "write a byte as \\x41");
                    st.broken = true;
                }
                break;
            }
            default:
                error(st.line, Token{s.substr(q, 2), col(q), col(q + 2)},
                      "unknown escape " + quoted(s.substr(q, 2)),
                      "use \\n \\t \\r \\0 \\\\ \\\" or \\xHH");
                st.broken = true;
            }
            q += length;
        }
        if (!closed) {
            std::size_t end = n;
            while (end > open && isBlank(s[end - 1]))
                --end;
            error(st.line, Token{s.substr(open, end - open), col(open), col(end)},
                  "unterminated string", "end it with '\"'");
            st.broken = true;
            st.endColumn = col(end);
            return;
        }
        st.endColumn = col(q);
        while (q < n && isBlank(s[q]))
            ++q;
        if (q < n && s[q] != ';') {
            std::size_t end = s.find(';', q);
            if (end == std::string_view::npos) end = n;
            while (end > q && isBlank(s[end - 1]))
                --end;
            error(st.line, Token{s.substr(q, end - q), col(q), col(end)},
                  "unexpected text after the string", "a comment starts with ';'");
            st.broken = true;
        }
    }

    // `include "PATH"`: the path between double quotes, nothing after it but a comment.
    void parseIncludePath(std::string_view s, std::size_t pos, Statement& st) {
        const std::size_t n = s.size();
        const auto col = [](std::size_t p) { return static_cast<int>(p) + 1; };
        while (pos < n && isBlank(s[pos]))
            ++pos;
        std::size_t end = s.find(';', pos);
        if (end == std::string_view::npos) end = n;
        while (end > pos && isBlank(s[end - 1]))
            --end;
        const Token all{s.substr(pos, end - pos), col(pos), col(end)};
        st.broken = true;
        if (end > pos) st.endColumn = col(end);
        const std::size_t close = pos < n && s[pos] == '"' ? s.find('"', pos + 1) : s.npos;
        if (close == s.npos || close >= end) {
            error(st.line, pos < end ? all : st.word,
                  pos < end && s[pos] == '"' ? "unterminated file name"
                                             : "'include' takes a file name in double quotes",
                  "write include \"lib/math.asm\"");
            return;
        }
        if (close + 1 != end) {
            error(st.line, Token{s.substr(close + 1, end - close - 1), col(close + 1), col(end)},
                  "unexpected text after the file name", "a comment starts with ';'");
            return;
        }
        st.data = std::string(s.substr(pos + 1, close - pos - 1));
        if (st.data.empty()) {
            error(st.line, all, "empty file name");
            return;
        }
        st.operands.push_back(all);
        st.broken = false;
    }

    // ---- pass 1: placing ---------------------------------------------------------------------

    void placeStatement(Statement& st) {
        if (!st.labels.empty()) afterTerminator_.clear();
        for (const Token& label : st.labels)
            defineLabel(label, st.line);

        switch (st.kind) {
        case StatementKind::Empty:
        case StatementKind::Invalid:
        case StatementKind::Include:
            return;
        case StatementKind::Instruction:
            sizeInstruction(st);
            break;
        case StatementKind::Db:
            st.size = static_cast<std::int64_t>(st.data.size()) + 1;
            break;
        case StatementKind::Dw:
        case StatementKind::Dd:
        case StatementKind::Byte: {
            if (st.operands.empty() && !st.broken) {
                error(st.line, st.word,
                      quoted(toLower(st.word.text)) + " takes at least one value");
                st.broken = true;
            }
            const int unit = st.kind == StatementKind::Dw   ? 4
                             : st.kind == StatementKind::Dd ? 8
                                                            : 1;
            st.size = unit * static_cast<std::int64_t>(st.operands.size());
            break;
        }
        case StatementKind::Equ:
            defineConstant(st);
            return;
        case StatementKind::Org:
            moveLocation(st);
            return;
        }
        place(st);
    }

    void sizeInstruction(Statement& st) {
        const std::string name = toLower(st.word.text);
        // `jmp rA` is jmpr: the mnemonic a reader expects, the encoding the machine needs.
        if (st.info->opcode == Opcode::Jmp && st.operands.size() == 1 &&
            parseRegister(st.operands[0].text) && !symbols_.count(std::string(st.operands[0].text)))
            st.info = instructionByOpcode(static_cast<std::uint8_t>(Opcode::Jmpr));
        st.size = st.info->size();

        if (!st.broken && static_cast<int>(st.operands.size()) != st.info->operandCount) {
            const int count = st.info->operandCount;
            std::string message = quoted(name) + " takes ";
            if (count == 0)
                message += "no operands";
            else
                message += std::to_string(count) + (count == 1 ? " operand: " : " operands: ") +
                           signature(*st.info);
            Token at = st.word;
            if (static_cast<int>(st.operands.size()) > count) {
                at = st.operands[static_cast<std::size_t>(count)];
                at.endColumn = st.operands.back().endColumn;
            }
            error(st.line, at, message);
            st.broken = true;
        }

        if (!afterTerminator_.empty()) {
            warning(st.line, st.word, "unreachable code after " + quoted(afterTerminator_),
                    "nothing jumps here; add a label if something should");
            afterTerminator_.clear();
        }
        if (isTerminator(st.info)) afterTerminator_ = name;
    }

    void place(Statement& st) {
        st.address = location_;
        const std::int64_t end = location_ + st.size;
        location_ = end;
        if (st.size <= 0) return;
        const Token at{st.word.text, st.column, st.endColumn};
        if (end > kTelemetryBase) {
            memoryFull_ = true;
            if (!overflowReported_) {
                overflowReported_ = true;
                if (end > kMemorySize)
                    error(st.line, at,
                          "does not fit in memory: it would end at address " +
                              std::to_string(end - 1) + ", the last is 65535");
                else
                    error(st.line, at,
                          "emits into the read-only telemetry block (" +
                              std::to_string(kTelemetryBase) + "-65535)",
                          "code and data must end below address " + std::to_string(kTelemetryBase));
            }
            return;
        }
        for (std::int64_t a = st.address; a < end; ++a) {
            if (const int other = owner_[static_cast<std::size_t>(a)]) {
                error(st.line, at, "overlaps bytes emitted at " + lineText(other),
                      "address " + std::to_string(a) + " is already used");
                return;
            }
        }
        std::fill(owner_.begin() + st.address, owner_.begin() + end, st.line);
        st.emits = true;
    }

    void defineLabel(const Token& token, int line) {
        Entry entry;
        entry.symbol = Symbol{Symbol::Kind::Label, location_, line, token.column};
        entry.resolved = true;
        define(token, line, entry, "label");
    }

    bool define(const Token& token, int line, const Entry& entry, const char* what) {
        const std::string name(token.text);
        auto [it, inserted] = symbols_.try_emplace(name, entry);
        if (!inserted) {
            error(line, token, std::string("duplicate ") + what + " " + quoted(name),
                  "first defined at " + lineText(it->second.symbol.line));
            return false;
        }
        order_.push_back(&*it);
        if (const PredefinedName* predefined = findPredefinedName(name))
            warning(line, token,
                    std::string(what) + " " + quoted(name) + " shadows the predefined name (" +
                        name + " = " + std::to_string(predefined->value) + ")",
                    "this program's value is used; rename it to keep the predefined one");
        return true;
    }

    void defineConstant(Statement& st) {
        if (st.broken) return;
        if (st.operands.size() != 2) {
            error(st.line, st.operands.size() > 2 ? st.operands[2] : st.word,
                  "'equ' takes 2 operands: NAME, value");
            return;
        }
        const Token& name = st.operands[0];
        if (!isLabelName(name.text)) {
            error(st.line, name, "invalid constant name " + quoted(name.text),
                  "a name is letters, digits, '_' and '.', not starting with a digit");
            return;
        }
        Entry entry;
        entry.symbol = Symbol{Symbol::Kind::Constant, 0, st.line, name.column};
        entry.valueToken = st.operands[1];
        entry.valueLine = st.line;
        // A literal or an already known name resolves now, so `org` can use it; names defined
        // later (or predefined ones a later label may shadow) wait for the end of pass 1.
        const std::string_view value = entry.valueToken.text;
        if (looksNumeric(value)) {
            if (const auto v = evaluateInteger(
                    entry.valueToken, st.line,
                    IntegerContext{
                        kInt64Min, kInt64Max,
                        "'equ' takes integers; write floating values in 'fset' or 'dd'"}))
                entry.symbol.value = *v;
            entry.resolved = true;
        } else if (auto it = symbols_.find(std::string(value));
                   it != symbols_.end() && it->second.resolved) {
            it->second.used = true;
            entry.symbol.value = it->second.symbol.value;
            entry.resolved = true;
        }
        define(name, st.line, entry, "constant");
    }

    void moveLocation(Statement& st) {
        afterTerminator_.clear();
        overflowReported_ = false;
        if (st.broken) return;
        if (st.operands.size() != 1) {
            error(st.line, st.operands.size() > 1 ? st.operands[1] : st.word,
                  "'org' takes 1 operand: address");
            return;
        }
        const Token& operand = st.operands[0];
        std::optional<std::int64_t> value;
        const IntegerContext range{0, kMemorySize, nullptr};
        if (looksNumeric(operand.text) || !isLabelName(operand.text)) {
            value = evaluateInteger(operand, st.line, range);
        } else if (auto it = symbols_.find(std::string(operand.text)); it != symbols_.end()) {
            it->second.used = true;
            if (it->second.resolved)
                value = it->second.symbol.value;
            else
                error(st.line, operand,
                      "'org' needs an address known at this point; " + quoted(operand.text) +
                          " depends on names defined later");
        } else if (const PredefinedName* predefined = findPredefinedName(operand.text)) {
            value = predefined->value;
        } else {
            error(st.line, operand,
                  "'org' needs an address known at this point; " + quoted(operand.text) +
                      " is not defined before this line");
        }
        if (!value) return;
        if (*value < 0 || *value > kMemorySize) {
            error(st.line, operand,
                  "address " + std::to_string(*value) + " out of range (0 to 65536)");
            return;
        }
        location_ = *value;
    }

    // ---- names -------------------------------------------------------------------------------

    void resolveConstants() {
        for (SymbolNode* node : order_) {
            Entry& entry = node->second;
            if (!entry.resolved) resolveConstant(entry, node->first, 0);
        }
    }

    std::optional<std::int64_t> resolveConstant(Entry& entry, const std::string& name, int depth) {
        if (entry.resolved) return entry.symbol.value;
        if (entry.visiting || depth > 256) {
            error(entry.valueLine, entry.valueToken,
                  entry.visiting ? "circular definition of " + quoted(name)
                                 : "definition chain of " + quoted(name) + " is too long");
            entry.resolved = true; // reported once
            return std::nullopt;
        }
        entry.visiting = true;
        const auto value =
            evaluateInteger(entry.valueToken, entry.valueLine,
                            IntegerContext{kInt64Min, kInt64Max, nullptr}, depth + 1);
        entry.visiting = false;
        if (entry.resolved) return std::nullopt; // a cycle through this entry was reported
        entry.resolved = true;
        entry.symbol.value = value.value_or(0);
        return value;
    }

    std::optional<std::int64_t> lookup(const Token& token, int line, int depth = 0) {
        const std::string name(token.text);
        if (auto it = symbols_.find(name); it != symbols_.end()) {
            it->second.used = true;
            if (it->second.resolved) return it->second.symbol.value;
            return resolveConstant(it->second, name, depth);
        }
        if (const PredefinedName* predefined = findPredefinedName(name)) return predefined->value;
        error(line, token, "undefined label " + quoted(name), nearestNames(name));
        return std::nullopt;
    }

    // The defined names nearest to `name`, for the undefined-label hint.
    std::string nearestNames(const std::string& name) {
        if (auto it = hintCache_.find(name); it != hintCache_.end()) return it->second;
        std::string hint;
        // Bounded so a file full of typos stays fast.
        if (hintCache_.size() < 64) {
            struct Candidate {
                std::string_view name;
                int distance;
                int prefix;
            };
            std::vector<Candidate> best;
            int bestDistance = 1 << 30;
            const auto consider = [&](std::string_view candidate) {
                if (candidate.size() > name.size() + 2 || candidate.size() + 2 < name.size())
                    return;
                const int distance = editDistance(name, candidate);
                if (distance > bestDistance || !closeEnough(distance, name)) return;
                if (distance < bestDistance) best.clear(), bestDistance = distance;
                best.push_back({candidate, distance, commonPrefix(name, candidate)});
            };
            for (const auto& [candidate, entry] : symbols_)
                consider(candidate);
            for (const PredefinedName& predefined : predefinedNames())
                if (!symbols_.count(std::string(predefined.name))) consider(predefined.name);
            std::sort(best.begin(), best.end(), [](const Candidate& a, const Candidate& b) {
                return a.prefix != b.prefix ? a.prefix > b.prefix : a.name < b.name;
            });
            std::vector<std::string> names;
            for (std::size_t i = 0; i < best.size() && i < 3; ++i)
                names.emplace_back(best[i].name);
            hint = didYouMean(names);
        }
        hintCache_.emplace(name, hint);
        return hint;
    }

    std::optional<std::int64_t> evaluateInteger(const Token& token, int line,
                                                const IntegerContext& context, int depth = 0) {
        std::optional<std::int64_t> value;
        bool fromName = false;
        if (looksNumeric(token.text)) {
            const IntegerResult r = parseInteger(token.text);
            if (r.status == NumberStatus::Ok) {
                value = r.value;
            } else if (r.status == NumberStatus::OutOfRange) {
                error(line, token,
                      "number " + std::string(token.text) + " out of range (" + rangeText(context) +
                          ")");
                return std::nullopt;
            } else {
                const bool isFloat = parseFloat(token.text).status != NumberStatus::Bad;
                error(line, token, "bad number literal " + quoted(token.text),
                      isFloat && context.floatHint ? context.floatHint : "");
                return std::nullopt;
            }
        } else if (isLabelName(token.text)) {
            value = lookup(token, line, depth);
            fromName = true;
        } else {
            error(line, token, "expected a number or a label, not " + quoted(token.text),
                  token.text.front() == '\''
                      ? "there are no character literals; write the character's code"
                      : "");
            return std::nullopt;
        }
        if (value && (*value < context.min || *value > context.max)) {
            error(line, token,
                  (fromName ? "value of " + quoted(token.text) + " (" + std::to_string(*value) + ")"
                            : "number " + std::string(token.text)) +
                      " out of range (" + rangeText(context) + ")");
            return std::nullopt;
        }
        return value;
    }

    static std::string rangeText(const IntegerContext& context) {
        return std::to_string(context.min) + " to " + std::to_string(context.max);
    }

    // ---- pass 2: encoding --------------------------------------------------------------------

    void encode(Statement& st) {
        std::vector<std::uint8_t> bytes;
        switch (st.kind) {
        case StatementKind::Instruction:
            bytes = encodeInstruction(st);
            break;
        case StatementKind::Db:
            bytes.assign(st.data.begin(), st.data.end());
            bytes.push_back(0);
            break;
        case StatementKind::Dw:
            for (const Token& operand : st.operands) {
                const auto v =
                    st.broken ? std::nullopt
                              : evaluateInteger(operand, st.line,
                                                IntegerContext{kMinImm32, kMaxImm32,
                                                               "use 'dd' for floating values"});
                appendLittleEndian(bytes, static_cast<std::uint64_t>(v.value_or(0)), 4);
            }
            break;
        case StatementKind::Dd:
            for (const Token& operand : st.operands) {
                const auto v = st.broken ? std::nullopt : evaluateDouble(operand, st, nullptr);
                appendDouble(bytes, v.value_or(0.0));
            }
            break;
        case StatementKind::Byte:
            for (const Token& operand : st.operands) {
                const auto v = st.broken ? std::nullopt
                                         : evaluateInteger(operand, st.line,
                                                           IntegerContext{-128, 255, nullptr});
                bytes.push_back(static_cast<std::uint8_t>(v.value_or(0)));
            }
            break;
        default:
            return;
        }
        if (!st.emits) return;
        bytes.resize(static_cast<std::size_t>(st.size), 0);
        std::copy(bytes.begin(), bytes.end(), program_.image.begin() + st.address);
        SourceSpan span;
        span.address = static_cast<std::uint32_t>(st.address);
        span.size = static_cast<std::uint32_t>(st.size);
        const LineRef ref = refOf(st.line);
        span.line = ref.line;
        span.file = ref.file;
        span.column = st.column;
        span.endColumn = st.endColumn;
        span.isCode = st.kind == StatementKind::Instruction;
        program_.spans.push_back(span);
    }

    static void appendLittleEndian(std::vector<std::uint8_t>& bytes, std::uint64_t value,
                                   int count) {
        for (int i = 0; i < count; ++i)
            bytes.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
    }
    static void appendDouble(std::vector<std::uint8_t>& bytes, double value) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        appendLittleEndian(bytes, bits, 8);
    }

    std::vector<std::uint8_t> encodeInstruction(Statement& st) {
        const InstructionInfo& info = *st.info;
        std::vector<std::uint8_t> bytes{static_cast<std::uint8_t>(info.opcode)};
        if (st.broken) return bytes;
        const std::string name = toLower(st.word.text);
        for (int i = 0; i < info.operandCount; ++i) {
            const Token& operand = st.operands[static_cast<std::size_t>(i)];
            const OperandKind kind = info.operands[static_cast<std::size_t>(i)];
            switch (kind) {
            case OperandKind::IntReg:
            case OperandKind::FloatReg:
                bytes.push_back(encodeRegister(operand, kind, name, st.line));
                break;
            case OperandKind::Imm32:
            case OperandKind::Address: {
                if (rejectRegister(operand, name, kind, st.line)) {
                    appendLittleEndian(bytes, 0, 4);
                    break;
                }
                const IntegerContext context =
                    kind == OperandKind::Imm32
                        ? IntegerContext{kMinImm32, kMaxImm32,
                                         "'set' takes integers; use 'fset' for floating values"}
                        : IntegerContext{0, kMaxImm32, nullptr};
                const auto v = evaluateInteger(operand, st.line, context);
                if (v && kind == OperandKind::Address && *v >= kMemorySize)
                    warning(st.line, operand,
                            "jump target " + std::to_string(*v) + " is outside memory (0-65535)");
                appendLittleEndian(bytes, static_cast<std::uint64_t>(v.value_or(0)), 4);
                break;
            }
            case OperandKind::Float64:
                appendDouble(bytes, evaluateDouble(operand, st, name.c_str()).value_or(0.0));
                break;
            }
        }
        return bytes;
    }

    std::uint8_t encodeRegister(const Token& operand, OperandKind kind, const std::string& name,
                                int line) {
        const char letter = kind == OperandKind::IntReg ? 'r' : 'f';
        const std::string range = std::string{letter} + "0-" + letter + "15";
        const auto reg = parseRegister(operand.text);
        if (!reg || reg->kind != letter) {
            std::string hint;
            if (reg && reg->number <= 15)
                hint = didYouMean({std::string{letter} + std::to_string(reg->number)});
            else if (!reg && looksFloat(operand.text))
                hint = std::string("load the number into a register with '") +
                       (letter == 'r' ? "set" : "fset") + "' first";
            error(line, operand,
                  quoted(name) + " takes " + letter + " registers (" + range + ") here, not " +
                      quoted(operand.text),
                  hint);
            return 0;
        }
        if (reg->number > 15) {
            error(line, operand,
                  "register " + quoted(operand.text) + " out of range (" + range + ")");
            return 0;
        }
        return static_cast<std::uint8_t>(reg->number);
    }

    // A register where a number or label belongs: say so instead of "undefined label 'r1'".
    bool rejectRegister(const Token& operand, const std::string& name, OperandKind kind, int line) {
        if (!parseRegister(operand.text) || symbols_.count(std::string(operand.text))) return false;
        std::string hint;
        const char kind0 = parseRegister(operand.text)->kind;
        if (name == "set" && kind0 == 'r') hint = didYouMean({"mov"});
        if (name == "fset" && kind0 == 'f') hint = didYouMean({"fmov"});
        const char* what = kind == OperandKind::Address
                               ? " takes a label or address here, not register "
                               : " takes a number or label here, not register ";
        error(line, operand, quoted(name) + what + quoted(operand.text), hint);
        return true;
    }

    std::optional<double> evaluateDouble(const Token& operand, const Statement& st,
                                         const char* name) {
        if (looksFloat(operand.text)) {
            const FloatResult r = parseFloat(operand.text);
            if (r.status == NumberStatus::Ok) return r.value;
            if (r.status == NumberStatus::OutOfRange)
                error(st.line, operand,
                      "number " + std::string(operand.text) + " out of range for a double");
            else
                error(st.line, operand, "bad number literal " + quoted(operand.text));
            return std::nullopt;
        }
        if (name && rejectRegister(operand, name, OperandKind::Float64, st.line))
            return std::nullopt;
        if (!isLabelName(operand.text)) {
            error(st.line, operand, "expected a number or a label, not " + quoted(operand.text));
            return std::nullopt;
        }
        const auto v = lookup(operand, st.line);
        if (!v) return std::nullopt;
        return static_cast<double>(*v);
    }

    // ---- results -----------------------------------------------------------------------------

    void reportUnusedLabels() {
        for (const SymbolNode* node : order_) {
            const std::string& name = node->first;
            const Entry& entry = node->second;
            // A library's routines are there to be picked from: only the program's own count.
            if (entry.symbol.kind == Symbol::Kind::Label && !entry.used &&
                fileOfLine(entry.symbol.line) == 0)
                warning(entry.symbol.line,
                        Token{name, entry.symbol.column,
                              entry.symbol.column + static_cast<int>(name.size())},
                        "label " + quoted(name) + " is never used");
        }
    }

    void finish() {
        // Moved, not copied, into the program's table: a file of labels holds one table at a time.
        for (const SymbolNode* node : order_) {
            Symbol symbol = node->second.symbol;
            const LineRef ref = refOf(symbol.line);
            symbol.line = ref.line;
            symbol.file = ref.file;
            auto handle = symbols_.extract(node->first);
            program_.symbols.emplace(std::move(handle.key()), symbol);
        }
        order_.clear();
        std::stable_sort(
            program_.spans.begin(), program_.spans.end(),
            [](const SourceSpan& a, const SourceSpan& b) { return a.address < b.address; });
        std::stable_sort(program_.diagnostics.begin(), program_.diagnostics.end(),
                         [](const Diagnostic& a, const Diagnostic& b) {
                             return a.line != b.line ? a.line < b.line : a.column < b.column;
                         });
        reportOmitted(); // last, after the ones it follows
        for (Diagnostic& d : program_.diagnostics) {
            const LineRef ref = refOf(d.line);
            d.line = ref.line;
            if (ref.file != 0) d.file = fileName(ref.file);
        }
    }

    const AssembleOptions& options_;
    Program program_;
    struct LineRun {
        int first = 0; // the first line of the run, numbered from 1 across all files
        int file = 0;
        int firstLocal = 0; // its number in its file
    };
    std::vector<LineRun> runs_;           // sorted by first
    int lineCount_ = 0;                   // every line read, across all files
    std::vector<std::string> identities_; // of program_.includes, index for index
    std::vector<Statement> statements_;
    std::unordered_map<std::string, Entry> symbols_;
    using SymbolNode = std::unordered_map<std::string, Entry>::value_type;
    std::vector<SymbolNode*> order_; // symbols_'s entries in definition order (nodes stay put)
    std::unordered_map<std::string, std::string> hintCache_;
    std::vector<int> owner_; // the line that emitted each byte, 0 for none
    std::int64_t location_ = 0;
    bool overflowReported_ = false;
    bool memoryFull_ = false; // a statement went past the memory below the telemetry block
    std::size_t omitted_ = 0; // diagnostics past kMaxDiagnostics
    bool omittedErrors_ = false;
    std::pair<int, int> firstOmitted_; // its line and column
    std::string afterTerminator_;      // the halt/jmp/jmpr just placed, as written; empty otherwise
};

} // namespace

std::string formatDiagnostic(std::string_view fileName, const Diagnostic& diagnostic) {
    std::string out(diagnostic.file.empty() ? fileName : std::string_view(diagnostic.file));
    out += ':' + std::to_string(diagnostic.line) + ':' + std::to_string(diagnostic.column) + ": ";
    out += diagnostic.severity == Diagnostic::Severity::Error ? "error: " : "warning: ";
    out += diagnostic.message;
    if (!diagnostic.hint.empty()) out += " (" + diagnostic.hint + ")";
    return out;
}

bool Program::ok() const {
    return errorCount() == 0;
}

int Program::errorCount() const {
    return static_cast<int>(
        std::count_if(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
            return d.severity == Diagnostic::Severity::Error;
        }));
}

const SourceSpan* Program::spanAt(std::uint32_t address) const {
    auto it =
        std::upper_bound(spans.begin(), spans.end(), address,
                         [](std::uint32_t a, const SourceSpan& span) { return a < span.address; });
    if (it == spans.begin()) return nullptr;
    --it;
    return address - it->address < it->size ? &*it : nullptr;
}

std::optional<std::uint32_t> Program::addressOfLine(int line) const {
    return addressOfLine(0, line);
}

std::optional<std::uint32_t> Program::addressOfLine(int file, int line) const {
    std::optional<std::uint32_t> best;
    for (const SourceSpan& span : spans)
        if (span.isCode && span.file == file && span.line == line &&
            (!best || span.address < *best))
            best = span.address;
    return best;
}

const std::vector<std::string>& Program::linesOf(int file) const {
    static const std::vector<std::string> kNone;
    if (file == 0) return lines;
    if (file < 0 || static_cast<std::size_t>(file) > includes.size()) return kNone;
    return includes[static_cast<std::size_t>(file) - 1].lines;
}

std::string Program::fileNameOf(int file, std::string_view mainName) const {
    if (file == 0) return fileName.empty() ? std::string(mainName) : fileName;
    if (file < 0 || static_cast<std::size_t>(file) > includes.size()) return {};
    return includes[static_cast<std::size_t>(file) - 1].path;
}

std::optional<int> Program::fileIndexOf(std::string_view path) const {
    if (path == fileName) return 0;
    for (std::size_t i = 0; i < includes.size(); ++i)
        if (includes[i].path == path) return static_cast<int>(i) + 1;
    return std::nullopt;
}

std::optional<std::string> Program::labelAt(std::uint32_t address) const {
    const std::pair<const std::string, Symbol>* best = nullptr;
    for (const auto& entry : symbols)
        if (entry.second.kind == Symbol::Kind::Label && entry.second.value == address &&
            (!best || entry.second.line < best->second.line))
            best = &entry;
    if (!best) return std::nullopt;
    return best->first;
}

std::string Program::sourceLineText(std::uint32_t address) const {
    const SourceSpan* span = spanAt(address);
    const std::vector<std::string>& text = span ? linesOf(span->file) : lines;
    if (!span || span->line < 1 || span->line > static_cast<int>(text.size())) return {};
    const std::string& line = text[static_cast<std::size_t>(span->line) - 1];
    const std::size_t end =
        std::min<std::size_t>(line.size(), static_cast<std::size_t>(span->endColumn - 1));
    std::string_view code = trim(std::string_view(line).substr(0, end));
    const std::string where = span->file == 0 ? "" : " of " + fileNameOf(span->file);
    return "line " + std::to_string(span->line) + where + ": " + std::string(code);
}

Program assemble(std::string_view source) {
    return assemble(source, AssembleOptions{});
}

Program assemble(std::string_view source, const AssembleOptions& options) {
    return Assembler(source, options).run();
}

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
        const std::vector<std::string>& lines = program_.linesOf(f);
        for (std::size_t line = 1; line <= lines.size(); ++line) {
            const int l = static_cast<int>(line);
            row(f, l, lines[line - 1]);
            if (const auto it = readAt_.find({f, l}); it != readAt_.end()) file(it->second);
        }
    }

    void row(int f, int line, const std::string& text) {
        // With includes, each source line says where it is from.
        const std::string source =
            program_.includes.empty()
                ? text
                : program_.fileNameOf(f, "program") + ":" + std::to_string(line) + "  " + text;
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

std::vector<std::string_view> directiveNames() {
    std::vector<std::string_view> names;
    for (const auto& d : kDirectives)
        names.push_back(d.name);
    return names;
}

} // namespace ofs::vm
