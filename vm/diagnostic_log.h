// SPDX-License-Identifier: GPL-3.0-or-later
// The assembler's diagnostics as they are found: at most kMaxDiagnostics kept, the rest counted
// and told in one last diagnostic, so that a 16 MiB file of typos keeps a thousand messages, not
// one a line.
#pragma once

#include "vm/program.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ofs::vm {

class DiagnosticLog {
public:
    explicit DiagnosticLog(std::vector<Diagnostic>& out) : out_(out) {}

    void report(Diagnostic::Severity severity, int line, int column, int endColumn,
                std::string message, std::string hint = {});
    [[nodiscard]] bool full() const { return out_.size() >= kMaxDiagnostics; }
    // The one diagnostic that says how many were left out (none when none were), with `hint`.
    void reportOmitted(std::string hint = "fix the first ones and assemble again");
    // Whether an error was among those left out.
    [[nodiscard]] bool omittedErrors() const { return omittedErrors_; }

private:
    std::vector<Diagnostic>& out_;
    std::size_t omitted_ = 0;
    bool omittedErrors_ = false;
    std::pair<int, int> firstOmitted_; // its line and column
};

} // namespace ofs::vm
