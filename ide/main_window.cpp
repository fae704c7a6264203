#include "ide/main_window.h"

#include "ide/manual_flight.h"
#include "vm/isa.h"
#include "vm/memory_map.h"

#include "ide/debugger/breakpoints_dock.h"
#include "ide/debugger/breakpoints_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/debugger/pl0_debug_controls.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/find_bar.h"
#include "ide/editor/generated_assembly.h"
#include "ide/editor/recovery_store.h"
#include "ide/help/help_window.h"
#include "ide/icons.h"
#include "ide/missions/mission_controller.h"
#include "ide/missions/objectives_dock.h"
#include "ide/panels/commands/commands_dock.h"
#include "ide/panels/memory/memory_dock.h"
#include "ide/panels/memory/memory_model.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/problems/problems_model.h"
#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/programs/programs_model.h"
#include "ide/panels/registers/registers_dock.h"
#include "ide/panels/registers/registers_model.h"
#include "ide/panels/telemetry/telemetry_dock.h"
#include "ide/panels/variables/variables_dock.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_controller.h"
#include "ide/view3d/flight_view.h"

#include "engine/io/resources.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>

namespace ofs::ide {

namespace {

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kThemeKey = QStringLiteral("ui/theme");

SimWorker::BackendFactory defaultBackend() {
    return [] { return makeFlightBackend(); };
}

struct WarpChoice {
    const char* label;
    double factor;
};
constexpr WarpChoice kWarps[] = {{"×1/4", 0.25}, {"×1/2", 0.5}, {"×1", 1},
                                 {"×2", 2},      {"×4", 4},     {"×10", 10},
                                 {"×16", 16},    {"×100", 100}, {"×1000", 1000}};

QString formatTime(double t_s) {
    const int total = static_cast<int>(t_s);
    return QStringLiteral("T+%1:%2:%3")
        .arg(total / 3600, 2, 10, QLatin1Char('0'))
        .arg(total / 60 % 60, 2, 10, QLatin1Char('0'))
        .arg(t_s - total / 60 * 60, 6, 'f', 3, QLatin1Char('0'));
}

} // namespace

MainWindow::MainWindow(Options options) : options_(std::move(options)) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("OFS — Orbital Flight Simulator"));
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    // The handles between the docks wide enough to grab (the styles' default is 4 px or less).
    setStyleSheet(QStringLiteral("QMainWindow::separator { width: 7px; height: 7px; }"));
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    sim_ = new SimController(options_.backend ? options_.backend : defaultBackend(), this);
    session_ = new DebugSession(sim_, this);
    problemsModel_ = new ProblemsModel(this);

    flightView_ = new view3d::FlightView(this);
    setCentralWidget(flightView_);
    createDocks();
    timeTravel_ = new TimeTravelControls(session_, editors_, this);
    // Missions (ide/missions/): the Mission dock shares the right column with the registers.
    missions_ = new MissionController(sim_, session_, editors_, timeTravel_, this);
    addDockWidget(Qt::RightDockWidgetArea, missions_->dock());
    tabifyDockWidget(registersDock_, missions_->dock());
    registersDock_->raise();
    session_->setEditors(editors_);
    createActions();
    createMenus();
    createStatusBar();
    connectMissions();

    connect(editors_, &EditorTabs::currentEditorChanged, this, [this](CodeEditor* e) {
        updateProblems(e);
        updateActions();
    });
    connect(editors_, &EditorTabs::editorAssembled, this, [this](CodeEditor* e) {
        if (e == editors_->currentEditor()) updateProblems(e);
    });
    connect(editors_, &EditorTabs::editorBreakpointsChanged, this,
            [this](CodeEditor* e) { session_->editorBreakpointsChanged(e); });
    connectBreakpointsDock();
    connect(editors_, &EditorTabs::recentFilesChanged, this, &MainWindow::updateRecentMenu);
    connect(editors_, &EditorTabs::fileError, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(editors_, &EditorTabs::fileSaved, this, [this](const QString& path) {
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    });
    connect(problemsDock_, &ProblemsDock::problemActivated, this,
            [this](const QString& file, int line, int column) {
                // A problem in an included file is fixed there: open (or show) that file's tab.
                CodeEditor* e =
                    file.isEmpty() ? editors_->currentEditor() : editors_->openFile(file);
                if (e) {
                    e->setCursorPosition(std::max(0, line - 1), std::max(0, column - 1));
                    e->ensureLineVisible(std::max(0, line - 1));
                    editorDock_->raise();
                    e->setFocus();
                }
            });
    connect(session_, &DebugSession::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(session_, &DebugSession::assemblyFailed, this, [this] {
        problemsDock_->show();
        problemsDock_->raise();
    });
    connect(session_, &DebugSession::snapshotApplied, this, &MainWindow::onSnapshot);
    connect(plotsDock_, &PlotsDock::timeClicked, session_, &DebugSession::jumpToTime);
    connect(session_, &DebugSession::snapshotApplied, flightView_,
            &view3d::FlightView::applySnapshot);
    connect(session_, &DebugSession::snapshotApplied, plotsDock_,
            [this](const SimSnapshot& s) { plotsDock_->setGhost(s.view.ghost); });
    connect(sim_, &SimController::view, this, [this](const FlightViewState& v) {
        flightView_->applyView(v);
        plotsDock_->setGhost(v.ghost);
    });
    connect(memoryDock_, &MemoryDock::watchRequested, session_, &DebugSession::addWatchpoint);
    connect(memoryDock_, &MemoryDock::clearWatchesRequested, session_,
            &DebugSession::clearWatchpoints);

    // What a crash left behind is read before this session starts writing its own.
    if (options_.crashRecovery) {
        recovery_ = std::make_unique<RecoveryStore>(options_.recoveryDir);
        pendingRecovery_ = recovery_->claimStranded();
        editors_->setRecoveryStore(recovery_.get());
    }

    defaultState_ = saveState(kLayoutVersion);
    QSettings settings;
    const bool geometryRestored =
        options_.restoreLayout && restoreGeometry(settings.value(kGeometryKey).toByteArray());
    if (!geometryRestored) fitToScreen();
    if (options_.restoreLayout)
        layoutRestored_ = restoreState(settings.value(kStateKey).toByteArray(), kLayoutVersion);
    setTheme(options_.restoreLayout && settings.contains(kThemeKey)
                 ? themeFromName(settings.value(kThemeKey).toString())
                 : options_.theme);
    updateRecentMenu();
    updateActions();
}

MainWindow::~MainWindow() = default;

void MainWindow::fitToScreen() {
    const QScreen* screen = QGuiApplication::primaryScreen();
    if (!screen) return;
    const QRect available = screen->availableGeometry();
    const QSize size(available.width() * 85 / 100, available.height() * 85 / 100);
    resize(size);
    move(available.center() - QPoint(size.width() / 2, size.height() / 2));
}

void MainWindow::createDocks() {
    editors_ = new EditorTabs;
    findBar_ = new FindBar;
    auto* editorArea = new QWidget;
    editorArea->setObjectName(QStringLiteral("editorArea"));
    auto* column = new QVBoxLayout(editorArea);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    column->addWidget(editors_, 1);
    column->addWidget(findBar_);
    connect(editors_, &EditorTabs::currentEditorChanged, findBar_, &FindBar::setEditor);
    editorDock_ = new QDockWidget(tr("Editor"), this);
    editorDock_->setObjectName(QStringLiteral("editorDock"));
    editorDock_->setWidget(editorArea);
    // A click on the tabs or the dock's title means the editor: the keys go there next, not
    // to the 3D view that had them (tab bars take no focus of their own).
    editors_->tabBar()->installEventFilter(this);
    editorDock_->installEventFilter(this);
    problemsDock_ = new ProblemsDock(problemsModel_, this);
    registersDock_ = new RegistersDock(session_->registers(), session_->callStack(), this);
    memoryDock_ = new MemoryDock(session_->memory(), session_->telemetryBlock(), this);
    telemetryDock_ = new TelemetryDock(session_->telemetry(), this);
    plotsDock_ = new PlotsDock(session_->plotSeries(), this);
    commandsDock_ = new CommandsDock(session_->commands(), session_->events(), this);
    programsModel_ = new ProgramsModel(this);
    programsDock_ = new ProgramsDock(programsModel_, this);
    connect(programsDock_, &ProgramsDock::programActivated, this,
            [this](const QString& path) { openFile(path); });
    breakpointsDock_ = new BreakpointsDock(session_->breakpoints(), this);
    pl0Debug_ = new Pl0DebugControls(session_, editors_, this);

    // Code on the left, the machine on the right, the flight below the 3D view in the centre.
    addDockWidget(Qt::LeftDockWidgetArea, editorDock_);
    // The generated assembly beside the PL/0 source (split before the editor has tabs: a
    // split of a tabbed dock would be one more tab); shown from the View menu.
    splitDockWidget(editorDock_, pl0Debug_->assemblyDock(), Qt::Horizontal);
    pl0Debug_->assemblyDock()->hide();
    addDockWidget(Qt::LeftDockWidgetArea, programsDock_);
    tabifyDockWidget(editorDock_, programsDock_);
    editorDock_->raise();
    addDockWidget(Qt::RightDockWidgetArea, registersDock_);
    addDockWidget(Qt::RightDockWidgetArea, telemetryDock_);
    tabifyDockWidget(registersDock_, pl0Debug_->variablesDock());
    registersDock_->raise();
    tabifyDockWidget(telemetryDock_, memoryDock_);
    addDockWidget(Qt::BottomDockWidgetArea, plotsDock_);
    tabifyDockWidget(plotsDock_, commandsDock_);
    tabifyDockWidget(commandsDock_, problemsDock_);
    tabifyDockWidget(problemsDock_, breakpointsDock_);
    plotsDock_->raise();
    telemetryDock_->raise();
}

void MainWindow::applyDefaultDockSizes() {
    // Proportions rather than pixels, so 1280x800 and 1920x1080 both read well. The right
    // column is at least as wide as the Memory dock's 16 hex bytes and their text.
    const int w = width(), h = height();
    const int right = std::clamp(memoryDock_->hexWidthHint(), w * 32 / 100, w * 40 / 100);
    // The editor shows 80 columns (and the margins) where the window is wide enough.
    const int columns80 =
        QFontMetrics(monospaceFont()).horizontalAdvance(QString(80, u'0')) +
        QFontMetrics(monospaceFont(9)).horizontalAdvance(QStringLiteral("00000")) + 2 * 16 +
        style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 24;
    // What the 3D view needs in the middle is the limit.
    const int spare = w - right - std::max(flightView_->minimumSizeHint().width(), w * 22 / 100);
    const int editor = std::clamp(columns80, w * 31 / 100, std::max(w * 31 / 100, spare));
    resizeDocks({editorDock_, registersDock_}, {editor, right}, Qt::Horizontal);
    resizeDocks({plotsDock_}, {h * 40 / 100}, Qt::Vertical);
    // The Telemetry dock gets the height its rows need (the whole list, down to Period);
    // Registers, whose rows a student scrolls anyway, gets the rest: at most half, at least 38%.
    // The tab bar below the Telemetry dock takes a share of what is asked: ask for its height more.
    layout()->activate();
    const int column = registersDock_->height() + telemetryDock_->height();
    const int tabBar = fontMetrics().height() + 10;
    const int needed = telemetryDock_->height() + telemetryDock_->missingHeight() + tabBar;
    const int telemetry = std::clamp(needed, column / 2, column * 62 / 100);
    resizeDocks({registersDock_, telemetryDock_}, {column - telemetry, telemetry}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (!shownOnce_) {
        shownOnce_ = true;
        shownClock_.start();
        if (!layoutRestored_) {
            applyDefaultDockSizes();
            QTimer::singleShot(0, this, [this] { applyDefaultDockSizes(); });
        }
    }
}

void MainWindow::resizeEvent(QResizeEvent* event) {
    QMainWindow::resizeEvent(event);
    // A first start: the window manager (or -geometry) sizes the window after it is shown.
    // Until the user had a moment to touch the layout, the default sizes follow the window.
    if (shownOnce_ && !layoutRestored_ && shownClock_.elapsed() < 2000)
        QTimer::singleShot(0, this, [this] { applyDefaultDockSizes(); });
}

QList<QDockWidget*> MainWindow::docks() const {
    return {editorDock_,
            problemsDock_,
            registersDock_,
            memoryDock_,
            telemetryDock_,
            plotsDock_,
            commandsDock_,
            programsDock_,
            breakpointsDock_,
            missions_->dock(),
            pl0Debug_->variablesDock(),
            pl0Debug_->assemblyDock()};
}

void MainWindow::connectMissions() {
    connect(missions_, &MissionController::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(missions_, &MissionController::started, this, [this](CodeEditor* e) {
        editorDock_->raise();
        e->setFocus();
    });
    // The scenario box shows the mission's scenario without choosing it again (which would
    // fly without the mission).
    connect(missions_, &MissionController::scenarioChosen, this, [this](const QString& preset) {
        const int i = scenarioBox_ ? scenarioBox_->findData(preset) : -1;
        if (i < 0) return;
        const QSignalBlocker quiet(scenarioBox_);
        scenarioBox_->setCurrentIndex(i);
    });
}

void MainWindow::connectBreakpointsDock() {
    // The dock lists the margins of every open editor, so it follows them all.
    BreakpointsModel* model = session_->breakpoints();
    model->setProgramSource([this]() -> const vm::Program* {
        if (session_->program()) return session_->program();
        CodeEditor* e = editors_->currentEditor();
        return e ? &e->program() : nullptr;
    });
    const auto follow = [this, model] { model->setEditors(editors_->editors()); };
    connect(editors_, &EditorTabs::currentEditorChanged, this, follow);
    connect(editors_, &EditorTabs::editorBreakpointsChanged, this, follow);
    connect(editors_, &EditorTabs::editorAssembled, this, follow);
    connect(breakpointsDock_, &BreakpointsDock::lineActivated, this,
            [this](CodeEditor* e, int line) {
                editors_->setCurrentWidget(e);
                e->setCursorPosition(std::max(0, line - 1), 0);
                e->ensureLineVisible(std::max(0, line - 1));
                editorDock_->raise();
                e->setFocus();
            });
}

namespace {

// The desktop's keys for a standard action, or `fallback` where it has none: on a plain X11
// desktop QKeySequence::SaveAs is empty, and Save As would have no key at all.
QList<QKeySequence> keysFor(QKeySequence::StandardKey key, const QKeySequence& fallback) {
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (keys.isEmpty()) keys << fallback;
    return keys;
}

} // namespace

void MainWindow::createActions() {
    QStyle* s = style();
    newAction_ = new QAction(s->standardIcon(QStyle::SP_FileIcon), tr("&New"), this);
    newAction_->setShortcuts(keysFor(QKeySequence::New, QKeySequence(QStringLiteral("Ctrl+N"))));
    connect(newAction_, &QAction::triggered, this, [this] { editors_->newFile(); });
    newPl0Action_ = new QAction(tr("New Flight &PL/0 Program"), this);
    newPl0Action_->setObjectName(QStringLiteral("newPl0Action"));
    newPl0Action_->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+N")));
    newPl0Action_->setToolTip(tr("A new program in Flight PL/0, the language above assembly "
                                 "(Help ▸ Flight PL/0 Reference)"));
    connect(newPl0Action_, &QAction::triggered, this, [this] {
        CodeEditor* editor = editors_->newFile();
        editor->setUntitledPl0(true);
        editor->setText(QStringLiteral("{ A Flight PL/0 program: Help > Flight PL/0 Reference }\n"
                                       "var h: real;\n"
                                       "begin\n"
                                       "  h := altitude\n"
                                       "end.\n"));
        editor->setModified(false);
        // The student types next: into the new program, not the tab they came from.
        editorDock_->raise();
        editor->setFocus();
    });
    openAction_ = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
    openAction_->setShortcuts(keysFor(QKeySequence::Open, QKeySequence(QStringLiteral("Ctrl+O"))));
    connect(openAction_, &QAction::triggered, this, &MainWindow::openWithDialog);
    saveAction_ = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
    saveAction_->setShortcuts(keysFor(QKeySequence::Save, QKeySequence(QStringLiteral("Ctrl+S"))));
    connect(saveAction_, &QAction::triggered, this,
            [this] { editors_->save(editors_->currentEditor()); });
    saveAsAction_ = new QAction(tr("Save &As…"), this);
    saveAsAction_->setShortcuts(
        keysFor(QKeySequence::SaveAs, QKeySequence(QStringLiteral("Ctrl+Shift+S"))));
    connect(saveAsAction_, &QAction::triggered, this,
            [this] { editors_->saveAs(editors_->currentEditor()); });
    reloadAction_ = new QAction(tr("&Reload from Disk"), this);
    connect(reloadAction_, &QAction::triggered, this, [this] {
        CodeEditor* e = editors_->currentEditor();
        if (!e) return;
        // Reloading drops unsaved changes: the same question as a change made outside.
        if (e->isModified() &&
            QMessageBox::question(
                this, tr("Reload"), tr("Drop the unsaved changes to %1?").arg(e->displayName()),
                QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
            return;
        editors_->reload(e);
    });
    closeAction_ = new QAction(tr("&Close"), this);
    closeAction_->setShortcuts(
        keysFor(QKeySequence::Close, QKeySequence(QStringLiteral("Ctrl+W"))));
    connect(closeAction_, &QAction::triggered, this,
            [this] { editors_->closeEditor(editors_->currentEditor()); });

    runAction_ = new QAction(debugIcon(DebugIcon::Run), tr("&Run / Continue"), this);
    runAction_->setShortcut(Qt::Key_F5);
    runAction_->setToolTip(tr("Run or continue the program and the flight (F5)"));
    connect(runAction_, &QAction::triggered, this,
            [this] { session_->run(editors_->currentEditor()); });
    pauseAction_ = new QAction(debugIcon(DebugIcon::Pause), tr("&Pause"), this);
    // F6 beside F5 (Run), as debuggers keep Continue and Interrupt apart; the Pause key too.
    pauseAction_->setShortcuts({QKeySequence(Qt::Key_F6), QKeySequence(Qt::Key_Pause)});
    pauseAction_->setToolTip(tr("Pause the program and the flight together (F6)"));
    connect(pauseAction_, &QAction::triggered, this, [this] { session_->pause(); });
    stopAction_ = new QAction(debugIcon(DebugIcon::Stop), tr("&Stop / Reset"), this);
    stopAction_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    stopAction_->setToolTip(tr("Stop and go back to the launch pad (Shift+F5)"));
    connect(stopAction_, &QAction::triggered, this, [this] { session_->stop(); });
    stepInstructionAction_ =
        new QAction(debugIcon(DebugIcon::StepInstruction), tr("Step &Instruction"), this);
    stepInstructionAction_->setShortcut(Qt::Key_F11);
    stepInstructionAction_->setToolTip(tr("Execute one instruction (F11)"));
    connect(stepInstructionAction_, &QAction::triggered, this,
            [this] { session_->stepInstruction(editors_->currentEditor()); });
    stepTickAction_ = new QAction(debugIcon(DebugIcon::StepTick), tr("Step &Tick"), this);
    stepTickAction_->setShortcut(Qt::Key_F10);
    stepTickAction_->setToolTip(tr("Run to the end of the current 4 ms tick (F10)"));
    connect(stepTickAction_, &QAction::triggered, this,
            [this] { session_->stepTick(editors_->currentEditor()); });
    // F11 is the instruction key: alone it steps into, with Ctrl over a call, with Ctrl+Shift
    // out of the subroutine; Shift alone goes back (Shift+F11, Shift+F10, Ctrl+Shift+F5).
    stepOverAction_ = new QAction(tr("Step &Over"), this);
    stepOverAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F11));
    stepOverAction_->setToolTip(
        tr("On a call, run the whole subroutine; else one instruction (Ctrl+F11)"));
    connect(stepOverAction_, &QAction::triggered, this,
            [this] { session_->stepOver(editors_->currentEditor()); });
    // F8 steps by source line: what a Flight PL/0 program is read in (a line is several
    // instructions), and in assembly a step that runs through calls.
    stepLineAction_ = new QAction(tr("Step &Line"), this);
    stepLineAction_->setObjectName(QStringLiteral("stepLineAction"));
    stepLineAction_->setShortcut(QKeySequence(Qt::Key_F8));
    stepLineAction_->setToolTip(
        tr("Run to the next source line, through any call (F8): a Flight PL/0 line at a time"));
    connect(stepLineAction_, &QAction::triggered, this,
            [this] { session_->stepLine(editors_->currentEditor()); });
    stepOutAction_ = new QAction(tr("Step O&ut"), this);
    stepOutAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F11));
    stepOutAction_->setToolTip(tr("Run to the return of this subroutine (Ctrl+Shift+F11)"));
    connect(stepOutAction_, &QAction::triggered, this,
            [this] { session_->stepOut(editors_->currentEditor()); });
    runToCursorAction_ = new QAction(tr("Run to &Cursor"), this);
    runToCursorAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F10));
    connect(runToCursorAction_, &QAction::triggered, this, [this] {
        if (CodeEditor* e = editors_->currentEditor()) {
            int line = 0, index = 0;
            e->getCursorPosition(&line, &index);
            session_->runToLine(e, line + 1);
        }
    });
    manualFlightAction_ = new QAction(tr("&Manual Flight"), this);
    manualFlightAction_->setCheckable(true);
    manualFlightAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    manualFlightAction_->setToolTip(
        tr("Fly with the keyboard instead of a program (switch before launch)"));
    connect(manualFlightAction_, &QAction::toggled, this, [this](bool on) {
        if (on != session_->isManual() && !confirmManualSwitch(on)) {
            const QSignalBlocker quiet(manualFlightAction_);
            manualFlightAction_->setChecked(!on);
            return;
        }
        setManualFlight(on);
    });
    toggleBreakpointAction_ = new QAction(tr("Toggle &Breakpoint"), this);
    toggleBreakpointAction_->setShortcut(Qt::Key_F9);
    connect(toggleBreakpointAction_, &QAction::triggered, this,
            &MainWindow::toggleBreakpointAtCursor);

    // The ghost run (docs/design.md, "Predictions"): the whole flight, program included, flown
    // ahead on the simulation's side and drawn dashed in the 3D view.
    ghostAction_ = new QAction(tr("&Ghost Run"), this);
    ghostAction_->setCheckable(true);
    ghostAction_->setChecked(true);
    ghostAction_->setToolTip(tr("Fly the program ahead and draw where it will take the rocket"));
    ghostSpans_ = new QActionGroup(this);
    for (int seconds : {120, 300, 600}) {
        QAction* a = ghostSpans_->addAction(tr("%1 s ahead").arg(seconds));
        a->setCheckable(true);
        a->setData(seconds);
        a->setChecked(seconds == kDefaultGhostSpan_s);
    }
    auto applyGhost = [this] {
        const QAction* span = ghostSpans_->checkedAction();
        const double seconds = span ? span->data().toDouble() : kDefaultGhostSpan_s;
        sim_->setGhostSpan(ghostAction_->isChecked() ? seconds : 0.0);
        flightView_->setGhostVisible(ghostAction_->isChecked());
        plotsDock_->setGhostVisible(ghostAction_->isChecked());
    };
    connect(ghostAction_, &QAction::toggled, this, applyGhost);
    connect(ghostSpans_, &QActionGroup::triggered, this, applyGhost);
    applyGhost();

    auto* themes = new QActionGroup(this);
    lightThemeAction_ = new QAction(tr("&Light"), themes);
    darkThemeAction_ = new QAction(tr("&Dark"), themes);
    for (QAction* a : {lightThemeAction_, darkThemeAction_})
        a->setCheckable(true);
    connect(lightThemeAction_, &QAction::triggered, this, [this] { setTheme(Theme::Light); });
    connect(darkThemeAction_, &QAction::triggered, this, [this] { setTheme(Theme::Dark); });

    createEditActions();

    warpBox_ = new QComboBox;
    warpBox_->setToolTip(
        tr("Time warp: how fast simulated time runs (the flight is the same at every warp)"));
    for (const WarpChoice& w : kWarps)
        warpBox_->addItem(QString::fromUtf8(w.label), w.factor);
    warpBox_->setCurrentIndex(2);
    connect(warpBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { session_->setWarp(warpBox_->itemData(i).toDouble()); });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(newAction_);
    file->addAction(newPl0Action_);
    file->addAction(openAction_);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addAction(saveAction_);
    file->addAction(saveAsAction_);
    file->addAction(reloadAction_);
    file->addAction(closeAction_);
    file->addSeparator();
    file->addAction(timeTravel_->openFlightAction());
    file->addAction(timeTravel_->saveFlightAction());
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcuts(keysFor(QKeySequence::Quit, QKeySequence(QStringLiteral("Ctrl+Q"))));
    quit->setMenuRole(QAction::QuitRole);

    createEditMenu();

    QMenu* debug = menuBar()->addMenu(tr("&Debug"));
    debug->addAction(runAction_);
    debug->addAction(pauseAction_);
    debug->addAction(stopAction_);
    debug->addSeparator();
    debug->addAction(stepInstructionAction_);
    debug->addAction(stepOverAction_);
    debug->addAction(stepLineAction_);
    debug->addAction(stepOutAction_);
    debug->addAction(pl0Debug_->stepIntoLineAction());
    debug->addAction(pl0Debug_->stepOutLineAction());
    debug->addAction(stepTickAction_);
    debug->addAction(runToCursorAction_);
    debug->addSeparator();
    debug->addAction(timeTravel_->stepBackAction());
    debug->addAction(timeTravel_->stepBackTickAction());
    debug->addAction(pl0Debug_->stepBackLineAction());
    debug->addAction(timeTravel_->reverseContinueAction());
    debug->addAction(timeTravel_->reflyAction());
    debug->addSeparator();
    debug->addAction(toggleBreakpointAction_);
    debug->addAction(tr("Add &Watchpoint…"), this, [this] {
        breakpointsDock_->show();
        breakpointsDock_->raise();
        breakpointsDock_->addWatchpoint();
    });
    debug->addAction(tr("Add &Flight Watchpoint…"), this, [this] {
        breakpointsDock_->show();
        breakpointsDock_->raise();
        breakpointsDock_->addFlightWatchpoint();
    });
    debug->addSeparator();
    debug->addAction(manualFlightAction_);

    menuBar()->addMenu(tr("&Missions"))->addAction(missions_->missionsAction());

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : docks()) {
        if (d != problemsDock_) {
            viewMenu_->addAction(d->toggleViewAction());
            continue;
        }
        // The dock's title counts the problems; its View entry is just "Problems".
        QAction* toggle = d->toggleViewAction();
        QAction* entry = viewMenu_->addAction(tr("Problems"));
        entry->setObjectName(QStringLiteral("viewProblemsAction"));
        entry->setCheckable(true);
        entry->setChecked(toggle->isChecked());
        connect(toggle, &QAction::toggled, entry, &QAction::setChecked);
        connect(entry, &QAction::triggered, toggle, &QAction::trigger);
    }
    viewMenu_->addSeparator();
    QMenu* camera = viewMenu_->addMenu(tr("&Camera"));
    camera->addActions(flightView_->cameraActions());
    viewMenu_->addAction(ghostAction_);
    QMenu* ghostSpan = viewMenu_->addMenu(tr("Ghost Run &Span"));
    ghostSpan->addActions(ghostSpans_->actions());
    viewMenu_->addSeparator();
    QMenu* theme = viewMenu_->addMenu(tr("&Theme"));
    theme->addAction(lightThemeAction_);
    theme->addAction(darkThemeAction_);
    viewMenu_->addAction(tr("&Reset Layout"), this, &MainWindow::resetLayout);

    createHelpMenu();

    QToolBar* files = addToolBar(tr("File"));
    files->setObjectName(QStringLiteral("fileToolBar"));
    files->addAction(newAction_);
    files->addAction(openAction_);
    files->addAction(saveAction_);
    QToolBar* sim = addToolBar(tr("Simulation"));
    sim->setObjectName(QStringLiteral("simulationToolBar"));
    sim->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    sim->addAction(runAction_);
    sim->addAction(pauseAction_);
    sim->addAction(stopAction_);
    sim->addSeparator();
    missions_->missionsAction()->setIcon(style()->standardIcon(QStyle::SP_FileDialogContentsView));
    sim->addAction(missions_->missionsAction());
    sim->addSeparator();
    sim->addAction(stepInstructionAction_);
    sim->addAction(stepTickAction_);
    sim->addSeparator();
    sim->addWidget(new QLabel(tr(" Warp ")));
    sim->addWidget(warpBox_);
    if (!options_.backend) {
        // The scenario presets shipped in resources/scenarios, and the VM without a rocket.
        scenarioBox_ = new QComboBox;
        scenarioBox_->setToolTip(
            tr("Scenario: planet, rocket and launch site (Stop/Reset keeps the program)"));
        const QDir dir(QString::fromStdString(ofs::scenariosDir().string()));
        for (const QFileInfo& f :
             dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
            scenarioBox_->addItem(f.completeBaseName(), f.completeBaseName());
        if (scenarioBox_->findData(QStringLiteral("earth")) < 0)
            scenarioBox_->insertItem(0, QStringLiteral("earth"), QStringLiteral("earth"));
        scenarioBox_->addItem(tr("VM only (no rocket)"), QString());
        scenarioBox_->setCurrentIndex(scenarioBox_->findData(QStringLiteral("earth")));
        connect(scenarioBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
            const QString name = scenarioBox_->itemData(i).toString();
            if (name.isEmpty())
                sim_->setBackendFactory([] { return makeComputerOnlyBackend(); });
            else
                sim_->setBackendFactory([name] { return makeFlightBackend(name); });
            statusBar()->showMessage(tr("Scenario: %1").arg(scenarioBox_->itemText(i)), 5000);
        });
        sim->addSeparator();
        sim->addWidget(new QLabel(tr(" Scenario ")));
        sim->addWidget(scenarioBox_);
    }
    // Time travel gets a row of its own: the slider wants the window's width.
    addToolBarBreak();
    QToolBar* timeline = addToolBar(tr("Timeline"));
    timeline->setObjectName(QStringLiteral("timelineToolBar"));
    timeline->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    timeline->addAction(timeTravel_->stepBackAction());
    timeline->addAction(timeTravel_->stepBackTickAction());
    timeline->addAction(timeTravel_->reverseContinueAction());
    timeline->addAction(timeTravel_->reflyAction());
    timeline->addSeparator();
    timeline->addWidget(timeTravel_->timeline()->widget());
}

