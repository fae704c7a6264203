// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/breakpoint_condition.h"

namespace ofs::ide {

std::optional<BreakpointCondition> parseBreakpointCondition(const QString& text, QString* error,
                                                            const vm::Program* program) {
    ConditionError why;
    auto condition = Condition::compile(text.toStdString(), &why, program);
    if (!condition && error) *error = QString::fromStdString(why.text());
    return condition;
}

} // namespace ofs::ide
