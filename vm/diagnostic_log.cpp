// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/diagnostic_log.h"

#include <algorithm>

namespace ofs::vm {

void DiagnosticLog::report(Diagnostic::Severity severity, int line, int column, int endColumn,
                           std::string message, std::string hint) {
    if (full()) {
        if (omitted_++ == 0) firstOmitted_ = {line, column};
        omittedErrors_ = omittedErrors_ || severity == Diagnostic::Severity::Error;
        return;
    }
    Diagnostic d;
    d.severity = severity;
    d.line = line;
    d.column = column;
    d.endColumn = std::max(endColumn, column + 1);
    d.message = std::move(message);
    d.hint = std::move(hint);
    out_.push_back(std::move(d));
}

void DiagnosticLog::reportOmitted(std::string hint) {
    if (omitted_ == 0) return;
    Diagnostic d;
    d.severity = omittedErrors_ ? Diagnostic::Severity::Error : Diagnostic::Severity::Warning;
    d.line = firstOmitted_.first;
    d.column = firstOmitted_.second;
    d.endColumn = d.column + 1;
    d.message = "too many errors and warnings: " + std::to_string(omitted_) +
                " more from here on are not shown";
    d.hint = std::move(hint);
    out_.push_back(std::move(d));
    omitted_ = 0;
}

} // namespace ofs::vm
