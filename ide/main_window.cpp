// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/main_window.h"

#include "engine/physics/units.h"

#include "ide/manual_flight.h"
#include "vm/memory_map.h"

#include "ide/debugger/breakpoints_controller.h"
#include "ide/debugger/breakpoints_dock.h"
#include "ide/debugger/debug_session.h"
#include "ide/debugger/pl0_debug_controls.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_dock.h"
#include "ide/editor/editor_tabs.h"
#include "ide/help/help_menu.h"
#include "ide/missions/mission_controller.h"
#include "ide/panels/plots/plots_controller.h"
#include "ide/panels/problems/problems_controller.h"
#include "ide/panels/programs/programs_controller.h"
#include "ide/panels/programs/programs_model.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_controller.h"
#include "ide/status_fields.h"
#include "ide/view3d/flight_view.h"
#include "ide/window_docks.h"

#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeyEvent>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include <utility>

namespace ofs::ide {

namespace {

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kThemeKey = QStringLiteral("ui/theme");

SimWorker::BackendFactory defaultBackend() {
    return [] { return makeFlightBackend(); };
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

    const SimWorker::BackendFactory factory =
        options_.backend ? options_.backend : defaultBackend();
    sim_ = new SimController(factory, this);
    session_ = new DebugSession(sim_, this);
    flightView_ = new view3d::FlightView(this);
    setCentralWidget(flightView_);
    editors_ = new EditorTabs; // the Editor dock holds it
    // The session maps a margin's breakpoints to addresses before the Breakpoints dock lists them.
    connect(editors_, &EditorTabs::editorBreakpointsChanged, this,
            [this](CodeEditor* e) { session_->editorBreakpointsChanged(e); });
    timeTravel_ = new TimeTravelControls(session_, editors_, this);
    const WindowContext context = makeContext();
    docks_ = new WindowDocks(context);
    session_->setEditors(editors_);
    actions_ = new WindowActions(this, context, docks_, flightView_, !options_.backend);
    // The editors check thrust against the scenario's rocket from the start (a backend made
    // only to ask: it loads a scenario file, no flight), and against each one chosen.
    editors_->setThrustLimit_N(factory()->thrustLimit_MN() * kNewtonsPerMN);
    if (QComboBox* box = scenarioBox())
        connect(box, &QComboBox::currentIndexChanged, this, [this, box](int i) {
            const QString name = box->itemData(i).toString();
            editors_->setThrustLimit_N(
                name.isEmpty() ? 0.0 : makeFlightBackend(name)->thrustLimit_MN() * kNewtonsPerMN);
        });
    status_ = new StatusFields(this, sim_);
    status_->setLineOfAddress([this](std::uint32_t pc) {
        const vm::Program* program = session_->program();
        const vm::SourceSpan* span = program ? program->spanAt(pc) : nullptr;
        if (!span || span->line < 1) return QString();
        const QString line = tr("line %1").arg(span->line);
        if (span->file == 0) return line;
        return tr("%1 of %2")
            .arg(line,
                 QFileInfo(QString::fromStdString(program->fileNameOf(span->file))).fileName());
    });
    onSnapshot(SimSnapshot{});
    statusBar()->showMessage(tr("Open a program (Ctrl+O) or pick one from File ▸ Open Recent; "
                                "F5 runs it, F6 pauses. F1: help."));

    connect(actions_, &WindowActions::manualFlightChanged, this, &MainWindow::setManualFlight);
    connect(docks_->missions(), &MissionController::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(docks_->missions(), &MissionController::started, this,
            [this](CodeEditor* e) { docks_->editor()->focus(e); });
    connect(editors_, &EditorTabs::currentEditorChanged, this, [this] {
        actions_->updateEnabled();
        showManualNote(); // it names the tab whose program does not run
    });
    connect(editors_, &EditorTabs::fileError, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(editors_, &EditorTabs::fileSaved, this, [this](const QString& path) {
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    });
    connect(session_, &DebugSession::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(session_, &DebugSession::snapshotApplied, this, &MainWindow::onSnapshot);
    connect(session_, &DebugSession::snapshotApplied, flightView_,
            &view3d::FlightView::applySnapshot);
    connect(sim_, &SimController::view, flightView_, &view3d::FlightView::applyView);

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
    actions_->updateEnabled();
}

MainWindow::~MainWindow() = default;

WindowContext MainWindow::makeContext() {
    WindowContext c;
    c.window = this;
    c.sim = sim_;
    c.session = session_;
    c.editors = editors_;
    c.timeTravel = timeTravel_;
    c.showMessage = [this](const QString& text, int timeout_ms) {
        statusBar()->showMessage(text, timeout_ms);
    };
    c.openFile = [this](const QString& path) { return openFile(path); };
    c.focusEditor = [this](CodeEditor* e) { docks_->editor()->focus(e); };
    c.showLine = [this](CodeEditor* e, int line, int column) {
        docks_->editor()->showLine(e, line, column);
    };
    return c;
}

ProblemsModel* MainWindow::problems() const {
    return docks_->problems()->model();
}
QDockWidget* MainWindow::editorDock() const {
    return docks_->editor()->dock();
}
ProblemsDock* MainWindow::problemsDock() const {
    return docks_->problems()->dock();
}
RegistersDock* MainWindow::registersDock() const {
    return docks_->registersDock();
}
MemoryDock* MainWindow::memoryDock() const {
    return docks_->memoryDock();
}
TelemetryDock* MainWindow::telemetryDock() const {
    return docks_->telemetryDock();
}
PlotsDock* MainWindow::plotsDock() const {
    return docks_->plots()->dock();
}
CommandsDock* MainWindow::commandsDock() const {
    return docks_->commandsDock();
}

ConsoleDock* MainWindow::consoleDock() const {
    return docks_->consoleDock();
}
ProgramsDock* MainWindow::programsDock() const {
    return docks_->programs()->dock();
}
BreakpointsDock* MainWindow::breakpointsDock() const {
    return docks_->breakpoints()->dock();
}
ProgramsModel* MainWindow::programs() const {
    return docks_->programs()->model();
}
QMenu* MainWindow::helpMenu() const {
    return actions_->help()->menu();
}
FindBar* MainWindow::findBar() const {
    return docks_->editor()->findBar();
}
HelpWindow* MainWindow::helpWindow() const {
    return actions_->help()->helpWindow();
}
Pl0DebugControls* MainWindow::pl0Debug() const {
    return docks_->pl0Debug();
}
MissionController* MainWindow::missions() const {
    return docks_->missions();
}
QAction* MainWindow::toggleBreakpointAction() const {
    return docks_->breakpoints()->toggleBreakpointAction();
}
QList<QDockWidget*> MainWindow::docks() const {
    return docks_->docks();
}

void MainWindow::fitToScreen() {
    const QScreen* screen = QGuiApplication::primaryScreen();
    if (!screen) return;
    const QRect available = screen->availableGeometry();
    // Below 1800 pixels every column counts (at 85 % of 1600 the editor had 68 of its 80):
    // the whole screen. On a larger one, most of it.
    if (available.width() < kFullScreenBelow_px) {
        resize(available.size());
        move(available.topLeft());
        setWindowState(windowState() | Qt::WindowMaximized);
        return;
    }
    const QSize size(available.width() * 85 / 100, available.height() * 85 / 100);
    resize(size);
    move(available.center() - QPoint(size.width() / 2, size.height() / 2));
}

void MainWindow::applyDefaultDockSizes() {
    docks_->applyDefaultSizes(flightView_->minimumSizeHint().width());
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

QWidget* MainWindow::busyIndicator() const {
    return status_->busyIndicator();
}

QString MainWindow::statusText() const {
    return status_->text();
}

void MainWindow::onSnapshot(const SimSnapshot& s) {
    // The flown scenario's rocket bounds the thrust the editors check for.
    if (!s.backendName.isEmpty()) editors_->setThrustLimit_N(s.thrustLimit_MN * kNewtonsPerMN);
    // Where the program stopped is what the user wants to see next.
    if (s.pauseReason == PauseReason::Breakpoint || s.pauseReason == PauseReason::Step ||
        s.pauseReason == PauseReason::Cursor || s.pauseReason == PauseReason::Watchpoint ||
        s.pauseReason == PauseReason::FlightWatchpoint || s.pauseReason == PauseReason::Travelled)
        if (session_->editor()) editorDock()->raise();
    status_->setSnapshot(s);
    docks_->setSnapshot(s);
    timeTravel_->setSnapshot(s);
    actions_->updateEnabled();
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

void MainWindow::setManualFlight(bool on) {
    session_->setManual(on);
    showManualNote();
    if (on)
        qApp->installEventFilter(this);
    else
        qApp->removeEventFilter(this);
    QAction* action = actions_->manualFlightAction();
    if (action->isChecked() != on) action->setChecked(on);
}

void MainWindow::showManualNote() {
    const CodeEditor* e = editors_->currentEditor();
    flightView_->setNote(session_->isManual() ? manualKeyMapText(e ? e->displayName() : QString())
                                              : QString());
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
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

void MainWindow::setTheme(Theme theme) {
    theme_ = theme;
    applyApplicationTheme(theme);
    docks_->setTheme(theme);
    actions_->setThemeChecked(theme);
    if (options_.saveLayout) QSettings().setValue(kThemeKey, themeName(theme));
}

void MainWindow::resetLayout() {
    restoreState(defaultState_, kLayoutVersion);
    for (QDockWidget* d : docks())
        d->show();
    docks_->raiseDefaultTabs();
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
