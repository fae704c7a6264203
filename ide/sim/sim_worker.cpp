#include "ide/sim/sim_worker.h"

#include "ide/debugger/call_stack.h"
#include "vm/isa.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace ofs::ide {

QString runStateName(RunState state) {
    switch (state) {
    case RunState::NoProgram:
        return QObject::tr("not started");
    case RunState::Stopped:
        return QObject::tr("stopped");
    case RunState::Running:
        return QObject::tr("running");
    case RunState::Paused:
        return QObject::tr("paused");
    case RunState::Finished:
        return QObject::tr("finished");
    }
    return {};
}

QString vmStateName(vm::MachineState state) {
    switch (state) {
    case vm::MachineState::Ready:
        return QObject::tr("ready");
    case vm::MachineState::Halted:
        return QObject::tr("halted");
    case vm::MachineState::Faulted:
        return QObject::tr("fault");
    }
    return {};
}

QString warpText(const SimSnapshot& s) {
    const auto factor = [](double w) {
        if (w < 1) return QStringLiteral("×1/%1").arg(1 / w);
        return QStringLiteral("×%1").arg(w, 0, 'f', w < 10 && w != std::floor(w) ? 1 : 0);
    };
    QString text =
        QObject::tr("warp %1").arg(s.warp < 1 ? factor(s.warp) : QStringLiteral("×%1").arg(s.warp));
    if (s.achievedWarp > 0 && s.achievedWarp < 0.95 * s.warp)
        text += QObject::tr(" (%1 achieved)").arg(factor(s.achievedWarp));
    return text;
}

double readMemoryDouble(const QByteArray& memory, std::uint32_t address) {
    double value = 0;
    if (address + sizeof value <= static_cast<std::uint32_t>(memory.size()))
        std::memcpy(&value, memory.constData() + address, sizeof value); // little-endian host
    return value;
}

SimWorker::SimWorker(BackendFactory factory, QObject* parent)
    : QObject(parent), factory_(std::move(factory)), frameTimer_(this), viewPoll_(this) {
    frameTimer_.setInterval(kFrameMs);
    connect(&frameTimer_, &QTimer::timeout, this, &SimWorker::frame);
    viewPoll_.setInterval(100);
    viewPoll_.setSingleShot(true);
    connect(&viewPoll_, &QTimer::timeout, this, [this] {
        if (!backend_ || state_ == RunState::Running) return;
        FlightViewState view;
        backend_->takeView(view, true);
        emit viewReady(view);
        if (backend_->viewPending()) viewPoll_.start();
    });
}

SimWorker::~SimWorker() = default;

void SimWorker::load(std::shared_ptr<const vm::Program> program,
                     const QList<quint32>& breakpoints) {
    frameTimer_.stop();
    auto backend = factory_();
    backend->load(program);
    adopt(std::move(backend), std::move(program), breakpoints);
    state_ = RunState::Stopped;
    publish(PauseReason::None);
}

void SimWorker::adopt(std::unique_ptr<SimBackend> backend,
                      std::shared_ptr<const vm::Program> program,
                      const QList<quint32>& breakpoints) {
    backend_ = std::move(backend);
    program_ = std::move(program);
    manualQueue_.clear();
    backend_->setGhostSpan(ghostSpan_s_);
    backend_->machine().setBreakpointFilter(this);
    // A copy: stop() and setBackendFactory() pass breakpoints_ itself.
    setBreakpoints(QList<quint32>(breakpoints));
    setMemoryWatchpoints(memoryWatches_);
    primeFlightWatches();
    missionSeen_ = backend_->missionProgress().status;
    until_s_.reset();
    ticksOwed_ = 0;
}

void SimWorker::setBackendFactory(BackendFactory factory) {
    factory_ = std::move(factory);
    if (program_) load(program_, breakpoints_);
}

void SimWorker::setGhostSpan(double seconds) {
    ghostSpan_s_ = std::max(0.0, seconds);
    if (backend_) backend_->setGhostSpan(ghostSpan_s_);
}

