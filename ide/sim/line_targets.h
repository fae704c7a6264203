// SPDX-License-Identifier: GPL-3.0-or-later
// Where the steps by source line and by call may stop, read from a program's source spans and
// the machine's state; no simulation is touched here. The worker runs to these targets (or,
// for Step Back Line, runs backwards through them) with the stack conditions it gives them.
#pragma once

#include "vm/assembler.h"
#include "vm/machine.h"

#include <QList>
#include <QSet>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace ofs::ide {

// Step Line: every code address of another line than the one `pc` is in (empty when `pc` has
// no line).
QSet<quint32> nextLineTargets(const vm::Program& program, std::uint32_t pc);

// The code addresses among `candidates` (all with a line, when empty) whose line is not that
// of `address`.
QSet<quint32> otherLineTargets(const vm::Program& program, const QList<quint32>& candidates,
                               std::uint32_t address);

// Step Over on a `call` at the PC: the instruction after it. Elsewhere (or the VM stopped):
// nullopt, a plain step.
std::optional<std::uint32_t> stepOverTarget(const vm::Machine& machine);

// Step Back Line: every candidate line instruction (all with a line, when `candidates` is
// empty) as a breakpoint for a reverse continue, and the filter that accepts the last entry
// into a line at stack depth `sp` or shallower. The filter sees the breakpoints in the order
// they ran and knows the line before each: an entry is an instruction of another line than the
// one before it. The search replays the history one keyframe interval at a time, each from its
// start: there the line before is not known, and a line's first instruction counts as its
// entry.
struct LineEntrySearch {
    std::vector<std::uint32_t> addresses;
    std::function<bool(const vm::Machine&)> accept;
};
LineEntrySearch lineEntrySearch(std::shared_ptr<const vm::Program> program,
                                const QList<quint32>& candidates, std::uint32_t sp);

} // namespace ofs::ide