void MainWindow::createEditActions() {
    // Each action works on the current editor. Keys are set explicitly where a plain X11
    // desktop defines none (keysFor); the editing keys act only while the focus is in the
    // editor's dock, so Ctrl+C in a table still copies the table.
    const auto add = [this](const char* name, const QString& text, QList<QKeySequence> keys,
                            std::function<void(CodeEditor*)> act, bool editorOnly) {
        auto* a = new QAction(text, this);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcuts(keys);
        if (editorOnly) {
            a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
            editorDock_->addAction(a);
        }
        connect(a, &QAction::triggered, this, [this, act] {
            if (CodeEditor* e = editors_->currentEditor()) act(e);
        });
        editActions_ << a;
        return a;
    };
    const auto key = [](const char* text) { return QKeySequence(QString::fromLatin1(text)); };
    add(
        "undoAction", tr("&Undo"), keysFor(QKeySequence::Undo, key("Ctrl+Z")),
        [](CodeEditor* e) { e->undo(); }, true);
    add(
        "redoAction", tr("&Redo"), keysFor(QKeySequence::Redo, key("Ctrl+Shift+Z")),
        [](CodeEditor* e) { e->redo(); }, true);
    add(
        "cutAction", tr("Cu&t"), keysFor(QKeySequence::Cut, key("Ctrl+X")),
        [](CodeEditor* e) { e->cut(); }, true);
    add(
        "copyAction", tr("&Copy"), keysFor(QKeySequence::Copy, key("Ctrl+C")),
        [](CodeEditor* e) { e->copy(); }, true);
    add(
        "pasteAction", tr("&Paste"), keysFor(QKeySequence::Paste, key("Ctrl+V")),
        [](CodeEditor* e) { e->paste(); }, true);
    add(
        "findAction", tr("&Find…"), keysFor(QKeySequence::Find, key("Ctrl+F")),
        [this](CodeEditor*) {
            editorDock_->show();
            editorDock_->raise();
            findBar_->showFind();
        },
        false);
    // F3 only: some desktops also give Find Next Ctrl+G, which is Go to Line here.
    add(
        "findNextAction", tr("Find &Next"), {key("F3")},
        [this](CodeEditor*) {
            if (!findBar_->isVisible() || !findBar_->findNext()) findBar_->showFind();
        },
        false);
    add(
        "findPreviousAction", tr("Find Pre&vious"), {key("Shift+F3")},
        [this](CodeEditor*) {
            if (!findBar_->isVisible() || !findBar_->findPrevious()) findBar_->showFind();
        },
        false);
    add(
        "replaceAction", tr("R&eplace…"), {key("Ctrl+H")},
        [this](CodeEditor*) {
            editorDock_->show();
            editorDock_->raise();
            findBar_->showReplace();
        },
        false);
    add(
        "goToLineAction", tr("&Go to Line…"), {key("Ctrl+G")}, [this](CodeEditor*) { goToLine(); },
        false);
    add(
        "toggleCommentAction", tr("Toggle &Comment"), {key("Ctrl+/")},
        [](CodeEditor* e) { e->toggleComment(); }, true);
    add(
        "zoomInAction", tr("Zoom &In"), {key("Ctrl++"), key("Ctrl+=")},
        [this](CodeEditor*) { editors_->setZoom(editors_->zoom() + 1); }, false);
    add(
        "zoomOutAction", tr("Zoom &Out"), {key("Ctrl+-")},
        [this](CodeEditor*) { editors_->setZoom(editors_->zoom() - 1); }, false);
    add(
        "zoomResetAction", tr("&Reset Zoom"), {key("Ctrl+0")},
        [this](CodeEditor*) { editors_->setZoom(0); }, false);
}

