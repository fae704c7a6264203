#include "pl0/compiler.h"

#include "pl0/checker.h"
#include "pl0/codegen.h"
#include "pl0/lexer.h"
#include "pl0/parser.h"

#include <algorithm>

namespace ofs::pl0 {

namespace {

std::vector<std::string> splitLines(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = text.find('\n', start);
        std::string_view l =
            text.substr(start, end == std::string_view::npos ? text.size() - start : end - start);
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        lines.emplace_back(l);
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return lines;
}

} // namespace

bool Compiled::ok() const {
    return std::none_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
        return d.severity == Diagnostic::Severity::Error;
    });
}

Compiled compile(std::string_view source) {
    Compiled out;
    Diagnostics diagnostics;
    if (source.size() > kMaxSourceBytes) {
        diagnostics.error(1, 1, 1,
                          "the program is larger than " +
                              std::to_string(kMaxSourceBytes / 1024 / 1024) + " MiB");
        out.diagnostics = diagnostics.take();
        return out;
    }
    const std::vector<Token> tokens = tokenize(source, diagnostics);
    Program program = parse(tokens, diagnostics);
    if (!diagnostics.hasErrors()) check(program, diagnostics);
    if (!diagnostics.hasErrors()) {
        Generated g = generate(program, splitLines(source));
        out.assembly = std::move(g.assembly);
        out.sourceLineOfAsmLine = std::move(g.sourceLineOfAsmLine);
    }
    out.diagnostics = diagnostics.take();
    std::stable_sort(out.diagnostics.begin(), out.diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    return out;
}

Pl0Program build(std::string_view source, const vm::AssembleOptions& options) {
    Pl0Program out;
    out.sourceLines = splitLines(source);
    out.compiled = compile(source);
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
    for (vm::Diagnostic& d : out.program.diagnostics) {
        if (d.severity != vm::Diagnostic::Severity::Error) continue;
        if (d.file.empty()) {
            d.message =
                "in the generated assembly, line " + std::to_string(d.line) + ": " + d.message;
            d.line = 1;
            d.column = 1;
        }
        diagnostics.push_back(std::move(d));
    }
    out.program.diagnostics = std::move(diagnostics);
    return out;
}

int Pl0Program::sourceLineAt(std::uint32_t address) const {
    const vm::SourceSpan* span = program.spanAt(address);
    if (!span || span->file != 0 || span->line <= 0) return 0;
    const auto i = static_cast<std::size_t>(span->line - 1);
    return i < compiled.sourceLineOfAsmLine.size() ? compiled.sourceLineOfAsmLine[i] : 0;
}

std::optional<std::uint32_t> Pl0Program::addressOfSourceLine(int line) const {
    for (const vm::SourceSpan& span : program.spans)
        if (span.isCode && span.file == 0 && sourceLineAt(span.address) == line)
            return span.address;
    return std::nullopt;
}

bool isPl0File(std::string_view path) {
    return path.size() >= 4 && path.substr(path.size() - 4) == ".pl0";
}

} // namespace ofs::pl0
