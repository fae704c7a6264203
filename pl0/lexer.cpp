// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/lexer.h"

#include "vm/assembler_text.h"

#include <cctype>
#include <cstdlib>

namespace ofs::pl0 {

namespace {

bool isNameStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}

bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isDigit(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

class Lexer {
public:
    Lexer(std::string_view source, Diagnostics& diagnostics)
        : source_(source), diagnostics_(diagnostics) {}

    std::vector<Token> run() {
        std::vector<Token> tokens;
        // A stray character counts as an item too: a file of three million of them stops at
        // the limit instead of making (and counting) three million errors.
        std::size_t items = 0;
        while (skipBlanksAndComments()) {
            if (items++ >= kMaxTokens) {
                diagnostics_.error(line_, column(), 1,
                                   "the program has more than " + std::to_string(kMaxTokens) +
                                       " names, numbers and symbols",
                                   "a program that fits in the memory has far fewer; is this "
                                   "file generated?");
                break;
            }
            Token t;
            t.line = line_;
            t.column = column();
            const std::size_t start = pos_;
            const char c = source_[pos_];
            if (isNameStart(c)) {
                while (pos_ < source_.size() && isNameChar(source_[pos_]))
                    ++pos_;
                t.kind = Token::Kind::Name;
                t.text = vm::text::toLower(source_.substr(start, pos_ - start));
            } else if (isDigit(c)) {
                number(t);
            } else if (c == '"') {
                string(t);
            } else {
                symbol(t);
            }
            t.length = static_cast<int>(pos_ - start);
            if (t.kind != Token::Kind::String && t.length > static_cast<int>(kMaxTokenLength)) {
                diagnostics_.error(t.line, t.column, t.length, "token too long");
                t.text.resize(kMaxTokenLength);
            }
            if (!t.text.empty() || t.kind != Token::Kind::Symbol) tokens.push_back(std::move(t));
        }
        Token end;
        end.line = line_;
        end.column = column();
        tokens.push_back(end);
        return tokens;
    }

private:
    int column() const { return static_cast<int>(pos_ - lineStart_) + 1; }

    void newLine() {
        ++line_;
        lineStart_ = pos_;
    }

    // Skips blanks and comments; false at the end of the source.
    bool skipBlanksAndComments() {
        while (pos_ < source_.size()) {
            const char c = source_[pos_];
            if (c == '\n') {
                ++pos_;
                newLine();
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                ++pos_;
            } else if (c == '/' && pos_ + 1 < source_.size() && source_[pos_ + 1] == '/') {
                while (pos_ < source_.size() && source_[pos_] != '\n')
                    ++pos_;
            } else if (c == '{') {
                const int line = line_, col = column();
                ++pos_;
                while (pos_ < source_.size() && source_[pos_] != '}') {
                    if (source_[pos_++] == '\n') newLine();
                }
                if (pos_ >= source_.size()) {
                    diagnostics_.error(line, col, 1, "comment not closed",
                                       "a comment opened with '{' ends with '}'");
                    return false;
                }
                ++pos_;
            } else {
                return true;
            }
        }
        return false;
    }

    void number(Token& t) {
        const std::size_t start = pos_;
        while (pos_ < source_.size() && isDigit(source_[pos_]))
            ++pos_;
        bool real = false;
        if (pos_ + 1 < source_.size() && source_[pos_] == '.' && isDigit(source_[pos_ + 1])) {
            real = true;
            ++pos_;
            while (pos_ < source_.size() && isDigit(source_[pos_]))
                ++pos_;
        }
        if (pos_ < source_.size() && (source_[pos_] == 'e' || source_[pos_] == 'E')) {
            std::size_t p = pos_ + 1;
            if (p < source_.size() && (source_[p] == '+' || source_[p] == '-')) ++p;
            if (p < source_.size() && isDigit(source_[p])) {
                real = true;
                pos_ = p;
                while (pos_ < source_.size() && isDigit(source_[pos_]))
                    ++pos_;
            }
        }
        const std::string text(source_.substr(start, pos_ - start));
        t.text = text;
        if (real) {
            t.kind = Token::Kind::Real;
            t.realValue = std::strtod(text.c_str(), nullptr);
            return;
        }
        t.kind = Token::Kind::Integer;
        // Integers are 32-bit. 2147483648 becomes a token so that the parser can take
        // -2147483648 and refuse it anywhere else (parser.cpp, kMaxIntegerHint).
        const std::size_t digits = text.find_first_not_of('0');
        const std::string_view value = digits == std::string::npos
                                           ? std::string_view("0")
                                           : std::string_view(text).substr(digits);
        if (value.size() > 10 ||
            std::strtoll(std::string(value).c_str(), nullptr, 10) > 2147483648LL) {
            const std::string shown = clipped(text);
            diagnostics_.error(t.line, t.column, static_cast<int>(text.size()),
                               "integer " + shown + " does not fit in 32 bits",
                               std::string(kMaxIntegerHint));
            return;
        }
        t.intValue = std::strtoll(std::string(value).c_str(), nullptr, 10);
    }

    // "text": on one line, with the escapes \" \\ \n \t; at most kMaxStringBytes bytes.
    void string(Token& t) {
        t.kind = Token::Kind::String;
        ++pos_;
        bool tooLong = false;
        while (pos_ < source_.size() && source_[pos_] != '"' && source_[pos_] != '\n') {
            const char c = source_[pos_];
            const int col = column();
            ++pos_;
            char byte = c;
            if (c == '\\') {
                const char e = pos_ < source_.size() ? source_[pos_] : '\0';
                if (e == '"' || e == '\\')
                    byte = e;
                else if (e == 'n')
                    byte = '\n';
                else if (e == 't')
                    byte = '\t';
                else {
                    diagnostics_.error(line_, col, 2,
                                       "unknown escape '\\" + std::string(1, e) + "' in a string",
                                       "a string knows \\\" \\\\ \\n and \\t");
                    continue;
                }
                ++pos_;
            } else if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
                diagnostics_.error(line_, col, 1, "control character in a string",
                                   "write a newline as \\n, a tab as \\t");
                continue;
            }
            if (t.text.size() < kMaxStringBytes)
                t.text += byte;
            else
                tooLong = true;
        }
        if (pos_ >= source_.size() || source_[pos_] != '"') {
            diagnostics_.error(t.line, t.column, 1, "string not closed",
                               "a string ends with '\"' on the line it starts");
            return;
        }
        ++pos_;
        if (tooLong)
            diagnostics_.error(t.line, t.column, 1,
                               "string longer than " + std::to_string(kMaxStringBytes) + " bytes",
                               "print it in pieces: print(\"first part\", \"second part\")");
    }

    // A number as a message echoes it: at most 80 bytes (a million digits are one line).
    static std::string clipped(const std::string& text) {
        constexpr std::size_t kMaxEcho = 80;
        return text.size() <= kMaxEcho ? text : text.substr(0, kMaxEcho) + "…";
    }

    void symbol(Token& t) {
        static constexpr std::string_view kTwo[] = {":=", "<=", ">=", "<>"};
        t.kind = Token::Kind::Symbol;
        for (std::string_view two : kTwo)
            if (source_.substr(pos_, 2) == two) {
                t.text = std::string(two);
                pos_ += 2;
                return;
            }
        const char c = source_[pos_];
        static constexpr std::string_view kOne = "+-*/=#<>(),;:.";
        if (kOne.find(c) != std::string_view::npos) {
            t.text = std::string(1, c);
            ++pos_;
            return;
        }
        // Skip a whole UTF-8 sequence so that one stray character is one error.
        std::size_t n = 1;
        while (pos_ + n < source_.size() &&
               (static_cast<unsigned char>(source_[pos_ + n]) & 0xC0) == 0x80)
            ++n;
        diagnostics_.error(t.line, t.column, 1,
                           "unexpected character '" + std::string(source_.substr(pos_, n)) + "'");
        pos_ += n;
    }

    std::string_view source_;
    Diagnostics& diagnostics_;
    std::size_t pos_ = 0;
    std::size_t lineStart_ = 0;
    int line_ = 1;
};

} // namespace

std::vector<Token> tokenize(std::string_view source, Diagnostics& diagnostics) {
    return Lexer(source, diagnostics).run();
}

} // namespace ofs::pl0
