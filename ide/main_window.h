// SPDX-License-Identifier: GPL-3.0-or-later
// The IDE's main window: the central area (the 3D view's place), the docks around it
// (window_docks: the one place a dock joins), the menus and toolbars (window_actions) and the
// status bar (status_fields). It holds the shared objects and hands them to those; what
// happens lives in the session and the docks' controllers, not here.
#pragma once

#include "ide/editor/recovery_store.h"
#include "ide/sim/sim_worker.h"
#include "ide/theme.h"
#include "ide/window_actions.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <functional>
#include <memory>

class QAction;
class QComboBox;
class QMenu;
class QDockWidget;

namespace ofs::ide {

class BreakpointsDock;
class CodeEditor;
class CommandsDock;
class ConsoleDock;
class DebugSession;
class EditorTabs;
class FindBar;
class HelpWindow;
class MemoryDock;
class MissionController;
class PlotsDock;
class TimeTravelControls;
class Pl0DebugControls;
class ProblemsDock;
class ProblemsModel;
class ProgramsDock;
class ProgramsModel;
class RegistersDock;
class SimController;
class StatusFields;
class TelemetryDock;
class WindowDocks;
struct SimSnapshot;
namespace view3d {
class FlightView;
}

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        Theme theme = Theme::Light;
        bool restoreLayout = true; // false for screenshots and tests: the default layout
        bool saveLayout = true;
        SimWorker::BackendFactory backend; // empty: the flight when engine/ is built in
        bool crashRecovery = true;         // keep unsaved edits on disk while running
        QString recoveryDir;               // empty: the default place for them
    };
    static constexpr int kLayoutVersion = 1;
    static constexpr int kDefaultGhostSpan_s = WindowActions::kDefaultGhostSpan_s;

    explicit MainWindow(Options options);
    MainWindow() : MainWindow(Options{}) {}
    ~MainWindow() override;

    EditorTabs* editors() const { return editors_; }
    // Null when crash recovery is off (Options::crashRecovery).
    RecoveryStore* recoveryStore() const { return recovery_.get(); }
    DebugSession* session() const { return session_; }
    WindowDocks* windowDocks() const { return docks_; }
    WindowActions* windowActions() const { return actions_; }
    ProblemsModel* problems() const;
    QList<QDockWidget*> docks() const;
    QDockWidget* editorDock() const;
    ProblemsDock* problemsDock() const;
    RegistersDock* registersDock() const;
    MemoryDock* memoryDock() const;
    TelemetryDock* telemetryDock() const;
    PlotsDock* plotsDock() const;
    CommandsDock* commandsDock() const;
    ConsoleDock* consoleDock() const;
    ProgramsDock* programsDock() const;
    BreakpointsDock* breakpointsDock() const;
    ProgramsModel* programs() const;
    QMenu* viewMenu() const { return actions_->viewMenu(); }
    QMenu* editMenu() const { return actions_->editMenu(); }
    QMenu* helpMenu() const;
    FindBar* findBar() const;
    // Null until Help is first opened.
    HelpWindow* helpWindow() const;
    TimeTravelControls* timeTravel() const { return timeTravel_; }
    Pl0DebugControls* pl0Debug() const;
    view3d::FlightView* flightView() const { return flightView_; }
    QAction* ghostAction() const { return actions_->ghostAction(); }
    MissionController* missions() const;

    QAction* runAction() const { return actions_->runAction(); }
    QAction* pauseAction() const { return actions_->pauseAction(); }
    QAction* stopAction() const { return actions_->stopAction(); }
    QAction* stepInstructionAction() const { return actions_->stepInstructionAction(); }
    QAction* stepTickAction() const { return actions_->stepTickAction(); }
    QAction* stepOverAction() const { return actions_->stepOverAction(); }
    QAction* stepOutAction() const { return actions_->stepOutAction(); }
    QAction* runToCursorAction() const { return actions_->runToCursorAction(); }
    QAction* toggleBreakpointAction() const;
    QAction* manualFlightAction() const { return actions_->manualFlightAction(); }
    QComboBox* scenarioBox() const { return actions_->scenarioBox(); }

    CodeEditor* openFile(const QString& path);
    // After a crash: asks (through `prompt`, given the number of buffers) whether to reopen
    // the unsaved edits left behind. Returns how many were reopened.
    using RecoveryPrompt = std::function<bool(int count)>;
    int offerRecovery(const RecoveryPrompt& prompt = {});
    void setTheme(Theme theme);
    Theme theme() const { return theme_; }
    void resetLayout();
    QString statusText() const;     // the permanent status fields, for tests
    QWidget* busyIndicator() const; // shown while a flight is saved or opened

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    WindowContext makeContext();
    void applyDefaultDockSizes();
    // The first start's size: most of the screen, not Qt's guess from the docks' hints.
    void fitToScreen();
    static constexpr int kFullScreenBelow_px = 1800;
    void onSnapshot(const SimSnapshot& snapshot);
    void setManualFlight(bool on);
    // The key map over the 3D view while flying by hand, naming the tab that does not run.
    void showManualNote();

    Options options_;
    Theme theme_ = Theme::Light;
    SimController* sim_ = nullptr;
    DebugSession* session_ = nullptr;
    EditorTabs* editors_ = nullptr;
    TimeTravelControls* timeTravel_ = nullptr;
    view3d::FlightView* flightView_ = nullptr;
    WindowDocks* docks_ = nullptr;
    WindowActions* actions_ = nullptr;
    StatusFields* status_ = nullptr;

    QByteArray defaultState_;
    std::unique_ptr<RecoveryStore> recovery_;
    QList<RecoveryStore::Entry> pendingRecovery_;
    bool layoutRestored_ = false;
    bool shownOnce_ = false;
    QElapsedTimer shownClock_;
};

} // namespace ofs::ide