void MainWindow::createEditMenu() {
    editMenu_ = menuBar()->addMenu(tr("&Edit"));
    for (QAction* a : editActions_) {
        editMenu_->addAction(a);
        const QString name = a->objectName();
        if (name == QLatin1String("redoAction") || name == QLatin1String("pasteAction") ||
            name == QLatin1String("findPreviousAction") ||
            name == QLatin1String("toggleCommentAction"))
            editMenu_->addSeparator();
    }
}

void MainWindow::createHelpMenu() {
    helpMenu_ = menuBar()->addMenu(tr("&Help"));
    QAction* context =
        helpMenu_->addAction(tr("Help on the &Word at the Cursor"), this, &MainWindow::contextHelp);
    context->setObjectName(QStringLiteral("contextHelpAction"));
    context->setShortcuts(keysFor(QKeySequence::HelpContents, QKeySequence(Qt::Key_F1)));
    context->setToolTip(tr("The instruction reference's entry for the word at the cursor (a "
                           "mnemonic, a TM_ or CMD_ name), else the user guide (F1)"));
    helpMenu_
        ->addAction(tr("User &Guide"), this,
                    [this] { ensureHelpWindow()->showPage(HelpWindow::Page::Guide); })
        ->setObjectName(QStringLiteral("userGuideAction"));
    helpMenu_
        ->addAction(tr("&Instruction Reference"), this,
                    [this] { ensureHelpWindow()->showPage(HelpWindow::Page::Reference); })
        ->setObjectName(QStringLiteral("referenceAction"));
    helpMenu_
        ->addAction(tr("Flight &PL/0 Reference"), this,
                    [this] { ensureHelpWindow()->showPage(HelpWindow::Page::Language); })
        ->setObjectName(QStringLiteral("pl0ReferenceAction"));
    helpMenu_->addSeparator();
    QAction* about = helpMenu_->addAction(
        tr("&About OFS"), this, [this] { QMessageBox::about(this, tr("About OFS"), aboutText()); });
    about->setMenuRole(QAction::AboutRole);
}

