// SPDX-License-Identifier: GPL-3.0-or-later
// The watchpoints the UI hands the simulation thread, each with the id the Breakpoints model
// gave it, so that a stop can say which one fired.
#pragma once

#include "engine/conditions/watchpoints.h"

#include <QList>

namespace ofs::ide {

struct MemoryWatchpoint {
    int id = -1;
    MemoryWatch watch;
};

struct FlightWatchpoint {
    int id = -1;
    FlightWatch watch;
};

} // namespace ofs::ide
