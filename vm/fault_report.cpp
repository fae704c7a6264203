// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/fault_report.h"

#include <cstdio>

namespace ofs::vm {

FaultLocation locateFault(const Fault& fault, const Program* program) {
    FaultLocation where;
    if (!program) return where;
    if (const SourceSpan* span = program->spanAt(fault.pc)) {
        where.line = span->line;
        where.column = span->column;
        where.file = span->file;
        const SourceLines& lines = program->linesOf(span->file);
        if (span->line >= 1 && static_cast<std::size_t>(span->line) <= lines.size()) {
            const std::string text(lines[static_cast<std::size_t>(span->line) - 1]);
            const auto first = text.find_first_not_of(" \t");
            const auto last = text.find_last_not_of(" \t\r");
            where.sourceText =
                first == std::string::npos ? "" : text.substr(first, last - first + 1);
        }
    }
    return where;
}

std::string formatFault(std::string_view fileName, const Fault& fault, const Program* program,
                        std::uint32_t telemetryBase) {
    const FaultLocation where = locateFault(fault, program);
    char pc[16];
    std::snprintf(pc, sizeof pc, "0x%04X", static_cast<unsigned>(fault.pc));
    std::string out(where.file != 0 ? program->fileNameOf(where.file) : std::string(fileName));
    if (where.line > 0)
        out += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
    out += ": error: VM fault (" + std::string(faultKindName(fault.kind)) + ") at pc " + pc + ": " +
           fault.message(telemetryBase);
    if (where.line > 0) {
        char gutter[16];
        std::snprintf(gutter, sizeof gutter, "%5d | ", where.line);
        out += "\n" + std::string(gutter) + where.sourceText;
    } else {
        out += "\n      | (no source line: the program counter left the assembled program)";
    }
    return out;
}

} // namespace ofs::vm
