// SPDX-License-Identifier: GPL-3.0-or-later
// `ofs [FILE.asm]` opens the IDE (`--mission ID` starts a mission); `ofs --screenshot FILE.png
// [--run-for SECONDS] [PROGRAM.asm]` renders the window after that much simulated time and exits.
#include "ide/debugger/breakpoint_condition.h"
#include "ide/debugger/breakpoints_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/missions/mission_controller.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_worker.h"
#include "ide/view3d/flight_scene.h"
#include "ide/view3d/flight_view.h"

#include <QApplication>
#include <QComboBox>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPainter>
#include <QTabWidget>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>

using namespace ofs::ide;

namespace {

// Lets queued snapshots arrive and the views repaint.
void settle(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
}

std::optional<view3d::CameraMode> cameraModeFromName(const QString& name) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("chase")) return view3d::CameraMode::Chase;
    if (n == QLatin1String("free")) return view3d::CameraMode::Free;
    if (n == QLatin1String("map")) return view3d::CameraMode::Map;
    if (n == QLatin1String("moon")) return view3d::CameraMode::Moon;
    return std::nullopt;
}

int screenshot(MainWindow& window, const QString& png, double runFor_s, CodeEditor* editor,
               view3d::CameraMode camera, std::optional<double> jumpTo_s, int steps,
               int lineSteps) {
    settle(200);
    if (editor) {
        DebugSession* session = window.session();
        const bool started =
            runFor_s > 0 ? session->runUntil(editor, runFor_s) : session->start(editor);
        QElapsedTimer wall;
        wall.start();
        // Wait for the run to end (time reached, flight over, a breakpoint): at most 5 minutes.
        while (started && wall.elapsed() < 300000) {
            settle(50);
            const SimSnapshot& s = session->latest();
            if (s.runState != RunState::Running && s.runState != RunState::NoProgram &&
                (runFor_s <= 0 || s.ticks > 0 || s.runState == RunState::Finished ||
                 s.pauseReason == PauseReason::Breakpoint))
                break;
        }
        // Time travel: back (or forward) to a moment of the flight just flown.
        if (started && jumpTo_s) {
            session->jumpToTime(*jumpTo_s);
            wall.restart();
            while (wall.elapsed() < 30000 &&
                   std::abs(session->latest().t_s - *jumpTo_s) > SimWorker::kTick_s)
                settle(50);
        }
        // Single steps (F11) from where it stopped, each waited for.
        for (int i = 0; started && i < steps; ++i) {
            const std::uint64_t serial = session->latest().serial;
            session->stepInstruction(editor);
            wall.restart();
            while (wall.elapsed() < 10000 && session->latest().serial == serial)
                settle(20);
        }
        // Source lines (F8) from there, each run to its end.
        for (int i = 0; started && i < lineSteps; ++i) {
            const std::uint64_t serial = session->latest().serial;
            session->stepLine(editor);
            wall.restart();
            while (wall.elapsed() < 30000 && (session->latest().serial == serial ||
                                              session->latest().runState == RunState::Running))
                settle(20);
        }
        window.plotsDock()->refresh();
    }
    // The camera after the flight, its switch finished; the Moon demo at its end (the Earth
    // rising over the Moon's limb). The ghost run from where the flight stopped, if it is on.
    if (view3d::FlightView* view = window.flightView()) {
        QElapsedTimer wait;
        wait.start();
        const auto ghostFresh = [&] {
            const auto& g = view->scene().ghost();
            return !window.ghostAction()->isChecked() || !window.session()->latest().hasRocket ||
                   (g && g->startTime_s == window.session()->latest().t_s);
        };
        while (!ghostFresh() && wait.elapsed() < 5000)
            settle(50);
        view->setCameraMode(camera);
        view->camera().setMoonProgress(1.0);
        view->setFixedFrameTime(view3d::CameraRig::kTransition_s);
        view->renderFrame();
        view->setFixedFrameTime(0.0);
    }
    settle(300);
    // QWidget::grab() redraws the GL view without what QPainter adds over it (its labels):
    // the view's own frame goes on top.
    QImage shot = window.grab().toImage();
    // (In the computer-only scenario the view is a sentence, no GL frame.)
    if (view3d::FlightView* view = window.flightView();
        view && view->hasGl() && !view->showsComputerOnly()) {
        const QImage frame = view->renderFrame();
        QPainter p(&shot);
        p.drawImage(QRect(view->mapTo(&window, QPoint(0, 0)), view->size()), frame);
    }
    if (!shot.save(png)) {
        std::fprintf(stderr, "ofs: cannot write %s\n", qPrintable(png));
        return 4;
    }
    return 0;
}

