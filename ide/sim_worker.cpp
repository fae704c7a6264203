#include "ide/sim_worker.h"

#include <algorithm>
#include <cstring>

namespace ofs::ide {

QString runStateName(RunState state) {
    switch (state) {
    case RunState::NoProgram:
        return QObject::tr("no program");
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
    program_ = std::move(program);
    manualQueue_.clear();
    backend_ = factory_();
    backend_->setGhostSpan(ghostSpan_s_);
    backend_->load(program_);
    breakpoints_.clear();
    setBreakpoints(breakpoints);
    setWatchpoints(watchpoints_);
    state_ = RunState::Stopped;
    until_s_.reset();
    ticksOwed_ = 0;
    publish(StopReason::None);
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
    if (cursorTarget_) m.setBreakpoint(*cursorTarget_);
}

void SimWorker::setWarp(double warp) {
    warp_ = std::clamp(warp, 0.25, 1000.0);
    if (state_ != RunState::Running) publish(stop_);
}

void SimWorker::run() {
    if (!backend_ || state_ == RunState::Running || state_ == RunState::Finished) return;
    state_ = RunState::Running;
    stop_ = StopReason::None;
    ticksOwed_ = 0;
    frameClock_.start();
    frameTimer_.setInterval(until_s_ ? 0 : kFrameMs);
    frameTimer_.start();
    publish(StopReason::None);
}

void SimWorker::runUntil(double t_s) {
    until_s_ = t_s;
    if (state_ == RunState::Running) frameTimer_.setInterval(0);
    run();
}

void SimWorker::pause() {
    if (state_ != RunState::Running) return;
    stopRunning(RunState::Paused, StopReason::Paused);
}

void SimWorker::stop() {
    if (!program_) return;
    load(program_, breakpoints_);
}

void SimWorker::stepInstruction() {
    if (!backend_ || state_ == RunState::Finished) return;
    frameTimer_.stop();
    offerManualCommands();
    const TickResult result = backend_->stepInstruction();
    state_ = result == TickResult::Finished ? RunState::Finished : RunState::Paused;
    publish(StopReason::Step);
}

void SimWorker::stepTick() {
    if (!backend_ || state_ == RunState::Finished) return;
    frameTimer_.stop();
    // Stepping a tick from a breakpoint runs its instruction; another breakpoint still stops.
    offerManualCommands();
    const TickResult result = backend_->tick();
    state_ = result == TickResult::Finished ? RunState::Finished : RunState::Paused;
    publish(result == TickResult::MidTick ? midTickReason() : StopReason::Step);
}

bool SimWorker::breakpointStops(std::uint32_t pc) const {
    if (cursorTarget_ == pc) return true;
    const auto it = conditions_.constFind(pc);
    return it == conditions_.constEnd() || it->holds(backend_->machine());
}

void SimWorker::setWatchpoints(const QList<vm::WatchRange>& ranges) {
    watchpoints_ = ranges;
    if (!backend_) return;
    vm::Machine& m = backend_->machine();
    m.clearWatchpoints();
    for (const vm::WatchRange& r : ranges)
        m.addWatchpoint(r);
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
}

bool SimWorker::advanceOneTick() {
    offerManualCommands();
    TickResult result = backend_->tick();
    // A conditional breakpoint whose condition is false resumes inside the same tick (the
    // backend runs on over the breakpoint it just stopped at).
    while (result == TickResult::MidTick &&
           backend_->lastStop().reason == vm::StopReason::Breakpoint &&
           !breakpointStops(backend_->machine().registers().pc))
        result = backend_->tick();
    if (result == TickResult::MidTick) {
        stopRunning(RunState::Paused, midTickReason());
        return false;
    }
    if (result == TickResult::Finished) {
        stopRunning(RunState::Finished, StopReason::FlightOver);
        return false;
    }
    if (until_s_ && backend_->time_s() >= *until_s_ - 1e-9) {
        until_s_.reset();
        stopRunning(RunState::Paused, StopReason::TimeReached);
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
        publish(StopReason::None);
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
    publish(StopReason::None);
}

void SimWorker::stopRunning(RunState state, StopReason reason) {
    frameTimer_.stop();
    state_ = state;
    until_s_.reset();
    clearCursorTarget();
    publish(reason);
}

StopReason SimWorker::midTickReason() const {
    // What stopped the VM, not what the PC's line has: a watched store can end just before a
    // breakpoint's instruction.
    switch (backend_->lastStop().reason) {
    case vm::StopReason::Watchpoint:
        return StopReason::Watchpoint;
    case vm::StopReason::Breakpoint:
        return cursorTarget_ == backend_->machine().registers().pc ? StopReason::Cursor
                                                                   : StopReason::Breakpoint;
    default:
        return StopReason::Step;
    }
}

void SimWorker::clearCursorTarget() {
    if (!cursorTarget_ || !backend_) return;
    if (!breakpoints_.contains(*cursorTarget_))
        backend_->machine().setBreakpoint(*cursorTarget_, false);
    cursorTarget_.reset();
}

void SimWorker::runTo(std::uint32_t address) {
    if (!backend_ || state_ == RunState::Running || state_ == RunState::Finished) return;
    clearCursorTarget();
    cursorTarget_ = address;
    backend_->machine().setBreakpoint(address);
    run();
}

void SimWorker::publish(StopReason reason) {
    if (reason != StopReason::None) stop_ = reason;
    SimSnapshot s;
    s.serial = ++serial_;
    s.runState = state_;
    s.stopReason = reason;
    s.warp = warp_;
    if (backend_) {
        vm::Machine& m = backend_->machine();
        s.hasRocket = backend_->hasRocket();
        s.backendName = backend_->name();
        s.registers = m.registers();
        s.vmState = m.state();
        s.fault = m.fault();
        s.instructions = m.instructionCount();
        const auto memory = m.memory();
        s.memory = QByteArray(reinterpret_cast<const char*>(memory.data()),
                              static_cast<qsizetype>(memory.size()));
        s.t_s = backend_->time_s();
        s.ticks = backend_->tickCount();
        s.deltaVLeft_kmps = backend_->deltaVLeft_kmps();
        s.maxThrust_MN = backend_->maxThrust_MN();
        if (reason == StopReason::Watchpoint) s.watchAddress = backend_->lastStop().watchAddress;
        backend_->takeOutput(s.newSamples, s.newCommands, s.newEvents);
        backend_->takeView(s.view, state_ != RunState::Running);
        if (state_ != RunState::Running && backend_->viewPending()) viewPoll_.start();
    }
    emit snapshotReady(s);
}

} // namespace ofs::ide
