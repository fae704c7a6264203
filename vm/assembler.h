// The two-pass assembler for the flight computer's language.
//
// It never stops at the first problem: every error and warning is collected with its line and
// column, and a hint where one helps. Besides the bytes it produces the source map and the
// symbol table that the debugger, the disassembler and the listing use.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::vm {

struct Diagnostic {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    int line = 0;      // 1-based
    int column = 0;    // 1-based, first character of the offending token
    int endColumn = 0; // one past its last character (for squiggles)
    std::string message;
    std::string hint; // e.g. "did you mean 'vxor'?"; empty when none
};

// `FILE:LINE:COL: error: MESSAGE (HINT)` — the one format of every tool.
std::string formatDiagnostic(std::string_view fileName, const Diagnostic& diagnostic);

// One emitted item: an instruction or a directive's data.
struct SourceSpan {
    std::uint32_t address = 0;
    std::uint32_t size = 0;
    int line = 0;
    int column = 0;    // 1-based start of the statement (after any label)
    int endColumn = 0; // one past its end, comments excluded
    bool isCode = false;
};

struct Symbol {
    enum class Kind { Label, Constant };
    Kind kind = Kind::Label;
    std::int64_t value = 0;
    int line = 0;
    int column = 0;
};

struct Program {
    std::vector<std::uint8_t> image; // from address 0 up to the highest byte emitted
    std::vector<SourceSpan> spans;   // sorted by address
    std::map<std::string, Symbol> symbols;
    std::vector<Diagnostic> diagnostics;
    std::vector<std::string> lines; // the source, for listings and fault reports

    [[nodiscard]] bool ok() const;
    [[nodiscard]] int errorCount() const;
    // The span covering `address`, or nullptr (free memory).
    [[nodiscard]] const SourceSpan* spanAt(std::uint32_t address) const;
    // Address of the first instruction on `line`, if any.
    [[nodiscard]] std::optional<std::uint32_t> addressOfLine(int line) const;
    // The label at exactly `address`, if any (used by the disassembler and the listing).
    [[nodiscard]] std::optional<std::string> labelAt(std::uint32_t address) const;
    // "line 7: fdiv f0, f1" for fault reports; empty when the address maps to no source.
    [[nodiscard]] std::string sourceLineText(std::uint32_t address) const;
};

Program assemble(std::string_view source);

// The directive names (db, dw, dd, byte, equ, org), for highlighters and completion.
std::vector<std::string_view> directiveNames();

// Address, bytes and source, one statement a line.
std::string listing(const Program& program);

} // namespace ofs::vm
