// SPDX-License-Identifier: GPL-3.0-or-later
// Conditional breakpoints: the IDE's side of engine/'s expression language
// (engine/conditions/condition.h), e.g. `altitude > 100 && f3 == 0` or `TM_VSPEED < 0`.
#pragma once

#include "engine/conditions/condition.h"

#include <QString>

#include <optional>

namespace ofs::ide {

using BreakpointCondition = ofs::Condition;

// nullopt and, in `error`, "column N: what is wrong; a hint" when `text` is no condition.
// `program` lends it its labels and constants ([counter] == 10).
std::optional<BreakpointCondition> parseBreakpointCondition(const QString& text,
                                                            QString* error = nullptr,
                                                            const vm::Program* program = nullptr);

} // namespace ofs::ide
