// SPDX-License-Identifier: GPL-3.0-or-later
// The debugger's expression language on arbitrary text: compiling must never crash, and what
// compiles must evaluate without harm on any machine state. The same text also goes through the
// flight-watch and memory-watch parsers, which users type into the same dock and `--stop-when`.
//
// Input: TEXT [ '\0' STATE ], where STATE fills the registers and flags and then places bytes in
// memory as (address: 2 bytes, length: 1 byte, bytes) runs, so telemetry and labels read
// fuzzed values too. Without STATE the machine is all zeros.
#include "engine/conditions/condition.h"
#include "engine/conditions/watchpoints.h"
#include "vm/assembler.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string_view>
#include <vector>

namespace {

// Labels and constants for the conditions that name them (`[counter] == 10`, `byte[message]`).
const ofs::vm::Program& namingProgram() {
    static const ofs::vm::Program program = ofs::vm::assemble(R"(
        LIMIT equ 10
        FAR equ 0xFFFFFFF0
start:  set r0, counter
        halt
counter: .word 3
message: .ascii "hi"
value:  .double 2.5
)");
    return program;
}

class Bytes {
public:
    explicit Bytes(std::span<const std::uint8_t> data) : data_(data) {}
    [[nodiscard]] bool empty() const { return data_.empty(); }
    template <typename T>
    T take() {
        T value{};
        const std::size_t n = std::min(sizeof(T), data_.size());
        if (n > 0) std::memcpy(&value, data_.data(), n); // an empty span may hold no pointer
        data_ = data_.subspan(n);
        return value;
    }
    std::span<const std::uint8_t> takeSpan(std::size_t n) {
        n = std::min(n, data_.size());
        const auto out = data_.first(n);
        data_ = data_.subspan(n);
        return out;
    }

private:
    std::span<const std::uint8_t> data_;
};

void fillMachine(ofs::vm::Machine& machine, Bytes in) {
    ofs::vm::Registers regs;
    for (auto& r : regs.r)
        r = in.take<std::uint32_t>();
    for (auto& f : regs.f)
        f = in.take<double>();
    const auto flags = in.take<std::uint8_t>();
    regs.zf = flags & 1;
    regs.cf = flags & 2;
    regs.pc = in.take<std::uint32_t>();
    machine.setRegisters(regs);
    while (!in.empty()) {
        const std::uint32_t address = in.take<std::uint16_t>();
        const std::size_t length = in.take<std::uint8_t>();
        // writeBytes is the host's write: keep it inside memory, as the bus does.
        const auto bytes =
            in.takeSpan(std::min<std::size_t>(length, ofs::vm::kMemorySize - address));
        machine.writeBytes(address, bytes);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto* end = static_cast<const std::uint8_t*>(std::memchr(data, '\0', size));
    const std::size_t textSize = end ? static_cast<std::size_t>(end - data) : size;
    const std::string_view text(reinterpret_cast<const char*>(data), textSize);
    const std::span<const std::uint8_t> state =
        end ? std::span(data + textSize + 1, size - textSize - 1) : std::span<const std::uint8_t>{};

    static ofs::vm::Machine machine;
    machine.load({});
    fillMachine(machine, Bytes(state));
    // The program's names are only in scope when one is given: try both ways.
    const ofs::vm::Program* program = !state.empty() && (state[0] & 1) ? &namingProgram() : nullptr;

    ofs::ConditionError error;
    if (const auto condition = ofs::Condition::compile(text, &error, program)) {
        const double value = condition->evaluate(machine);
        const bool holds = condition->holds(machine);
        // holds() is "nonzero and not NaN" of evaluate(), bit for bit.
        if (holds != (value != 0.0 && !std::isnan(value))) std::abort();
        if (condition->text().empty() && !condition->code().empty()) std::abort();
    } else {
        (void)error.text();
        (void)ofs::nearestConditionName(text, program);
    }

    if (const auto watch = ofs::parseFlightWatch(text, &error, program)) {
        (void)watch->describe();
        ofs::FlightWatcher watcher;
        watcher.setWatches({*watch}, machine);
        const ofs::TickFacts facts{state.empty() ? 0u : state[0] * 0x01010101u,
                                   state.size() > 1 ? std::optional<std::uint32_t>(state[1])
                                                    : std::nullopt};
        (void)watcher.check(machine, facts);
        (void)watcher.check(machine, facts);
    } else {
        (void)error.text();
    }

    if (const auto watch = ofs::parseMemoryWatch(text, &error, program)) {
        (void)ofs::describeMemoryWatchValue(*watch);
        // current() and range() guard against a range outside memory themselves, so even a
        // watch that validation refuses must be harmless to ask.
        (void)ofs::validateMemoryWatch(*watch);
        const ofs::vm::WatchRange range = watch->range();
        if (range.begin > range.end && range.begin < ofs::vm::kMemorySize) std::abort();
        (void)watch->current(machine);
        // Stores the VM can make: inside memory, 1 to 8 bytes.
        const std::uint32_t store = std::min(watch->address, ofs::vm::kMemorySize - 8);
        (void)watch->stops(machine, store, 1);
        (void)watch->stops(machine, store, 8);
    } else {
        (void)error.text();
    }
    return 0;
}