HelpWindow* MainWindow::ensureHelpWindow() {
    if (!helpWindow_) {
        helpWindow_ = new HelpWindow(this);
        const QRect frame = geometry();
        helpWindow_->resize(std::min(900, frame.width() * 2 / 3), frame.height() * 9 / 10);
    }
    return helpWindow_;
}

void MainWindow::contextHelp() {
    CodeEditor* e = editors_->currentEditor();
    const QString word = e ? e->wordAtCursor() : QString();
    const std::string name = word.toStdString();
    const std::string lower = word.toLower().toStdString();
    const bool known = vm::instructionByMnemonic(lower) || vm::findPredefinedName(name) ||
                       QStringList{"db", "dw", "dd", "byte", "equ", "org"}.contains(word.toLower());
    HelpWindow* help = ensureHelpWindow();
    if (!known || !help->showEntry(word)) help->showPage(HelpWindow::Page::Guide);
}

void MainWindow::goToLine() {
    CodeEditor* e = editors_->currentEditor();
    if (!e) return;
    int line = 0, index = 0;
    e->getCursorPosition(&line, &index);
    bool ok = false;
    const int target =
        QInputDialog::getInt(this, tr("Go to Line"), tr("Line (1 to %1):").arg(e->lines()),
                             line + 1, 1, std::max(1, e->lines()), 1, &ok);
    if (!ok) return;
    e->setCursorPosition(target - 1, 0);
    e->ensureLineVisible(target - 1);
    e->setFocus();
}

