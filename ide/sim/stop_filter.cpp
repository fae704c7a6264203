// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/sim/stop_filter.h"

namespace ofs::ide {

void StopFilter::setConditions(const QHash<quint32, BreakpointCondition>& conditions) {
    conditions_ = conditions;
    cachedPc_ = vm::kMemorySize; // no address: look up afresh
    cachedCondition_ = nullptr;
}

void StopFilter::installBreakpoints(vm::Machine& machine) {
    machine.setBreakpointFilter(this);
    machine.clearBreakpoints();
    for (quint32 a : breakpoints_)
        machine.setBreakpoint(a);
    for (quint32 t : targets_)
        machine.setBreakpoint(t);
}

void StopFilter::installWatches(vm::Machine& machine) const {
    machine.clearWatchpoints();
    for (const MemoryWatchpoint& w : memoryWatches_)
        machine.addWatchpoint(w.watch.range());
}

void StopFilter::setTargets(vm::Machine& machine, const QSet<quint32>& addresses,
                            std::uint32_t minSp, PauseReason reason) {
    clearTargets(&machine);
    targets_ = addresses;
    targetMinSp_ = minSp;
    targetReason_ = reason;
    for (quint32 a : addresses)
        machine.setBreakpoint(a);
}

void StopFilter::clearTargets(vm::Machine* machine) {
    if (targets_.isEmpty()) return;
    if (machine)
        for (quint32 t : targets_)
            if (!breakpoints_.contains(t)) machine->setBreakpoint(t, false);
    targets_.clear();
    targetMinSp_ = 0;
    targetReason_ = PauseReason::Cursor;
}

bool StopFilter::targetStops(const vm::Machine& machine) const {
    return targets_.contains(machine.registers().pc) && machine.registers().sp >= targetMinSp_;
}

bool StopFilter::breakpointStops(const vm::Machine& machine) const {
    const std::uint32_t pc = machine.registers().pc;
    if (targetStops(machine)) return true;
    // Only a target's, and its stack condition does not hold (a deeper return): run on.
    if (targets_.contains(pc) && !breakpoints_.contains(pc)) return false;
    return conditionHolds(machine);
}

bool StopFilter::conditionHolds(const vm::Machine& machine) const {
    const auto it = conditions_.constFind(machine.registers().pc);
    return it == conditions_.constEnd() || it->holds(machine);
}

bool StopFilter::stopsAt(const vm::Machine& machine) {
    // Asked at every hit, so a hot loop's breakpoint keeps its condition at hand.
    const std::uint32_t pc = machine.registers().pc;
    if (targets_.contains(pc)) {
        if (machine.registers().sp >= targetMinSp_) return true;
        if (!breakpoints_.contains(pc)) return false;
    }
    if (pc != cachedPc_) {
        const auto it = conditions_.constFind(pc);
        cachedPc_ = pc;
        cachedCondition_ = it == conditions_.constEnd() ? nullptr : &*it;
    }
    return !cachedCondition_ || cachedCondition_->holds(machine);
}

PauseReason StopFilter::breakpointReason(const vm::Machine& machine) const {
    return targetStops(machine) ? targetReason_ : PauseReason::Breakpoint;
}

std::optional<PauseReason> StopFilter::standingStop(const vm::Machine& machine,
                                                    const vm::RunResult& stop,
                                                    int& firedWatch) const {
    const std::uint32_t pc = machine.registers().pc;
    switch (stop.reason) {
    case vm::StopReason::Breakpoint:
        if (breakpointStops(machine)) return breakpointReason(machine);
        return std::nullopt;
    case vm::StopReason::Watchpoint:
        for (const MemoryWatchpoint& w : memoryWatches_)
            if (w.watch.stops(machine, stop.watchAddress, stop.watchSize)) {
                firedWatch = w.id;
                return PauseReason::Watchpoint;
            }
        // Resuming would step over a breakpoint on the instruction after the store.
        if (machine.hasBreakpoint(pc) && breakpointStops(machine)) return breakpointReason(machine);
        return std::nullopt;
    default:
        return PauseReason::Step;
    }
}

} // namespace ofs::ide
