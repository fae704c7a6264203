// SPDX-License-Identifier: GPL-3.0-or-later
// The models behind the docks, without their views.
#include "ide/debugger/breakpoint_condition.h"
#include "ide/manual_flight.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/memory/memory_dock.h"
#include "ide/panels/memory/telemetry_block_model.h"
#include "ide/panels/plots/plot_series.h"
#include "ide/panels/registers/registers_model.h"
#include "ide/panels/telemetry/telemetry_model.h"
#include "vm/assembler.h"
#include "vm/memory_map.h"

#include <QtTest>

#include <cstring>

using namespace ofs::ide;

namespace {
QByteArray memoryWith(std::uint32_t address, double value) {
    QByteArray memory(static_cast<qsizetype>(ofs::vm::kMemorySize), '\0');
    std::memcpy(memory.data() + address, &value, sizeof value);
    return memory;
}
} // namespace

class TestIdeModels : public QObject {
    Q_OBJECT
private slots:
    void registersShowDecimalHexAndSigned() {
        RegistersModel m;
        ofs::vm::Registers r;
        r.r[3] = 0xFFFFFFFEu;
        r.f[1] = 1.5;
        r.pc = 0x12;
        m.setRegisters(r);
        const auto text = [&](int row, int col) {
            return m.data(m.index(row, col), Qt::DisplayRole).toString();
        };
        QCOMPARE(text(3, RegistersModel::ValueColumn), QStringLiteral("4294967294"));
        QCOMPARE(text(3, RegistersModel::HexColumn), QStringLiteral("0xFFFFFFFE"));
        QCOMPARE(text(3, RegistersModel::SignedColumn), QStringLiteral("-2"));
        QCOMPARE(text(RegistersModel::kFloatRow + 1, RegistersModel::ValueColumn),
                 QStringLiteral("1.5"));
        QCOMPARE(text(RegistersModel::kFloatRow + 1, RegistersModel::HexColumn),
                 QStringLiteral("0x3FF8000000000000"));
        QCOMPARE(text(RegistersModel::kPcRow, RegistersModel::HexColumn), QStringLiteral("0x0012"));
        QVERIFY(m.isChanged(3));
        QVERIFY(!m.isChanged(4));
    }

    void aFreshLoadHighlightsNothing() {
        RegistersModel m;
        ofs::vm::Registers r;
        r.r[0] = 7;
        m.setRegisters(r, false);
        QVERIFY(!m.isChanged(0));
    }

    void telemetryBlockShowsNamedValuesInTheirUnits() {
        TelemetryBlockModel m;
        m.setMemory(memoryWith(65440, 12.5));
        const int row = m.rowOf(QStringLiteral("TM_ALTITUDE"));
        QVERIFY(row >= 0);
        QCOMPARE(m.value(row), 12.5);
        QCOMPARE(
            m.data(m.index(row, TelemetryBlockModel::AddressColumn), Qt::DisplayRole).toString(),
            QStringLiteral("65440"));
        QCOMPARE(m.data(m.index(row, TelemetryBlockModel::UnitColumn), Qt::DisplayRole).toString(),
                 QStringLiteral("km"));
    }

    void telemetryBlockValuesAreCompactAndUnitsReadable() {
        TelemetryBlockModel m;
        m.setMemory(memoryWith(65440, 1789.7512345678));
        const int row = m.rowOf(QStringLiteral("TM_ALTITUDE"));
        QCOMPARE(m.data(m.index(row, TelemetryBlockModel::ValueColumn), Qt::DisplayRole).toString(),
                 QStringLiteral("1789.75"));
        const int accel = m.rowOf(QStringLiteral("TM_ACCEL"));
        QVERIFY(accel >= 0);
        QCOMPARE(
            m.data(m.index(accel, TelemetryBlockModel::UnitColumn), Qt::DisplayRole).toString(),
            QStringLiteral("m/s²"));
    }

