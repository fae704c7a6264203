// SPDX-License-Identifier: GPL-3.0-or-later
// The debugger's toolbar icons, drawn in colours that read on light and dark toolbars alike
// (the style's standard media icons are black and vanish on a dark theme).
#pragma once

#include <QIcon>

namespace ofs::ide {

enum class DebugIcon { Run, Pause, Stop, StepInstruction, StepTick, StepBack, ReverseContinue };

QIcon debugIcon(DebugIcon kind);

} // namespace ofs::ide
