// Flight PL/0 → assembly → byte-code. The one entry point for the tools: the CLI, the IDE and
// the tests compile through here, and keep the map from each address back to its PL/0 line.
#pragma once

#include "pl0/diagnostics.h"
#include "vm/assembler.h"

#include <string>
#include <string_view>
#include <vector>

namespace ofs::pl0 {

struct Compiled {
    std::vector<Diagnostic> diagnostics;  // the compiler's, all at once
    std::string assembly;                 // empty when there are errors
    std::vector<int> sourceLineOfAsmLine; // [assembly line - 1] -> PL/0 line, 0 for none
    [[nodiscard]] bool ok() const;
};

Compiled compile(std::string_view source);

// A compiled and assembled program. `program`'s spans and lines are the generated assembly's;
// sourceLineAt() maps an address back to the PL/0 line it came from.
struct Pl0Program {
    vm::Program program;
    Compiled compiled;
    std::vector<std::string> sourceLines;
    [[nodiscard]] bool ok() const { return compiled.ok() && program.ok(); }
    [[nodiscard]] int sourceLineAt(std::uint32_t address) const;
    // The first address of PL/0 line `line`'s code, if it has any.
    [[nodiscard]] std::optional<std::uint32_t> addressOfSourceLine(int line) const;
};

// Compiles and assembles; the assembly's `include "math.asm"` is looked up with `options`'
// resolver from `options.fileName`, like an include in a hand-written program.
Pl0Program build(std::string_view source, const vm::AssembleOptions& options);

// True for a file the tools should compile as Flight PL/0 (its name ends in .pl0).
bool isPl0File(std::string_view path);

} // namespace ofs::pl0
