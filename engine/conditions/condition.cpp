// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/conditions/condition.h"

#include "vm/assembler_text.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace ofs {

namespace {

using Op = Condition::Op;
using Instruction = Condition::Instruction;

constexpr int kMaxNesting = 64; // parentheses and unary operators: keeps the parser's stack small

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isNameStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}

bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// A telemetry word as the language names it: its condition name (altitude) and its
// predefined name (TM_ALTITUDE), from the telemetry table.
struct TelemetryWord {
    std::string_view condition;
    std::string_view name;
    std::uint32_t address;
};

constexpr TelemetryWord kTelemetryWords[] = {
#define OFS_TM_WORD(name, address, unit, desc, readout, conversion, condition, ...)                \
    {condition, #name, address},
    OFS_TELEMETRY_TABLE(OFS_TM_WORD)
#undef OFS_TM_WORD
};

// The word a condition name (any case) names, or nullptr.
const TelemetryWord* telemetryWord(std::string_view lowered) {
    for (const TelemetryWord& word : kTelemetryWords)
        if (word.condition == lowered) return &word;
    return nullptr;
}

// Every name the language accepts, as a user would write it: for hints.
const std::vector<std::string>& knownNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out{"pc",   "sp",   "zf",     "cf",  "time",
                                     "byte", "word", "double", "text"};
        for (int i = 0; i < 16; ++i) {
            out.push_back("r" + std::to_string(i));
            out.push_back("f" + std::to_string(i));
        }
        for (const TelemetryWord& word : kTelemetryWords) {
            out.emplace_back(word.name);
            out.emplace_back(word.condition);
        }
        for (const vm::PredefinedName& p : vm::predefinedNames())
            if (p.kind == vm::PredefinedName::Kind::Command) out.emplace_back(p.name);
        return out;
    }();
    return names;
}

struct Token {
    enum class Kind { End, Number, Name, Punct, String } kind = Kind::End;
    std::string_view text;
    int column = 1;
    double number = 0.0;
};

class Compiler {
public:
    Compiler(std::string_view text, const vm::Program* program, ConditionNames names)
        : text_(text), program_(program), names_(names) {}

    std::vector<std::string> takeStrings() { return std::move(strings_); }

    std::optional<std::vector<Instruction>> compile(ConditionError* error) {
        if (!advance()) return fail(error);
        if (token_.kind == Token::Kind::End) {
            error_ = {1, "the condition is empty", "write e.g. altitude > 100 or r3 == 0"};
            return fail(error);
        }
        if (!parseOr()) return fail(error);
        if (token_.kind != Token::Kind::End) {
            setError(token_.column, "unexpected '" + std::string(token_.text) + "'",
                     "join conditions with && or ||");
            return fail(error);
        }
        return std::move(code_);
    }

private:
    std::nullopt_t fail(ConditionError* error) const {
        if (error) *error = error_;
        return std::nullopt;
    }

    bool setError(int column, std::string message, std::string hint = {}) {
        error_ = {column, std::move(message), std::move(hint)};
        return false;
    }

