// SPDX-License-Identifier: GPL-3.0-or-later
// Missions in the IDE, wired together: the Missions action and window, Start (the mission's
// scenario with the mission evaluated, its starter in a new tab named after it), the Mission
// dock fed from every snapshot, and when a run decides the mission: a pass kept in the
// progress file and shown in the result dialog, a failure's banner whose Step Back and Re-fly
// from Here go to just before it with the debugger's time travel.
#pragma once

#include "ide/dock_controller.h"
#include "ide/sim/sim_snapshot.h"

#include <QObject>
#include <QPointer>

#include <memory>

class QAction;
class QWidget;

namespace ofs::ide {

class CodeEditor;
class DebugSession;
class EditorTabs;
class MissionCatalog;
class MissionResultDialog;
class MissionsWindow;
class ObjectivesDock;
class SimController;
class TimeTravelControls;

class MissionController : public QObject, public DockController {
    Q_OBJECT
public:
    MissionController(SimController* sim, DebugSession* session, EditorTabs* editors,
                      TimeTravelControls* timeTravel, QWidget* window);
    ~MissionController() override;

    // Missions ▸ Missions… (Ctrl+Shift+M): opens the window.
    [[nodiscard]] QAction* missionsAction() const { return missionsAction_; }
    // Missions ▸ Leave Mission: the flight goes on in the mission's world without it; enabled
    // while a mission is flown.
    [[nodiscard]] QAction* leaveAction() const { return leaveAction_; }
    [[nodiscard]] ObjectivesDock* dock() const { return dock_; }
    // The Mission dock (it follows the snapshots itself).
    [[nodiscard]] QList<QDockWidget*> docks() const override;
    // Null until first opened.
    [[nodiscard]] MissionsWindow* missionsWindow() const { return window_; }
    // The latest pass's dialog (null before one).
    [[nodiscard]] MissionResultDialog* resultDialog() const;
    // The tab the last Start opened (null once closed).
    [[nodiscard]] CodeEditor* missionEditor() const;

    void showMissionsWindow(const QString& id = {});
    // What Start does; false (and message) when the mission or its starter cannot be read.
    bool start(const QString& id);
    // What Leave Mission does.
    void leave();

signals:
    // The flight now flies in this preset ("" for the computer alone, "inline" for a scenario
    // of the mission's own): the scenario box shows it.
    void scenarioChosen(const QString& preset);
    // A mission was started in `editor`: the editor wants to be seen.
    void started(ofs::ide::CodeEditor* editor);
    void message(const QString& text);

private:
    void onSnapshot(const SimSnapshot& snapshot);
    void passed(const SimSnapshot& snapshot);
    // Back to the moment before the present mission's failure (time travel).
    void stepBackBeforeFailure();
    void reflyBeforeFailure();
    void refly();

    SimController* sim_;
    DebugSession* session_;
    EditorTabs* editors_;
    TimeTravelControls* timeTravel_;
    QWidget* window_parent_;
    std::unique_ptr<MissionCatalog> catalog_;
    QAction* missionsAction_;
    QAction* leaveAction_;
    ObjectivesDock* dock_;
    MissionsWindow* window_ = nullptr;
    QPointer<MissionResultDialog> result_;
    QPointer<CodeEditor> editor_;
    SimSnapshot latest_; // the dock's last: where the failure was
    std::uint64_t decidedSerial_ = 0;
    bool reflyPending_ = false; // Re-fly from Here waits for the step back to land
};

} // namespace ofs::ide
