// SPDX-License-Identifier: GPL-3.0-or-later
// Watchpoints: when a write into memory or something in the flight stops the run.
//
// A memory watchpoint stops after the program writes into [address, address + size); with a
// value, only when the watched value equals it after that write. The value's type follows the
// size: 1 byte reads an unsigned byte, 4 a signed 32-bit word (as `cmp` reads r registers),
// 8 a double; other sizes take no value.
//
// A flight watchpoint is checked after every tick and written as one of
//   CONDITION       e.g. `altitude < 50`: fires when it turns true (false -> true)
//   event NAME      e.g. `event apogee`: fires in the tick the engine records that event
//   cmd CODE        e.g. `cmd 1`, `cmd CMD_THRUST`: fires in the tick a command with that code
//                   is carried out
#pragma once

#include "engine/conditions/condition.h"
#include "engine/flight/bus.h"
#include "engine/flight/events.h"
#include "vm/machine.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

struct MemoryWatch {
    std::uint32_t address = 0;
    std::uint32_t size = 1;
    std::optional<double> value;

    [[nodiscard]] vm::WatchRange range() const;
    // The watched value as its type reads it (byte, int32 or double by size), NaN otherwise.
    [[nodiscard]] double current(const vm::Machine& machine) const;
    // After a store of `storeSize` bytes at `storeAddress` stopped the VM: does this one stop?
    [[nodiscard]] bool stops(const vm::Machine& machine, std::uint32_t storeAddress,
                             std::uint32_t storeSize) const;
};

// "ADDRESS[, SIZE][ == VALUE]", e.g. `0x100`, `256, 1`, `0x100 == -2`, `0x200, 8 == 2.5`; the
// size is 4 when not given; with a program, ADDRESS may be one of its labels. Checked by
// validateMemoryWatch.
std::optional<MemoryWatch> parseMemoryWatch(std::string_view text, ConditionError* error = nullptr,
                                            const vm::Program* program = nullptr);
// "0x0100, 4 bytes == -2 (int32)" style pieces, for lists and messages.
std::string describeMemoryWatchValue(const MemoryWatch& watch); // "any write" or "== -2 (int32)"

// Empty when `watch` is sound, else why not (a value on a size other than 1, 4 or 8; a range
// outside memory).
std::string validateMemoryWatch(const MemoryWatch& watch);

// What one completed tick did, for flight watchpoints.
struct TickFacts {
    std::uint32_t events = 0;             // bit (1 << EventKind) per event recorded
    std::optional<std::uint32_t> command; // the code of the command carried out
    static std::uint32_t bit(EventKind kind) { return 1u << static_cast<unsigned>(kind); }
};

// The facts of a tick from what it added to the history's events and the bus's log.
TickFacts tickFacts(std::span<const Event> newEvents, std::span<const CommandLogEntry> newCommands);

struct FlightWatch {
    enum class Kind { Condition, Event, Command };
    Kind kind = Kind::Condition;
    Condition condition;       // Kind::Condition
    EventKind event{};         // Kind::Event
    std::uint32_t command = 0; // Kind::Command
    std::string text;          // as written
    // "altitude < 50 became true", "apogee", "a command with code 1 was carried out"
    [[nodiscard]] std::string describe() const;
};

// `program` lends its labels and constants to conditions and `cmd` codes.
std::optional<FlightWatch> parseFlightWatch(std::string_view text, ConditionError* error = nullptr,
                                            const vm::Program* program = nullptr);

// The flight watchpoints of a run and the edge state of their conditions.
class FlightWatcher {
public:
    // Conditions start from their value in `now`: one already true fires only after it has
    // been false.
    void setWatches(std::vector<FlightWatch> watches, const vm::Machine& now);
    [[nodiscard]] const std::vector<FlightWatch>& watches() const { return watches_; }
    [[nodiscard]] bool empty() const { return watches_.empty(); }
    // After a completed tick: the index of the first watch that fires, if any. Every
    // condition's state moves on, whether it fires or not.
    std::optional<std::size_t> check(const vm::Machine& machine, const TickFacts& facts);

private:
    std::vector<FlightWatch> watches_;
    std::vector<char> held_; // each condition's value after the previous check
};

} // namespace ofs
