// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/plots/plots_controller.h"

#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/sim/sim_controller.h"

#include <QMainWindow>

namespace ofs::ide {

PlotsController::PlotsController(const WindowContext& context)
    : QObject(context.window), dock_(new PlotsDock(context.session->plotSeries(), context.window)) {
    connect(dock_, &PlotsDock::timeClicked, context.session, &DebugSession::jumpToTime);
    connect(context.sim, &SimController::view, this,
            [this](const FlightViewState& v) { dock_->setGhost(v.ghost); });
}

QList<QDockWidget*> PlotsController::docks() const {
    return {dock_};
}

void PlotsController::setSnapshot(const SimSnapshot& snapshot) {
    dock_->setGhost(snapshot.view.ghost);
}

void PlotsController::setTheme(Theme theme) {
    dock_->setTheme(theme);
}

} // namespace ofs::ide
