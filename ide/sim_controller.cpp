#include "ide/sim_controller.h"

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
void SimController::runTo(std::uint32_t address) {
    post([w = worker_, address] { w->runTo(address); });
}
void SimController::setBreakpointConditions(const QHash<quint32, BreakpointCondition>& conditions) {
    post([w = worker_, conditions] { w->setBreakpointConditions(conditions); });
}
void SimController::setWatchpoints(const QList<vm::WatchRange>& ranges) {
    post([w = worker_, ranges] { w->setWatchpoints(ranges); });
}
void SimController::manualCommand(std::uint32_t code, double value) {
    post([w = worker_, code, value] { w->manualCommand(code, value); });
}
void SimController::runUntil(double t_s) {
    post([w = worker_, t_s] { w->runUntil(t_s); });
}

} // namespace ofs::ide