void SimWorker::setBreakpoints(const QList<quint32>& addresses) {
    breakpoints_ = addresses;
    if (!backend_) return;
    vm::Machine& m = backend_->machine();
    m.clearBreakpoints();
    for (quint32 a : addresses)
        m.setBreakpoint(a);
    for (quint32 t : cursorTargets_)
        m.setBreakpoint(t);
}

void SimWorker::setWarp(double warp) {
    warp_ = std::clamp(warp, 0.25, 1000.0);
    // A new warp is measured afresh.
    achievedWarp_ = 0.0;
    achievedClock_.start();
    if (backend_) achievedFrom_s_ = backend_->time_s();
    if (state_ != RunState::Running) publish(stop_);
}

void SimWorker::run() {
    if (!backend_ || state_ == RunState::Running || state_ == RunState::Finished) return;
    state_ = RunState::Running;
    stop_ = PauseReason::None;
    ticksOwed_ = 0;
    frameClock_.start();
    achievedClock_.start();
    achievedFrom_s_ = backend_->time_s();
    achievedWarp_ = 0.0;
    frameTimer_.setInterval(until_s_ ? 0 : kFrameMs);
    frameTimer_.start();
    publish(PauseReason::None);
}

void SimWorker::runUntil(double t_s) {
    until_s_ = t_s;
    if (state_ == RunState::Running) frameTimer_.setInterval(0);
    run();
}

void SimWorker::pause() {
    if (state_ != RunState::Running) return;
    stopRunning(RunState::Paused, PauseReason::Paused);
}

void SimWorker::stop() {
    if (!program_) return;
    load(program_, breakpoints_);
}

void SimWorker::stepInstruction() {
    if (!backend_ || state_ == RunState::Finished) return;
    frameTimer_.stop();
    offerManualCommands();
    const TickStatus result = backend_->stepInstruction();
    state_ = result == TickStatus::Finished ? RunState::Finished : RunState::Paused;
    PauseReason stop = flightWatchFired() ? PauseReason::FlightWatchpoint : PauseReason::Step;
    if (missionDecided()) stop = PauseReason::Mission;
    publish(stop);
}

void SimWorker::stepTick() {
    if (!backend_ || state_ == RunState::Finished) return;
    frameTimer_.stop();
    // Stepping a tick from a breakpoint runs its instruction; another breakpoint still stops.
    offerManualCommands();
    PauseReason stop = PauseReason::Step;
    const TickStatus result = tickThrough(stop);
    state_ = result == TickStatus::Finished ? RunState::Finished : RunState::Paused;
    if (result != TickStatus::MidTick && flightWatchFired()) stop = PauseReason::FlightWatchpoint;
    if (result != TickStatus::MidTick && missionDecided()) stop = PauseReason::Mission;
    publish(stop);
}

bool SimWorker::cursorStops(const vm::Machine& machine) const {
    return cursorTargets_.contains(machine.registers().pc) &&
           machine.registers().sp >= cursorMinSp_;
}

bool SimWorker::breakpointStops(std::uint32_t pc) const {
    const vm::Machine& m = backend_->machine();
    if (cursorStops(m)) return true;
    // Only the cursor's, and its stack condition does not hold (a deeper return): run on.
    if (cursorTargets_.contains(pc) && !breakpoints_.contains(pc)) return false;
    return conditionHolds(m);
}

bool SimWorker::conditionHolds(const vm::Machine& machine) const {
    const auto it = conditions_.constFind(machine.registers().pc);
    return it == conditions_.constEnd() || it->holds(machine);
}

bool SimWorker::stopsAt(const vm::Machine& machine) {
    // Asked at every hit, so a hot loop's breakpoint keeps its condition at hand.
    const std::uint32_t pc = machine.registers().pc;
    if (cursorTargets_.contains(pc)) {
        if (machine.registers().sp >= cursorMinSp_) return true;
        if (!breakpoints_.contains(pc)) return false;
    }
    if (pc != cachedPc_) {
        const auto it = conditions_.constFind(pc);
        cachedPc_ = pc;
        cachedCondition_ = it == conditions_.constEnd() ? nullptr : &*it;
    }
    return !cachedCondition_ || cachedCondition_->holds(machine);
}

