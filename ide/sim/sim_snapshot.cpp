// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/sim/sim_snapshot.h"

#include <QObject>

#include <cmath>
#include <cstring>

namespace ofs::ide {

QString runStateName(RunState state) {
    switch (state) {
    case RunState::NoProgram:
        return QObject::tr("not started");
    case RunState::Stopped:
        return QObject::tr("stopped");
    case RunState::Running:
        return QObject::tr("running");
    case RunState::Paused:
        return QObject::tr("paused");
    case RunState::Finished:
        return QObject::tr("finished");
    }
    return {};
}

QString vmStateName(vm::MachineState state) {
    switch (state) {
    case vm::MachineState::Ready:
        return QObject::tr("ready");
    case vm::MachineState::Halted:
        return QObject::tr("halted");
    case vm::MachineState::Faulted:
        return QObject::tr("fault");
    }
    return {};
}

QString warpText(const SimSnapshot& s) {
    const auto factor = [](double w) {
        if (w < 1) return QStringLiteral("×1/%1").arg(1 / w);
        return QStringLiteral("×%1").arg(w, 0, 'f', w < 10 && w != std::floor(w) ? 1 : 0);
    };
    QString text = QObject::tr("warp %1").arg(factor(s.warp));
    // Past ×1000 the warp is the rails' (ticking runs ×1000 at most): what it achieves is
    // always said.
    if (s.achievedWarp > 0 && (s.achievedWarp < 0.95 * s.warp || s.warp > 1000))
        text += QObject::tr(" (%1 achieved)").arg(factor(s.achievedWarp));
    if (s.onRails) text += QObject::tr(" · on rails");
    return text;
}

double readMemoryDouble(const QByteArray& memory, std::uint32_t address) {
    double value = 0;
    if (address + sizeof value <= static_cast<std::uint32_t>(memory.size()))
        std::memcpy(&value, memory.constData() + address, sizeof value); // little-endian host
    return value;
}

} // namespace ofs::ide