bool MainWindow::confirmManualSwitch(bool on) {
    const SimSnapshot& s = session_->latest();
    if (s.runState == RunState::NoProgram || (s.ticks == 0 && s.instructions == 0)) return true;
    const QString question =
        on ? tr("Flying by hand starts a new flight from the launch pad: the flight now at %1 "
                "ends (save it first with File ▸ Save Flight… to keep it). Fly by hand?")
           : tr("Turning manual flight off ends the flight now at %1 and goes back to the "
                "launch pad (save it first with File ▸ Save Flight… to keep it). Turn it off?");
    return QMessageBox::question(this, tr("Manual Flight"), question.arg(formatTime(s.t_s)),
                                 QMessageBox::Yes | QMessageBox::No,
                                 QMessageBox::No) == QMessageBox::Yes;
}

void MainWindow::createStatusBar() {
    timeLabel_ = new QLabel;
    warpLabel_ = new QLabel;
    vmLabel_ = new QLabel;
    instructionsLabel_ = new QLabel;
    backendLabel_ = new QLabel;
    for (QLabel* l : {backendLabel_, timeLabel_, warpLabel_, vmLabel_, instructionsLabel_}) {
        l->setContentsMargins(6, 0, 6, 0);
        statusBar()->addPermanentWidget(l);
    }
    timeLabel_->setFont(monospaceFont(9));
    // Saving or opening a long flight replays it; the bar and the busy cursor say it is working.
    busyBar_ = new QProgressBar;
    busyBar_->setObjectName(QStringLiteral("busyIndicator"));
    busyBar_->setRange(0, 0);
    busyBar_->setMaximumWidth(120);
    busyBar_->setMaximumHeight(fontMetrics().height());
    busyBar_->hide();
    statusBar()->insertPermanentWidget(0, busyBar_);
    connect(sim_, &SimController::fileWorkStarted, this, [this](const QString& what) {
        statusBar()->showMessage(what);
        if (!busyBar_->isVisible()) QApplication::setOverrideCursor(Qt::BusyCursor);
        busyBar_->show();
    });
    connect(sim_, &SimController::fileWorkFinished, this, [this] {
        if (!busyBar_->isVisible()) return;
        busyBar_->hide();
        QApplication::restoreOverrideCursor();
    });
    onSnapshot(SimSnapshot{});
    statusBar()->showMessage(tr("Open a program (Ctrl+O) or pick one from File ▸ Open Recent; "
                                "F5 runs it, F6 pauses. F1: help."));
}

