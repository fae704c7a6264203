// The UI thread's handle on the simulation thread: it owns the QThread and the SimWorker,
// forwards commands to it as queued calls and hands out the latest snapshot. Nothing here
// blocks on the simulation.
#pragma once

#include "ide/sim/sim_snapshot.h"
#include "ide/sim/sim_worker.h"

#include <QObject>
#include <QThread>

namespace ofs::ide {

class SimController : public QObject {
    Q_OBJECT
public:
    explicit SimController(SimWorker::BackendFactory factory, QObject* parent = nullptr);
    ~SimController() override;

    void load(std::shared_ptr<const vm::Program> program, const QList<quint32>& breakpoints);
    void run();
    void pause();
    void stepInstruction();
    void stepTick();
    void stop();
    void setWarp(double warp);
    void setBreakpoints(const QList<quint32>& addresses);
    void setBreakpointConditions(const QHash<quint32, BreakpointCondition>& conditions);
    void setWatchpoints(const QList<vm::WatchRange>& ranges);
    void setMemoryWatchpoints(const QList<MemoryWatchpoint>& watches);
    void setFlightWatchpoints(const QList<FlightWatchpoint>& watches);
    void manualCommand(std::uint32_t code, double value);
    void runUntil(double t_s);
    void runTo(std::uint32_t address);
    void stepOver();
    void stepLine();
    void stepOut();
    void stepIntoLine(const QList<quint32>& candidates);
    void stepOutLine(const QList<quint32>& candidates);
    void stepBackLine(const QList<quint32>& candidates);
    void setBackendFactory(SimWorker::BackendFactory factory);
    // Time travel (see SimWorker).
    void jumpToTime(double t_s);
    void stepBackInstruction();
    void stepBackTick();
    void reverseContinue();
    void reflyFrom(std::shared_ptr<const vm::Program> program, const QList<quint32>& breakpoints);
    void saveRecording(const QString& path, const QString& programFile);
    void loadRecording(const QString& path, std::shared_ptr<const vm::Program> program,
                       const QList<quint32>& breakpoints);
    void setGhostSpan(double seconds);

    const SimSnapshot& latest() const { return latest_; }

signals:
    void snapshot(const ofs::ide::SimSnapshot& snapshot);
    void notice(const QString& text);
    void view(const ofs::ide::FlightViewState& view);
    // Saving or opening a flight replays it on the simulation thread and can take seconds on a
    // long flight: these say when that starts (with what to show) and when it is over.
    void fileWorkStarted(const QString& what);
    void fileWorkFinished();

private:
    template <typename F>
    void post(F&& f) {
        QMetaObject::invokeMethod(worker_, std::forward<F>(f), Qt::QueuedConnection);
    }

    QThread thread_;
    SimWorker* worker_;
    SimSnapshot latest_;
};

} // namespace ofs::ide
