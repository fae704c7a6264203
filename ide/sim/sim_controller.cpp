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

void SimController::load(std::shared_ptr<const vm::Program> program,
                         const QList<quint32>& breakpoints) {
    post([w = worker_, program, breakpoints] { w->load(program, breakpoints); });
}
void SimController::run() {
    post([w = worker_] { w->run(); });
}
void SimController::pause() {
    post([w = worker_] { w->pause(); });
}
void SimController::stepInstruction() {
    post([w = worker_] { w->stepInstruction(); });
}
void SimController::stepTick() {
    post([w = worker_] { w->stepTick(); });
}
void SimController::jumpToTime(double t_s) {
    post([w = worker_, t_s] { w->jumpToTime(t_s); });
}
void SimController::stepBackInstruction() {
    post([w = worker_] { w->stepBackInstruction(); });
}
void SimController::stepBackTick() {
    post([w = worker_] { w->stepBackTick(); });
}
void SimController::reverseContinue() {
    post([w = worker_] { w->reverseContinue(); });
}
void SimController::reflyFrom(std::shared_ptr<const vm::Program> program,
                              const QList<quint32>& breakpoints) {
    post([w = worker_, program = std::move(program), breakpoints] {
        w->reflyFrom(program, breakpoints);
    });
}
void SimController::saveRecording(const QString& path, const QString& programFile) {
    emit fileWorkStarted(tr("Saving the flight…"));
    post([w = worker_, path, programFile] { w->saveRecording(path, programFile); });
}
void SimController::loadRecording(const QString& path, std::shared_ptr<const vm::Program> program,
                                  const QList<quint32>& breakpoints) {
    emit fileWorkStarted(tr("Opening the flight…"));
    post([w = worker_, path, program = std::move(program), breakpoints] {
        w->loadRecording(path, program, breakpoints);
    });
}
void SimController::stop() {
    post([w = worker_] { w->stop(); });
}
void SimController::setWarp(double warp) {
    post([w = worker_, warp] { w->setWarp(warp); });
}
void SimController::setBreakpoints(const QList<quint32>& addresses) {
    post([w = worker_, addresses] { w->setBreakpoints(addresses); });
}
void SimController::setBackendFactory(SimWorker::BackendFactory factory) {
    post([w = worker_, factory = std::move(factory)] { w->setBackendFactory(factory); });
}
void SimController::setGhostSpan(double seconds) {
    post([w = worker_, seconds] { w->setGhostSpan(seconds); });
}
void SimController::stepLine() {
    post([w = worker_] { w->stepLine(); });
}
void SimController::stepOver() {
    post([w = worker_] { w->stepOver(); });
}

void SimController::stepIntoLine(const QList<quint32>& candidates) {
    post([w = worker_, candidates] { w->stepIntoLine(candidates); });
}

void SimController::stepOutLine(const QList<quint32>& candidates) {
    post([w = worker_, candidates] { w->stepOutLine(candidates); });
}

void SimController::stepBackLine(const QList<quint32>& candidates) {
    post([w = worker_, candidates] { w->stepBackLine(candidates); });
}

void SimController::stepOut() {
    post([w = worker_] { w->stepOut(); });
}

void SimController::runTo(std::uint32_t address) {
    post([w = worker_, address] { w->runTo(address); });
}
void SimController::setBreakpointConditions(const QHash<quint32, BreakpointCondition>& conditions) {
    post([w = worker_, conditions] { w->setBreakpointConditions(conditions); });
}
void SimController::setWatchpoints(const QList<vm::WatchRange>& ranges) {
    post([w = worker_, ranges] { w->setWatchpoints(ranges); });
}
void SimController::setMemoryWatchpoints(const QList<MemoryWatchpoint>& watches) {
    post([w = worker_, watches] { w->setMemoryWatchpoints(watches); });
}
void SimController::setFlightWatchpoints(const QList<FlightWatchpoint>& watches) {
    post([w = worker_, watches] { w->setFlightWatchpoints(watches); });
}
void SimController::manualCommand(std::uint32_t code, double value) {
    post([w = worker_, code, value] { w->manualCommand(code, value); });
}
void SimController::runUntil(double t_s) {
    post([w = worker_, t_s] { w->runUntil(t_s); });
}

} // namespace ofs::ide
