// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/conditions/watchpoints.h"

#include "vm/assembler_text.h"
#include "vm/memory_map.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace ofs {

namespace {

constexpr EventKind kEventKinds[] = {
    EventKind::Ignition,     EventKind::LiftOff,
    EventKind::EngineCutOff, EventKind::PropellantExhausted,
    EventKind::Apogee,       EventKind::Perigee,
    EventKind::Perilune,     EventKind::Impact,
    EventKind::VmHalt,       EventKind::VmFault,
    EventKind::StateInvalid, EventKind::StageSeparation,
    EventKind::StageImpact,  EventKind::Landed,
};

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// `keyword REST` with a blank after the keyword: REST, else nullopt.
std::optional<std::string_view> afterKeyword(std::string_view text, std::string_view keyword) {
    if (text.size() <= keyword.size() || lower(text.substr(0, keyword.size())) != keyword ||
        !std::isspace(static_cast<unsigned char>(text[keyword.size()])))
        return std::nullopt;
    return text.substr(keyword.size());
}

// A number, or the value of one of the program's labels or constants.
vm::text::IntegerResult integerOrSymbol(std::string_view text, const vm::Program* program) {
    vm::text::IntegerResult n = vm::text::parseInteger(text);
    if (n.status == vm::text::NumberStatus::Ok || !program) return n;
    if (const auto it = program->symbols.find(std::string(text)); it != program->symbols.end())
        n = {vm::text::NumberStatus::Ok, it->second.value};
    return n;
}

int columnOf(std::string_view whole, std::string_view part) {
    return static_cast<int>(part.data() - whole.data()) + 1;
}

std::optional<FlightWatch> fail(ConditionError* error, ConditionError e) {
    if (error) *error = std::move(e);
    return std::nullopt;
}

std::optional<FlightWatch> parseEvent(std::string_view whole, std::string_view rest,
                                      ConditionError* error) {
    const std::string_view name = vm::text::trim(rest);
    const std::string low = lower(name);
    std::string list, nearest;
    int best = std::numeric_limits<int>::max();
    for (EventKind kind : kEventKinds) {
        const std::string_view id = eventKindName(kind);
        if (low == id) {
            FlightWatch w;
            w.kind = FlightWatch::Kind::Event;
            w.event = kind;
            return w;
        }
        list += (list.empty() ? "" : ", ") + std::string(id);
        const int d = vm::text::editDistance(low, id);
        if (d < best) {
            best = d;
            nearest = id;
        }
    }
    const bool close = vm::text::closeEnough(best, low);
    return fail(error, {columnOf(whole, name), "unknown event '" + std::string(name) + "'",
                        close ? "did you mean '" + nearest + "'?" : "events are " + list});
}

std::optional<FlightWatch> parseCommand(std::string_view whole, std::string_view rest,
                                        ConditionError* error, const vm::Program* program) {
    const std::string_view code = vm::text::trim(rest);
    FlightWatch w;
    w.kind = FlightWatch::Kind::Command;
    const vm::text::IntegerResult n = integerOrSymbol(code, program);
    if (n.status == vm::text::NumberStatus::Ok && n.value >= 0 && n.value <= 0xFFFFFFFFLL) {
        w.command = static_cast<std::uint32_t>(n.value);
        return w;
    }
    std::string upper(code);
    for (char& c : upper)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (const vm::PredefinedName* p = vm::findPredefinedName(upper);
        p && p->kind == vm::PredefinedName::Kind::Command) {
        w.command = p->value;
        return w;
    }
    return fail(error, {columnOf(whole, code), "'" + std::string(code) + "' is no command code",
                        "write a number such as 1 or a name such as CMD_THRUST"});
}

} // namespace

TickFacts tickFacts(std::span<const Event> newEvents,
                    std::span<const CommandLogEntry> newCommands) {
    TickFacts facts;
    for (const Event& e : newEvents)
        facts.events |= TickFacts::bit(e.kind);
    if (!newCommands.empty()) facts.command = newCommands.back().code; // one a tick
    return facts;
}

vm::WatchRange MemoryWatch::range() const {
    const std::uint64_t end =
        std::min<std::uint64_t>(std::uint64_t{address} + size, vm::kMemorySize);
    return {address, static_cast<std::uint32_t>(end)};
}

double MemoryWatch::current(const vm::Machine& m) const {
    if (address >= vm::kMemorySize || size > vm::kMemorySize - address)
        return std::numeric_limits<double>::quiet_NaN();
    switch (size) {
    case 1:
        return m.memory()[address];
    case 4:
        return static_cast<std::int32_t>(m.readWord(address));
    case 8:
        return m.readDouble(address);
    default:
        return std::numeric_limits<double>::quiet_NaN();
    }
}

bool MemoryWatch::stops(const vm::Machine& m, std::uint32_t storeAddress,
                        std::uint32_t storeSize) const {
    const vm::WatchRange r = range();
    const bool touched = storeAddress < r.end && storeAddress + storeSize > r.begin;
    return touched && (!value || current(m) == *value);
}