    // --- lexer ---
    bool advance() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
        token_ = {};
        token_.column = static_cast<int>(pos_) + 1;
        if (pos_ >= text_.size()) return true;
        const char c = text_[pos_];
        if (std::isdigit(static_cast<unsigned char>(c)) ||
            (c == '.' && pos_ + 1 < text_.size() &&
             std::isdigit(static_cast<unsigned char>(text_[pos_ + 1]))))
            return lexNumber();
        if (isNameStart(c)) {
            const std::size_t start = pos_;
            while (pos_ < text_.size() && isNameChar(text_[pos_]))
                ++pos_;
            token_ = {Token::Kind::Name, text_.substr(start, pos_ - start), token_.column};
            return true;
        }
        static constexpr std::array<std::string_view, 6> kTwoChar{
            "<=", ">=", "==", "!=", "&&", "||"};
        for (std::string_view op : kTwoChar)
            if (text_.substr(pos_, 2) == op) {
                token_ = {Token::Kind::Punct, text_.substr(pos_, 2), token_.column};
                pos_ += 2;
                return true;
            }
        if (std::strchr("<>=!+-*/()[]", c) && c != '\0') {
            token_ = {Token::Kind::Punct, text_.substr(pos_, 1), token_.column};
            ++pos_;
            return true;
        }
        if (c == '"') return lexString();
        if (c == '&' || c == '|')
            return setError(token_.column, std::string("'") + c + "' alone is no operator",
                            std::string("write ") + c + c);
        return setError(token_.column, "unexpected character " + characterAt(pos_));
    }

    // The character at `at` as a message shows it: a whole UTF-8 sequence ('ü', not a lone
    // byte), a control byte or a stray continuation byte as its code ('\x00'), never raw.
    [[nodiscard]] std::string characterAt(std::size_t at) const {
        const auto byte = static_cast<unsigned char>(text_[at]);
        std::size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 1;
        bool whole = byte >= 0x20 && byte != 0x7F && !(byte >= 0x80 && byte < 0xC0) &&
                     at + length <= text_.size();
        for (std::size_t i = 1; whole && i < length; ++i)
            whole = (static_cast<unsigned char>(text_[at + i]) & 0xC0) == 0x80;
        if (whole) return "'" + std::string(text_.substr(at, length)) + "'";
        char code[16];
        std::snprintf(code, sizeof code, "byte 0x%02X", byte);
        return code;
    }

    // "…": no escapes; a text to compare with has no use for a quote or a control character.
    bool lexString() {
        const std::size_t start = pos_;
        const std::size_t close = text_.find('"', start + 1);
        if (close == std::string_view::npos)
            return setError(token_.column, "the string has no closing '\"'");
        token_ = {Token::Kind::String, text_.substr(start + 1, close - start - 1), token_.column};
        pos_ = close + 1;
        return true;
    }

    bool lexNumber() {
        const std::size_t start = pos_;
        const bool hex = text_.substr(pos_, 2) == "0x" || text_.substr(pos_, 2) == "0X";
        if (hex) {
            pos_ += 2;
            while (pos_ < text_.size() && std::isxdigit(static_cast<unsigned char>(text_[pos_])))
                ++pos_;
        } else {
            while (pos_ < text_.size() &&
                   (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.'))
                ++pos_;
            if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
                std::size_t e = pos_ + 1;
                if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
                if (e < text_.size() && std::isdigit(static_cast<unsigned char>(text_[e]))) {
                    pos_ = e;
                    while (pos_ < text_.size() &&
                           std::isdigit(static_cast<unsigned char>(text_[pos_])))
                        ++pos_;
                }
            }
        }
        while (pos_ < text_.size() && (isNameChar(text_[pos_]) || text_[pos_] == '.'))
            ++pos_; // swallow "100km" whole, to say what is wrong with it
        const std::string_view word = text_.substr(start, pos_ - start);
        token_ = {Token::Kind::Number, word, static_cast<int>(start) + 1};
        const char* first = word.data() + (hex ? 2 : 0);
        const char* last = word.data() + word.size();
        if (hex) {
            std::uint64_t value = 0;
            const auto [end, ec] = std::from_chars(first, last, value, 16);
            if (ec == std::errc{} && end == last && first != last) {
                token_.number = static_cast<double>(value);
                return true;
            }
        } else {
            const auto [end, ec] = std::from_chars(first, last, token_.number);
            if (ec == std::errc{} && end == last) return true;
        }
        return setError(token_.column, "'" + std::string(word) + "' is not a number",
                        "numbers read 42, 0x2A, 2.5 or 1e3, in the telemetry's units");
    }

    bool isPunct(std::string_view p) const {
        return token_.kind == Token::Kind::Punct && token_.text == p;
    }

    // --- parser: each level emits stack code for its operands, then its operator ---
    void emit(Op op, std::uint32_t index = 0, double value = 0.0) {
        code_.push_back({op, index, value});
        switch (op) {
        case Op::Constant:
        case Op::IntReg:
        case Op::FloatReg:
        case Op::Pc:
        case Op::Sp:
        case Op::Zf:
        case Op::Cf:
        case Op::Telemetry:
            ++depth_;
            break;
        case Op::ReadByte:
        case Op::ReadWord:
        case Op::ReadDouble:
        case Op::Negate:
        case Op::Not:
        case Op::TextEquals:
            break;
        case Op::Impacted:
        case Op::Halted:
        case Op::Landed:
            ++depth_;
            break;
        default:
            --depth_; // binary: two in, one out
        }
        maxDepth_ = std::max(maxDepth_, depth_);
    }

    bool checkDepth() {
        if (maxDepth_ <= Condition::kMaxStack) return true;
        return setError(token_.column, "the condition is too long to evaluate",
                        "split it into simpler breakpoints");
    }

    bool parseOr() {
        if (!parseAnd()) return false;
        while (isPunct("||")) {
            if (!advance() || !parseAnd()) return false;
            emit(Op::Or);
        }
        return true;
    }

    bool parseAnd() {
        if (!parseCompare()) return false;
        while (isPunct("&&")) {
            if (!advance() || !parseCompare()) return false;
            emit(Op::And);
        }
        return true;
    }

    static std::optional<Op> comparison(const Token& t) {
        if (t.kind != Token::Kind::Punct) return std::nullopt;
        if (t.text == "<") return Op::Less;
        if (t.text == "<=") return Op::LessEqual;
        if (t.text == ">") return Op::Greater;
        if (t.text == ">=") return Op::GreaterEqual;
        if (t.text == "==" || t.text == "=") return Op::Equal;
        if (t.text == "!=") return Op::NotEqual;
        return std::nullopt;
    }

    bool parseCompare() {
        if (!parseSum()) return false;
        const std::optional<Op> op = comparison(token_);
        if (!op) return true;
        if (!advance() || !parseSum()) return false;
        emit(*op);
        if (comparison(token_))
            return setError(token_.column, "comparisons do not chain", "write a < b && b < c");
        return true;
    }

    bool parseSum() {
        if (!parseProduct()) return false;
        while (isPunct("+") || isPunct("-")) {
            const Op op = isPunct("+") ? Op::Add : Op::Subtract;
            if (!advance() || !parseProduct()) return false;
            emit(op);
        }
        return true;
    }

    bool parseProduct() {
        if (!parseUnary()) return false;
        while (isPunct("*") || isPunct("/")) {
            const Op op = isPunct("*") ? Op::Multiply : Op::Divide;
            if (!advance() || !parseUnary()) return false;
            emit(op);
        }
        return true;
    }

    bool parseUnary() {
        if (!isPunct("!") && !isPunct("-") && !isPunct("+")) return parsePrimary();
        if (++nesting_ > kMaxNesting)
            return setError(token_.column, "too deeply nested", "simplify the condition");
        const char op = token_.text[0];
        if (!advance() || !parseUnary()) return false;
        --nesting_;
        if (op == '!') emit(Op::Not);
        if (op == '-') emit(Op::Negate);
        return true;
    }

    bool parsePrimary() {
        if (token_.kind == Token::Kind::Number) {
            emit(Op::Constant, 0, token_.number);
            return checkDepth() && advance();
        }
        if (token_.kind == Token::Kind::Name) return parseName();
        if (isPunct("(")) return parseGroup(")", std::nullopt);
        if (isPunct("[")) return parseGroup("]", Op::ReadWord);
        if (token_.kind == Token::Kind::End)
            return setError(token_.column, "the condition ends too early",
                            "a number, a register or a telemetry name must follow");
        return setError(token_.column, "expected a value, found '" + std::string(token_.text) + "'",
                        "a number, a register or a telemetry name goes here");
    }

    // "(" or ")" … or a memory read "[" … "]"; `read` says what it reads.
    bool parseGroup(std::string_view close, std::optional<Op> read) {
        const int open = token_.column;
        if (++nesting_ > kMaxNesting)
            return setError(open, "too deeply nested", "simplify the condition");
        if (!advance() || !parseOr()) return false;
        --nesting_;
        if (!isPunct(close))
            return setError(token_.column, "missing '" + std::string(close) +
                                               "' for the one at column " + std::to_string(open));
        if (read) emit(*read);
        return advance();
    }

    bool parseName() {
        const Token name = token_;
        const std::string low = lower(name.text);
        if (!advance()) return false;
        if (low == "byte" || low == "word" || low == "double") {
            if (!isPunct("["))
                return setError(token_.column,
                                "'" + low + "' reads memory: write " + low + "[ADDRESS]");
            const Op read = low == "byte"   ? Op::ReadByte
                            : low == "word" ? Op::ReadWord
                                            : Op::ReadDouble;
            return parseGroup("]", read);
        }
        if (low == "text") return parseText();
        if (emitName(low, name.text)) return checkDepth();
        std::string hint = nearestConditionName(name.text, program_);
        hint = hint.empty()
                   ? "names are r0-r15, f0-f15, pc, sp, zf, cf, time and telemetry such as "
                     "altitude or TM_VSPEED"
                   : "did you mean '" + hint + "'?";
        return setError(name.column, "unknown name '" + std::string(name.text) + "'", hint);
    }

    // text(ADDRESS) == "…" or text(ADDRESS) != "…", a comparison of its own.
    bool parseText() {
        if (!isPunct("("))
            return setError(token_.column, "'text' reads memory: write text(ADDRESS) == \"…\"");
        if (!parseGroup(")", std::nullopt)) return false;
        const bool equal = isPunct("==") || isPunct("=");
        if (!equal && !isPunct("!="))
            return setError(token_.column, "text(…) is compared with a string",
                            "write text(256) == \"Hello world\"");
        if (!advance()) return false;
        if (token_.kind != Token::Kind::String)
            return setError(token_.column, "expected a string in double quotes",
                            "write text(256) == \"Hello world\"");
        strings_.emplace_back(token_.text);
        emit(Op::TextEquals, static_cast<std::uint32_t>(strings_.size() - 1));
        if (!equal) emit(Op::Not);
        return advance();
    }

    bool emitName(const std::string& low, std::string_view original) {
        if (names_ == ConditionNames::Mission &&
            (low == "impacted" || low == "halted" || low == "landed")) {
            emit(low == "impacted" ? Op::Impacted : low == "halted" ? Op::Halted : Op::Landed);
            return true;
        }
        if (const auto reg = vm::text::parseRegister(low);
            reg && reg->number <= 15 && low.size() <= 3) {
            emit(reg->kind == 'r' ? Op::IntReg : Op::FloatReg,
                 static_cast<std::uint32_t>(reg->number));
            return true;
        }
        if (low == "pc" || low == "sp" || low == "zf" || low == "cf") {
            emit(low == "pc" ? Op::Pc : low == "sp" ? Op::Sp : low == "zf" ? Op::Zf : Op::Cf);
            return true;
        }
        if (low == "time") {
            emit(Op::Telemetry, static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP),
                 1e-3);
            return true;
        }
        if (const TelemetryWord* word = telemetryWord(low)) {
            emit(Op::Telemetry, word->address, 1.0);
            return true;
        }
        const vm::PredefinedName* p = vm::findPredefinedName(upper(original));
        if (!p) return emitSymbol(original);
        if (p->kind == vm::PredefinedName::Kind::Telemetry)
            emit(Op::Telemetry, p->value, 1.0);
        else
            emit(Op::Constant, 0, static_cast<double>(p->value));
        return true;
    }

    // The program's labels and equ constants, case-sensitive as in the assembler.
    bool emitSymbol(std::string_view name) {
        if (!program_) return false;
        const auto it = program_->symbols.find(std::string(name));
        if (it == program_->symbols.end()) return false;
        emit(Op::Constant, 0, static_cast<double>(it->second.value));
        return true;
    }

    std::string_view text_;
    const vm::Program* program_;
    ConditionNames names_;
    std::vector<std::string> strings_;
    std::size_t pos_ = 0;
    Token token_;
    ConditionError error_;
    std::vector<Instruction> code_;
    int depth_ = 0;
    int maxDepth_ = 0;
    int nesting_ = 0;
};