QWidget* MainWindow::busyIndicator() const {
    return busyBar_;
}

QString MainWindow::statusText() const {
    return QStringList{backendLabel_->text(), timeLabel_->text(), warpLabel_->text(),
                       vmLabel_->text(), instructionsLabel_->text()}
        .join(QStringLiteral(" | "));
}

void MainWindow::onSnapshot(const SimSnapshot& s) {
    // Where the program stopped is what the user wants to see next.
    if (s.pauseReason == PauseReason::Breakpoint || s.pauseReason == PauseReason::Step ||
        s.pauseReason == PauseReason::Cursor || s.pauseReason == PauseReason::Watchpoint ||
        s.pauseReason == PauseReason::FlightWatchpoint || s.pauseReason == PauseReason::Travelled)
        if (session_->editor()) editorDock_->raise();
    timeLabel_->setText(formatTime(s.t_s));
    warpLabel_->setText(warpText(s));
    // Two states in one line: the program's (ready/halted/fault) and the flight's. Naming each
    // keeps "halted" and "running" from reading as a contradiction.
    QString vm = tr("program %1 · flight %2").arg(vmStateName(s.vmState), runStateName(s.runState));
    vmLabel_->setText(vm);
    instructionsLabel_->setText(tr("%L1 instructions").arg(s.instructions));
    backendLabel_->setText(s.backendName.isEmpty() ? QString()
                                                   : tr("scenario: %1").arg(s.backendName));
    if (s.runState != RunState::Running) memoryDock_->setPc(s.registers.pc);
    memoryDock_->setProgram(session_->program());
    timeTravel_->setSnapshot(s);
    pl0Debug_->setSnapshot(s);
    updateActions();
}