std::optional<MemoryWatch> parseMemoryWatch(std::string_view text, ConditionError* error,
                                            const vm::Program* program) {
    const auto failed = [&](std::string_view part, std::string message, std::string hint = {}) {
        if (error) *error = {columnOf(text, part), std::move(message), std::move(hint)};
        return std::nullopt;
    };
    std::string_view where = text, value;
    const std::size_t eq = text.find('=');
    if (eq != std::string_view::npos) {
        where = text.substr(0, eq);
        value = text.substr(eq + 1);
        if (!value.empty() && value.front() == '=') value.remove_prefix(1);
    }
    std::string_view address = where, size;
    if (const std::size_t comma = where.find(','); comma != std::string_view::npos) {
        address = where.substr(0, comma);
        size = where.substr(comma + 1);
    }
    MemoryWatch w;
    w.size = 4;
    address = vm::text::trim(address);
    const vm::text::IntegerResult a = integerOrSymbol(address, program);
    if (a.status != vm::text::NumberStatus::Ok || a.value < 0 || a.value >= vm::kMemorySize)
        return failed(address.empty() ? text : address,
                      "'" + std::string(address) + "' is no address",
                      "write an address from 0 to 65535 (e.g. 0x100) or a label");
    w.address = static_cast<std::uint32_t>(a.value);
    if (const std::string_view s = vm::text::trim(size); !size.empty()) {
        const vm::text::IntegerResult n = vm::text::parseInteger(s);
        if (n.status != vm::text::NumberStatus::Ok || n.value < 1 || n.value > vm::kMemorySize)
            return failed(s.empty() ? size : s, "'" + std::string(s) + "' is no size in bytes",
                          "1 (byte), 4 (int32) and 8 (double) can also take a value");
        w.size = static_cast<std::uint32_t>(n.value);
    }
    if (const std::string_view v = vm::text::trim(value); eq != std::string_view::npos) {
        const vm::text::FloatResult f = vm::text::parseFloat(v);
        const vm::text::IntegerResult i = vm::text::parseInteger(v);
        if (i.status == vm::text::NumberStatus::Ok)
            w.value = static_cast<double>(i.value);
        else if (f.status == vm::text::NumberStatus::Ok)
            w.value = f.value;
        else
            return failed(v.empty() ? value : v, "'" + std::string(v) + "' is not a number");
    }
    if (std::string why = validateMemoryWatch(w); !why.empty()) return failed(text, why);
    return w;
}

std::string describeMemoryWatchValue(const MemoryWatch& w) {
    if (!w.value) return "any write";
    const char* type = w.size == 1 ? "byte" : w.size == 4 ? "int32" : "double";
    char number[32];
    for (int digits = 6; digits <= 17; ++digits) { // the shortest that reads back the same
        std::snprintf(number, sizeof number, "%.*g", digits, *w.value);
        if (std::strtod(number, nullptr) == *w.value) break;
    }
    return std::string("== ") + number + " (" + type + ")";
}

std::string validateMemoryWatch(const MemoryWatch& w) {
    if (w.size == 0) return "a watchpoint watches at least one byte";
    if (w.address >= vm::kMemorySize || w.size > vm::kMemorySize - w.address)
        return "the range ends past the end of memory (65,536 bytes)";
    if (w.value && w.size != 1 && w.size != 4 && w.size != 8)
        return "a value needs a size of 1 (byte), 4 (int32) or 8 (double)";
    return {};
}

std::string FlightWatch::describe() const {
    switch (kind) {
    case Kind::Condition:
        return condition.text() + " became true";
    case Kind::Event:
        return std::string(eventKindName(event));
    case Kind::Command:
        return "a command with code " + std::to_string(command) + " was carried out";
    }
    return text;
}

std::optional<FlightWatch> parseFlightWatch(std::string_view text, ConditionError* error,
                                            const vm::Program* program) {
    const std::string_view trimmed = vm::text::trim(text);
    std::optional<FlightWatch> w;
    if (const auto rest = afterKeyword(trimmed, "event"))
        w = parseEvent(text, *rest, error);
    else if (const auto code = afterKeyword(trimmed, "cmd"))
        w = parseCommand(text, *code, error, program);
    else if (auto c = Condition::compile(text, error, program)) {
        w.emplace();
        w->condition = std::move(*c);
    }
    if (w) w->text = std::string(trimmed);
    return w;
}

void FlightWatcher::setWatches(std::vector<FlightWatch> watches, const vm::Machine& now) {
    watches_ = std::move(watches);
    held_.assign(watches_.size(), 0);
    for (std::size_t i = 0; i < watches_.size(); ++i)
        if (watches_[i].kind == FlightWatch::Kind::Condition)
            held_[i] = watches_[i].condition.holds(now);
}

std::optional<std::size_t> FlightWatcher::check(const vm::Machine& m, const TickFacts& facts) {
    std::optional<std::size_t> fired;
    for (std::size_t i = 0; i < watches_.size(); ++i) {
        const FlightWatch& w = watches_[i];
        bool fires = false;
        switch (w.kind) {
        case FlightWatch::Kind::Condition: {
            const bool holds = w.condition.holds(m);
            fires = holds && !held_[i];
            held_[i] = holds;
            break;
        }
        case FlightWatch::Kind::Event:
            fires = (facts.events & TickFacts::bit(w.event)) != 0;
            break;
        case FlightWatch::Kind::Command:
            fires = facts.command == w.command;
            break;
        }
        if (fires && !fired) fired = i;
    }
    return fired;
}

} // namespace ofs