// The command line, shared by the GUI start and the display-less --help/--version.
struct Cli {
    QCommandLineParser parser;
    QCommandLineOption shot{QStringLiteral("screenshot"),
                            QStringLiteral("Render the window to FILE.png and exit."),
                            QStringLiteral("FILE.png")};
    QCommandLineOption runFor{QStringLiteral("run-for"),
                              QStringLiteral("With --screenshot: fly the program this long first."),
                              QStringLiteral("SECONDS"), QStringLiteral("0")};
    QCommandLineOption theme{QStringLiteral("theme"), QStringLiteral("light or dark."),
                             QStringLiteral("THEME")};
    QCommandLineOption size{QStringLiteral("size"),
                            QStringLiteral("With --screenshot: window size (default 1280x800)."),
                            QStringLiteral("WxH"), QStringLiteral("1280x800")};
    QCommandLineOption vmOnly{QStringLiteral("vm-only"),
                              QStringLiteral("Run the flight computer alone, without the rocket.")};
    QCommandLineOption raise{
        QStringLiteral("raise"),
        QStringLiteral("With --screenshot: bring these docks, or tabs inside them, to the "
                       "front (e.g. memory,commands,breakpoints or \"telemetry block\")."),
        QStringLiteral("DOCKS")};
    QCommandLineOption breakAt{
        QStringLiteral("break"),
        QStringLiteral("A breakpoint in the first file, at LINE, optionally conditional "
                       "(e.g. \"42:altitude > 100 && f3 == 0\"). Repeatable."),
        QStringLiteral("LINE[:CONDITION]")};
    QCommandLineOption watch{
        QStringLiteral("watch"),
        QStringLiteral("A memory watchpoint, e.g. \"0x100, 4 == 42\". Repeatable."),
        QStringLiteral("ADDRESS[, SIZE][ == VALUE]")};
    QCommandLineOption flightWatch{
        QStringLiteral("flight-watch"),
        QStringLiteral("A flight watchpoint: a condition (altitude < 50), event NAME or cmd CODE. "
                       "Repeatable."),
        QStringLiteral("WATCH")};
    QCommandLineOption jumpTo{
        QStringLiteral("jump-to"),
        QStringLiteral("With --screenshot: after --run-for, travel back to this simulated time."),
        QStringLiteral("SECONDS")};
    QCommandLineOption steps{
        QStringLiteral("steps"),
        QStringLiteral("With --screenshot: single-step this many instructions (F11) at the end."),
        QStringLiteral("N"), QStringLiteral("0")};
    QCommandLineOption lineSteps{
        QStringLiteral("line-steps"),
        QStringLiteral("With --screenshot: step this many source lines (F8) at the end."),
        QStringLiteral("N"), QStringLiteral("0")};
    QCommandLineOption camera{
        QStringLiteral("camera"),
        QStringLiteral("With --screenshot: the 3D view's camera, chase, free, map or moon."),
        QStringLiteral("MODE"), QStringLiteral("chase")};
    QCommandLineOption scenario{
        QStringLiteral("scenario"),
        QStringLiteral("Fly in this scenario preset (the toolbar's Scenario box: earth, "
                       "earth-moon, moon-flyby, leo-400, ...)."),
        QStringLiteral("NAME")};
    QCommandLineOption mission{
        QStringLiteral("mission"),
        QStringLiteral("Start a mission (an id of ofs-cli missions): its scenario, evaluated "
                       "every tick, and its starter in a new tab; a FILE given flies instead."),
        QStringLiteral("ID")};
    QCommandLineOption plots{
        QStringLiteral("plots"),
        QStringLiteral("With --screenshot: the plotted series, one or two of %1 "
                       "(e.g. altitude,thrust).")
            .arg(PlotSeries::seriesKeys().join(QStringLiteral(", "))),
        QStringLiteral("SERIES")};

