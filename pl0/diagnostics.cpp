// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/diagnostics.h"

#include "vm/assembler_text.h"

namespace ofs::pl0 {

namespace {

Diagnostic make(Diagnostic::Severity severity, int line, int column, int length,
                std::string message, std::string hint) {
    Diagnostic d;
    d.severity = severity;
    d.line = line;
    d.column = column;
    d.endColumn = column + (length > 0 ? length : 1);
    d.message = std::move(message);
    d.hint = std::move(hint);
    return d;
}

} // namespace

void Diagnostics::add(Diagnostic d) {
    log_.report(d.severity, d.line, d.column, d.endColumn, std::move(d.message), std::move(d.hint));
}

void Diagnostics::error(int line, int column, int length, std::string message, std::string hint) {
    add(make(Diagnostic::Severity::Error, line, column, length, std::move(message),
             std::move(hint)));
}

void Diagnostics::warning(int line, int column, int length, std::string message, std::string hint) {
    add(make(Diagnostic::Severity::Warning, line, column, length, std::move(message),
             std::move(hint)));
}

bool Diagnostics::hasErrors() const {
    if (log_.omittedErrors()) return true;
    for (const Diagnostic& d : list_)
        if (d.severity == Diagnostic::Severity::Error) return true;
    return false;
}

std::vector<Diagnostic> Diagnostics::take() {
    log_.reportOmitted("fix the first ones and compile again");
    return std::move(list_);
}

std::string nearestName(const std::string& name, const std::vector<std::string>& candidates) {
    std::string best;
    int bestDistance = 1 << 30, bestPrefix = -1;
    for (const std::string& c : candidates) {
        const int d = vm::text::editDistance(name, c);
        const int p = vm::text::commonPrefix(name, c);
        if (d < bestDistance || (d == bestDistance && p > bestPrefix)) {
            best = c;
            bestDistance = d;
            bestPrefix = p;
        }
    }
    return !best.empty() && vm::text::closeEnough(bestDistance, name) ? best : std::string();
}

} // namespace ofs::pl0