    void telemetryDockReadsTheBlockTheProgramSees() {
        TelemetryModel m;
        SimSnapshot s;
        s.hasRocket = true;
        s.memory = memoryWith(65408, 1e9); // unbound apoapsis
        m.setSnapshot(s);
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_APOGEE)),
                 QStringLiteral("unbound"));
        s.memory = memoryWith(65432, 1500.0);
        m.setSnapshot(s);
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_TIMESTAMP)),
                 QStringLiteral("1.500"));
        // Where the rocket is over the ground, and the Moon only where there is one.
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_MOON_DIST)),
                 QStringLiteral("—"));
        s.memory = memoryWith(65288, 512.25);
        m.setSnapshot(s);
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_DOWNRANGE)),
                 QStringLiteral("512.250"));
        s.memory = memoryWith(65280, 384400.0);
        m.setSnapshot(s);
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_MOON_DIST)),
                 QStringLiteral("384400.000"));
        // The stage only for a staged rocket; the turning rates about the body axes.
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_STAGE)),
                 QStringLiteral("—"));
        s.memory = memoryWith(65272, 2.0);
        m.setSnapshot(s);
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_STAGE)),
                 QStringLiteral("2"));
        s.memory = memoryWith(65256, -1.5); // TM_RATE_Y, the roll rate
        m.setSnapshot(s);
        QCOMPARE(m.valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_RATE_X)),
                 QStringLiteral("0.00, -1.50, 0.00"));
    }

    // A quantity without meaning reads "—" (engine/flight/readout_meaning.h); its word keeps
    // its value. The case: Mach 5.42 at 50,985 km, and an inclination climbing straight.
    void telemetryDockShowsADashWhereAQuantityHasNoMeaning() {
        using TA = ofs::vm::TelemetryAddress;
        const auto put = [](QByteArray& memory, TA word, double v) {
            std::memcpy(memory.data() + static_cast<std::uint32_t>(word), &v, sizeof v);
        };
        const auto text = [](const TelemetryModel& m, TA word) {
            return m.valueText(TelemetryModel::rowOf(word));
        };
        TelemetryModel m;
        SimSnapshot s;
        s.hasRocket = true;
        s.atmosphere = ofs::AtmosphereModel::Ussa76;
        s.memory = memoryWith(65432, 3000.0);
        put(s.memory, TA::TM_ALTITUDE, 50985.0);
        put(s.memory, TA::TM_POS_Y, 57356.0); // straight up from the north pole
        put(s.memory, TA::TM_VEL_Y, 2.0);
        put(s.memory, TA::TM_MACH, 5.42);
        put(s.memory, TA::TM_QBAR, 0.0);
        put(s.memory, TA::TM_INCL, 104.0);
        put(s.memory, TA::TM_ECC, 1.0);
        m.setSnapshot(s);
        QCOMPARE(text(m, TA::TM_MACH), QStringLiteral("—"));
        QCOMPARE(text(m, TA::TM_QBAR), QStringLiteral("—"));
        QCOMPARE(text(m, TA::TM_INCL), QStringLiteral("—"));
        QCOMPARE(text(m, TA::TM_ECC), QStringLiteral("1.00000")); // a radial conic still has one
        QCOMPARE(text(m, TA::TM_ALTITUDE), QStringLiteral("50985.000"));

        // Low and going round: Mach and an inclination.
        put(s.memory, TA::TM_ALTITUDE, 80.0);
        put(s.memory, TA::TM_VEL_Y, 0.0);
        put(s.memory, TA::TM_VEL_X, 7.8);
        put(s.memory, TA::TM_MACH, 26.0);
        put(s.memory, TA::TM_INCL, 90.0);
        m.setSnapshot(s);
        QCOMPARE(text(m, TA::TM_MACH), QStringLiteral("26.00"));
        QCOMPARE(text(m, TA::TM_INCL), QStringLiteral("90.000"));
        // A scenario without air has no Mach even low down.
        s.atmosphere = ofs::AtmosphereModel::None;
        m.setSnapshot(s);
        QCOMPARE(text(m, TA::TM_MACH), QStringLiteral("—"));
        QCOMPARE(text(m, TA::TM_QBAR), QStringLiteral("—"));

        // No rocket (the computer alone): everything but the clock.
        s.hasRocket = false;
        m.setSnapshot(s);
        QCOMPARE(text(m, TA::TM_TIMESTAMP), QStringLiteral("3.000"));
        QCOMPARE(text(m, TA::TM_ALTITUDE), QStringLiteral("—"));
        QCOMPARE(text(m, TA::TM_DIR_X), QStringLiteral("—")); // one dash for the row of three
        QCOMPARE(m.valueText(TelemetryModel::deltaVRow()), QStringLiteral("—"));
    }

    // The dock's rows come from the telemetry table (vm/telemetry_table.h), in its dock order,
    // the words shown together in one row each, and Δv left, which no word holds.
    void telemetryDockRowsComeFromTheTable() {
        TelemetryModel m;
        QStringList labels;
        for (int row = 0; row < m.rowCount(); ++row)
            labels
                << m.data(m.index(row, TelemetryModel::QuantityColumn), Qt::DisplayRole).toString();
        const QStringList expected{"Time",
                                   "Altitude",
                                   "Speed",
                                   "Surface speed",
                                   "Vertical speed",
                                   "Mass",
                                   "Propellant",
                                   "Δv left (vacuum)",
                                   "Thrust",
                                   "Thrust axis",
                                   "Commanded rotation",
                                   "Turning rate",
                                   "Dynamic pressure",
                                   "Mach",
                                   "Acceleration",
                                   "Apogee",
                                   "Perigee",
                                   "Eccentricity",
                                   "Inclination",
                                   "Period",
                                   "Latitude",
                                   "Longitude",
                                   "Downrange",
                                   "Moon distance",
                                   "Stage",
                                   "Reference body",
                                   "Target",
                                   "Target distance",
                                   "Sun direction",
                                   "Sunlit",
                                   "Julian date (TDB)"};
        QCOMPARE(labels, expected);
        using TA = ofs::vm::TelemetryAddress;
        QCOMPARE(TelemetryModel::rowOf(TA::TM_DIR_Y), TelemetryModel::rowOf(TA::TM_DIR_X));
        QCOMPARE(TelemetryModel::rowOf(TA::TM_POS_X), -1);
        QCOMPARE(TelemetryModel::deltaVRow(), 7);
        QCOMPARE(m.data(m.index(TelemetryModel::rowOf(TA::TM_ACCEL), TelemetryModel::UnitColumn),
                        Qt::DisplayRole)
                     .toString(),
                 QStringLiteral("m/s²"));
    }

    void commandsAreListedNewestFirst() {
        LogModel m;
        m.append({{1.0, QStringLiteral("first")}, {2.0, QStringLiteral("second")}});
        m.append({{3.0, QStringLiteral("third")}});
        QCOMPARE(m.rowCount(), 3);
        QCOMPARE(m.text(0), QStringLiteral("third"));
        QCOMPARE(m.text(2), QStringLiteral("first"));
    }

    void plotsHistoryReceivesSamplesAndExportsCsv() {
        PlotSeries h;
        QSignalSpy appended(&h, &PlotSeries::appended);
        h.append({{0.0, 0.0, 0.0, 10.0, 0.3, 0.0, 0.0}, {0.1, 0.01, 0.02, 9.99, 0.3, 0.1, 20.0}});
        QCOMPARE(appended.count(), 1);
        QCOMPARE(h.size(), 2);
        QCOMPARE(h.values(PlotSeries::Mass).value(1), 9.99);
        const QStringList lines = h.toCsv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 3);
        QCOMPARE(lines[0],
                 QStringLiteral("t_s,altitude_km,speed_kmps,mass_t,thrust_MN,qbar_kPa,accel_mps2"));
        const QStringList row = lines[2].split(QLatin1Char(','));
        const double expected[] = {0.1, 0.01, 0.02, 9.99, 0.3, 0.1, 20.0};
        QCOMPARE(row.size(), 7);
        for (int i = 0; i < 7; ++i)
            QCOMPARE(row[i].toDouble(), expected[i]);
    }

    void plotSeriesAreNamedByOneTable() {
        QCOMPARE(PlotSeries::seriesKeys().size(), int(PlotSeries::SeriesCount));
        for (int k = 0; k < PlotSeries::SeriesCount; ++k) {
            const auto series = static_cast<PlotSeries::Series>(k);
            QCOMPARE(PlotSeries::seriesFromKey(PlotSeries::seriesKey(series)), series);
            QVERIFY(!PlotSeries::seriesName(series).isEmpty());
            QVERIFY(!PlotSeries::seriesUnit(series).isEmpty());
        }
        QCOMPARE(PlotSeries::seriesFromKey(QStringLiteral(" QBar ")), PlotSeries::Qbar);
        QVERIFY(!PlotSeries::seriesFromKey(QStringLiteral("height")));
        QCOMPARE(PlotSeries::seriesUnit(PlotSeries::Accel), QString::fromUtf8("m/s²"));
        const ofs::ide::FlightSample sample{1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0};
        QCOMPARE(PlotSeries::sampleValue(sample, PlotSeries::Qbar), 6.0);
        QCOMPARE(PlotSeries::sampleValue(sample, PlotSeries::Accel), 7.0);
    }

    void breakpointConditionsReadRegistersAndTelemetry() {
        ofs::vm::Machine m;
        ofs::vm::Registers r;
        r.r[3] = 0xFFFFFFFFu; // -1 as cmp sees it
        r.f[1] = 2.5;
        m.setRegisters(r);
        m.writeTelemetryDouble(65440, 120.0);
        m.writeTelemetryDouble(65432, 3000.0);
        const auto holds = [&](const char* text) {
            const auto c = parseBreakpointCondition(QString::fromLatin1(text));
            return c && c->holds(m);
        };
        QVERIFY(holds("altitude > 100"));
        QVERIFY(!holds("TM_ALTITUDE <= 100"));
        QVERIFY(holds("r3 < 0"));
        QVERIFY(holds("f1 == 2.5"));
        QVERIFY(holds("time >= 3"));
        QString error;
        QVERIFY(!parseBreakpointCondition(QStringLiteral("height > 1"), &error));
        QVERIFY(error.contains(QLatin1String("height")));
        QVERIFY(!parseBreakpointCondition(QStringLiteral("r3 >"), &error));
    }

    void manualFlightKeysMapToBusCommands() {
        const auto thrust = manualCommandForKey(Qt::Key_Shift, Qt::ShiftModifier, 0.3, 0.5);
        QVERIFY(thrust);
        QCOMPARE(thrust->code, 1u);
        QCOMPARE(thrust->value, 0.35);
        QCOMPARE(manualCommandForKey(Qt::Key_Control, {}, 0.0, 0.5)->value, 0.0); // not below 0
        QCOMPARE(manualCommandForKey(Qt::Key_Z, {}, 0.1, 0.5)->value, 0.5);
        QCOMPARE(manualCommandForKey(Qt::Key_X, {}, 0.4, 0.5)->value, 0.0);
        QCOMPARE(manualCommandForKey(Qt::Key_W, {}, 0, 0.5)->code, 2u);
        QCOMPARE(manualCommandForKey(Qt::Key_A, {}, 0, 0.5)->code, 3u);
        QCOMPARE(manualCommandForKey(Qt::Key_E, {}, 0, 0.5)->code, 4u);
        QVERIFY(!manualCommandForKey(Qt::Key_P, {}, 0, 0.5));
        QVERIFY(ofs::vm::assemble(manualIdleSource()).ok());
    }

    void addressBoxAcceptsNumbersLabelsAndTelemetryNames() {
        const ofs::vm::Program p = ofs::vm::assemble("start: halt\nhere: halt\n");
        QCOMPARE(MemoryDock::parseAddress(QStringLiteral("100"), &p),
                 std::optional<std::uint32_t>(100));
        QCOMPARE(MemoryDock::parseAddress(QStringLiteral("0xFF20"), &p),
                 std::optional<std::uint32_t>(0xFF20));
        QCOMPARE(MemoryDock::parseAddress(QStringLiteral("here"), &p),
                 std::optional<std::uint32_t>(1));
        QCOMPARE(MemoryDock::parseAddress(QStringLiteral("TM_ALTITUDE"), &p),
                 std::optional<std::uint32_t>(65440));
        QVERIFY(!MemoryDock::parseAddress(QStringLiteral("70000"), &p));
        QVERIFY(!MemoryDock::parseAddress(QStringLiteral("nowhere"), &p));
    }
};

QTEST_MAIN(TestIdeModels)
#include "test_panel_models.moc"
