// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/machine.h"

#include "vm/decode_cache.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>

namespace ofs::vm {

using namespace detail;

bool Registers::operator==(const Registers& other) const {
    return r == other.r && std::memcmp(f.data(), other.f.data(), sizeof f) == 0 && zf == other.zf &&
           cf == other.cf && pc == other.pc && sp == other.sp;
}

std::string_view faultKindName(FaultKind kind) {
    switch (kind) {
    case FaultKind::None:
        return "none";
    case FaultKind::MemoryOutOfRange:
        return "memory-out-of-range";
    case FaultKind::TelemetryWrite:
        return "telemetry-write";
    case FaultKind::DivisionByZero:
        return "division-by-zero";
    case FaultKind::UnknownOpcode:
        return "unknown-opcode";
    case FaultKind::BadRegister:
        return "bad-register";
    case FaultKind::PcOutOfRange:
        return "pc-out-of-range";
    case FaultKind::StackOverflow:
        return "stack-overflow";
    case FaultKind::StackUnderflow:
        return "stack-underflow";
    case FaultKind::BadSleep:
        return "bad-sleep";
    }
    return "unknown";
}

std::string Fault::message(std::uint32_t telemetryBase) const {
    const std::string v = std::to_string(value);
    switch (kind) {
    case FaultKind::None:
        return "no fault";
    case FaultKind::MemoryOutOfRange:
        return "memory access out of range: address " + v + " runs past the end of memory (" +
               std::to_string(kMemorySize) + ")";
    case FaultKind::TelemetryWrite:
        return "store into the read-only telemetry block (" + std::to_string(telemetryBase) + "-" +
               std::to_string(kTelemetryEnd - 1) + ") at address " + v;
    case FaultKind::DivisionByZero:
        return "integer division by zero (dividend " + v + ")";
    case FaultKind::UnknownOpcode: {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(value));
        return std::string("unknown opcode ") + hex + " (did the program run into data?)";
    }
    case FaultKind::BadRegister:
        return "operand byte " + v + " names no register (registers are 0-" +
               std::to_string(kRegisterCount - 1) + ")";
    case FaultKind::PcOutOfRange:
        return "program counter out of range: " + v;
    case FaultKind::StackOverflow:
        return "stack overflow: sp would become " + v +
               ", below the end of the program's bytes (too deep a recursion, or a push "
               "without its pop?)";
    case FaultKind::StackUnderflow:
        if (value > telemetryBase)
            return "stack underflow: sp would become " + v + ", above the top of the stack (" +
                   std::to_string(telemetryBase) + ")";
        return "stack underflow: sp " + v + ": a pop or ret would read at or above " +
               std::to_string(telemetryBase) +
               " (a ret without its call, or a pop without its push?)";
    case FaultKind::BadSleep:
        return "sleep time in f" + v +
               " is negative, infinite or not a number (sleep waits a time in milliseconds, 0 or "
               "more)";
    }
    return "fault";
}

std::string_view stopReasonName(StopReason reason) {
    switch (reason) {
    case StopReason::Budget:
        return "budget";
    case StopReason::Halted:
        return "halted";
    case StopReason::Fault:
        return "fault";
    case StopReason::Breakpoint:
        return "breakpoint";
    case StopReason::Watchpoint:
        return "watchpoint";
    case StopReason::CommandBusFull:
        return "command-bus-full";
    case StopReason::Sleeping:
        return "sleeping";
    }
    return "unknown";
}

Machine::Decoded* Machine::zeroedEntries() {
    static_assert(std::is_trivially_copyable_v<Decoded> && kUndecoded == 0);
    // Zero pages the kernel maps on first touch: a machine pays only for the pages its code
    // occupies, not for the whole megabyte.
    void* entries = std::calloc(kDecodedEntries, sizeof(Decoded));
    if (!entries) throw std::bad_alloc();
    return static_cast<Decoded*>(entries);
}

void Machine::FreeDecoded::operator()(Decoded* entries) const noexcept {
    std::free(entries);
}

Machine::Machine() : decoded_(zeroedEntries()), breakpoints_(kMemorySize / 64, 0) {}

Machine::~Machine() = default;

Machine::Machine(const Machine& other)
    : regs_(other.regs_), state_(other.state_), fault_(other.fault_),
      instructionCount_(other.instructionCount_), sleep_(other.sleep_), memory_(other.memory_),
      decoded_(zeroedEntries()), breakpoints_(other.breakpoints_), watchpoints_(other.watchpoints_),
      telemetryDecoded_(other.telemetryDecoded_), stackLimit_(other.stackLimit_),
      telemetryBase_(other.telemetryBase_) {
    copyDecoded(other);
}

Machine& Machine::operator=(const Machine& other) {
    if (this == &other) return *this;
    regs_ = other.regs_;
    state_ = other.state_;
    fault_ = other.fault_;
    instructionCount_ = other.instructionCount_;
    sleep_ = other.sleep_;
    memory_ = other.memory_;
    invalidateAll();
    copyDecoded(other);
    breakpoints_ = other.breakpoints_;
    watchpoints_ = other.watchpoints_;
    telemetryDecoded_ = other.telemetryDecoded_;
    stackLimit_ = other.stackLimit_;
    telemetryBase_ = other.telemetryBase_;
    // The breakpoint filter belongs to whoever owns this machine: an assignment keeps it.
    return *this;
}

