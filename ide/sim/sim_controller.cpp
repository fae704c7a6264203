// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/sim/sim_controller.h"

namespace ofs::ide {

SimController::SimController(SimWorker::BackendFactory factory, QObject* parent)
    : QObject(parent), worker_(new SimWorker(std::move(factory))) {
    qRegisterMetaType<ofs::ide::SimSnapshot>();
    qRegisterMetaType<ofs::ide::FlightViewState>();
    thread_.setObjectName(QStringLiteral("simulation"));
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &SimWorker::snapshotReady, this, [this](const SimSnapshot& s) {
        // Snapshots can arrive after a newer load was requested; the serial keeps order.
        if (s.serial <= latest_.serial && latest_.serial != 0) return;
        latest_ = s;
        emit snapshot(latest_);
    });
    connect(worker_, &SimWorker::notice, this, &SimController::notice);
    connect(worker_, &SimWorker::fileWorkFinished, this, &SimController::fileWorkFinished);
    connect(worker_, &SimWorker::viewReady, this, &SimController::view);
    thread_.start();
}

SimController::~SimController() {
    thread_.quit();
    thread_.wait();
}

void SimController::saveRecording(const QString& path, const QString& programFile) {
    emit fileWorkStarted(tr("Saving the flight…"));
    post(&SimWorker::saveRecording, path, programFile);
}

void SimController::loadRecording(const QString& path, std::shared_ptr<const vm::Program> program,
                                  const QList<quint32>& breakpoints) {
    emit fileWorkStarted(tr("Opening the flight…"));
    post(&SimWorker::loadRecording, path, std::move(program), breakpoints);
}

} // namespace ofs::ide
