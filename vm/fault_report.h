// SPDX-License-Identifier: GPL-3.0-or-later
// A VM fault told the way every front end shows it: kind, PC, the source line and the value.
#pragma once

#include "vm/machine.h"
#include "vm/program.h"

#include <string>
#include <string_view>

namespace ofs::vm {

struct FaultLocation {
    int line = 0; // 0 when the PC maps to no source (e.g. it ran into free memory)
    int column = 0;
    int file = 0;           // as SourceSpan::file
    std::string sourceText; // the trimmed source statement, or empty
};

FaultLocation locateFault(const Fault& fault, const Program* program);

// "FILE:LINE:COL: error: VM fault (division-by-zero) at pc 0x0012: integer division by zero
// (dividend 5)\n   12 | div r0, r1" — the first line in the assembler's diagnostic format (FILE
// is the included file's path when the faulting line is in one). `telemetryBase`: that of the
// machine that faulted (Machine::telemetryBase()), which the message names.
std::string formatFault(std::string_view fileName, const Fault& fault, const Program* program,
                        std::uint32_t telemetryBase = kTelemetryBase);

} // namespace ofs::vm