    Cli() {
        parser.setApplicationDescription(QStringLiteral("OFS — Orbital Flight Simulator: the IDE"));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addPositionalArgument(QStringLiteral("file"),
                                     QStringLiteral("Assembly program(s) to open."),
                                     QStringLiteral("[FILE.asm...]"));
        parser.addOptions({shot, runFor, theme, size, vmOnly, raise, plots, breakAt, watch,
                           flightWatch, camera, jumpTo, steps, lineSteps, scenario, mission});
    }
};

// --break, --watch and --flight-watch; false (after saying why) when one is not understood.
bool addDebugPoints(MainWindow& window, CodeEditor* editor, const Cli& cli) {
    for (const QString& spec : cli.parser.values(cli.breakAt)) {
        bool ok = false;
        const int line = spec.section(QLatin1Char(':'), 0, 0).toInt(&ok);
        const QString condition = spec.section(QLatin1Char(':'), 1);
        if (!editor || !ok) {
            std::fprintf(stderr, "ofs: --break needs a file and LINE[:CONDITION]: %s\n",
                         qPrintable(spec));
            return false;
        }
        QString why;
        if (!condition.trimmed().isEmpty() &&
            !parseBreakpointCondition(condition, &why, &editor->program())) {
            std::fprintf(stderr, "ofs: --break %s: %s\n", qPrintable(spec), qPrintable(why));
            return false;
        }
        editor->setBreakpointCondition(line, condition);
    }
    BreakpointsModel* model = window.session()->breakpoints();
    QString error;
    for (const QString& spec : cli.parser.values(cli.watch))
        if (!model->addMemoryWatch(spec, &error)) {
            std::fprintf(stderr, "ofs: --watch %s: %s\n", qPrintable(spec), qPrintable(error));
            return false;
        }
    for (const QString& spec : cli.parser.values(cli.flightWatch))
        if (!model->addFlightWatch(spec, &error)) {
            std::fprintf(stderr, "ofs: --flight-watch %s: %s\n", qPrintable(spec),
                         qPrintable(error));
            return false;
        }
    return true;
}

void nameApplication() {
    QCoreApplication::setOrganizationName(QStringLiteral("OFS"));
    QCoreApplication::setApplicationName(QStringLiteral("ofs"));
    QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
}

} // namespace

