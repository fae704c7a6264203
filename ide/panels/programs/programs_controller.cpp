// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/programs/programs_controller.h"

#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/programs/programs_model.h"

#include <QMainWindow>

namespace ofs::ide {

ProgramsController::ProgramsController(const WindowContext& context)
    : QObject(context.window), model_(new ProgramsModel(this)),
      dock_(new ProgramsDock(model_, context.window)) {
    connect(dock_, &ProgramsDock::programActivated, this,
            [open = context.openFile](const QString& path) { open(path); });
}

QList<QDockWidget*> ProgramsController::docks() const {
    return {dock_};
}

} // namespace ofs::ide