PauseReason SimWorker::breakpointReason(std::uint32_t pc) const {
    return cursorTargets_.contains(pc) && cursorStops(backend_->machine())
               ? cursorReason_
               : PauseReason::Breakpoint;
}

void SimWorker::setWatchpoints(const QList<vm::WatchRange>& ranges) {
    QList<MemoryWatchpoint> watches;
    for (const vm::WatchRange& r : ranges)
        watches.append({-1, MemoryWatch{r.begin, r.end - r.begin, std::nullopt}});
    setMemoryWatchpoints(watches);
}

void SimWorker::setMemoryWatchpoints(const QList<MemoryWatchpoint>& watches) {
    memoryWatches_ = watches;
    if (!backend_) return;
    vm::Machine& m = backend_->machine();
    m.clearWatchpoints();
    for (const MemoryWatchpoint& w : watches)
        m.addWatchpoint(w.watch.range());
}

bool SimWorker::memoryWatchStops(const vm::RunResult& stop) {
    for (const MemoryWatchpoint& w : memoryWatches_)
        if (w.watch.stops(backend_->machine(), stop.watchAddress, stop.watchSize)) {
            firedWatch_ = w.id;
            return true;
        }
    return false;
}

void SimWorker::setFlightWatchpoints(const QList<FlightWatchpoint>& watches) {
    flightWatches_ = watches;
    primeFlightWatches();
}

void SimWorker::primeFlightWatches() {
    if (!backend_) return;
    std::vector<FlightWatch> watches;
    for (const FlightWatchpoint& w : flightWatches_)
        watches.push_back(w.watch);
    flightWatcher_.setWatches(std::move(watches), backend_->machine());
    watchedTick_ = backend_->tickCount();
}

bool SimWorker::flightWatchFired() {
    if (!backend_ || backend_->tickCount() == watchedTick_) return false;
    watchedTick_ = backend_->tickCount();
    if (flightWatcher_.empty()) return false;
    const auto fired = flightWatcher_.check(backend_->machine(), backend_->lastTickFacts());
    if (!fired) return false;
    const FlightWatchpoint& w = flightWatches_.at(static_cast<qsizetype>(*fired));
    firedWatch_ = w.id;
    stopDetail_ = QString::fromStdString(w.watch.describe());
    return true;
}

bool SimWorker::missionDecided() {
    if (!backend_ || !backend_->mission()) return false;
    const MissionStatus now = backend_->missionProgress().status;
    const bool decided = missionSeen_ == MissionStatus::Flying && now != MissionStatus::Flying;
    missionSeen_ = now;
    return decided;
}

void SimWorker::manualCommand(std::uint32_t code, double value) {
    manualQueue_.push_back({code, value});
    offerManualCommands();
}

void SimWorker::offerManualCommands() {
    // The backend takes host commands only between ticks and while its bus has room; the rest
    // wait here, in order, for a later tick (nothing typed is lost).
    while (backend_ && !manualQueue_.empty() &&
           backend_->offerCommand(manualQueue_.front().code, manualQueue_.front().value))
        manualQueue_.pop_front();
}

void SimWorker::setBreakpointConditions(const QHash<quint32, BreakpointCondition>& conditions) {
    conditions_ = conditions;
    cachedPc_ = vm::kMemorySize; // no address: look up afresh
    cachedCondition_ = nullptr;
}

TickStatus SimWorker::tickThrough(PauseReason& stop) {
    // A stop that does not stand resumes inside the same tick (the backend runs on over the
    // breakpoint or store it just stopped at).
    TickStatus result = backend_->tick();
    while (result == TickStatus::MidTick) {
        if (const auto reason = standingStop()) {
            stop = *reason;
            return result;
        }
        result = backend_->tick();
    }
    return result;
}