void MainWindow::updateActions() {
    const RunState state = sim_ ? sim_->latest().runState : RunState::NoProgram;
    const bool haveEditor = editors_ && editors_->currentEditor();
    runAction_->setEnabled(haveEditor && state != RunState::Running);
    pauseAction_->setEnabled(state == RunState::Running);
    stopAction_->setEnabled(state != RunState::NoProgram);
    stepInstructionAction_->setEnabled(haveEditor && state != RunState::Running);
    stepTickAction_->setEnabled(haveEditor && state != RunState::Running);
    stepOverAction_->setEnabled(haveEditor && state != RunState::Running);
    stepLineAction_->setEnabled(haveEditor && state != RunState::Running);
    stepOutAction_->setEnabled(haveEditor && state != RunState::Running);
    pl0Debug_->setStepsEnabled(haveEditor && state != RunState::Running);
    runToCursorAction_->setEnabled(haveEditor && state != RunState::Running);
    saveAction_->setEnabled(haveEditor);
    saveAsAction_->setEnabled(haveEditor);
    closeAction_->setEnabled(haveEditor);
    reloadAction_->setEnabled(haveEditor && !editors_->currentEditor()->filePath().isEmpty());
    toggleBreakpointAction_->setEnabled(haveEditor);
    for (QAction* a : editActions_)
        a->setEnabled(haveEditor);
}