bool truthy(double v) {
    return v != 0.0 && !std::isnan(v);
}

double readMemory(const vm::Machine& m, Op op, double address) {
    const std::uint32_t size = op == Op::ReadByte ? 1 : op == Op::ReadWord ? 4 : 8;
    if (!(address >= 0.0) || address != std::floor(address) ||
        address > static_cast<double>(vm::kMemorySize - size))
        return std::numeric_limits<double>::quiet_NaN();
    const auto a = static_cast<std::uint32_t>(address);
    switch (op) {
    case Op::ReadByte:
        return m.memory()[a];
    case Op::ReadWord:
        return static_cast<std::int32_t>(m.readWord(a));
    default:
        return m.readDouble(a);
    }
}

// The text at `address`, ended by a zero byte (or by the end of memory), is `expected`.
bool textAt(const vm::Machine& m, double address, const std::string& expected) {
    if (!(address >= 0.0) || address != std::floor(address) ||
        address + static_cast<double>(expected.size()) > vm::kMemorySize)
        return false;
    const auto a = static_cast<std::size_t>(address);
    const auto memory = m.memory();
    if (!std::equal(expected.begin(), expected.end(), memory.begin() + a,
                    [](char c, std::uint8_t b) { return static_cast<std::uint8_t>(c) == b; }))
        return false;
    const std::size_t end = a + expected.size();
    return end == memory.size() || memory[end] == 0;
}

} // namespace

