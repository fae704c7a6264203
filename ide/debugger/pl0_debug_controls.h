// SPDX-License-Identifier: GPL-3.0-or-later
// The Flight PL/0 debugger in the window: the Variables dock (globals, the current call's
// parameters and locals, the call stack by PL/0 names), the Generated Assembly dock (View ▸
// Generated Assembly, Ctrl+Shift+A) and stepping by source line beside F8's Step Line: Step
// Into Line (F7), Step Out Line (Ctrl+Shift+F8) and Step Back Line (Shift+F8, time travel).
// The keys follow F11's family: Ctrl+Shift steps out, Shift steps back. The main window adds
// the docks and actions and hands in snapshots.
#pragma once

#include "ide/dock_controller.h"
#include "ide/sim/sim_snapshot.h"
#include "ide/theme.h"

#include <QObject>

class QAction;
class QMainWindow;

namespace ofs::ide {

class DebugSession;
class EditorTabs;
class GeneratedAssemblyDock;
class VariablesDock;

class Pl0DebugControls : public QObject, public DockController {
    Q_OBJECT
public:
    Pl0DebugControls(DebugSession* session, EditorTabs* editors, QMainWindow* window);

    VariablesDock* variablesDock() const { return variablesDock_; }
    GeneratedAssemblyDock* assemblyDock() const { return assemblyDock_; }
    QAction* stepIntoLineAction() const { return stepIntoLine_; }
    QAction* stepOutLineAction() const { return stepOutLine_; }
    QAction* stepBackLineAction() const { return stepBackLine_; }

    // Variables, then Generated Assembly.
    [[nodiscard]] QList<QDockWidget*> docks() const override;
    void setSnapshot(const SimSnapshot& snapshot) override;
    // The forward steps work with a tab to debug and while nothing runs.
    void setStepsEnabled(bool enabled);
    void setTheme(Theme theme) override;

private:
    // Tells the Variables dock which program is debugged and which tab is current.
    void updateContext();

    DebugSession* session_;
    EditorTabs* editors_;
    VariablesDock* variablesDock_;
    GeneratedAssemblyDock* assemblyDock_;
    QAction* stepIntoLine_;
    QAction* stepOutLine_;
    QAction* stepBackLine_;
    bool wasPl0_ = false;
};

} // namespace ofs::ide