std::optional<PauseReason> SimWorker::standingStop() {
    const vm::RunResult stop = backend_->lastStop();
    const std::uint32_t pc = backend_->machine().registers().pc;
    switch (stop.reason) {
    case vm::StopReason::Breakpoint:
        if (breakpointStops(pc)) return breakpointReason(pc);
        return std::nullopt;
    case vm::StopReason::Watchpoint:
        if (memoryWatchStops(stop)) return PauseReason::Watchpoint;
        // Resuming would step over a breakpoint on the instruction after the store.
        if (backend_->machine().hasBreakpoint(pc) && breakpointStops(pc))
            return breakpointReason(pc);
        return std::nullopt;
    default:
        return PauseReason::Step;
    }
}

bool SimWorker::advanceOneTick() {
    offerManualCommands();
    PauseReason stop = PauseReason::Step;
    const TickStatus result = tickThrough(stop);
    if (result == TickStatus::MidTick) {
        stopRunning(RunState::Paused, stop);
        return false;
    }
    // A decided mission pauses the flight there, as ofs-cli ends it: the result, or the
    // failure to step back from, is what the student looks at next.
    if (missionDecided()) {
        stopRunning(result == TickStatus::Finished ? RunState::Finished : RunState::Paused,
                    PauseReason::Mission);
        return false;
    }
    if (flightWatchFired()) {
        stopRunning(result == TickStatus::Finished ? RunState::Finished : RunState::Paused,
                    PauseReason::FlightWatchpoint);
        return false;
    }
    if (result == TickStatus::Finished) {
        stopRunning(RunState::Finished, PauseReason::FlightOver);
        return false;
    }
    if (until_s_ && backend_->time_s() >= *until_s_ - 1e-9) {
        until_s_.reset();
        stopRunning(RunState::Paused, PauseReason::TimeReached);
        return false;
    }
    return true;
}

void SimWorker::frame() {
    if (state_ != RunState::Running || !backend_) {
        frameTimer_.stop();
        return;
    }
    QElapsedTimer wall;
    wall.start();
    if (until_s_) {
        // Unpaced: as many ticks as fit in the frame's budget.
        for (int i = 0;; ++i) {
            if (!advanceOneTick()) return;
            if ((i & 63) == 63 && wall.elapsed() >= kFrameBudgetMs) break;
        }
        publish(PauseReason::None);
        return;
    }
    const double elapsed_s = std::min<qint64>(frameClock_.restart(), 100) / 1000.0;
    ticksOwed_ += elapsed_s * warp_ / kTick_s;
    for (int i = 0; ticksOwed_ >= 1.0; ++i) {
        if (!advanceOneTick()) return;
        ticksOwed_ -= 1.0;
        if ((i & 63) == 63 && wall.elapsed() >= kFrameBudgetMs) {
            // The host cannot keep up: let simulated time fall behind rather than the UI.
            ticksOwed_ = std::min(ticksOwed_, warp_ * kFrameMs / 1000.0 / kTick_s);
            break;
        }
    }
    measureAchievedWarp();
    publish(PauseReason::None);
}

void SimWorker::measureAchievedWarp() {
    if (!achievedClock_.isValid()) return;
    const qint64 wall_ms = achievedClock_.elapsed();
    if (wall_ms < kAchievedWindowMs) return;
    achievedWarp_ = (backend_->time_s() - achievedFrom_s_) / (wall_ms / 1000.0);
    achievedClock_.start();
    achievedFrom_s_ = backend_->time_s();
}

void SimWorker::stopRunning(RunState state, PauseReason reason) {
    frameTimer_.stop();
    state_ = state;
    until_s_.reset();
    clearCursorTarget();
    publish(reason);
}

void SimWorker::clearCursorTarget() {
    if (cursorTargets_.isEmpty() || !backend_) return;
    for (quint32 t : cursorTargets_)
        if (!breakpoints_.contains(t)) backend_->machine().setBreakpoint(t, false);
    cursorTargets_.clear();
    cursorMinSp_ = 0;
    cursorReason_ = PauseReason::Cursor;
}

