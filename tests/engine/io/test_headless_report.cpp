// SPDX-License-Identifier: GPL-3.0-or-later
// What a headless flight reports: the JSON summary, the text, the CSV, and how fly()
// ends a flight.
#include "engine/flight/headless_flight.h"
#include "engine/io/headless_report.h"
#include "engine/physics/place_text.h"
#include "engine_test_support.h"

#include <QTest>

#include <cstdlib>
#include <limits>
#include <sstream>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

namespace {

class Rows : public FlightObserver {
public:
    void sample(const Readout& r) override {
        times.push_back(r.time_s);
        rows.push_back(csvRow(r, AtmosphereModel::Ussa76));
    }
    std::vector<double> times;
    std::vector<std::string> rows;
};

const char* kLoopForever = "loop: jmp loop\n";

} // namespace

class TestFlightReport : public QObject {
    Q_OBJECT
private slots:
    void theSummaryHasEveryKeyTheSpecLists() {
        Simulation sim(preset("earth"),
                       assembleOrDie(test::readSourceFile("programs/ballistic.asm")));
        FlightReport report{"ballistic.asm", "earth", fly(sim, FlightOptions{})};
        const nlohmann::json j = summaryJson(sim, report);
        for (const char* key :
             {"outcome", "t_end_s", "vm", "max_altitude_km", "apogee_km", "perigee_km",
              "eccentricity", "inclination_deg", "period_s", "speed_kmps", "mass_t", "propellant_t",
              "commands_executed", "commands_dropped", "events", "impact", "console",
              "console_dropped", "console_pending"})
            QVERIFY2(j.contains(key), key);
        for (const char* key : {"state", "instructions", "fault"})
            QVERIFY2(j["vm"].contains(key), key);
        QCOMPARE(QString::fromStdString(j["outcome"].get<std::string>()), QString("impact"));
        QCOMPARE(QString::fromStdString(j["vm"]["state"].get<std::string>()), QString("halted"));
        QVERIFY(j["vm"]["fault"].is_null());
        for (const char* key : {"t_s", "speed_kmps", "lat_deg", "lon_deg"})
            QVERIFY2(j["impact"].contains(key), key);
        for (const auto& e : j["events"])
            for (const char* key : {"t_s", "kind", "text"})
                QVERIFY2(e.contains(key), key);
        QCOMPARE(j["commands_executed"].get<int>(), 3);
        QCOMPARE(j["commands_dropped"].get<int>(), 0);
    }

    void aVerticalClimbsSummaryHasANullInclination() {
        Simulation sim(preset("earth"), assembleOrDie("set r0, CMD_THRUST\nfset f0, 1000.0\n"
                                                      "cmd r0, f0\nloop: jmp loop\n"));
        FlightOptions options;
        options.tMax_s = 10.0;
        const FlightReport report{"up.asm", "earth", fly(sim, options)};
        QVERIFY(sim.readout().altitude_m > 100.0);
        QVERIFY(summaryJson(sim, report)["inclination_deg"].is_null());
        QVERIFY(QString::fromStdString(summaryText(sim, report)).contains(QStringLiteral("i —,")));
        // Leaning off the vertical gives the path a plane, and the summary a number.
        Simulation leo(preset("leo-400"), test::haltProgram());
        fly(leo, options);
        QVERIFY(summaryJson(leo, {"halt.asm", "leo-400", Outcome::TMax})["inclination_deg"]
                    .is_number());
    }

    // --- Hardening ---------------------------------------------------------------------------

