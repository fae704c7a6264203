// SPDX-License-Identifier: GPL-3.0-or-later
// The flight computer: registers, 64 KiB of memory and the interpreter (docs/design.md).
//
// The machine knows nothing of rockets. The engine hands run() its command bus (a CommandSink)
// and writes telemetry through writeTelemetryDouble(); the debugger drives it with
// run()/step(), breakpoints and watchpoints, and saves it with snapshot()/restore().
#pragma once

#include "vm/memory_map.h"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::vm {

enum class FaultKind : std::uint8_t {
    None,
    MemoryOutOfRange, // address + size > 65,536
    TelemetryWrite,   // store into the read-only telemetry block
    DivisionByZero,   // integer div or mod by zero
    UnknownOpcode,    // e.g. PC ran into data
    BadRegister,      // an operand byte that names no register (> 15)
    PcOutOfRange,     // the instruction does not fit before the end of memory
    StackOverflow,    // push, call or setsp would put sp below the end of the program's bytes
    StackUnderflow,   // pop or ret would read at or above the stack's top, or sp set above it
    BadSleep,         // sleep with a time that is negative, infinite or not a number
};

std::string_view faultKindName(FaultKind kind); // stable identifiers: "memory-out-of-range", …

struct Fault {
    FaultKind kind = FaultKind::None;
    std::uint32_t pc = 0; // address of the faulting instruction
    // The offending value: address, opcode byte, register byte; for the stack faults the sp
    // the instruction would have set (overflow, setsp) or found (pop, ret).
    std::uint32_t value = 0;
    // Without source information. The telemetry-write and stack-underflow messages name the
    // telemetry block and the stack's top: those of a machine whose telemetry base is
    // `telemetryBase` (Machine::telemetryBase()).
    [[nodiscard]] std::string message(std::uint32_t telemetryBase = kTelemetryBase) const;
};

enum class MachineState : std::uint8_t { Ready, Halted, Faulted };

enum class StopReason : std::uint8_t {
    Budget,         // ran the requested number of instructions
    Halted,         // executed halt (or was already halted)
    Fault,          // see Machine::fault()
    Breakpoint,     // PC reached a breakpoint (the instruction there has not run)
    Watchpoint,     // a store touched a watched range (the store has run)
    CommandBusFull, // a cmd found the bus full; PC stays on the cmd, nothing executed
    Sleeping,       // a sleep ran (PC past it), or the machine sleeps still: nothing executed
};

std::string_view stopReasonName(StopReason reason);

struct RunResult {
    StopReason reason = StopReason::Budget;
    std::uint64_t executed = 0;     // instructions executed by this call
    std::uint32_t watchAddress = 0; // first written address, for StopReason::Watchpoint
    std::uint32_t watchSize = 0;    // and how many bytes that store wrote
};

// Receives each `cmd`. Returns false when the bus is full: the VM stalls on the cmd and retries
// it on the next run() (back-pressure, no loss).
class CommandSink {
public:
    virtual ~CommandSink() = default;
    virtual bool offer(std::uint32_t code, double value) = 0;
    // The machine offers through this one, with the address of the `cmd`: a sink that wants
    // to know which instruction commanded (the engine's bus) overrides it.
    virtual bool offerFrom(std::uint32_t pc, std::uint32_t code, double value) {
        (void)pc;
        return offer(code, value);
    }
};

// Receives the text of each `out`, `outi` and `outf`, in the order the program prints it. The
// machine keeps no console of its own: lines (a newline byte ends one), their times and their
// bound are the host's (vm/console.h splits the text into lines).
class ConsoleSink {
public:
    virtual ~ConsoleSink() = default;
    virtual void print(std::string_view text) = 0;
};

class Machine;

// Asked by run() at a breakpoint it reaches (not the one a run starts on, which it steps
// over), with registers() up to date: false lets the VM run on without stopping, as for a
// conditional breakpoint whose condition does not hold. Deciding inside run() spares a stop
// and a resume per hit.
class BreakpointFilter {
public:
    virtual ~BreakpointFilter() = default;
    virtual bool stopsAt(const Machine& machine) = 0;
};

struct Registers {
    std::array<std::uint32_t, 16> r{};
    std::array<double, 16> f{};
    bool zf = false;
    bool cf = false;
    std::uint32_t pc = 0;
    // The stack pointer: not one of r0..r15, so no program that predates it can clobber it.
    // It starts at the top of the stack, the first byte of the telemetry block, and grows down.
    std::uint32_t sp = kStackTop;
    // Bit for bit, so a NaN equals itself: what determinism and snapshots mean by "equal".
    bool operator==(const Registers& other) const;
};

// A `sleep` the machine is in: it runs no instruction until the telemetry clock (the double at
// TM_TIMESTAMP, milliseconds) reads `wake_ms` or later.
struct Sleep {
    bool asleep = false;
    double wake_ms = 0.0;
    bool operator==(const Sleep&) const = default;
};

// The whole architectural state, for time travel and forks.
struct MachineSnapshot {
    Registers registers;
    MachineState state = MachineState::Ready;
    Fault fault;
    std::uint64_t instructionCount = 0;
    std::vector<std::uint8_t> memory; // kMemorySize bytes
    std::uint32_t stackLimit = 0;     // Machine::stackLimit()
    Sleep sleep;                      // Machine::sleep()
};

struct WatchRange {
    std::uint32_t begin = 0; // first byte
    std::uint32_t end = 0;   // one past the last byte
};

class Machine {
public:
    Machine();
    ~Machine();
    Machine(const Machine& other);
    Machine& operator=(const Machine& other);

    // Reset registers, flags, memory and counters to zero (sp to telemetryBase()), then copy
    // `image` to address 0; the stack may grow down to the image's end.
    void load(std::span<const std::uint8_t> image);
    void reset();