void SimWorker::runTo(std::uint32_t address) {
    runToTarget(address, 0, PauseReason::Cursor);
}

void SimWorker::runToTarget(std::uint32_t address, std::uint32_t minSp, PauseReason reason) {
    runToTargets({address}, minSp, reason);
}

void SimWorker::runToTargets(const QSet<quint32>& addresses, std::uint32_t minSp,
                             PauseReason reason) {
    if (!backend_ || state_ == RunState::Running || state_ == RunState::Finished) return;
    clearCursorTarget();
    cursorTargets_ = addresses;
    cursorMinSp_ = minSp;
    cursorReason_ = reason;
    for (quint32 a : addresses)
        backend_->machine().setBreakpoint(a);
    run();
}

// The next source line at this depth or shallower: every instruction of another line is a
// one-shot target that counts only with sp at least where it is now, so a call runs through
// and a return stops in the caller. For Flight PL/0 the lines are the PL/0 file's.
void SimWorker::stepLine() {
    if (!backend_ || !program_ || state_ == RunState::Running || state_ == RunState::Finished)
        return;
    const vm::Machine& m = backend_->machine();
    const vm::SourceSpan* here = program_->spanAt(m.registers().pc);
    QSet<quint32> targets;
    if (here && m.state() == vm::MachineState::Ready)
        for (const vm::SourceSpan& s : program_->spans)
            if (s.isCode && s.line > 0 && (s.file != here->file || s.line != here->line))
                targets.insert(s.address);
    if (targets.isEmpty()) {
        stepInstruction();
        return;
    }
    runToTargets(targets, m.registers().sp, PauseReason::Step);
}

QSet<quint32> SimWorker::otherLines(const QList<quint32>& candidates, std::uint32_t address) const {
    const vm::SourceSpan* here = program_->spanAt(address);
    const QSet<quint32> allowed(candidates.begin(), candidates.end());
    QSet<quint32> targets;
    for (const vm::SourceSpan& s : program_->spans)
        if (s.isCode && s.line > 0 && (allowed.isEmpty() || allowed.contains(s.address)) &&
            (!here || s.file != here->file || s.line != here->line))
            targets.insert(s.address);
    return targets;
}

void SimWorker::stepIntoLine(const QList<quint32>& candidates) {
    if (!backend_ || !program_ || state_ == RunState::Running || state_ == RunState::Finished)
        return;
    const vm::Machine& m = backend_->machine();
    const QSet<quint32> targets = m.state() == vm::MachineState::Ready
                                      ? otherLines(candidates, m.registers().pc)
                                      : QSet<quint32>{};
    if (targets.isEmpty()) {
        stepInstruction();
        return;
    }
    runToTargets(targets, 0, PauseReason::Step);
}

void SimWorker::stepOutLine(const QList<quint32>& candidates) {
    if (!backend_ || !program_ || state_ == RunState::Running || state_ == RunState::Finished)
        return;
    const vm::Machine& m = backend_->machine();
    const auto frames = callStack(*program_, m.memory(), m.registers().sp);
    if (frames.empty() || m.state() != vm::MachineState::Ready) {
        emit notice(tr("Step Out Line: the program is not in a subroutine (no return address on "
                       "the stack)"));
        publish(stop_);
        return;
    }
    // The caller's line goes on after the return: its next line is where this stops.
    QSet<quint32> targets = otherLines(candidates, frames.front().callAddress);
    if (targets.isEmpty()) targets.insert(frames.front().returnAddress);
    runToTargets(targets, frames.front().slot + 4, PauseReason::Step);
}

