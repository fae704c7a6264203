// SPDX-License-Identifier: GPL-3.0-or-later
// What the compiler says about a program: errors and warnings in the assembler's format.
#pragma once

#include "vm/diagnostic_log.h"
#include "vm/program.h"

#include <string>
#include <vector>

namespace ofs::pl0 {

using Diagnostic = vm::Diagnostic;

class Diagnostics {
public:
    Diagnostics() = default;
    // log_ refers to list_: a copy would write into the original's.
    Diagnostics(const Diagnostics&) = delete;
    Diagnostics& operator=(const Diagnostics&) = delete;

    void error(int line, int column, int length, std::string message, std::string hint = {});
    void warning(int line, int column, int length, std::string message, std::string hint = {});
    [[nodiscard]] bool hasErrors() const;
    [[nodiscard]] const std::vector<Diagnostic>& all() const { return list_; }
    // All of them; past vm::kMaxDiagnostics, one last that counts the rest (a 4 MiB file of
    // stray characters would otherwise keep a message a byte).
    std::vector<Diagnostic> take();

private:
    void add(Diagnostic d);
    std::vector<Diagnostic> list_;
    vm::DiagnosticLog log_{list_}; // the assembler's cap: kMaxDiagnostics kept, the rest counted
};

// The nearest of `candidates` to `name` (the assembler's rule: edit distance, then the longest
// common prefix), or empty when none is close enough to suggest.
std::string nearestName(const std::string& name, const std::vector<std::string>& candidates);

} // namespace ofs::pl0