    void aStateNoLongerFiniteIsItsOwnOutcome() {
        // Such a flight flew to the time limit printing "-nan km", with outcome t-max.
        Simulation sim(preset("leo-400"), test::haltProgram());
        FlightState state = sim.state();
        state.loop.rocket.velocity_mps.y = std::numeric_limits<double>::infinity();
        sim.restore(state, nullptr);
        const Outcome outcome = fly(sim, FlightOptions{});
        QCOMPARE(outcome, Outcome::Invalid);
        QCOMPARE(outcomeName(outcome), std::string_view("invalid"));
        QCOMPARE(sim.tickCount(), std::uint64_t{1});
        const FlightReport report{"halt.asm", "leo-400", outcome};
        QCOMPARE(summaryJson(sim, report)["outcome"].get<std::string>(), std::string("invalid"));
        const std::string text = summaryText(sim, report);
        QVERIFY2(text.starts_with("Flight of halt.asm in scenario leo-400: the state stopped being "
                                  "finite at 0.004 s: the simulation stopped\n"),
                 text.c_str());
        QVERIFY2(text.find("State         no longer finite") != std::string::npos, text.c_str());
        QVERIFY2(text.find("nan") == std::string::npos, text.c_str());
        QVERIFY(text.find("state-invalid") != std::string::npos);
    }

    void aCommandWatchFiresAfterTheLogIsFull() {
        // The log stops keeping entries at Bus::kMaxLoggedCommands; what a tick carried out is
        // still known to the flight watchpoints.
        constexpr std::uint32_t kCount = Bus::kMaxLoggedCommands + 5;
        Simulation sim(preset("earth"), assembleOrDie(test::commandStream(kCount)));
        FlightOptions options;
        options.tMax_s = 1000.0;
        options.stopWhen.push_back(*parseFlightWatch("cmd CMD_THRUST"));
        QCOMPARE(fly(sim, options), Outcome::Watch);
        QCOMPARE(sim.tickCount(), std::uint64_t{kCount + 1});
        const nlohmann::json j = summaryJson(sim, {"stream.asm", "earth", Outcome::Watch});
        QCOMPARE(j["commands_executed"].get<std::size_t>(), std::size_t{kCount + 1});
        QCOMPARE(j["commands_dropped"].get<std::size_t>(), std::size_t{6});
        QCOMPARE(j["commands"].size(), Bus::kMaxLoggedCommands);
        QVERIFY(summaryText(sim, {"stream.asm", "earth", Outcome::Watch})
                    .find("100,006 executed (the log keeps the first 100,000)") !=
                std::string::npos);
    }

    void flyWithoutHistoryKeepsNoSamplesAndFliesTheSame() {
        // A long headless run held every 0.1 s readout it never read: 129 MB at 10 hours.
        const auto program = test::assembleProgramFile("programs/orbital.asm");
        FlightOptions options;
        options.tMax_s = 300.0;
        Simulation kept(preset("earth"), program), counted(preset("earth"), program);
        fly(kept, options);
        options.keepHistory = false;
        fly(counted, options);
        QCOMPARE(counted.digest(), kept.digest());
        QVERIFY(counted.history().samples().empty());
        QCOMPARE(counted.history().sampleCount(), kept.history().samples().size());
        QCOMPARE(counted.history().events().size(), kept.history().events().size());
    }

    void theEndTickOfATimeLimitCannotOverflow() {
        QCOMPARE(endTickOf(2.5), std::uint64_t{625});
        QCOMPARE(endTickOf(0.001), std::uint64_t{1});
        QCOMPARE(endTickOf(1e30), std::uint64_t{250000000000});
        QCOMPARE(endTickOf(std::numeric_limits<double>::infinity()), std::uint64_t{250000000000});
        QCOMPARE(endTickOf(std::nan("")), std::uint64_t{0});
        QCOMPARE(endTickOf(-5.0), std::uint64_t{0});
    }