void SimWorker::stepBackLine(const QList<quint32>& candidates) {
    if (!backend_ || !program_ || !backend_->canTravel()) return;
    frameTimer_.stop();
    const std::uint32_t sp = backend_->machine().registers().sp;
    std::vector<std::uint32_t> addresses;
    QSet<quint32> lineStarts; // the first instruction of each line
    QSet<QPair<int, int>> seen;
    const QSet<quint32> allowed(candidates.begin(), candidates.end());
    for (const vm::SourceSpan& s : program_->spans) {
        if (!s.isCode || s.line <= 0 || (!allowed.isEmpty() && !allowed.contains(s.address)))
            continue;
        addresses.push_back(s.address);
        if (!seen.contains({s.file, s.line})) lineStarts.insert(s.address);
        seen.insert({s.file, s.line});
    }
    // Every candidate is a breakpoint, so the filter sees them all in the order they ran and
    // knows the line before each: a hit is an instruction of another line than the one before
    // it (a line's entry), at this depth or shallower. The search replays the history one
    // keyframe interval at a time, each from its start: there the line before is not known,
    // and a line's first instruction counts as its entry.
    struct Seen {
        std::uint64_t count = 0;
        const vm::SourceSpan* line = nullptr;
    };
    auto last = std::make_shared<Seen>();
    const std::shared_ptr<const vm::Program> program = program_;
    const auto accept = [program, last, lineStarts, sp](const vm::Machine& m) {
        const std::uint64_t count = m.instructionCount();
        const vm::SourceSpan* span = program->spanAt(m.registers().pc);
        const bool known = last->line && count > last->count;
        const bool entry =
            known ? span && (span->file != last->line->file || span->line != last->line->line)
                  : lineStarts.contains(m.registers().pc);
        last->count = count;
        last->line = span;
        return entry && m.registers().sp >= sp;
    };
    const bool hit = backend_->reverseContinue(addresses, accept);
    landed(true, hit ? PauseReason::Step : PauseReason::Travelled);
}

void SimWorker::stepOver() {
    if (!backend_ || state_ == RunState::Running || state_ == RunState::Finished) return;
    const vm::Machine& m = backend_->machine();
    const vm::Registers& regs = m.registers();
    const auto callSize = static_cast<std::uint32_t>(
        vm::instructionByOpcode(static_cast<std::uint8_t>(vm::Opcode::Call))->size());
    if (m.state() != vm::MachineState::Ready || regs.pc + callSize > vm::kMemorySize ||
        m.memory()[regs.pc] != static_cast<std::uint8_t>(vm::Opcode::Call)) {
        stepInstruction();
        return;
    }
    runToTarget(regs.pc + callSize, regs.sp, PauseReason::Step);
}

void SimWorker::stepOut() {
    if (!backend_ || !program_ || state_ == RunState::Running || state_ == RunState::Finished)
        return;
    const vm::Machine& m = backend_->machine();
    const auto frames = callStack(*program_, m.memory(), m.registers().sp);
    if (frames.empty() || m.state() != vm::MachineState::Ready) {
        emit notice(tr("Step Out: the program is not in a subroutine (no return address on the "
                       "stack)"));
        publish(stop_);
        return;
    }
    runToTarget(frames.front().returnAddress, frames.front().slot + 4, PauseReason::Step);
}

void SimWorker::jumpToTime(double t_s) {
    if (!backend_ || !backend_->canTravel()) return;
    frameTimer_.stop();
    landed(backend_->jumpToTime(t_s));
}

void SimWorker::stepBackInstruction() {
    if (!backend_ || !backend_->canTravel()) return;
    frameTimer_.stop();
    landed(backend_->stepBackInstruction());
}

void SimWorker::stepBackTick() {
    if (!backend_ || !backend_->canTravel()) return;
    frameTimer_.stop();
    landed(backend_->stepBackTick());
}

void SimWorker::reverseContinue() {
    if (!backend_ || !backend_->canTravel()) return;
    frameTimer_.stop();
    const std::vector<std::uint32_t> addresses(breakpoints_.begin(), breakpoints_.end());
    const bool hit = backend_->reverseContinue(
        addresses, [this](const vm::Machine& m) { return conditionHolds(m); });
    landed(true, hit ? PauseReason::Breakpoint : PauseReason::Travelled);
}