int main(int argc, char** argv) {
    // --help and --version must work without a display, so they get no QApplication.
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" ||
            arg == "--version") {
            QCoreApplication core(argc, argv);
            nameApplication();
            Cli cli;
            cli.parser.process(core); // prints and exits
            return 0;
        }
    }
    QApplication app(argc, argv);
    nameApplication();
    Cli cli;
    QCommandLineParser& parser = cli.parser;
    parser.process(app);

    const bool screenshotMode = parser.isSet(cli.shot);
    MainWindow::Options options;
    options.theme = themeFromName(parser.value(cli.theme));
    // A screenshot shows the default layout and leaves the user's settings alone.
    options.restoreLayout = !screenshotMode;
    options.saveLayout = !screenshotMode;
    options.crashRecovery = !screenshotMode;
    if (parser.isSet(cli.vmOnly)) options.backend = [] { return makeComputerOnlyBackend(); };
    MainWindow window(options);
    if (parser.isSet(cli.theme)) window.setTheme(themeFromName(parser.value(cli.theme)));
    if (parser.isSet(cli.scenario)) {
        QComboBox* box = window.scenarioBox();
        const int i = box ? box->findData(parser.value(cli.scenario)) : -1;
        if (i < 0) {
            std::fprintf(stderr, "ofs: no scenario preset %s\n",
                         qPrintable(parser.value(cli.scenario)));
            return 3;
        }
        box->setCurrentIndex(i); // as if chosen in the toolbar
    }

    CodeEditor* first = nullptr;
    for (const QString& path : parser.positionalArguments()) {
        CodeEditor* e = window.openFile(path);
        if (!e) {
            std::fprintf(stderr, "ofs: cannot open %s\n", qPrintable(path));
            if (screenshotMode) return 4;
        }
        if (!first) first = e;
    }
    if (parser.isSet(cli.mission)) {
        if (!window.missions()->start(parser.value(cli.mission))) {
            std::fprintf(stderr, "ofs: no mission %s (ofs-cli missions lists them)\n",
                         qPrintable(parser.value(cli.mission)));
            return 3;
        }
        // A program given is the one flown against the mission; else its starter.
        if (first)
            window.editors()->setCurrentWidget(first);
        else
            first = window.missions()->missionEditor();
    }
    if (!first && screenshotMode) window.editors()->newFile();
    if (!addDebugPoints(window, first, cli)) return 3;

    if (screenshotMode) {
        const QStringList wh = parser.value(cli.size).split(QLatin1Char('x'));
        const int w = wh.value(0).toInt(), h = wh.value(1).toInt();
        window.resize(w > 0 ? w : 1280, h > 0 ? h : 800);
        window.show();
        bool ok = false;
        const double seconds = parser.value(cli.runFor).toDouble(&ok);
        if (!ok || seconds < 0) {
            std::fprintf(stderr, "ofs: --run-for needs a number of seconds\n");
            return 3;
        }
        for (const QString& name :
             parser.value(cli.raise).split(QLatin1Char(','), Qt::SkipEmptyParts))
            for (QDockWidget* dock : window.docks())
                if (dock->objectName().startsWith(name.trimmed(), Qt::CaseInsensitive)) {
                    dock->show();
                    dock->raise();
                }
        // A name may also be a tab inside a dock ("telemetry block" in Memory).
        for (const QString& name :
             parser.value(cli.raise).split(QLatin1Char(','), Qt::SkipEmptyParts))
            for (QTabWidget* tabs : window.findChildren<QTabWidget*>())
                for (int i = 0; i < tabs->count(); ++i)
                    if (tabs->tabText(i).compare(name.trimmed(), Qt::CaseInsensitive) == 0)
                        tabs->setCurrentIndex(i);
        const QStringList series =
            parser.value(cli.plots).split(QLatin1Char(','), Qt::SkipEmptyParts);
        for (int i = 0; i < series.size() && i < 2; ++i) {
            const auto s = PlotSeries::seriesFromKey(series[i]);
            if (!s) {
                std::fprintf(stderr, "ofs: unknown series %s\n", qPrintable(series[i]));
                return 3;
            }
            if (i == 0)
                window.plotsDock()->setSeries(*s);
            else
                window.plotsDock()->setSecondSeries(*s);
        }
        const auto mode = cameraModeFromName(parser.value(cli.camera));
        if (!mode) {
            std::fprintf(stderr, "ofs: --camera takes chase, free, map or moon\n");
            return 3;
        }
        std::optional<double> jumpTo;
        if (parser.isSet(cli.jumpTo)) {
            jumpTo = parser.value(cli.jumpTo).toDouble(&ok);
            if (!ok || *jumpTo < 0) {
                std::fprintf(stderr, "ofs: --jump-to needs a number of seconds\n");
                return 3;
            }
        }
        const int steps = parser.value(cli.steps).toInt(&ok);
        if (!ok || steps < 0) {
            std::fprintf(stderr, "ofs: --steps needs a number of instructions\n");
            return 3;
        }
        const int lineSteps = parser.value(cli.lineSteps).toInt(&ok);
        if (!ok || lineSteps < 0) {
            std::fprintf(stderr, "ofs: --line-steps needs a number of lines\n");
            return 3;
        }
        return screenshot(window, parser.value(cli.shot), seconds, first, *mode, jumpTo, steps,
                          lineSteps);
    }
    window.show();
    window.offerRecovery();
    if (window.editors()->count() == 0) window.editors()->newFile();
    return app.exec();
}
