// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/time_travel_controls.h"

#include "pl0/compiler.h"

#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/icons.h"
#include "ide/sim/sim_worker.h"

#include "engine/io/recording.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QWidget>

#include <cmath>

namespace ofs::ide {

namespace {

QString clock(double t_s) {
    const auto total = static_cast<long long>(std::floor(t_s));
    return QStringLiteral("%1:%2:%3")
        .arg(total / 3600)
        .arg(total / 60 % 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

TimelineSlider::TimelineSlider(QObject* parent)
    : QObject(parent), widget_(new QWidget), slider_(new QSlider(Qt::Horizontal)),
      label_(new QLabel) {
    widget_->setObjectName(QStringLiteral("timelineSlider"));
    auto* layout = new QHBoxLayout(widget_);
    layout->setContentsMargins(4, 0, 4, 0);
    layout->addWidget(new QLabel(tr("Time")));
    layout->addWidget(slider_, 1);
    layout->addWidget(label_);
    slider_->setMinimumWidth(160);
    slider_->setRange(0, 0);
    slider_->setToolTip(tr("The flight from the launch to the furthest moment known: drag to "
                           "travel in time (the whole flight goes back with it)"));
    label_->setText(clock(0) + QStringLiteral(" / ") + clock(0));
    throttle_.setSingleShot(true);
    throttle_.setInterval(kThrottleMs);
    connect(&throttle_, &QTimer::timeout, this, &TimelineSlider::flush);
    // Only the user's moves jump (sliderMoved while dragging, actionTriggered for clicks and
    // keys), never the updates that follow the flight.
    connect(slider_, &QSlider::sliderMoved, this, &TimelineSlider::moved);
    connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
        if (action != QAbstractSlider::SliderMove) moved(slider_->sliderPosition());
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] {
        pending_ = slider_->value();
        flush();
    });
    widget_->setEnabled(false);
}

void TimelineSlider::moved(int value) {
    pending_ = value;
    if (!throttle_.isActive()) {
        flush();
        throttle_.start(); // the next move waits for it
    }
}

void TimelineSlider::flush() {
    if (pending_ < 0) return;
    emit jumpRequested(static_cast<double>(pending_) / kStepsPerSecond);
    pending_ = -1;
}

void TimelineSlider::setSnapshot(const SimSnapshot& s) {
    widget_->setEnabled(s.canTravel && s.runState != RunState::NoProgram);
    label_->setText(clock(s.t_s) + QStringLiteral(" / ") + clock(s.knownEnd_s));
    if (slider_->isSliderDown() || throttle_.isActive()) return; // the user has it
    const QSignalBlocker quiet(slider_);
    slider_->setRange(0, static_cast<int>(std::ceil(s.knownEnd_s * kStepsPerSecond)));
    slider_->setValue(static_cast<int>(std::lround(s.t_s * kStepsPerSecond)));
}

TimeTravelControls::TimeTravelControls(DebugSession* session, EditorTabs* editors, QWidget* window)
    : QObject(window), session_(session), editors_(editors), window_(window),
      stepBack_(new QAction(tr("Step &Back"), this)),
      stepBackTick_(new QAction(tr("Step Back T&ick"), this)),
      reverseContinue_(new QAction(tr("Reverse &Continue"), this)),
      refly_(new QAction(tr("Re-&fly from Here"), this)),
      saveFlight_(new QAction(tr("Save &Flight…"), this)),
      openFlight_(new QAction(tr("Open F&light…"), this)), timeline_(new TimelineSlider(this)) {
    stepBack_->setIcon(debugIcon(DebugIcon::StepBack));
    reverseContinue_->setIcon(debugIcon(DebugIcon::ReverseContinue));
    stepBack_->setObjectName(QStringLiteral("stepBackAction"));
    stepBack_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F11));
    stepBack_->setToolTip(tr("Undo one instruction; the rocket goes back with it (Shift+F11)"));
    stepBackTick_->setObjectName(QStringLiteral("stepBackTickAction"));
    stepBackTick_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F10));
    stepBackTick_->setToolTip(tr("Go back one 4 ms tick (Shift+F10)"));
    reverseContinue_->setObjectName(QStringLiteral("reverseContinueAction"));
    reverseContinue_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F5));
    reverseContinue_->setToolTip(
        tr("Run backwards to the previous breakpoint hit (Ctrl+Shift+F5)"));
    refly_->setObjectName(QStringLiteral("reflyAction"));
    refly_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    refly_->setToolTip(tr("Fly on from this moment with the program as the editor has it now: "
                          "the computer restarts, the rocket keeps its state (Ctrl+Shift+R)"));
    connect(stepBack_, &QAction::triggered, session_, &DebugSession::stepBackInstruction);
    connect(stepBackTick_, &QAction::triggered, session_, &DebugSession::stepBackTick);
    connect(reverseContinue_, &QAction::triggered, session_, &DebugSession::reverseContinue);
    connect(refly_, &QAction::triggered, this,
            [this] { session_->reflyFromHere(editors_->currentEditor()); });
    saveFlight_->setObjectName(QStringLiteral("saveFlightAction"));
    saveFlight_->setToolTip(tr("Save the flight (program, scenario, manual inputs) as a "
                               "recording that replays exactly"));
    openFlight_->setObjectName(QStringLiteral("openFlightAction"));
    openFlight_->setToolTip(tr("Open a recorded flight: it replays, with time travel"));
    connect(saveFlight_, &QAction::triggered, this, [this] {
        QString path = QFileDialog::getSaveFileName(window_, tr("Save flight"),
                                                    QStringLiteral("flight.ofsflight"),
                                                    tr("Recorded flights (*.ofsflight)"));
        if (path.isEmpty()) return;
        if (!path.endsWith(QStringLiteral(".ofsflight"))) path += QStringLiteral(".ofsflight");
        saveFlight(path);
    });
    connect(openFlight_, &QAction::triggered, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(window_, tr("Open flight"), QString(),
                                         tr("Recorded flights (*.ofsflight);;All files (*)"));
        if (!path.isEmpty()) openFlight(path);
    });
    connect(timeline_, &TimelineSlider::jumpRequested, session_, &DebugSession::jumpToTime);
    setSnapshot(SimSnapshot{});
}

