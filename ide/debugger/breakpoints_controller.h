// SPDX-License-Identifier: GPL-3.0-or-later
// The Breakpoints dock in the window: it lists the margins of every open editor (and follows
// them), a row activated shows its line, and the Debug menu's Toggle Breakpoint (F9), Add
// Watchpoint… and Add Flight Watchpoint… act on it.
#pragma once

#include "ide/dock_controller.h"

#include <QObject>

class QAction;

namespace ofs::ide {

class BreakpointsDock;

class BreakpointsController : public QObject, public DockController {
    Q_OBJECT
public:
    explicit BreakpointsController(const WindowContext& context);

    [[nodiscard]] QList<QDockWidget*> docks() const override;
    [[nodiscard]] BreakpointsDock* dock() const { return dock_; }
    [[nodiscard]] QAction* toggleBreakpointAction() const { return toggleBreakpoint_; }
    [[nodiscard]] QAction* addWatchpointAction() const { return addWatchpoint_; }
    [[nodiscard]] QAction* addFlightWatchpointAction() const { return addFlightWatchpoint_; }

private:
    void toggleBreakpointAtCursor();

    WindowContext context_;
    BreakpointsDock* dock_;
    QAction* toggleBreakpoint_;
    QAction* addWatchpoint_;
    QAction* addFlightWatchpoint_;
};

} // namespace ofs::ide
