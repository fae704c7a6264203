// SPDX-License-Identifier: GPL-3.0-or-later
// What the window tells about the flight: one time in the status bar and the Telemetry dock,
// the warp achieved when the host cannot keep up, plots drawn at the screen's resolution
// (exactly), another flight overlaid for comparison, and the events named at impact and orbit.
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/plots/plot_decimation.h"
#include "ide/panels/plots/plot_series.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/panels/telemetry/telemetry_model.h"
#include "ide/view3d/flight_scene.h"
#include "ide/view3d/flight_view.h"
#include "tests/ide/ide_test_support.h"

#include <QApplication>
#include <QComboBox>
#include <QMenu>
#include <QTimer>
#include <QToolButton>
#include <QtTest>
#include <qcustomplot.h>

#include <cmath>
#include <random>

using namespace ofs::ide;

namespace {

// A series with sharp features: noise, a spike and a step, so that decimation that loses a
// sample's extreme shows.
std::vector<FlightSample> jaggedFlight(int n, double t0 = 0.0) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> noise(-1.0, 1.0);
    std::vector<FlightSample> samples(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        FlightSample& s = samples[static_cast<std::size_t>(i)];
        s.t_s = t0 + 0.1 * i;
        s.altitude_km = 200 + 30 * std::sin(i * 1e-4) + noise(rng) + (i == n / 3 ? 500 : 0);
        s.speed_kmps = i < n / 2 ? 7.0 : 7.5;
    }
    return samples;
}

// Clicks `button` (a menu button) and then the menu's entry `name`, as a user would.
void chooseFromMenu(QToolButton* button, const QString& objectName) {
    QTimer::singleShot(200, [objectName] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        QVERIFY(menu);
        for (QAction* a : menu->actions())
            if (a->objectName() == objectName) {
                QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
                return;
            }
        QFAIL("no such menu entry");
    });
    QTest::mouseClick(button, Qt::LeftButton);
}

} // namespace

