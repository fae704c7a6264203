// Conditional breakpoints (SPEC §8): "altitude > 100", "r3 == 0", "f1 <= -2.5". The left side
// is a register or a telemetry name (TM_ALTITUDE, or its short form "altitude"; "time" is
// TM_TIMESTAMP in seconds), compared with a number in the telemetry's own units.
#pragma once

#include "vm/machine.h"

#include <QString>

#include <optional>

namespace ofs::ide {

struct BreakpointCondition {
    enum class Source { IntRegister, FloatRegister, Telemetry };
    enum class Op { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };
    Source source = Source::IntRegister;
    int reg = 0;               // register number
    std::uint32_t address = 0; // telemetry address
    double scale = 1.0;        // "time" reads milliseconds as seconds
    Op op = Op::Equal;
    double value = 0.0;
    QString text; // as the user wrote it

    // Integer registers compare as signed 32-bit values, like `cmp`.
    [[nodiscard]] bool holds(const vm::Machine& machine) const;
};

// nullopt and a message in `error` when `text` is not a condition.
std::optional<BreakpointCondition> parseBreakpointCondition(const QString& text,
                                                            QString* error = nullptr);

} // namespace ofs::ide