    // Run at most `budget` instructions. A breakpoint at the PC where the call starts is
    // stepped over (so continue works); any other breakpoint stops before its instruction.
    // Each `cmd` is offered to `bus`; with none (the VM on its own, in tests) a cmd does nothing.
    // The bus is an argument, not a member: whoever runs the machine owns it, and a copy of the
    // machine (a fork of a flight) cannot post into the original's bus. The same goes for the
    // console: each out/outi/outf prints to `console`; with none the text goes nowhere (the
    // instructions still run, and `out` still faults on a bad address).
    RunResult run(std::uint64_t budget, CommandSink* bus = nullptr, ConsoleSink* console = nullptr);
    RunResult step(CommandSink* bus = nullptr, ConsoleSink* console = nullptr) {
        return run(1, bus, console);
    }

    // The first byte of the read-only telemetry block, which is also the stack's top: a store
    // at or above it faults, a pop or ret reading there underflows, load() and reset() set sp
    // to it. kTelemetryBase unless the host says otherwise (kLegacyTelemetryBase for a recording
    // made before the block grew); set it before load(). It is host configuration, like the bus,
    // not machine state: snapshots leave it out, so restoring one keeps the map the host chose
    // (every snapshot of a flight has the same), and their format does not change. A copy of
    // the machine has it. It is kept within [8, kMemorySize].
    void setTelemetryBase(std::uint32_t base);
    [[nodiscard]] std::uint32_t telemetryBase() const { return telemetryBase_; }

    // It belongs to this machine's owner: a copy starts without one.
    void setBreakpointFilter(BreakpointFilter* filter) { breakpointFilter_ = filter; }

    // Breakpoints by address; watchpoints on written byte ranges.
    void setBreakpoint(std::uint32_t address, bool enabled = true);
    [[nodiscard]] bool hasBreakpoint(std::uint32_t address) const;
    void clearBreakpoints();
    void addWatchpoint(WatchRange range);
    void clearWatchpoints();

    // State access. Setters invalidate what they must; the interpreter sees them at once.
    [[nodiscard]] const Registers& registers() const { return regs_; }
    void setRegisters(const Registers& regs) { regs_ = regs; }
    [[nodiscard]] MachineState state() const { return state_; }
    [[nodiscard]] const Fault& fault() const { return fault_; }
    [[nodiscard]] std::uint64_t instructionCount() const { return instructionCount_; }
    // The sleep the machine is in, if any (`sleep fS`): run() executes nothing, returning
    // StopReason::Sleeping, until the telemetry clock reads the wake time; then it runs on
    // from the instruction after the sleep. wake() ends it at once (a host without a clock,
    // ofs-cli exec).
    [[nodiscard]] const Sleep& sleep() const { return sleep_; }
    [[nodiscard]] bool sleeping() const { return sleep_.asleep; }
    // Sleeping, and the clock in the telemetry block still reads before the wake time: run()
    // would execute nothing now.
    [[nodiscard]] bool asleepNow() const;
    void wake() { sleep_ = Sleep{}; }
    // The lowest address the stack may occupy: one past the loaded image's last byte, so that
    // a runaway recursion faults before it overwrites the program.
    [[nodiscard]] std::uint32_t stackLimit() const { return stackLimit_; }
    [[nodiscard]] std::span<const std::uint8_t> memory() const { return memory_; }
    // Host-side writes: not subject to the telemetry read-only rule (the bus uses them).
    void writeBytes(std::uint32_t address, std::span<const std::uint8_t> bytes);
    void writeTelemetryDouble(std::uint32_t address, double value);
    [[nodiscard]] double readDouble(std::uint32_t address) const;
    [[nodiscard]] std::uint32_t readWord(std::uint32_t address) const;

    [[nodiscard]] MachineSnapshot snapshot() const;
    void restore(const MachineSnapshot& snapshot);

private:
    struct Decoded;
    RunResult execute(std::uint64_t budget, CommandSink* bus, ConsoleSink* console);
    bool decodeAt(std::uint32_t pc);
    std::uint16_t fusedOpcode(std::uint32_t pc, Decoded& d) const;
    std::uint16_t pollOpcode(std::uint32_t pc, Decoded& d) const;
    void invalidate(std::uint32_t address, std::uint32_t size); // in vm/decode_cache.h
    void invalidateAll();
    void copyDecoded(const Machine& other);
    static Decoded* zeroedEntries();
    bool watched(std::uint32_t address, std::uint32_t size) const;

    Registers regs_;
    MachineState state_ = MachineState::Ready;
    Fault fault_;
    std::uint64_t instructionCount_ = 0;
    Sleep sleep_;
    std::array<std::uint8_t, kMemorySize> memory_{};
    // Decode cache: one entry per address, filled lazily, invalidated by stores (self-modifying
    // code keeps working) so the hot loop never decodes the same instruction twice.
    struct FreeDecoded {
        void operator()(Decoded* entries) const noexcept;
    };
    std::unique_ptr<Decoded[], FreeDecoded> decoded_; // calloc'd: zero is "undecoded"
    // Which 256-byte pages of addresses have decoded entries (see vm/decode_cache.h).
    std::array<std::uint8_t, kMemorySize / 256> codePages_{};
    std::vector<std::uint64_t> breakpoints_; // bitmap, kMemorySize bits
    std::vector<WatchRange> watchpoints_;
    BreakpointFilter* breakpointFilter_ = nullptr;
    bool telemetryDecoded_ = false; // a cache entry depends on bytes in the telemetry block
    std::uint32_t stackLimit_ = 0;
    std::uint32_t telemetryBase_ = kTelemetryBase;
};

} // namespace ofs::vm