    void aFaultIsReportedWithItsKindMessagePcAndLine() {
        Simulation sim(preset("earth"), assembleOrDie("set r0, 1\nset r1, 0\ndiv r0, r1\n"));
        const Outcome outcome = fly(sim, FlightOptions{});
        QCOMPARE(outcome, Outcome::Fault);
        const nlohmann::json j = summaryJson(sim, {"f.asm", "earth", outcome});
        QCOMPARE(QString::fromStdString(j["outcome"].get<std::string>()), QString("fault"));
        QCOMPARE(QString::fromStdString(j["vm"]["state"].get<std::string>()), QString("fault"));
        QCOMPARE(QString::fromStdString(j["vm"]["fault"]["kind"].get<std::string>()),
                 QString("division-by-zero"));
        QCOMPARE(j["vm"]["fault"]["line"].get<int>(), 3);
        QCOMPARE(j["vm"]["fault"]["pc"].get<int>(), 12);
        QVERIFY(j["impact"].is_null());
    }

    void flyEndsAtTheTimeLimit() {
        Simulation sim(preset("earth"), assembleOrDie(kLoopForever));
        FlightOptions options;
        options.tMax_s = 2.5;
        QCOMPARE(fly(sim, options), Outcome::TMax);
        QCOMPARE(sim.time_s(), 2.5);
    }

    void flyEndsAtAHaltOnlyWhenAsked() {
        FlightOptions options;
        options.tMax_s = 1.0;
        Simulation a(preset("earth"), test::haltProgram());
        QCOMPARE(fly(a, options), Outcome::TMax);
        options.until = StopAt::Halt;
        Simulation b(preset("earth"), test::haltProgram());
        QCOMPARE(fly(b, options), Outcome::Halt);
        QCOMPARE(b.tickCount(), std::uint64_t{1});
    }

    void untilTMaxFliesOnAfterAFault() {
        FlightOptions options;
        options.tMax_s = 1.0;
        options.until = StopAt::TMax;
        Simulation sim(preset("earth"), assembleOrDie("set r1, 0\ndiv r0, r1\n"));
        QCOMPARE(fly(sim, options), Outcome::TMax);
        QCOMPARE(sim.time_s(), 1.0);
    }

    void theCsvHeaderHasTheColumnsTheSpecLists() {
        const QString header = QString::fromStdString(csvHeader()).trimmed();
        const QStringList columns = header.split(',');
        for (const char* c :
             {"t_s", "altitude_km", "pos_x_km", "pos_y_km", "pos_z_km", "vel_x_kmps", "vel_y_kmps",
              "vel_z_kmps", "speed_kmps", "mass_t", "propellant_t", "thrust_MN", "apogee_km",
              "perigee_km", "qbar_kPa", "mach", "accel_mps2"})
            QVERIFY2(columns.contains(c), c);
        QCOMPARE(QString::fromStdString(csvRow(Readout{}, AtmosphereModel::Ussa76))
                     .trimmed()
                     .split(',')
                     .size(),
                 columns.size());
    }

    void csvCellsWithoutMeaningAreEmpty() {
        const QStringList columns = QString::fromStdString(csvHeader()).trimmed().split(',');
        const auto cell = [&](const std::string& row, const char* column) {
            return QString::fromStdString(row).trimmed().split(',').at(columns.indexOf(column));
        };
        Readout vacuum; // 50,985 km up, climbing straight: no air, no orbit plane
        vacuum.altitude_m = 50985e3;
        vacuum.position_m = {0.0, 57356e3, 0.0};
        vacuum.velocity_mps = {0.0, 2000.0, 0.0};
        vacuum.mach = 5.42;
        vacuum.inclination_rad = 2.0;
        const std::string row = csvRow(vacuum, AtmosphereModel::Ussa76);
        QCOMPARE(cell(row, "mach"), QString());
        QCOMPARE(cell(row, "qbar_kPa"), QString());
        QCOMPARE(cell(row, "inclination_deg"), QString());
        QCOMPARE(cell(row, "eccentricity"), QStringLiteral("0")); // the conic keeps its shape
        QCOMPARE(QString::fromStdString(row).trimmed().split(',').size(), columns.size());

        Readout orbit; // 200 km up, going round, in the air's top layers
        orbit.altitude_m = 200e3;
        orbit.position_m = {6571e3, 0.0, 0.0};
        orbit.velocity_mps = {0.0, 0.0, 7800.0};
        orbit.mach = 9.5;
        orbit.inclination_rad = 0.0;
        const std::string flying = csvRow(orbit, AtmosphereModel::Ussa76);
        QCOMPARE(cell(flying, "mach"), QStringLiteral("9.5"));
        QCOMPARE(cell(flying, "inclination_deg"), QStringLiteral("0"));
        QCOMPARE(cell(csvRow(orbit, AtmosphereModel::None), "mach"), QString());
    }

