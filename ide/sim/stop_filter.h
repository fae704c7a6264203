// SPDX-License-Identifier: GPL-3.0-or-later
// Whether a stop of the VM inside a tick stands: the user's breakpoints with their conditions,
// the one-shot targets of Run to Cursor and the steps (each counting only with sp at least a
// given depth, so a call runs through and a return stops in the caller), and the memory
// watchpoints with their values. It is also the VM's breakpoint filter, asked at every hit:
// a conditional breakpoint whose condition is false lets the VM run on inside its slice.
// Lives on the simulation thread (SimWorker's).
#pragma once

#include "ide/debugger/breakpoint_condition.h"
#include "ide/debugger/debug_points.h"
#include "ide/sim/sim_snapshot.h"
#include "vm/machine.h"

#include <QHash>
#include <QList>
#include <QSet>

#include <cstdint>
#include <optional>

namespace ofs::ide {

class StopFilter : public vm::BreakpointFilter {
public:
    void setBreakpoints(const QList<quint32>& addresses) { breakpoints_ = addresses; }
    [[nodiscard]] const QList<quint32>& breakpoints() const { return breakpoints_; }
    // A breakpoint at an address with a condition stops only when the condition holds.
    void setConditions(const QHash<quint32, BreakpointCondition>& conditions);
    void setMemoryWatches(const QList<MemoryWatchpoint>& watches) { memoryWatches_ = watches; }
    [[nodiscard]] const QList<MemoryWatchpoint>& memoryWatches() const { return memoryWatches_; }

    // The breakpoints and the targets on `machine`, and this filter asked at their hits.
    void installBreakpoints(vm::Machine& machine);
    // The memory watchpoints' ranges on `machine`.
    void installWatches(vm::Machine& machine) const;

    // One-shot targets for `reason` (Cursor or Step), set on `machine` too.
    void setTargets(vm::Machine& machine, const QSet<quint32>& addresses, std::uint32_t minSp,
                    PauseReason reason);
    // The targets gone (from `machine` too, but for those that are breakpoints as well).
    void clearTargets(vm::Machine* machine);

    // Why the VM's stop `stop` inside the tick stands, or nullopt when the run goes on over it.
    // A memory watchpoint that stands leaves its id in `firedWatch`.
    std::optional<PauseReason> standingStop(const vm::Machine& machine, const vm::RunResult& stop,
                                            int& firedWatch) const;
    // The condition on the breakpoint at `machine`'s PC holds, or it has none.
    [[nodiscard]] bool conditionHolds(const vm::Machine& machine) const;

    bool stopsAt(const vm::Machine& machine) override; // vm::BreakpointFilter

private:
    // The target at `machine`'s PC is reached and its stack condition holds.
    [[nodiscard]] bool targetStops(const vm::Machine& machine) const;
    // At a breakpoint: does it stop here (a target reached, its condition holds, or none)?
    [[nodiscard]] bool breakpointStops(const vm::Machine& machine) const;
    [[nodiscard]] PauseReason breakpointReason(const vm::Machine& machine) const;

    QList<quint32> breakpoints_;
    QHash<quint32, BreakpointCondition> conditions_;
    std::uint32_t cachedPc_ = vm::kMemorySize;             // stopsAt()'s last lookup …
    const BreakpointCondition* cachedCondition_ = nullptr; // … and what it found
    QSet<quint32> targets_;
    std::uint32_t targetMinSp_ = 0;
    PauseReason targetReason_ = PauseReason::Cursor;
    QList<MemoryWatchpoint> memoryWatches_;
};

} // namespace ofs::ide
