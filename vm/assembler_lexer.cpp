// SPDX-License-Identifier: GPL-3.0-or-later
// Pass 1's lexing: one line into a Statement (vm/assembler_lexer.h).
#include "vm/assembler_lexer.h"

#include "vm/assembler_text.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace ofs::vm::assembly {

using namespace text;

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

namespace {

class Lexer {
public:
    explicit Lexer(std::vector<Diagnostic>& diagnostics) : diagnostics_(diagnostics) {}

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

private:
    void error(int line, const Token& at, std::string message, std::string hint = {}) {
        Diagnostic d;
        d.severity = Diagnostic::Severity::Error;
        d.line = line;
        d.column = at.column;
        d.endColumn = std::max(at.endColumn, at.column + 1);
        d.message = std::move(message);
        d.hint = std::move(hint);
        diagnostics_.push_back(std::move(d));
    }

    std::vector<Diagnostic>& diagnostics_;
};

} // namespace

Statement parseLine(std::string_view text, int line, std::vector<Diagnostic>& diagnostics) {
    return Lexer(diagnostics).parseLine(text, line);
}

} // namespace ofs::vm::assembly