void MainWindow::updateProblems(CodeEditor* editor) {
    if (!editor) {
        problemsModel_->setDiagnostics({}, {});
        return;
    }
    problemsModel_->setDiagnostics(editor->displayName(), editor->program().diagnostics);
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = editors_->recentFiles();
    for (const QString& f : files)
        recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); })
            ->setToolTip(f);
    recentMenu_->setEnabled(!files.isEmpty());
}

CodeEditor* MainWindow::openFile(const QString& path) {
    CodeEditor* e = editors_->openFile(path);
    if (!e) return nullptr;
    if (EditorTabs::isProtected(e->filePath()))
        statusBar()->showMessage(
            tr("%1 is a shipped program: change it freely; Ctrl+S saves your version in %2")
                .arg(e->displayName(), QDir::toNativeSeparators(ProgramsModel::userDir())),
            10000);
    else
        statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    return e;
}

void MainWindow::openWithDialog() {
    QString dir;
#ifdef OFS_IDE_PROGRAMS_DIR
    dir = QStringLiteral(OFS_IDE_PROGRAMS_DIR);
#endif
    const QStringList paths =
        QFileDialog::getOpenFileNames(this, tr("Open program"), dir,
                                      tr("Programs (*.asm *.pl0);;Assembly programs "
                                         "(*.asm);;Flight PL/0 programs (*.pl0);;All files (*)"));
    for (const QString& p : paths)
        openFile(p);
}

void MainWindow::setManualFlight(bool on) {
    session_->setManual(on);
    flightView_->setNote(on ? manualKeyMapText() : QString());
    if (on)
        qApp->installEventFilter(this);
    else
        qApp->removeEventFilter(this);
    if (manualFlightAction_->isChecked() != on) manualFlightAction_->setChecked(on);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress &&
        (watched == editors_->tabBar() || watched == editorDock_)) {
        QWidget* focus = QApplication::focusWidget();
        if (CodeEditor* e = editors_->currentEditor(); e && !editorDock_->isAncestorOf(focus))
            QTimer::singleShot(0, e, [e] { e->setFocus(Qt::MouseFocusReason); });
    }
    // While flying by hand, the flight keys belong to the rocket wherever the focus is in
    // this window (the editor would otherwise type them).
    if (event->type() == QEvent::KeyPress && session_->isManual()) {
        auto* key = static_cast<QKeyEvent*>(event);
        auto* widget = qobject_cast<QWidget*>(watched);
        if (widget && widget->window() == this && !(key->modifiers() & Qt::AltModifier) &&
            (key->key() == Qt::Key_Shift || key->key() == Qt::Key_Control ||
             !(key->modifiers() & Qt::ControlModifier))) {
            const SimSnapshot& s = session_->latest();
            const double thrust = readMemoryDouble(
                s.memory, static_cast<std::uint32_t>(vm::TelemetryAddress::TM_THRUST));
            if (const auto c =
                    manualCommandForKey(key->key(), key->modifiers(), thrust, s.maxThrust_MN)) {
                session_->manualCommand(c->code, c->value);
                return true;
            }
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::toggleBreakpointAtCursor() {
    CodeEditor* e = editors_->currentEditor();
    if (!e) return;
    int line = 0, index = 0;
    e->getCursorPosition(&line, &index);
    e->toggleBreakpoint(line + 1);
}

void MainWindow::setTheme(Theme theme) {
    theme_ = theme;
    applyApplicationTheme(theme);
    editors_->setTheme(theme);
    session_->registers()->setTheme(theme);
    pl0Debug_->setTheme(theme);
    session_->memory()->setTheme(theme);
    memoryDock_->setTheme(theme);
    plotsDock_->setTheme(theme);
    (theme == Theme::Dark ? darkThemeAction_ : lightThemeAction_)->setChecked(true);
    if (options_.saveLayout) QSettings().setValue(kThemeKey, themeName(theme));
}

void MainWindow::resetLayout() {
    restoreState(defaultState_, kLayoutVersion);
    for (QDockWidget* d : docks())
        d->show();
    plotsDock_->raise();
    telemetryDock_->raise();
    editorDock_->raise();
    applyDefaultDockSizes();
}

int MainWindow::offerRecovery(const RecoveryPrompt& prompt) {
    const QList<RecoveryStore::Entry> entries = std::exchange(pendingRecovery_, {});
    if (entries.isEmpty() || !recovery_) return 0;
    const bool accept =
        prompt ? prompt(static_cast<int>(entries.size()))
               : QMessageBox::question(
                     this, tr("Recover unsaved edits?"),
                     tr("OFS did not close properly last time. Reopen the %n unsaved "
                        "file(s) it kept?",
                        nullptr, static_cast<int>(entries.size())),
                     QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    if (accept) editors_->recover(entries);
    // Recovered buffers get new ids in this session (saved again on the next tick); what the
    // crashed sessions left goes, whatever the answer.
    recovery_->discardStranded();
    if (accept) editors_->saveRecoveryNow();
    return accept ? static_cast<int>(entries.size()) : 0;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!editors_->closeAll()) {
        event->ignore();
        return;
    }
    // A clean exit: nothing to recover next time.
    if (recovery_) recovery_->clear();
    if (options_.saveLayout) {
        QSettings settings;
        settings.setValue(kGeometryKey, saveGeometry());
        settings.setValue(kStateKey, saveState(kLayoutVersion));
    }
    event->accept();
}

} // namespace ofs::ide
