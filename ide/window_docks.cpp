// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/window_docks.h"

#include "ide/debugger/breakpoints_controller.h"
#include "ide/debugger/breakpoints_dock.h"
#include "ide/debugger/debug_session.h"
#include "ide/debugger/pl0_debug_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_dock.h"
#include "ide/editor/editor_tabs.h"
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
#include "ide/theme.h"

#include <QAction>
#include <QFontMetrics>
#include <QLayout>
#include <QMainWindow>
#include <QStyle>
#include <QTimer>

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
    keepEditorWidthBeside(pl0Debug_->assemblyDock());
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

// Shown beside the editor, a dock takes its width from the 3D view and then from the
// right-hand column, never from the editor: the source keeps the columns it had (the generated
// assembly is read beside it, not instead). Hidden again, both get their widths back.
void WindowDocks::keepEditorWidthBeside(QDockWidget* beside) {
    QDockWidget* editor = editor_->dock();
    QDockWidget* right = registers_;
    connect(beside->toggleViewAction(), &QAction::toggled, this,
            [this, editor, beside, right](bool on) {
                if (beside->isFloating() || !editor->isVisible()) return;
                if (on) widthsBefore_ = {editor->width(), right->width()};
                if (widthsBefore_.first <= 0) return;
                // Once the layout has the dock in or out (that happens on the next turn).
                QTimer::singleShot(0, this, [this, editor, beside, right, on] {
                    if (on)
                        showBeside(editor, beside);
                    else
                        context_.window->resizeDocks({editor, right},
                                                     {widthsBefore_.first, widthsBefore_.second},
                                                     Qt::Horizontal);
                });
            });
}

// The room comes first from the editor's columns past the 80th, then from the 3D view down to
// what its column needs (the Plots dock below it), then from the right-hand column down to its
// minimum; the assembly gets its longest lines where that is enough, else what there is.
void WindowDocks::showBeside(QDockWidget* editor, QDockWidget* beside) {
    QDockWidget* right = registers_;
    const QFontMetrics metrics(monospaceFont());
    const int past80 = editorColumnsPast80();
    QWidget* centre = context_.window->centralWidget();
    const int centreSpare =
        std::max(0, centre->width() - std::max(centre->minimumSizeHint().width(),
                                               widestMinimum(Qt::BottomDockWidgetArea)));
    const int rightSpare =
        right->isVisible() ? std::max(0, right->width() - widestMinimum(Qt::RightDockWidgetArea))
                           : 0;
    const int wanted = std::clamp(past80 + centreSpare + rightSpare,
                                  metrics.horizontalAdvance(QString(kBesideMinColumns, u'0')),
                                  metrics.horizontalAdvance(QString(kBesideColumns, u'0')));
    QList<QDockWidget*> docks{editor, beside};
    QList<int> widths{widthsBefore_.first - past80, wanted};
    if (right->isVisible()) {
        docks << right;
        widths << right->width() - std::clamp(wanted - past80 - centreSpare, 0, rightSpare);
    }
    context_.window->resizeDocks(docks, widths, Qt::Horizontal);
}

// The widest minimum of the docks in `area`, tabbed ones too: the area is no narrower.
int WindowDocks::widestMinimum(Qt::DockWidgetArea area) const {
    int widest = 0;
    for (QDockWidget* d : docks())
        if (!d->isHidden() && !d->isFloating() && context_.window->dockWidgetArea(d) == area)
            widest = std::max(widest, d->minimumSizeHint().width());
    return widest;
}

// How many pixels of the current editor's text area are past its 80th column (0 if fewer).
int WindowDocks::editorColumnsPast80() const {
    CodeEditor* e = context_.editors ? context_.editors->currentEditor() : nullptr;
    if (!e) return 0;
    const long columns80 =
        e->SendScintilla(QsciScintillaBase::SCI_TEXTWIDTH, QsciScintillaBase::STYLE_DEFAULT,
                         QByteArray(80, '0').constData());
    int margins = 0;
    for (int m = 0; m < 3; ++m)
        margins += e->marginWidth(m);
    return std::max(0, e->viewport()->width() - margins - static_cast<int>(columns80));
}

// The editor dock's width for `columns` columns of code beside its margins and scroll bar.
int WindowDocks::editorWidthFor(int columns) const {
    return QFontMetrics(monospaceFont()).horizontalAdvance(QString(columns, u'0')) +
           QFontMetrics(monospaceFont(9)).horizontalAdvance(QStringLiteral("00000")) + 2 * 16 +
           context_.window->style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 24;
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
    const int columns80 = editorWidthFor(80);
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