void TimeTravelControls::saveFlight(const QString& path) {
    session_->saveFlight(path);
}

bool TimeTravelControls::openFlight(const QString& path) {
    // Read here for the programs' text (the editors show it); the worker flies it. A re-flown
    // recording holds a program per branch: each gets its tab, named after the recording and
    // the moment it took over, as the file has it (not modified). The flight opens at T+0,
    // where the first one runs.
    try {
        const Recording recording = readRecording(path.toStdString());
        const QString base = QFileInfo(path).completeBaseName();
        const std::size_t count = recording.programs.size();
        CodeEditor* first = nullptr;
        for (std::size_t i = 0; i < count; ++i) {
            const RecordedProgram& program = recording.programs[i];
            const double from_s = static_cast<double>(program.fromTick) * SimWorker::kTick_s;
            const QString name =
                count == 1 ? base
                           : tr("%1 v%2 (from T+%3 s)").arg(base).arg(i + 1).arg(from_s, 0, 'f', 3);
            CodeEditor* editor = editors_->newFile(name);
            // The recorded file's name says its language: a .pl0 program's tab compiles it so.
            editor->setPl0(pl0::isPl0File(program.file));
            editor->setText(QString::fromStdString(program.text));
            editor->setModified(false);
            if (!first) first = editor;
        }
        if (!first) return false;
        editors_->setCurrentWidget(first);
        return session_->openFlight(first, path);
    } catch (const std::exception& e) {
        emit session_->message(QString::fromStdString(e.what()));
        return false;
    }
}

void TimeTravelControls::setSnapshot(const SimSnapshot& s) {
    const bool travel =
        s.canTravel && s.runState != RunState::NoProgram && s.runState != RunState::Running;
    const bool back = travel && (s.ticks > 0 || s.instructions > 0);
    stepBack_->setEnabled(back);
    stepBackTick_->setEnabled(back);
    reverseContinue_->setEnabled(back);
    // Re-fly needs a flight to fly on from: a rocket, and a tick flown.
    refly_->setEnabled(travel && s.hasRocket && s.ticks > 0 && s.runState != RunState::Finished);
    // A recording replays a scenario with a rocket; the VM alone has nothing to record.
    saveFlight_->setEnabled(s.canTravel && s.hasRocket && s.runState != RunState::NoProgram);
    timeline_->setSnapshot(s);
}

} // namespace ofs::ide
