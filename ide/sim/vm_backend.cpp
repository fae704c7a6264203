// The flight computer without a rocket: the same 4 ms ticks and slices as the flight, so the
// debugger behaves the same with or without engine/. Only TM_TIMESTAMP is written; commands
// are taken one per tick and logged, and act on nothing.
#include "ide/sim/sim_backend.h"

#include "vm/memory_map.h"

#include <deque>
#include <optional>

namespace ofs::ide {

namespace {

constexpr std::uint64_t kTicksPerSecond = 250;
constexpr std::size_t kQueueCapacity = 64;

class CommandQueue final : public vm::CommandSink {
public:
    bool offer(std::uint32_t code, double value) override {
        if (queue.size() >= kQueueCapacity) return false;
        queue.push_back({code, value});
        return true;
    }
    struct Entry {
        std::uint32_t code;
        double value;
    };
    std::deque<Entry> queue;
};

QString commandName(std::uint32_t code) {
    for (const vm::PredefinedName& p : vm::predefinedNames())
        if (p.kind == vm::PredefinedName::Kind::Command && p.value == code)
            return QString::fromUtf8(p.name.data(), p.name.size());
    return QStringLiteral("unknown command %1").arg(code);
}

class VmBackend final : public SimBackend {
public:
    explicit VmBackend(std::uint64_t clock_Hz) : clock_Hz_(clock_Hz) {}

    QString name() const override { return QStringLiteral("VM only"); }
    bool hasRocket() const override { return false; }

    void load(std::shared_ptr<const vm::Program> program) override {
        program_ = std::move(program);
        machine_.load(program_->image);
        machine_.setCommandSink(&bus_);
        bus_.queue.clear();
        tick_ = 0;
        remainder_ = 0;
        sliceLeft_ = 0;
        sliceOpen_ = false;
        lastStop_ = {};
        facts_ = {};
        resumeFrom_.reset();
        commands_.clear();
        events_.clear();
        lastState_ = vm::MachineState::Ready;
    }

    TickResult tick() override { return advance(UINT64_MAX); }
    TickResult stepInstruction() override { return advance(1); }
    bool offerCommand(std::uint32_t code, double value) override {
        if (sliceOpen_ || !program_) return false;
        return bus_.offer(code, value);
    }
    vm::RunResult lastStop() const override { return lastStop_; }
    TickFacts lastTickFacts() const override { return facts_; }

    vm::Machine& machine() override { return machine_; }
    double time_s() const override { return static_cast<double>(tick_) / kTicksPerSecond; }
    std::uint64_t tickCount() const override { return tick_; }
    bool midTick() const override { return sliceOpen_; }

    void takeOutput(std::vector<FlightSample>&, std::vector<LogLine>& commands,
                    std::vector<LogLine>& events) override {
        commands.insert(commands.end(), commands_.begin(), commands_.end());
        events.insert(events.end(), events_.begin(), events_.end());
        commands_.clear();
        events_.clear();
    }

private:
    TickResult advance(std::uint64_t maxInstructions) {
        if (!sliceOpen_) {
            machine_.writeTelemetryDouble(
                static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP),
                static_cast<double>(tick_) * 4.0);
            const std::uint64_t cycles = clock_Hz_ + remainder_;
            sliceLeft_ = cycles / kTicksPerSecond;
            remainder_ = cycles % kTicksPerSecond;
            sliceOpen_ = true;
        }
        const bool sliceDone = runSlice(maxInstructions);
        // As engine/'s Simulation: where the host saw the VM stop, resuming runs on over a
        // breakpoint instead of stopping on it again.
        if (!sliceDone || maxInstructions == 1) resumeFrom_ = machine_.registers().pc;
        if (!sliceDone) return TickResult::MidTick;
        sliceOpen_ = false;
        sliceLeft_ = 0;
        const double now = time_s();
        facts_ = {};
        if (!bus_.queue.empty()) {
            const auto c = bus_.queue.front();
            bus_.queue.pop_front();
            facts_.command = c.code;
            commands_.push_back({now, QStringLiteral("%1s: %2: %3 (no rocket: the VM runs alone)")
                                          .arg(now, 0, 'f', 3)
                                          .arg(commandName(c.code))
                                          .arg(c.value, 0, 'f', 6)});
        }
        ++tick_;
        if (machine_.state() != lastState_) {
            lastState_ = machine_.state();
            facts_.events |= TickFacts::bit(
                lastState_ == vm::MachineState::Halted ? EventKind::VmHalt : EventKind::VmFault);
            if (lastState_ == vm::MachineState::Halted)
                events_.push_back({now, QStringLiteral("program halted after %1 instructions")
                                            .arg(machine_.instructionCount())});
            else if (lastState_ == vm::MachineState::Faulted)
                events_.push_back(
                    {now, QStringLiteral("program fault: %1")
                              .arg(QString::fromStdString(machine_.fault().message()))});
        }
        // Without a rocket nothing happens once the program has stopped and its commands are out.
        return machine_.state() == vm::MachineState::Ready || !bus_.queue.empty()
                   ? TickResult::Done
                   : TickResult::Finished;
    }

    // The VM's part of the tick, as engine/'s Simulation::runVmSlice: false when it stopped
    // inside the slice. Machine::run steps over a breakpoint at the PC it starts from, so one
    // that a slice begins on is honoured here (a single step always executes its instruction).
    bool runSlice(std::uint64_t maxInstructions) {
        const std::uint32_t pc = machine_.registers().pc;
        if (maxInstructions != 1 && sliceLeft_ > 0 && machine_.state() == vm::MachineState::Ready &&
            machine_.hasBreakpoint(pc) && resumeFrom_ != pc) {
            lastStop_ = vm::RunResult{vm::StopReason::Breakpoint, 0, 0};
            return false;
        }
        std::uint64_t allowed = maxInstructions;
        while (sliceLeft_ > 0) {
            if (allowed == 0) return false;
            lastStop_ = machine_.run(std::min(sliceLeft_, allowed));
            sliceLeft_ -= lastStop_.executed;
            allowed -= lastStop_.executed;
            if (lastStop_.executed > 0) resumeFrom_.reset();
            if (lastStop_.reason == vm::StopReason::Breakpoint ||
                lastStop_.reason == vm::StopReason::Watchpoint)
                return false;
            if (lastStop_.reason != vm::StopReason::Budget) break; // halted, faulted, bus full
        }
        return true;
    }

    std::uint64_t clock_Hz_;
    std::shared_ptr<const vm::Program> program_;
    vm::Machine machine_;
    CommandQueue bus_;
    std::uint64_t tick_ = 0;
    std::uint64_t remainder_ = 0;
    std::uint64_t sliceLeft_ = 0;
    bool sliceOpen_ = false;
    vm::MachineState lastState_ = vm::MachineState::Ready;
    vm::RunResult lastStop_;
    TickFacts facts_;
    std::optional<std::uint32_t> resumeFrom_;
    std::vector<LogLine> commands_;
    std::vector<LogLine> events_;
};

} // namespace

std::unique_ptr<SimBackend> makeVmBackend(std::uint64_t clock_Hz) {
    return std::make_unique<VmBackend>(clock_Hz);
}

} // namespace ofs::ide
