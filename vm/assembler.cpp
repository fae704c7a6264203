// SPDX-License-Identifier: GPL-3.0-or-later
// The assembler: pass 1 splits every line into a statement, sizes it and places it (labels get
// their addresses, `org` moves the location counter); pass 2 resolves names and encodes. Both
// passes keep going after an error so that the user sees every problem at once.
#include "vm/assembler.h"

#include "vm/assembler_lexer.h"
#include "vm/assembler_text.h"
#include "vm/diagnostic_log.h"
#include "vm/isa.h"
#include "vm/line_table.h"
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
using namespace assembly;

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

class Assembler {
public:
    Assembler(std::string_view source, const AssembleOptions& options) : options_(options) {
        program_.lines = SourceLines::split(source);
        program_.fileName = options.fileName;
    }

    Program run() {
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

    void error(int line, const Token& at, std::string message, std::string hint = {}) {
        log_.report(Diagnostic::Severity::Error, line, at.column, at.endColumn, std::move(message),
                    std::move(hint));
    }
    void warning(int line, const Token& at, std::string message, std::string hint = {}) {
        log_.report(Diagnostic::Severity::Warning, line, at.column, at.endColumn,
                    std::move(message), std::move(hint));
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

    LineRef refOf(int line) const { return lines_.refOf(line); }

    // ---- includes ----------------------------------------------------------------------------

    // Reads file `file` statement by statement, an include's file in its place. `chain` is the
    // files being read, the program first: what a cycle and the depth are told by.
    void readFile(int file, std::vector<int>& chain) {
        // Looked up again each time: an include adds files, which may move the lists (the lines'
        // own characters stay where they are, so the statements' tokens do too).
        bool afterInclude = true; // the file's first line starts a run too
        std::vector<Diagnostic> lexed;
        for (std::size_t i = 0; i < program_.linesOf(file).size(); ++i) {
            const int line = lines_.add(file, static_cast<int>(i) + 1, afterInclude);
            afterInclude = false;
            lexed.clear();
            Statement st = parseLine(program_.linesOf(file)[i], line, lexed);
            for (Diagnostic& d : lexed) // through report(), which keeps kMaxDiagnostics
                log_.report(d.severity, d.line, d.column, d.endColumn, std::move(d.message),
                            std::move(d.hint));
            placeStatement(st);
            if (st.kind == StatementKind::Include && !st.broken) {
                include(st, file, static_cast<int>(i) + 1, chain);
                afterInclude = true;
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
            return st.emits || (!memoryFull_ && !log_.full());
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
        program_.includes.push_back(SourceFile{found.path, SourceLines::split(found.text)});
        identities_.push_back(identity);
        const int index = static_cast<int>(program_.includes.size());
        program_.inclusions.push_back(Inclusion{file, localLine, name, index});
        chain.push_back(index);
        readFile(index, chain);
        chain.pop_back();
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
                if (log_.full()) { // not shown: no hint to look for
                    error(st.line, st.word, {});
                    return;
                }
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
        // Grown to the highest byte placed, not to all of memory up front: a short program
        // costs no 256 KiB to clear.
        if (owner_.size() < static_cast<std::size_t>(end))
            owner_.resize(static_cast<std::size_t>(end), 0);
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
            // A library's routines are there to be picked from: only the program's own count,
            // and not even those when the program is a library file opened on its own.
            if (entry.symbol.kind == Symbol::Kind::Label && !entry.used &&
                fileOfLine(entry.symbol.line) == 0 && !options_.library)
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
        log_.reportOmitted(); // last, after the ones it follows
        for (Diagnostic& d : program_.diagnostics) {
            const LineRef ref = refOf(d.line);
            d.line = ref.line;
            if (ref.file != 0) d.file = fileName(ref.file);
        }
    }

    const AssembleOptions& options_;
    Program program_;
    DiagnosticLog log_{program_.diagnostics};
    LineTable lines_;                     // every line read, across all files
    std::vector<std::string> identities_; // of program_.includes, index for index
    std::vector<Statement> statements_;
    std::unordered_map<std::string, Entry> symbols_;
    using SymbolNode = std::unordered_map<std::string, Entry>::value_type;
    std::vector<SymbolNode*> order_; // symbols_'s entries in definition order (nodes stay put)
    std::unordered_map<std::string, std::string> hintCache_;
    std::vector<int> owner_; // the line that emitted each byte, 0 for none
    std::int64_t location_ = 0;
    bool overflowReported_ = false;
    bool memoryFull_ = false;     // a statement went past the memory below the telemetry block
    std::string afterTerminator_; // the halt/jmp/jmpr just placed, as written; empty otherwise
};

} // namespace

Program assemble(std::string_view source) {
    return assemble(source, AssembleOptions{});
}

Program assemble(std::string_view source, const AssembleOptions& options) {
    return Assembler(source, options).run();
}

std::vector<std::string_view> directiveNames() {
    std::vector<std::string_view> names;
    for (const auto& d : kDirectives)
        names.push_back(d.name);
    return names;
}

} // namespace ofs::vm
