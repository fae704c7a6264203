// The IDE's main window: the central area (the 3D view's place), the docks around it, the
// menus and toolbar, and the status bar. It wires views to models and actions to the
// DebugSession; what happens lives in those, not here.
#pragma once

#include "ide/editor/recovery_store.h"
#include "ide/sim/sim_worker.h"
#include "ide/theme.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <functional>
#include <memory>

class QAction;
class QActionGroup;
class QComboBox;
class QLabel;
class QProgressBar;
class QMenu;
class QDockWidget;

namespace ofs::ide {

class BreakpointsDock;
class CodeEditor;
class CommandsDock;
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
class TelemetryDock;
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
    static constexpr int kDefaultGhostSpan_s = 120;

    explicit MainWindow(Options options);
    MainWindow() : MainWindow(Options{}) {}
    ~MainWindow() override;

    EditorTabs* editors() const { return editors_; }
    // Null when crash recovery is off (Options::crashRecovery).
    RecoveryStore* recoveryStore() const { return recovery_.get(); }
    DebugSession* session() const { return session_; }
    ProblemsModel* problems() const { return problemsModel_; }
    QList<QDockWidget*> docks() const;
    QDockWidget* editorDock() const { return editorDock_; }
    ProblemsDock* problemsDock() const { return problemsDock_; }
    RegistersDock* registersDock() const { return registersDock_; }
    MemoryDock* memoryDock() const { return memoryDock_; }
    TelemetryDock* telemetryDock() const { return telemetryDock_; }
    PlotsDock* plotsDock() const { return plotsDock_; }
    CommandsDock* commandsDock() const { return commandsDock_; }
    ProgramsDock* programsDock() const { return programsDock_; }
    BreakpointsDock* breakpointsDock() const { return breakpointsDock_; }
    ProgramsModel* programs() const { return programsModel_; }
    QMenu* viewMenu() const { return viewMenu_; }
    QMenu* editMenu() const { return editMenu_; }
    QMenu* helpMenu() const { return helpMenu_; }
    FindBar* findBar() const { return findBar_; }
    // Null until Help is first opened.
    HelpWindow* helpWindow() const { return helpWindow_; }
    TimeTravelControls* timeTravel() const { return timeTravel_; }
    Pl0DebugControls* pl0Debug() const { return pl0Debug_; }
    view3d::FlightView* flightView() const { return flightView_; }
    QAction* ghostAction() const { return ghostAction_; }
    MissionController* missions() const { return missions_; }

    QAction* runAction() const { return runAction_; }
    QAction* pauseAction() const { return pauseAction_; }
    QAction* stopAction() const { return stopAction_; }
    QAction* stepInstructionAction() const { return stepInstructionAction_; }
    QAction* stepTickAction() const { return stepTickAction_; }
    QAction* stepOverAction() const { return stepOverAction_; }
    QAction* stepOutAction() const { return stepOutAction_; }
    QAction* runToCursorAction() const { return runToCursorAction_; }
    QAction* toggleBreakpointAction() const { return toggleBreakpointAction_; }
    QAction* manualFlightAction() const { return manualFlightAction_; }
    QComboBox* scenarioBox() const { return scenarioBox_; }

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
    void createDocks();
    void applyDefaultDockSizes();
    void createActions();
    void createEditActions();
    void createMenus();
    void createEditMenu();
    void createHelpMenu();
    // The first start's size: most of the screen, not Qt's guess from the docks' hints.
    void fitToScreen();
    HelpWindow* ensureHelpWindow();
    void contextHelp();
    void goToLine();
    // Manual flight on or off ends the flight in progress: asked first. False: keep flying.
    bool confirmManualSwitch(bool on);
    void createStatusBar();
    void updateProblems(CodeEditor* editor);
    void updateRecentMenu();
    void updateActions();
    void onSnapshot(const SimSnapshot& snapshot);
    void openWithDialog();
    void toggleBreakpointAtCursor();
    void connectBreakpointsDock();
    void connectMissions();
    void setManualFlight(bool on);

    Options options_;
    Theme theme_ = Theme::Light;
    SimController* sim_ = nullptr;
    DebugSession* session_ = nullptr;
    TimeTravelControls* timeTravel_ = nullptr;
    MissionController* missions_ = nullptr;
    Pl0DebugControls* pl0Debug_ = nullptr;
    EditorTabs* editors_ = nullptr;
    ProblemsModel* problemsModel_ = nullptr;

    QDockWidget* editorDock_ = nullptr;
    ProblemsDock* problemsDock_ = nullptr;
    RegistersDock* registersDock_ = nullptr;
    MemoryDock* memoryDock_ = nullptr;
    TelemetryDock* telemetryDock_ = nullptr;
    PlotsDock* plotsDock_ = nullptr;
    CommandsDock* commandsDock_ = nullptr;
    ProgramsDock* programsDock_ = nullptr;
    BreakpointsDock* breakpointsDock_ = nullptr;
    ProgramsModel* programsModel_ = nullptr;

    view3d::FlightView* flightView_ = nullptr;
    QAction* ghostAction_ = nullptr;
    QActionGroup* ghostSpans_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* editMenu_ = nullptr;
    QMenu* helpMenu_ = nullptr;
    FindBar* findBar_ = nullptr;
    HelpWindow* helpWindow_ = nullptr;
    QList<QAction*> editActions_;
    QMenu* recentMenu_ = nullptr;
    QAction* newAction_ = nullptr;
    QAction* newPl0Action_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* saveAsAction_ = nullptr;
    QAction* closeAction_ = nullptr;
    QAction* reloadAction_ = nullptr;
    QAction* runAction_ = nullptr;
    QAction* pauseAction_ = nullptr;
    QAction* stopAction_ = nullptr;
    QAction* stepInstructionAction_ = nullptr;
    QAction* stepTickAction_ = nullptr;
    QAction* stepOverAction_ = nullptr;
    QAction* stepLineAction_ = nullptr;
    QAction* stepOutAction_ = nullptr;
    QAction* runToCursorAction_ = nullptr;
    QAction* manualFlightAction_ = nullptr;
    QAction* toggleBreakpointAction_ = nullptr;
    QAction* lightThemeAction_ = nullptr;
    QAction* darkThemeAction_ = nullptr;
    QComboBox* warpBox_ = nullptr;
    QComboBox* scenarioBox_ = nullptr; // only when the flight (engine/) is built in

    QLabel* timeLabel_ = nullptr;
    QLabel* warpLabel_ = nullptr;
    QLabel* vmLabel_ = nullptr;
    QLabel* instructionsLabel_ = nullptr;
    QLabel* backendLabel_ = nullptr;
    QProgressBar* busyBar_ = nullptr;
    QByteArray defaultState_;
    std::unique_ptr<RecoveryStore> recovery_;
    QList<RecoveryStore::Entry> pendingRecovery_;
    bool layoutRestored_ = false;
    bool shownOnce_ = false;
    QElapsedTimer shownClock_;
};

} // namespace ofs::ide
