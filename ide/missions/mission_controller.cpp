// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/missions/mission_controller.h"

#include "ide/debugger/debug_session.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/missions/mission_catalog.h"
#include "ide/missions/mission_result_dialog.h"
#include "ide/missions/missions_window.h"
#include "ide/missions/objectives_dock.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_controller.h"

#include "engine/physics/units.h"

#include <QAction>
#include <QTreeWidget>
#include <QWidget>

namespace ofs::ide {

MissionController::MissionController(SimController* sim, DebugSession* session, EditorTabs* editors,
                                     TimeTravelControls* timeTravel, QWidget* window)
    : QObject(window), sim_(sim), session_(session), editors_(editors), timeTravel_(timeTravel),
      window_parent_(window), catalog_(std::make_unique<MissionCatalog>()),
      missionsAction_(new QAction(tr("&Missions…"), this)),
      leaveAction_(new QAction(tr("&Leave Mission"), this)), dock_(new ObjectivesDock(window)) {
    leaveAction_->setObjectName(QStringLiteral("leaveMissionAction"));
    leaveAction_->setToolTip(tr("Fly on in the mission's world without the mission"));
    leaveAction_->setEnabled(false);
    connect(leaveAction_, &QAction::triggered, this, &MissionController::leave);
    connect(dock_, &ObjectivesDock::leaveRequested, this, &MissionController::leave);
    missionsAction_->setObjectName(QStringLiteral("missionsAction"));
    missionsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    missionsAction_->setToolTip(
        tr("The missions: briefings, hints, your done marks; Start flies one (Ctrl+Shift+M)"));
    connect(missionsAction_, &QAction::triggered, this, [this] {
        const Mission* flying = latest_.mission.get();
        showMissionsWindow(flying ? QString::fromStdString(flying->id) : QString());
    });
    connect(session_, &DebugSession::snapshotApplied, this, &MissionController::onSnapshot);
    connect(dock_, &ObjectivesDock::stepBackRequested, this,
            &MissionController::stepBackBeforeFailure);
    connect(dock_, &ObjectivesDock::reflyRequested, this, &MissionController::reflyBeforeFailure);
    connect(dock_, &ObjectivesDock::briefingRequested, missionsAction_, &QAction::trigger);
}

MissionController::~MissionController() = default;

MissionResultDialog* MissionController::resultDialog() const {
    return result_.data();
}

CodeEditor* MissionController::missionEditor() const {
    return editor_.data();
}

QList<QDockWidget*> MissionController::docks() const {
    return {dock_};
}

void MissionController::showMissionsWindow(const QString& id) {
    if (!window_) {
        window_ = new MissionsWindow(catalog_.get(), window_parent_);
        connect(window_, &MissionsWindow::startRequested, this, &MissionController::start);
    }
    window_->refreshProgress();
    if (!id.isEmpty()) window_->select(id);
    window_->show();
    window_->raise();
    window_->activateWindow();
    window_->ladder()->setFocus();
}

bool MissionController::start(const QString& id) {
    const std::shared_ptr<const Mission> mission = catalog_->find(id);
    if (!mission) {
        emit message(tr("Mission %1 cannot be loaded").arg(id));
        return false;
    }
    QString error;
    const QString starter = catalog_->starterText(*mission, &error);
    if (!error.isEmpty()) {
        emit message(error);
        return false;
    }
    // The flight first: the program loaded below goes into the mission's scenario.
    sim_->post(&SimWorker::setBackendFactory, [mission] { return makeMissionBackend(mission); });
    const QString source = QString::fromStdString(mission->scenarioSource);
    emit scenarioChosen(mission->scenario.computerOnly ? QString() : source);
    // Starting the same mission again reuses its tab while it holds nothing of the student's.
    const QString name = id + QStringLiteral(".asm");
    CodeEditor* editor = editor_ && !editor_->isModified() && editor_->displayName() == name
                             ? editor_.data()
                             : editors_->newFile(name);
    editors_->setCurrentWidget(editor);
    editor->setText(starter);
    editor->setModified(false);
    editor_ = editor;
    session_->start(editor);
    if (window_) window_->hide();
    window_parent_->activateWindow(); // the keys (F5) go to the flight next
    dock_->show();
    dock_->raise();
    emit started(editor);
    emit message(tr("Mission %1: the starter is in the tab %2; F5 flies it against the mission")
                     .arg(QString::fromStdString(mission->title), editor->displayName()));
    return true;
}

void MissionController::leave() {
    const std::shared_ptr<const Mission> flying = latest_.mission;
    if (!flying) return;
    // The same world, the same program; only the judging goes (and the flight starts again,
    // as choosing a scenario does).
    const QString source =
        flying->scenario.computerOnly ? QString() : QString::fromStdString(flying->scenarioSource);
    sim_->post(&SimWorker::setBackendFactory, [scenario = flying->scenario, source] {
        return makeScenarioBackend(scenario, source);
    });
    emit scenarioChosen(source);
    leaveAction_->setEnabled(false);
    dock_->hide();
    emit message(tr("Left mission %1: the flight goes on in its world, nothing judged")
                     .arg(QString::fromStdString(flying->title)));
}

void MissionController::onSnapshot(const SimSnapshot& s) {
    latest_ = s;
    dock_->setSnapshot(s);
    leaveAction_->setEnabled(s.mission != nullptr);
    if (!s.mission) return;
    const MissionStatus status = s.missionProgress.status;
    // The next snapshot answers the step back (the flight stands still, nothing else
    // publishes): landed before the failure, or not moved at all; a later jump never re-flies.
    if (reflyPending_) {
        reflyPending_ = false;
        if (s.pauseReason == PauseReason::Travelled && status == MissionStatus::Flying) refly();
    }
    if (s.pauseReason != PauseReason::Mission || s.serial == decidedSerial_) return;
    decidedSerial_ = s.serial;
    dock_->show();
    dock_->raise();
    if (status == MissionStatus::Passed) passed(s);
    if (status == MissionStatus::Failed)
        emit message(
            tr("Mission failed: %1")
                .arg(QString::fromStdString(missionReason(*s.mission, s.missionProgress))));
}

void MissionController::passed(const SimSnapshot& s) {
    const Mission& mission = *s.mission;
    const vm::Program* program = session_->program();
    const std::size_t bytes = program ? program->image.size() : 0;
    std::vector<std::optional<double>> scores;
    for (const MissionScore& score : mission.scores)
        scores.push_back(scoreValue(score, s.missionProgress, bytes));
    const auto all = MissionCatalog::progress();
    const auto found = all.find(mission.id);
    const std::optional<MissionRecord> before =
        found == all.end() ? std::nullopt : std::optional<MissionRecord>(found->second);
    if (!MissionCatalog::recordPass(mission, scores))
        emit message(
            tr("Cannot write %1: the pass is not kept").arg(MissionCatalog::progressFilePath()));
    if (window_) window_->refreshProgress();
    if (result_) result_->deleteLater();
    const QString next = catalog_->nextId(QString::fromStdString(mission.id));
    result_ = new MissionResultDialog(mission, s.missionProgress, scores, before, !next.isEmpty(),
                                      window_parent_);
    result_->setAttribute(Qt::WA_DeleteOnClose);
    connect(result_, &MissionResultDialog::nextRequested, this,
            [this, next] { showMissionsWindow(next); });
    result_->show();
}

void MissionController::stepBackBeforeFailure() {
    const MissionProgress& p = latest_.missionProgress;
    if (!latest_.mission || p.status != MissionStatus::Failed || p.decidedTick == 0) return;
    // The tick before the deciding one: every objective as it was, the failure not yet.
    session_->jumpToTime(static_cast<double>(p.decidedTick - 1) * kTickSeconds);
}

void MissionController::reflyBeforeFailure() {
    if (latest_.missionProgress.status != MissionStatus::Failed) {
        refly();
        return;
    }
    reflyPending_ = true;
    stepBackBeforeFailure();
}

void MissionController::refly() {
    if (editor_) editors_->setCurrentWidget(editor_);
    // What Re-fly from Here does, on the mission's tab (the action itself may not be enabled
    // yet: the snapshot that landed reaches the window's actions after this).
    session_->reflyFromHere(editor_ ? editor_.data() : editors_->currentEditor());
}

} // namespace ofs::ide