    void csvNumbersReadBackToTheSameDouble() {
        Readout r;
        r.time_s = 0.1 + 0.2;
        r.position_m = {1.0 / 3.0 * 1e7, -2.0 / 7.0, 6771000.123456789};
        const QStringList fields =
            QString::fromStdString(csvRow(r, AtmosphereModel::Ussa76)).trimmed().split(',');
        QCOMPARE(std::strtod(fields[0].toStdString().c_str(), nullptr), r.time_s);
        QVERIFY(std::strtod(fields[2].toStdString().c_str(), nullptr) == r.position_m.x / 1000.0);
        QVERIFY(std::strtod(fields[4].toStdString().c_str(), nullptr) == r.position_m.z / 1000.0);
    }

    void samplesComeAtTheRequestedRateAndTheFinalStateLast() {
        Simulation sim(preset("earth"), assembleOrDie(kLoopForever));
        FlightOptions options;
        options.tMax_s = 1.7;
        options.sampleHz = 2.0;
        Rows rows;
        fly(sim, options, &rows);
        const std::vector<double> expected{0.0, 0.5, 1.0, 1.5, 1.7};
        QVERIFY(rows.times == expected);
    }

    void aSampleRateThatDoesNotDivideTheTickRateStillLandsOnTicks() {
        Simulation sim(preset("earth"), assembleOrDie(kLoopForever));
        FlightOptions options;
        options.tMax_s = 1.0;
        options.sampleHz = 3.0;
        Rows rows;
        fly(sim, options, &rows);
        const std::vector<double> expected{0.0, 0.336, 0.668, 1.0};
        QCOMPARE(rows.times.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i)
            QVERIFY(std::abs(rows.times[i] - expected[i]) < 1e-12);
    }

    void theTextSummaryTellsWhatHappened() {
        Simulation sim(preset("earth"),
                       assembleOrDie(test::readSourceFile("programs/ballistic.asm")));
        const FlightReport report{"ballistic.asm", "earth", fly(sim, FlightOptions{})};
        const QString text = QString::fromStdString(summaryText(sim, report));
        QVERIFY2(text.startsWith("Flight of ballistic.asm in scenario earth: impact after"),
                 qPrintable(text));
        QVERIFY(text.contains("Highest"));
        QVERIFY(text.contains("Impact"));
        QVERIFY(text.contains("lift-off"));
        QVERIFY(text.contains("engine-cut-off"));
        QVERIFY2(text.contains(QString::fromUtf8("°N ")) || text.contains(QString::fromUtf8("°S ")),
                 qPrintable(text));
    }

    void placesAreWrittenWithTheirHemispheres() {
        QVERIFY(formatLatLon(30.0, -45.25) == "30.000°N 45.250°W");
        QVERIFY(formatLatLon(-12.5, 120.0, 2) == "12.50°S 120.00°E");
    }

    void theUntilWordsGoBothWays() {
        for (StopAt until : {StopAt::Impact, StopAt::Halt, StopAt::TMax})
            QVERIFY(stopAtFromName(stopAtName(until)) == until);
        QVERIFY(stopAtName(StopAt::TMax) == "t-max");
        QVERIFY(!stopAtFromName("never"));
    }
};

QTEST_GUILESS_MAIN(TestFlightReport)
#include "test_headless_report.moc"