std::string ConditionError::text() const {
    std::string out = "column " + std::to_string(column) + ": " + message;
    if (!hint.empty()) out += "; " + hint;
    return out;
}

std::optional<Condition> Condition::compile(std::string_view text, ConditionError* error,
                                            const vm::Program* program, ConditionNames names) {
    Compiler compiler(text, program, names);
    auto code = compiler.compile(error);
    if (!code) return std::nullopt;
    Condition c;
    c.text_ = std::string(vm::text::trim(text));
    c.code_ = std::move(*code);
    c.strings_ = compiler.takeStrings();
    return c;
}

bool Condition::readsTelemetry() const {
    return std::any_of(code_.begin(), code_.end(),
                       [](const Instruction& i) { return i.op == Op::Telemetry; });
}

double Condition::evaluate(const vm::Machine& m, const ConditionContext* context) const {
    if (code_.empty()) return 1.0;
    // One switch per instruction, operands in place on the stack: a breakpoint on a hot loop
    // asks this at every pass.
    double stack[kMaxStack + 1];
    double* top = stack; // one past the top value
    const vm::Registers& regs = m.registers();
    const auto binary = [&top](auto f) {
        top[-2] = f(top[-2], top[-1]);
        --top;
    };
    for (const Instruction& i : code_) {
        switch (i.op) {
        case Op::Constant:
            *top++ = i.value;
            break;
        case Op::IntReg:
            *top++ = static_cast<std::int32_t>(regs.r[i.index]);
            break;
        case Op::FloatReg:
            *top++ = regs.f[i.index];
            break;
        case Op::Pc:
            *top++ = regs.pc;
            break;
        case Op::Sp:
            *top++ = regs.sp;
            break;
        case Op::Zf:
            *top++ = regs.zf ? 1.0 : 0.0;
            break;
        case Op::Cf:
            *top++ = regs.cf ? 1.0 : 0.0;
            break;
        case Op::Telemetry:
            *top++ = (context && context->telemetry ? context->telemetry->read(i.index)
                                                    : m.readDouble(i.index)) *
                     i.value;
            break;
        case Op::TextEquals:
            top[-1] = textAt(m, top[-1], strings_[i.index]) ? 1.0 : 0.0;
            break;
        case Op::Impacted:
            *top++ = context && context->impacted ? 1.0 : 0.0;
            break;
        case Op::Halted:
            *top++ = context && context->halted ? 1.0 : 0.0;
            break;
        case Op::Landed:
            *top++ = context && context->landed ? 1.0 : 0.0;
            break;
        case Op::ReadByte:
        case Op::ReadWord:
        case Op::ReadDouble:
            top[-1] = readMemory(m, i.op, top[-1]);
            break;
        case Op::Negate:
            top[-1] = -top[-1];
            break;
        case Op::Not:
            top[-1] = truthy(top[-1]) ? 0.0 : 1.0;
            break;
        case Op::Add:
            binary([](double a, double b) { return a + b; });
            break;
        case Op::Subtract:
            binary([](double a, double b) { return a - b; });
            break;
        case Op::Multiply:
            binary([](double a, double b) { return a * b; });
            break;
        case Op::Divide:
            binary([](double a, double b) { return a / b; });
            break;
        case Op::Less:
            binary([](double a, double b) { return a < b ? 1.0 : 0.0; });
            break;
        case Op::LessEqual:
            binary([](double a, double b) { return a <= b ? 1.0 : 0.0; });
            break;
        case Op::Greater:
            binary([](double a, double b) { return a > b ? 1.0 : 0.0; });
            break;
        case Op::GreaterEqual:
            binary([](double a, double b) { return a >= b ? 1.0 : 0.0; });
            break;
        case Op::Equal:
            binary([](double a, double b) { return a == b ? 1.0 : 0.0; });
            break;
        case Op::NotEqual:
            binary([](double a, double b) { return a != b ? 1.0 : 0.0; });
            break;
        case Op::And:
            binary([](double a, double b) { return truthy(a) && truthy(b) ? 1.0 : 0.0; });
            break;
        case Op::Or:
            binary([](double a, double b) { return truthy(a) || truthy(b) ? 1.0 : 0.0; });
            break;
        }
    }
    return stack[0];
}

bool Condition::holds(const vm::Machine& machine, const ConditionContext* context) const {
    return truthy(evaluate(machine, context));
}

std::string nearestConditionName(std::string_view word, const vm::Program* program) {
    // As the assembler's hints: smallest edit distance, ties to the longest common prefix.
    const std::string low = lower(word);
    const std::string* best = nullptr;
    int bestDistance = std::numeric_limits<int>::max(), bestPrefix = -1;
    const auto consider = [&](const std::string& name) {
        const std::string candidate = lower(name);
        const int d = vm::text::editDistance(low, candidate);
        const int prefix = vm::text::commonPrefix(low, candidate);
        if (d < bestDistance || (d == bestDistance && prefix > bestPrefix)) {
            best = &name;
            bestDistance = d;
            bestPrefix = prefix;
        }
    };
    for (const std::string& name : knownNames())
        consider(name);
    if (program)
        for (const auto& [name, symbol] : program->symbols)
            consider(name);
    if (!best || !vm::text::closeEnough(bestDistance, low)) return {};
    return *best;
}

} // namespace ofs
