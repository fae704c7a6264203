// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/window_docks.h"

#include "ide/debugger/breakpoints_controller.h"
#include "ide/debugger/breakpoints_dock.h"
#include "ide/debugger/debug_session.h"
#include "ide/debugger/pl0_debug_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_dock.h"
#include "ide/editor/generated_assembly.h"
#include "ide/editor/way_back_bar.h"
#include "ide/missions/mission_controller.h"
#include "ide/missions/objectives_dock.h"
#include "ide/panels/commands/commands_dock.h"
#include "ide/panels/console/console_dock.h"
#include "ide/panels/memory/memory_dock.h"
#include "ide/panels/memory/memory_model.h"
#include "ide/panels/plots/plots_controller.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/panels/problems/problems_controller.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/programs/programs_controller.h"
#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/registers/registers_dock.h"
#include "ide/panels/registers/registers_model.h"
#include "ide/panels/telemetry/telemetry_dock.h"
#include "ide/panels/variables/variables_dock.h"

#include <QLayout>
#include <QMainWindow>
#include <QStyle>

#include <algorithm>

namespace ofs::ide {

WindowDocks::WindowDocks(const WindowContext& context)
    : QObject(context.window), context_(context) {
    QMainWindow* w = context.window;
    DebugSession* session = context.session;
    // A new dock: its controller here, in the View menu's order, and its place in placeDefault().
    editor_ = add(new EditorDock(context));
    connect(session, &DebugSession::wayBackChanged, editor_->wayBackBar(), &WayBackBar::offer);
    problems_ = add(new ProblemsController(context));
    registers_ = new RegistersDock(session->registers(), session->callStack(), w);
    addBasic(std::make_unique<BasicDockController>(
        registers_, nullptr, [session](Theme t) { session->registers()->setTheme(t); }));
    memory_ = new MemoryDock(session->memory(), session->telemetryBlock(), w);
    connect(memory_, &MemoryDock::watchRequested, session, &DebugSession::addWatchpoint);
    connect(memory_, &MemoryDock::clearWatchesRequested, session, &DebugSession::clearWatchpoints);
    addBasic(std::make_unique<BasicDockController>(
        memory_,
        [this, session](const SimSnapshot& s) {
            if (s.runState != RunState::Running) memory_->setPc(s.registers.pc);
            memory_->setProgram(session->program());
        },
        [this, session](Theme t) {
            session->memory()->setTheme(t);
            memory_->setTheme(t);
        }));
    telemetry_ = new TelemetryDock(session->telemetry(), w);
    addBasic(std::make_unique<BasicDockController>(telemetry_));
    plots_ = add(new PlotsController(context));
    commands_ = new CommandsDock(session->commands(), session->events(), w);
    addBasic(std::make_unique<BasicDockController>(commands_));
    console_ = new ConsoleDock(w);
    addBasic(std::make_unique<BasicDockController>(
        console_, [this](const SimSnapshot& s) { console_->setSnapshot(s); }));
    programs_ = add(new ProgramsController(context));
    breakpoints_ = add(new BreakpointsController(context));
    missions_ =
        add(new MissionController(context.sim, session, context.editors, context.timeTravel, w));
    pl0Debug_ = add(new Pl0DebugControls(session, context.editors, w));
    placeDefault();
}

WindowDocks::~WindowDocks() = default;

DockController* WindowDocks::addBasic(std::unique_ptr<BasicDockController> controller) {
    controllers_.push_back(controller.get());
    basic_.push_back(std::move(controller));
    return basic_.back().get();
}

void WindowDocks::placeDefault() {
    QMainWindow* w = context_.window;
    QDockWidget* editor = editor_->dock();
    w->addDockWidget(Qt::LeftDockWidgetArea, editor);
    // The generated assembly beside the PL/0 source (split before the editor has tabs: a
    // split of a tabbed dock would be one more tab); shown from the View menu.
    w->splitDockWidget(editor, pl0Debug_->assemblyDock(), Qt::Horizontal);
    pl0Debug_->assemblyDock()->hide();
    w->addDockWidget(Qt::LeftDockWidgetArea, programs_->dock());
    w->tabifyDockWidget(editor, programs_->dock());
    editor->raise();
    w->addDockWidget(Qt::RightDockWidgetArea, registers_);
    w->addDockWidget(Qt::RightDockWidgetArea, telemetry_);
    w->tabifyDockWidget(registers_, pl0Debug_->variablesDock());
    registers_->raise();
    w->tabifyDockWidget(telemetry_, memory_);
    w->addDockWidget(Qt::BottomDockWidgetArea, plots_->dock());
    w->tabifyDockWidget(plots_->dock(), console_);
    w->tabifyDockWidget(console_, commands_);
    w->tabifyDockWidget(commands_, problems_->dock());
    w->tabifyDockWidget(problems_->dock(), breakpoints_->dock());
    plots_->dock()->raise();
    telemetry_->raise();
    // The Mission dock shares the right column with the registers.
    w->addDockWidget(Qt::RightDockWidgetArea, missions_->dock());
    w->tabifyDockWidget(registers_, missions_->dock());
    registers_->raise();
}

void WindowDocks::raiseDefaultTabs() {
    plots_->dock()->raise();
    telemetry_->raise();
    editor_->dock()->raise();
}

QList<QDockWidget*> WindowDocks::docks() const {
    QList<QDockWidget*> all;
    for (const DockController* c : controllers_)
        all << c->docks();
    return all;
}

void WindowDocks::setSnapshot(const SimSnapshot& snapshot) {
    for (DockController* c : controllers_)
        c->setSnapshot(snapshot);
}

void WindowDocks::setTheme(Theme theme) {
    for (DockController* c : controllers_)
        c->setTheme(theme);
}

void WindowDocks::applyDefaultSizes(int centreMin) {
    QMainWindow* window = context_.window;
    QDockWidget* editor = editor_->dock();
    // Proportions rather than pixels, so 1280x800 and 1920x1080 both read well. The right
    // column is at least as wide as the Memory dock's 16 hex bytes and their text.
    const int w = window->width(), h = window->height();
    const int right = std::clamp(memory_->hexWidthHint(), w * 32 / 100, w * 40 / 100);
    // The editor shows 80 columns (and the margins) where the window is wide enough.
    const int columns80 =
        QFontMetrics(monospaceFont()).horizontalAdvance(QString(80, u'0')) +
        QFontMetrics(monospaceFont(9)).horizontalAdvance(QStringLiteral("00000")) + 2 * 16 +
        window->style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 24;
    // What the 3D view needs in the middle is the limit.
    const int spare = w - right - std::max(centreMin, w * 22 / 100);
    const int editorWidth = std::clamp(columns80, w * 31 / 100, std::max(w * 31 / 100, spare));
    window->resizeDocks({editor, registers_}, {editorWidth, right}, Qt::Horizontal);
    window->resizeDocks({plots_->dock()}, {h * 40 / 100}, Qt::Vertical);
    // The Telemetry dock gets the height its rows need (the whole list, down to Period);
    // Registers, whose rows a student scrolls anyway, gets the rest: at most half, at least 35%
    // (the Telemetry rows down to Period include the surface speed's).
    // The tab bar below the Telemetry dock takes a share of what is asked: ask for its height more.
    window->layout()->activate();
    const int column = registers_->height() + telemetry_->height();
    const int tabBar = window->fontMetrics().height() + 10;
    const int needed = telemetry_->height() + telemetry_->missingHeight() + tabBar;
    const int telemetry = std::clamp(needed, column / 2, column * 65 / 100);
    window->resizeDocks({registers_, telemetry_}, {column - telemetry, telemetry}, Qt::Vertical);
}

} // namespace ofs::ide
