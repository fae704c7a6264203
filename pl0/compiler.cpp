// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/compiler.h"

#include "pl0/checker.h"
#include "pl0/codegen.h"
#include "pl0/lexer.h"
#include "pl0/parser.h"
#include "vm/memory_map.h"

#include <algorithm>

namespace ofs::pl0 {

namespace {

// The editor's lines: a text that ends with a newline (or is empty) has a last, empty line.
vm::SourceLines splitLines(std::string_view text) {
    vm::SourceLines lines = vm::SourceLines::split(text);
    if (text.empty() || text.back() == '\n') lines.push_back({});
    return lines;
}

// The program's source map, symbols and lines become the PL/0 file's: a fault, a breakpoint,
// the debugger's current line and a listing all speak of the lines the student wrote. (The
// generated assembly stays in Compiled::assembly; included library files keep their own.)
void toSourceLines(Pl0Program& p) {
    const std::vector<int>& map = p.compiled.sourceLineOfAsmLine;
    const auto pl0Line = [&](int asmLine) {
        const auto i = static_cast<std::size_t>(asmLine - 1);
        return asmLine > 0 && i < map.size() ? map[i] : 0;
    };
    p.assemblySpans = p.program.spans;
    for (vm::SourceSpan& span : p.program.spans) {
        if (span.file != 0) continue;
        span.line = pl0Line(span.line);
        const auto i = static_cast<std::size_t>(span.line - 1);
        span.column = 1;
        span.endColumn = span.line > 0 && i < p.sourceLines.size()
                             ? static_cast<int>(p.sourceLines[i].size()) + 1
                             : 1;
    }
    for (auto& [name, symbol] : p.program.symbols)
        if (symbol.file == 0) symbol.line = pl0Line(symbol.line), symbol.column = 1;
    p.program.lines = p.sourceLines;
}

} // namespace

bool Compiled::ok() const {
    return std::none_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
        return d.severity == Diagnostic::Severity::Error;
    });
}

Compiled compile(std::string_view source, const CompileOptions& compileOptions) {
    Compiled out;
    Diagnostics diagnostics;
    if (source.size() > kMaxSourceBytes) {
        diagnostics.error(1, 1, 1,
                          "the program is larger than " +
                              std::to_string(kMaxSourceBytes / 1024 / 1024) + " MiB");
        out.diagnostics = diagnostics.take();
        return out;
    }
    Program program;
    { // the tokens go before the tree is checked and compiled: one of the two at a time
        const std::vector<Token> tokens = tokenize(source, diagnostics);
        program = parse(tokens, diagnostics);
    }
    if (!diagnostics.hasErrors()) check(program, diagnostics);
    if (!diagnostics.hasErrors()) {
        const vm::SourceLines lines = splitLines(source);
        Generated g = generate(program, lines, compileOptions.waitSleeps);
        out.assembly = std::move(g.assembly);
        out.sourceLineOfAsmLine = std::move(g.sourceLineOfAsmLine);
        out.debug = collectDebugInfo(program, lines);
    }
    out.diagnostics = diagnostics.take();
    std::stable_sort(out.diagnostics.begin(), out.diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    return out;
}

Pl0Program build(std::string_view source, const vm::AssembleOptions& options,
                 const CompileOptions& compileOptions) {
    Pl0Program out;
    out.sourceLines = splitLines(source);
    out.compiled = compile(source, compileOptions);
    if (!out.compiled.ok()) {
        out.program.fileName = options.fileName;
        out.program.diagnostics = out.compiled.diagnostics;
        out.program.lines = out.sourceLines;
        return out;
    }
    out.program = vm::assemble(out.compiled.assembly, options);
    // What the student reads is the compiler's warnings, not the assembler's about code it
    // never wrote; the generated code assembles unless the compiler has a bug or an include
    // is missing, and those errors say so.
    std::vector<vm::Diagnostic> diagnostics = out.compiled.diagnostics;
    // Too large for the memory below the telemetry block: said as the program's size, not as
    // the generated line the assembler stopped at.
    const auto end = out.program.symbols.find(std::string(kEndLabel));
    const bool tooLarge =
        end != out.program.symbols.end() && end->second.value > vm::kTelemetryBase;
    if (tooLarge) {
        vm::Diagnostic d;
        d.line = 1;
        d.column = 1;
        d.endColumn = 2;
        d.message = "the program is " + std::to_string(end->second.value) + " bytes, the most is " +
                    std::to_string(vm::kTelemetryBase);
        d.hint = "code and variables must end below the telemetry block at address " +
                 std::to_string(vm::kTelemetryBase);
        diagnostics.push_back(std::move(d));
    }
    for (vm::Diagnostic& d : out.program.diagnostics) {
        if (d.severity != vm::Diagnostic::Severity::Error) continue;
        if (tooLarge && d.file.empty() &&
            (d.message.starts_with("emits into the read-only") ||
             d.message.starts_with("does not fit in memory")))
            continue; // said above
        if (d.file.empty()) {
            d.message =
                "in the generated assembly, line " + std::to_string(d.line) + ": " + d.message;
            d.line = 1;
            d.column = 1;
        }
        diagnostics.push_back(std::move(d));
    }
    out.program.diagnostics = std::move(diagnostics);
    locate(out.compiled.debug, out.program);
    toSourceLines(out);
    return out;
}

vm::Program assembleProgram(std::string_view source, const vm::AssembleOptions& options,
                            const CompileOptions& compileOptions) {
    if (!isPl0File(options.fileName)) return vm::assemble(source, options);
    return build(source, options, compileOptions).program;
}

int Pl0Program::sourceLineAt(std::uint32_t address) const {
    const vm::SourceSpan* span = program.spanAt(address);
    return span && span->file == 0 ? span->line : 0;
}

std::optional<std::uint32_t> Pl0Program::addressOfSourceLine(int line) const {
    for (const vm::SourceSpan& span : program.spans)
        if (span.isCode && span.file == 0 && sourceLineAt(span.address) == line)
            return span.address;
    return std::nullopt;
}

std::string listing(const Pl0Program& p) {
    const vm::SourceLines asmLines = splitLines(p.compiled.assembly);
    std::vector<const vm::SourceSpan*> spanOfLine(asmLines.size() + 1, nullptr);
    for (const vm::SourceSpan& span : p.assemblySpans)
        if (span.file == 0 && span.line > 0 &&
            static_cast<std::size_t>(span.line) <= asmLines.size() &&
            !spanOfLine[static_cast<std::size_t>(span.line)])
            spanOfLine[static_cast<std::size_t>(span.line)] = &span;
    std::string out;
    char prefix[64];
    for (std::size_t i = 0; i < asmLines.size(); ++i) {
        const vm::SourceSpan* span = spanOfLine[i + 1];
        if (!span) {
            out.append(30, ' ').append(asmLines[i]).append("\n");
            continue;
        }
        std::snprintf(prefix, sizeof prefix, "%04X  ", span->address);
        std::string bytes;
        for (std::uint32_t k = 0; k < std::min<std::uint32_t>(span->size, 8); ++k) {
            char b[4];
            std::snprintf(b, sizeof b, "%02X ", p.program.image[span->address + k]);
            bytes += b;
        }
        if (span->size > 8) bytes += "…";
        bytes.resize(std::max<std::size_t>(bytes.size(), 24), ' ');
        out.append(prefix).append(bytes).append(asmLines[i]).append("\n");
    }
    return out;
}

bool isPl0File(std::string_view path) {
    return path.size() >= 4 && path.substr(path.size() - 4) == ".pl0";
}

} // namespace ofs::pl0
