// SPDX-License-Identifier: GPL-3.0-or-later
// What the compiler says about a program: errors and warnings in the assembler's format.
#pragma once

#include "vm/program.h"

#include <string>
#include <vector>

namespace ofs::pl0 {

using Diagnostic = vm::Diagnostic;

class Diagnostics {
public:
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
    std::size_t omitted_ = 0;
    bool omittedErrors_ = false;
    int omittedLine_ = 0, omittedColumn_ = 0;
};

// The nearest of `candidates` to `name` (the assembler's rule: edit distance, then the longest
// common prefix), or empty when none is close enough to suggest.
std::string nearestName(const std::string& name, const std::vector<std::string>& candidates);

} // namespace ofs::pl0