void SimWorker::reflyFrom(std::shared_ptr<const vm::Program> program,
                          const QList<quint32>& breakpoints) {
    if (!backend_ || !backend_->canTravel() || !program) return;
    frameTimer_.stop();
    if (!backend_->reflyFrom(program)) {
        landed(false);
        return;
    }
    program_ = std::move(program);
    setBreakpoints(breakpoints);
    landed(true);
}

void SimWorker::saveRecording(const QString& path, const QString& programFile) {
    if (backend_) {
        pause();
        QString error;
        if (backend_->writeRecording(path, programFile, &error))
            emit notice(tr("Saved the flight (%1 s) to %2").arg(backend_->knownEnd_s()).arg(path));
        else
            emit notice(tr("Could not save the flight: %1").arg(error));
    }
    emit fileWorkFinished();
}

void SimWorker::loadRecording(const QString& path, std::shared_ptr<const vm::Program> program,
                              const QList<quint32>& breakpoints) {
    frameTimer_.stop();
    auto backend = factory_();
    QString report;
    if (!backend->loadRecording(path, &report)) {
        emit notice(tr("Could not open the flight: %1").arg(report));
        emit fileWorkFinished();
        return;
    }
    adopt(std::move(backend), std::move(program), breakpoints);
    state_ = RunState::Paused;
    restartHistory_ = true;
    publish(PauseReason::Travelled);
    emit notice(tr("Opened %1: %2").arg(path, report));
    emit fileWorkFinished();
}

void SimWorker::landed(bool ok, PauseReason reason) {
    until_s_.reset();
    clearCursorTarget();
    if (ok) {
        // Back from the impact, the flight goes on again; at the end it is still over.
        const bool over =
            state_ == RunState::Finished && backend_->time_s() >= backend_->knownEnd_s();
        state_ = over ? RunState::Finished : RunState::Paused;
        // A flight watchpoint fires on a change from here on, not on the jump itself; so does
        // the mission's decision.
        primeFlightWatches();
        missionSeen_ = backend_->missionProgress().status;
    }
    publish(ok ? reason : PauseReason::None);
}

void SimWorker::publish(PauseReason reason) {
    if (reason != PauseReason::None) stop_ = reason;
    SimSnapshot s;
    s.serial = ++serial_;
    s.runState = state_;
    s.pauseReason = reason;
    s.warp = warp_;
    s.achievedWarp = state_ == RunState::Running && !until_s_ ? achievedWarp_ : 0.0;
    if (backend_) {
        vm::Machine& m = backend_->machine();
        s.hasRocket = backend_->hasRocket();
        s.backendName = backend_->name();
        s.registers = m.registers();
        s.telemetryBase = m.telemetryBase();
        s.vmState = m.state();
        s.fault = m.fault();
        s.instructions = m.instructionCount();
        const auto memory = m.memory();
        s.memory = QByteArray(reinterpret_cast<const char*>(memory.data()),
                              static_cast<qsizetype>(memory.size()));
        s.presentTelemetry = backend_->presentTelemetry();
        s.t_s = backend_->time_s();
        s.ticks = backend_->tickCount();
        s.deltaVLeft_kmps = backend_->deltaVLeft_kmps();
        s.maxThrust_MN = backend_->maxThrust_MN();
        if (reason == PauseReason::Watchpoint) s.watchAddress = backend_->lastStop().watchAddress;
        if (reason == PauseReason::Watchpoint || reason == PauseReason::FlightWatchpoint)
            s.watchId = firedWatch_;
        if (reason == PauseReason::FlightWatchpoint) s.stopDetail = stopDetail_;
        s.mission = backend_->mission();
        s.missionProgress = backend_->missionProgress();
        s.canTravel = backend_->canTravel();
        s.knownEnd_s = backend_->knownEnd_s();
        s.historyRestarts = backend_->takeHistoryRestart() || std::exchange(restartHistory_, false);
        backend_->takeOutput(s.newSamples, s.newCommands, s.newEvents);
        backend_->takeView(s.view, state_ != RunState::Running);
        if (state_ != RunState::Running && backend_->viewPending()) viewPoll_.start();
    }
    emit snapshotReady(s);
}

} // namespace ofs::ide
