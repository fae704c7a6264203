// SPDX-License-Identifier: GPL-3.0-or-later
// The Programs dock in the window: the shipped and the user's programs; a double-click opens
// one in a tab.
#pragma once

#include "ide/dock_controller.h"

#include <QObject>

namespace ofs::ide {

class ProgramsDock;
class ProgramsModel;

class ProgramsController : public QObject, public DockController {
    Q_OBJECT
public:
    explicit ProgramsController(const WindowContext& context);

    [[nodiscard]] QList<QDockWidget*> docks() const override;
    [[nodiscard]] ProgramsDock* dock() const { return dock_; }
    [[nodiscard]] ProgramsModel* model() const { return model_; }

private:
    ProgramsModel* model_;
    ProgramsDock* dock_;
};

} // namespace ofs::ide