// Copies the pages of `other`'s cache that hold decoded entries into this one, all of whose
// entries are undecoded.
void Machine::copyDecoded(const Machine& other) {
    codePages_ = other.codePages_;
    for (std::uint32_t page = 0; page < kCodePages; ++page)
        if (codePages_[page])
            std::copy_n(other.decoded_.get() + page * kCodePageSize, kCodePageSize,
                        decoded_.get() + page * kCodePageSize);
}

void Machine::reset() {
    regs_ = Registers{};
    regs_.sp = telemetryBase_;
    state_ = MachineState::Ready;
    fault_ = Fault{};
    instructionCount_ = 0;
    sleep_ = Sleep{};
    memory_.fill(0);
    stackLimit_ = 0;
    invalidateAll();
}

void Machine::load(std::span<const std::uint8_t> image) {
    reset();
    const std::size_t n = std::min<std::size_t>(image.size(), kMemorySize);
    std::copy_n(image.begin(), n, memory_.begin());
    stackLimit_ = static_cast<std::uint32_t>(n);
}

void Machine::setTelemetryBase(std::uint32_t base) {
    telemetryBase_ = std::clamp<std::uint32_t>(base, 8, kMemorySize);
    invalidateAll(); // which entries reach the block has changed
}

// Only the pages that hold decoded entries (the entry one past the end is never decoded).
void Machine::invalidateAll() {
    for (std::uint32_t page = 0; page < kCodePages; ++page)
        if (codePages_[page]) {
            for (std::uint32_t i = page * kCodePageSize; i < (page + 1) * kCodePageSize; ++i)
                decoded_[i].op = kUndecoded;
            codePages_[page] = 0;
        }
    telemetryDecoded_ = false;
}

void Machine::writeBytes(std::uint32_t address, std::span<const std::uint8_t> bytes) {
    if (address >= kMemorySize) return;
    const std::uint32_t n = std::min<std::uint32_t>(bytes.size(), kMemorySize - address);
    std::memcpy(memory_.data() + address, bytes.data(), n);
    invalidate(address, n);
}

void Machine::writeTelemetryDouble(std::uint32_t address, double value) {
    if (address > kMemorySize - 8) return;
    std::memcpy(memory_.data() + address, &value, 8);
    // The bus writes ~30 doubles a tick; only pay for invalidation if code ever ran up there
    // (or, for a write below the block, always).
    if (telemetryDecoded_ || address < telemetryBase_) invalidate(address, 8);
}

bool Machine::asleepNow() const {
    return sleep_.asleep &&
           !(readDouble(static_cast<std::uint32_t>(TelemetryAddress::TM_TIMESTAMP)) >=
             sleep_.wake_ms);
}

double Machine::readDouble(std::uint32_t address) const {
    return address <= kMemorySize - 8 ? loadDouble(memory_.data() + address) : 0.0;
}

std::uint32_t Machine::readWord(std::uint32_t address) const {
    return address <= kMemorySize - 4 ? loadWord(memory_.data() + address) : 0;
}

void Machine::setBreakpoint(std::uint32_t address, bool enabled) {
    if (address >= kMemorySize) return;
    auto& word = breakpoints_[address / 64];
    const std::uint64_t bit = std::uint64_t{1} << (address % 64);
    word = enabled ? (word | bit) : (word & ~bit);
    // Re-decode here and just before (a cmp there may have fused the jump at `address`).
    invalidate(address, 1);
}

bool Machine::hasBreakpoint(std::uint32_t address) const {
    return address < kMemorySize && (breakpoints_[address / 64] >> (address % 64)) & 1;
}

void Machine::clearBreakpoints() {
    for (std::uint32_t word = 0; word < breakpoints_.size(); ++word)
        while (breakpoints_[word] != 0) {
            const auto bit = static_cast<std::uint32_t>(std::countr_zero(breakpoints_[word]));
            setBreakpoint(word * 64 + bit, false);
        }
}

void Machine::addWatchpoint(WatchRange range) {
    if (range.end > range.begin) watchpoints_.push_back(range);
}

void Machine::clearWatchpoints() {
    watchpoints_.clear();
}

bool Machine::watched(std::uint32_t address, std::uint32_t size) const {
    for (const auto& w : watchpoints_)
        if (address < w.end && address + size > w.begin) return true;
    return false;
}

MachineSnapshot Machine::snapshot() const {
    return MachineSnapshot{regs_,
                           state_,
                           fault_,
                           instructionCount_,
                           std::vector<std::uint8_t>(memory_.begin(), memory_.end()),
                           stackLimit_,
                           sleep_};
}

void Machine::restore(const MachineSnapshot& s) {
    regs_ = s.registers;
    state_ = s.state;
    fault_ = s.fault;
    instructionCount_ = s.instructionCount;
    stackLimit_ = s.stackLimit;
    sleep_ = s.sleep;
    memory_.fill(0);
    std::copy_n(s.memory.begin(), std::min<std::size_t>(s.memory.size(), kMemorySize),
                memory_.begin());
    invalidateAll();
}

} // namespace ofs::vm
