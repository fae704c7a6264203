// How fast the IDE answers while the simulation runs flat out: the time from Pause on the UI
// thread to the paused snapshot arriving back, with a program stuck in a tight loop at ×1000
// warp (the IDE issue: input handled within 50 ms). Real flight backend.
//
// What breakpoints and watchpoints cost the simulation thread's loop (issue 6: conditions
// evaluated without slowing unconditional running more than 10 %): ticks flown unpaced by a
// SimWorker with nothing to check, with three flight watchpoints, and with a conditional
// breakpoint that never holds on the hot loop.
#include "ide/debugger/breakpoint_condition.h"
#include "ide/panels/plots/plot_series.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_controller.h"
#include "ide/sim/sim_worker.h"
#include "vm/assembler.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QThread>
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace {

using namespace ofs::ide;

// Runs the UI thread's event loop until `done` holds or two seconds pass.
template <typename Predicate>
bool spinUntil(Predicate done) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < 2000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    return done();
}

void BM_PauseLatencyAtWarp1000(benchmark::State& state) {
    SimController controller([] { return makeFlightBackend(QStringLiteral("earth")); });
    auto program = std::make_shared<ofs::vm::Program>(ofs::vm::assemble("loop: jmp loop\n"));
    controller.load(program, {});
    controller.setWarp(1000);
    for (auto _ : state) {
        controller.run();
        spinUntil([&] { return controller.latest().runState == RunState::Running; });
        // Let it run a while, as a user would before pressing Pause.
        QElapsedTimer warm;
        warm.start();
        while (warm.elapsed() < 200)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        const auto start = std::chrono::steady_clock::now();
        controller.pause();
        if (!spinUntil([&] { return controller.latest().runState == RunState::Paused; }))
            state.SkipWithError("the simulation did not pause within 2 s");
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        state.SetIterationTime(elapsed.count());
    }
}
BENCHMARK(BM_PauseLatencyAtWarp1000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

// One refresh of the Plots dock (new data handed to QCustomPlot and a full replot) with an
// hour of 10 Hz samples, 36,000 points, two series: what the live plot pays at 10 Hz.
void BM_PlotRefresh36kPoints(benchmark::State& state) {
    PlotSeries history;
    std::vector<FlightSample> samples(36'000);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double t = 0.1 * static_cast<double>(i);
        samples[i] = {t, 400 + 10 * std::sin(t / 900), 7.67 + 0.01 * std::cos(t / 900), 1, 0, 0, 0};
    }
    history.append(samples);
    PlotsDock dock(&history);
    dock.resize(900, 500);
    dock.setSecondSeries(PlotSeries::Series::Speed);
    dock.show();
    for (auto _ : state) {
        dock.refresh();
        QCoreApplication::processEvents(); // the queued replot
    }
}
BENCHMARK(BM_PlotRefresh36kPoints)->Unit(benchmark::kMillisecond);

// A VM that computes every one of its 400 instructions a tick, looping over five of them: a
// breakpoint on the loop is reached 80 times a tick.
constexpr const char* kHotLoop = R"(
        set r0, TM_ALTITUDE
        fset f2, 1.000001
loop:   fld f0, r0          ; address 16
        fmul f0, f2
        fadd f3, f0
        fsub f3, f2
        jmp loop
)";
constexpr std::uint32_t kHotLoopAddress = 16;
// A program waiting on telemetry, the way flight programs do, doing its work once a tick: a
// breakpoint on that work is reached once a tick.
constexpr const char* kPolling = R"(
        set r0, TM_TIMESTAMP
        fld f1, r0
wait:   fld f0, r0
        fcmp f0, f1
        jz wait             ; until the next tick's telemetry
        fmov f1, f0         ; address 20
        jmp wait
)";
constexpr std::uint32_t kPollingWorkAddress = 20;
constexpr double kFlown_s = 20.0; // 5,000 ticks

enum class Checks { None, ThreeFlightWatchpoints, ConditionalBreakpoint };

void workerTicks(benchmark::State& state, const char* source, std::uint32_t breakAt,
                 Checks checks) {
    SimWorker worker([] { return makeFlightBackend(QStringLiteral("leo-400")); });
    SimSnapshot latest;
    QObject::connect(&worker, &SimWorker::snapshotReady,
                     [&latest](const SimSnapshot& s) { latest = s; });
    const auto program = std::make_shared<ofs::vm::Program>(ofs::vm::assemble(source));
    QList<quint32> breakpoints;
    if (checks == Checks::ConditionalBreakpoint) {
        // Never true, so the run goes on: what is measured is asking.
        breakpoints = {breakAt};
        worker.setBreakpointConditions(
            {{breakAt, *parseBreakpointCondition(QStringLiteral("f0 < -1 && r0 == 0"))}});
    }
    if (checks == Checks::ThreeFlightWatchpoints) {
        QList<FlightWatchpoint> watches;
        int id = 0;
        for (const char* text : {"altitude < 100 && vspeed < 0", "event impact", "cmd 99"})
            watches.append({++id, *ofs::parseFlightWatch(text)});
        worker.setFlightWatchpoints(watches);
    }
    worker.load(program, breakpoints);
    std::uint64_t ticks = 0, instructions = 0;
    for (auto _ : state) {
        worker.stop(); // back to t = 0
        worker.runUntil(kFlown_s);
        while (latest.runState != RunState::Paused || latest.pauseReason == PauseReason::None)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        if (latest.pauseReason != PauseReason::TimeReached)
            state.SkipWithError("something other than the time stopped the run");
        ticks += latest.ticks;
        instructions += latest.instructions;
    }
    state.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
    state.counters["instructions/tick"] =
        static_cast<double>(instructions) / static_cast<double>(ticks);
}

void BM_WorkerTicks_HotLoop_NoChecks(benchmark::State& state) {
    workerTicks(state, kHotLoop, kHotLoopAddress, Checks::None);
}
void BM_WorkerTicks_HotLoop_ThreeFlightWatchpoints(benchmark::State& state) {
    workerTicks(state, kHotLoop, kHotLoopAddress, Checks::ThreeFlightWatchpoints);
}
void BM_WorkerTicks_HotLoop_ConditionalBreakpoint(benchmark::State& state) {
    workerTicks(state, kHotLoop, kHotLoopAddress, Checks::ConditionalBreakpoint);
}
void BM_WorkerTicks_Polling_NoChecks(benchmark::State& state) {
    workerTicks(state, kPolling, kPollingWorkAddress, Checks::None);
}
void BM_WorkerTicks_Polling_ConditionalBreakpoint(benchmark::State& state) {
    workerTicks(state, kPolling, kPollingWorkAddress, Checks::ConditionalBreakpoint);
}
BENCHMARK(BM_WorkerTicks_HotLoop_NoChecks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorkerTicks_HotLoop_ThreeFlightWatchpoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorkerTicks_HotLoop_ConditionalBreakpoint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorkerTicks_Polling_NoChecks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorkerTicks_Polling_ConditionalBreakpoint)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
    // Widgets without a display: the offscreen platform renders in software as on screen.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