class TestFlightFeedback : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }

    // Bug: after F10 the status bar said T+1.004 and the Telemetry dock 1.000 (the memory's
    // block is written at a tick's start).
    void telemetryTimeIsTheStatusBarsAfterStepTick() {
        MainWindow w(test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("loop:   jmp loop\n"));
        TelemetryModel* telemetry = w.session()->telemetry();
        for (int step = 1; step <= 3; ++step) {
            QTest::keyClick(&w, Qt::Key_F10);
            QTRY_COMPARE(w.session()->latest().ticks, std::uint64_t(step));
            const QString time = telemetry->valueText(
                TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_TIMESTAMP));
            QCOMPARE(time, QString::number(0.004 * step, 'f', 3));
            QVERIFY2(w.statusText().contains(QStringLiteral("T+00:00:0%1").arg(time)),
                     qPrintable(w.statusText() + QStringLiteral(" / ") + time));
        }
    }

    void warpTextSaysWhatWasAchieved() {
        SimSnapshot s;
        s.warp = 1000;
        QCOMPARE(warpText(s), QStringLiteral("warp ×1000"));
        s.achievedWarp = 675.4;
        QCOMPARE(warpText(s), QStringLiteral("warp ×1000 (×675 achieved)"));
        s.achievedWarp = 980; // within 5 %: kept up
        QCOMPARE(warpText(s), QStringLiteral("warp ×1000"));
        s.warp = 0.25;
        s.achievedWarp = 0;
        QCOMPARE(warpText(s), QStringLiteral("warp ×1/4"));
    }

    void statusBarShowsTheAchievedWarpWhenTheHostCannotKeepUp() {
        // 400 million instructions a simulated second: ×1000 would need 4·10^11 a second.
        MainWindow w(test::vmWindowOptions(400'000'000));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QComboBox* warp = nullptr;
        for (QComboBox* box : w.findChildren<QComboBox*>())
            if (box->findText(QStringLiteral("×1000")) >= 0) warp = box;
        QVERIFY(warp);
        QTest::keyClick(warp, Qt::Key_End); // the last entry, ×1000
        QCOMPARE(warp->currentText(), QStringLiteral("×1000"));
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("loop:   jmp loop\n"));
        QTest::keyClick(&w, Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(w.statusText().contains(QLatin1String("achieved)")), 5000);
        const SimSnapshot& s = w.session()->latest();
        QVERIFY2(s.achievedWarp > 0 && s.achievedWarp < 100, qPrintable(w.statusText()));
        w.session()->pause();
        QTRY_COMPARE(w.session()->latest().runState, RunState::Paused);
        QVERIFY(!w.statusText().contains(QLatin1String("achieved")));
    }

    void decimationKeepsEveryPixelColumnsExtremes() {
        SeriesTable table;
        const auto samples = jaggedFlight(100'000);
        table.append(samples);
        const int pixels = 400;
        const double t0 = 1234.5, t1 = 8765.4;
        const DecimatedSeries d = table.decimated(PlotSeries::Altitude, t0, t1, pixels);
        QVERIFY2(d.keys.size() <= 4 * pixels + 8, qPrintable(QString::number(d.keys.size())));
        QVERIFY(d.keys.size() > pixels);
        QVERIFY(std::is_sorted(d.keys.begin(), d.keys.end()));
        // Every point drawn is a sample, at its own time.
        for (qsizetype i = 0; i < d.keys.size(); ++i) {
            const auto k = static_cast<std::size_t>(std::lround(d.keys[i] * 10));
            QCOMPARE(d.values[i], samples[k].altitude_km);
        }
        // In every pixel column the drawn extremes are the samples' (the brute-force ones).
        const auto column = [&](double t) {
            return std::min(pixels - 1, static_cast<int>((t - t0) / (t1 - t0) * pixels));
        };
        std::vector<double> lo(pixels, 1e300), hi(pixels, -1e300);
        for (const FlightSample& s : samples)
            if (s.t_s >= t0 && s.t_s <= t1) {
                lo[column(s.t_s)] = std::min(lo[column(s.t_s)], s.altitude_km);
                hi[column(s.t_s)] = std::max(hi[column(s.t_s)], s.altitude_km);
            }
        std::vector<double> dlo(pixels, 1e300), dhi(pixels, -1e300);
        for (qsizetype i = 0; i < d.keys.size(); ++i)
            if (d.keys[i] >= t0 && d.keys[i] <= t1) {
                const int c = column(d.keys[i]);
                dlo[c] = std::min(dlo[c], d.values[i]);
                dhi[c] = std::max(dhi[c], d.values[i]);
            }
        // A bucket never straddles more than two columns; a column's extremes come from the
        // buckets in it, so each is matched in that column or in a neighbour.
        for (int c = 0; c < pixels; ++c) {
            const auto near = [&](const std::vector<double>& v, double want) {
                for (int k = std::max(0, c - 1); k <= std::min(pixels - 1, c + 1); ++k)
                    if (v[k] == want) return true;
                return false;
            };
            QVERIFY2(near(dlo, lo[c]) && near(dhi, hi[c]), qPrintable(QString::number(c)));
        }
        // The spike and the range's ends are exact.
        QVERIFY(std::find(d.values.begin(), d.values.end(), samples[100'000 / 3].altitude_km) !=
                d.values.end());
        // Few samples: all of them.
        QCOMPARE(table.decimated(PlotSeries::Altitude, 0, 10, pixels).keys.size(), 102);
    }

    void plotsCostTheScreenNotTheFlight() {
        PlotSeries history;
        PlotsDock dock(&history);
        dock.resize(800, 400);
        dock.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dock));
        history.append(jaggedFlight(360'000)); // ten hours at 10 Hz
        dock.refresh();
        const int points = dock.plot()->graph(0)->dataCount();
        QVERIFY2(points < 4 * 800 + 8, qPrintable(QString::number(points)));
        // The axis still spans every sample's value: the spike is in view.
        QVERIFY(dock.plot()->yAxis->range().upper >= 650);
    }

    void comparesWithThePreviousRun() {
        PlotSeries history;
        PlotsDock dock(&history);
        dock.resize(800, 400);
        dock.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dock));
        history.append(jaggedFlight(3000));
        history.clear(); // a new run starts
        QVERIFY(history.previousRun());
        history.append(jaggedFlight(1000));
        chooseFromMenu(dock.compareButton(), QStringLiteral("comparePreviousRunAction"));
        QCOMPARE(dock.compareName(), QStringLiteral("previous run"));
        QVERIFY(dock.compareGraph()->dataCount() > 0);
        QVERIFY(dock.plot()->legend->visible());
        QCOMPARE(dock.plot()->legend->itemCount(), 2);
        QVERIFY(dock.compareGraph()->pen().color() != dock.plot()->graph(0)->pen().color());
        // Over this flight's time span: the previous run's longer tail is not drawn.
        QVERIFY(dock.compareGraph()->data()->at(dock.compareGraph()->dataCount() - 1)->key <=
                history.time().back() + 0.2);
        chooseFromMenu(dock.compareButton(), QStringLiteral("compareOffAction"));
        QVERIFY(dock.compareName().isEmpty());
        QVERIFY(!dock.plot()->legend->visible());
        QCOMPARE(dock.compareGraph()->dataCount(), 0);
    }

    void impactAndOrbitInsertionAreMarkedAndNamed() {
        auto options = test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(); };
        MainWindow w(options);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const auto markers = [&](FlightMarker::Kind kind) {
            int n = 0;
            for (const FlightMarker& m : w.flightView()->scene().state().markers)
                n += m.kind == kind;
            return n;
        };
        const auto eventsNaming = [&](const QString& word) {
            int n = 0;
            LogModel* events = w.session()->events();
            for (int row = 0; row < events->rowCount(); ++row)
                n += events->text(row).contains(word);
            return n;
        };
        CodeEditor* e = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/leo.asm"));
        QVERIFY(e);
        QVERIFY(w.session()->runUntil(e, 1500.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 60000);
        QTRY_COMPARE(markers(FlightMarker::OrbitInsertion), 1);
        QCOMPARE(markers(FlightMarker::Impact), 0);
        QCOMPARE(eventsNaming(QStringLiteral("orbit insertion")), 1);
        // Back before it: the marker goes (the event stays: the known flight has it).
        w.session()->jumpToTime(100.0);
        QTRY_COMPARE(markers(FlightMarker::OrbitInsertion), 0);

        CodeEditor* b = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.asm"));
        QVERIFY(b);
        QVERIFY(w.session()->runUntil(b, 3000.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().runState == RunState::Finished, 60000);
        QTRY_COMPARE(markers(FlightMarker::Impact), 1);
        QCOMPARE(markers(FlightMarker::OrbitInsertion), 0);
        QCOMPARE(eventsNaming(QStringLiteral("impact")), 1);
        QCOMPARE(eventsNaming(QStringLiteral("orbit insertion")), 0);
    }

    void comparesWithARecordingFlownAgain() {
        auto options = test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(); };
        MainWindow w(options);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        CodeEditor* e = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.asm"));
        QVERIFY(e);
        QVERIFY(w.session()->runUntil(e, 20.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 20000);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("first.ofsflight"));
        w.session()->saveFlight(path);
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(path), 20000);
        PlotsDock* dock = w.plotsDock();
        dock->raise();
        dock->setRecordingPrompt([&](QWidget*) { return path; });
        QSignalSpy ready(dock, &PlotsDock::compareReady);
        chooseFromMenu(dock->compareButton(), QStringLiteral("compareRecordingAction"));
        QVERIFY(ready.wait(30000));
        QCOMPARE(dock->compareName(), QStringLiteral("recording first"));
        QVERIFY(dock->compareGraph()->dataCount() > 100);
        // The same flight: the overlay lies on this flight's line.
        const auto* mine = dock->plot()->graph(0)->data().data();
        const auto* theirs = dock->compareGraph()->data().data();
        QCOMPARE(theirs->at(50)->value, mine->at(50)->value);
        // A file that is no recording: said, and nothing overlaid.
        dock->setRecordingPrompt([&](QWidget*) { return dir.filePath(QStringLiteral("none")); });
        chooseFromMenu(dock->compareButton(), QStringLiteral("compareRecordingAction"));
        QVERIFY(ready.wait(30000));
        QCOMPARE(dock->compareName(), QStringLiteral("recording first")); // the old one stays
    }
};

QTEST_MAIN(TestFlightFeedback)
#include "test_flight_feedback.moc"
