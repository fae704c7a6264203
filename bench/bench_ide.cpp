// How fast the IDE answers while the simulation runs flat out: the time from Pause on the UI
// thread to the paused snapshot arriving back, with a program stuck in a tight loop at ×1000
// warp (SPEC §8 / the IDE issue: input handled within 50 ms). Real flight backend.
#include "ide/flight_history.h"
#include "ide/plots_dock.h"
#include "ide/sim_backend.h"
#include "ide/sim_controller.h"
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
    FlightHistory history;
    std::vector<FlightSample> samples(36'000);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double t = 0.1 * static_cast<double>(i);
        samples[i] = {t, 400 + 10 * std::sin(t / 900), 7.67 + 0.01 * std::cos(t / 900), 1, 0, 0, 0};
    }
    history.append(samples);
    PlotsDock dock(&history);
    dock.resize(900, 500);
    dock.setSecondSeries(FlightHistory::Series::Speed);
    dock.show();
    for (auto _ : state) {
        dock.refresh();
        QCoreApplication::processEvents(); // the queued replot
    }
}
BENCHMARK(BM_PlotRefresh36kPoints)->Unit(benchmark::kMillisecond);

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
