// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/programs/programs_controller.h"

#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/programs/programs_model.h"

#include <QMainWindow>

namespace ofs::ide {

ProgramsController::ProgramsController(const WindowContext& context)
    : QObject(context.window), model_(new ProgramsModel(this)),
      dock_(new ProgramsDock(model_, context.window)) {
    // The program comes to the front with the keys in it: the Programs tab stays behind.
    connect(dock_, &ProgramsDock::programActivated, this,
            [open = context.openFile, focus = context.focusEditor](const QString& path) {
                if (CodeEditor* editor = open(path)) focus(editor);
            });
}

QList<QDockWidget*> ProgramsController::docks() const {
    return {dock_};
}

} // namespace ofs::ide
