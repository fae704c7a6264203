// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/manual_flight.h"

#include "vm/memory_map.h"

#include <QObject>

#include <algorithm>

namespace ofs::ide {

namespace {
constexpr std::uint32_t code(vm::CommandCode c) {
    return static_cast<std::uint32_t>(c);
}
} // namespace

std::optional<ManualCommand> manualCommandForKey(int key, Qt::KeyboardModifiers, double thrust_MN,
                                                 double maxThrust_MN) {
    using vm::CommandCode;
    const auto thrust = [&](double v) {
        return ManualCommand{code(CommandCode::CMD_THRUST), std::clamp(v, 0.0, maxThrust_MN)};
    };
    switch (key) {
    case Qt::Key_Shift:
        return thrust(thrust_MN + kThrottleStep_MN);
    case Qt::Key_Control:
        return thrust(thrust_MN - kThrottleStep_MN);
    case Qt::Key_Z:
        return thrust(maxThrust_MN);
    case Qt::Key_X:
        return thrust(0.0);
    case Qt::Key_W:
        return ManualCommand{code(CommandCode::CMD_ROT_X), -kRotationStep_deg};
    case Qt::Key_S:
        return ManualCommand{code(CommandCode::CMD_ROT_X), kRotationStep_deg};
    case Qt::Key_A:
        return ManualCommand{code(CommandCode::CMD_ROT_Y), kRotationStep_deg};
    case Qt::Key_D:
        return ManualCommand{code(CommandCode::CMD_ROT_Y), -kRotationStep_deg};
    case Qt::Key_Q:
        return ManualCommand{code(CommandCode::CMD_ROT_Z), kRotationStep_deg};
    case Qt::Key_E:
        return ManualCommand{code(CommandCode::CMD_ROT_Z), -kRotationStep_deg};
    default:
        return std::nullopt;
    }
}

QString manualKeyMapText(const QString& program) {
    const QString keys =
        QObject::tr(
            "Manual flight — Shift / Ctrl: throttle up / down   Z: full thrust   X: cut engine\n"
            "W / S: pitch about X   A / D: about Y   Q / E: about Z   (%1° a press)")
            .arg(kRotationStep_deg);
    const QString what = program.isEmpty()
                             ? QObject::tr("The program in the editor")
                             : QObject::tr("The program in the editor (%1)").arg(program);
    return keys + QLatin1Char('\n') +
           QObject::tr("%1 is not run while you fly by hand: Ctrl+M (Debug ▸ Manual Flight) "
                       "turns manual flight off, then F5 runs it.")
               .arg(what);
}

const char* manualIdleSource() {
    return "; manual flight: the keyboard's commands go straight to the command bus\n"
           "idle:   jmp idle\n";
}

} // namespace ofs::ide
