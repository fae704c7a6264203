// SPDX-License-Identifier: GPL-3.0-or-later
// The Plots dock in the window: the session's history plotted, the ghost run's samples from
// every snapshot and view update, a click on a plot a jump in time.
#pragma once

#include "ide/dock_controller.h"

#include <QObject>

namespace ofs::ide {

class PlotsDock;

class PlotsController : public QObject, public DockController {
    Q_OBJECT
public:
    explicit PlotsController(const WindowContext& context);

    [[nodiscard]] QList<QDockWidget*> docks() const override;
    void setSnapshot(const SimSnapshot& snapshot) override;
    void setTheme(Theme theme) override;
    [[nodiscard]] PlotsDock* dock() const { return dock_; }

private:
    PlotsDock* dock_;
};

} // namespace ofs::ide
