// SPDX-License-Identifier: GPL-3.0-or-later
// Scenarios: presets, overrides of named fields only, errors that name the field.
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"
#include "engine_test_support.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>

using namespace ofs;
using ofs::test::presetDir;

namespace {

Scenario parse(const char* json) {
    return parseScenario(json, "scenario.json", presetDir());
}

QString errorOf(const std::string& json) {
    try {
        parse(json.c_str());
    } catch (const ScenarioError& e) {
        return QString::fromStdString(e.what());
    }
    return "(no error)";
}

// The message of the ScenarioFileError that loading `file` throws, or why there was none.
QString fileErrorOf(const std::filesystem::path& file) {
    try {
        loadScenarioFile(file, presetDir());
    } catch (const ScenarioFileError& e) {
        return QString::fromStdString(e.what());
    } catch (const ScenarioError& e) {
        return "(not a file error) " + QString::fromStdString(e.what());
    }
    return "(no error)";
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

} // namespace

class TestScenario : public QObject {
    Q_OBJECT
private slots:
    // issue 24.1: what grading compares a recording's scenario with.
    void aScenarioDiffersByItsFiguresNotItsName() {
        const auto read = [](const char* text) {
            return parseScenario(text, "s.json", test::presetDir());
        };
        const Scenario earth = test::preset("earth");
        QCOMPARE(scenarioDifference(earth, read(R"({"preset": "earth"})")), std::string());
        QCOMPARE(scenarioDifference(earth, read(R"({"name": "x", "description": "y",
                                                    "t_max_s": 10})")),
                 std::string());
        QCOMPARE(scenarioDifference(earth, read(R"({"rocket": {"max_thrust_mn": 5}})")),
                 std::string("rocket.max_thrust_mn"));
        QCOMPARE(scenarioDifference(earth, read(R"({"launch_site": {"lon_deg": 31}})")),
                 std::string("launch_site.lon_deg"));
        QCOMPARE(scenarioDifference(earth, test::preset("earth-moon")), std::string("moon"));
        QCOMPARE(scenarioDifference(earth, test::preset("earth-2stage")).rfind("rocket.", 0), 0u);
        Scenario fast = earth;
        fast.clock_Hz = 100000000;
        QCOMPARE(scenarioDifference(earth, fast), std::string("clock_hz"));
        QCOMPARE(scenarioDifference(earth, computerOnlyScenario()).empty(), false);
    }

    void theEarthPresetIsSpecSection41And42() {
        const Scenario s = test::preset("earth");
        QCOMPARE(QString::fromStdString(s.name), QString("earth"));
        QCOMPARE(s.planet.radius_m, 6371e3);
        QCOMPARE(s.planet.mu_m3ps2, 3.986004418e14);
        QVERIFY(s.planet.gravity == GravityModel::InverseSquare);
        QVERIFY(s.atmosphere == AtmosphereModel::Ussa76);
        QCOMPARE(s.rocket.stages[0].dryMass_kg, 1000.0);
        QCOMPARE(s.rocket.stages[0].propellant_kg, 9000.0);
        QCOMPARE(s.rocket.stages[0].maxThrust_N, 0.5e6);
        QCOMPARE(s.rocket.stages[0].ispVacuum_s, 450.0);
        QCOMPARE(s.rocket.stages[0].ispSeaLevel_s, 380.0);
        QCOMPARE(s.rocket.stages[0].diameter_m, 1.2);
        QCOMPARE(s.rocket.stages[0].length_m, 12.0);
        QCOMPARE(s.launchSite.latitude_deg, 30.0);
        QCOMPARE(s.launchSite.longitude_deg, 30.0);
        QVERIFY(!s.initialState);
        QCOMPARE(s.clock_Hz, std::uint64_t{100000});
        QCOMPARE(s.tMax_s, 3600.0);
    }

    void leo400StartsInACircularEquatorialOrbit() {
        const Scenario s = test::preset("leo-400");
        QVERIFY(s.initialState);
        QCOMPARE(s.initialState->position_m.x, 6771e3);
        QCOMPARE(s.initialState->velocity_mps.z, -7672.5994);
        QCOMPARE(s.rocket.stages[0].propellant_kg, 9000.0); // tank full
        QCOMPARE(s.planet.radius_m, 6371e3);                // everything else is earth
    }

    void ofsClassicIsASmallPlanetWithConstantGravityAndFlow() {
        const Scenario s = test::preset("ofs-classic");
        QCOMPARE(s.planet.radius_m, 3185e3);
        QVERIFY(s.planet.gravity == GravityModel::Constant);
        QCOMPARE(s.planet.surfaceGravity_mps2, 9.81);
        QVERIFY(s.atmosphere == AtmosphereModel::Classic);
        QCOMPARE(s.rocket.stages[0].dryMass_kg + s.rocket.stages[0].propellant_kg, 10000.0);
        QCOMPARE(s.rocket.stages[0].dryMass_kg, 3000.0);
        QVERIFY(s.rocket.stages[0].engine == EngineModel::ConstantFlow);
        QCOMPARE(s.rocket.stages[0].massFlow_kgps, 33.3);
        QCOMPARE(s.rocket.stages[0].minFlowThrust_N, 0.01e6);
    }

    void aFileWithoutAPresetStartsFromEarth() {
        const Scenario s = parse(R"({"t_max_s": 100})");
        QCOMPARE(s.tMax_s, 100.0);
        QCOMPARE(s.planet.radius_m, 6371e3);
        QCOMPARE(s.rocket.stages[0].propellant_kg, 9000.0);
    }

    void aFileOverridesOnlyTheFieldsItNames() {
        const Scenario s = parse(R"({"preset": "leo-400", "vm": {"clock_hz": 1000000}})");
        QCOMPARE(s.clock_Hz, std::uint64_t{1000000});
        QVERIFY(s.initialState);
        QCOMPARE(s.initialState->position_m.x, 6771e3);
        QCOMPARE(QString::fromStdString(s.name), QString("leo-400"));
    }

    void nestedFieldsOverrideOneByOne() {
        const Scenario s = parse(R"({"rocket": {"dry_mass_t": 2.5}})");
        QCOMPARE(s.rocket.stages[0].dryMass_kg, 2500.0);
        QCOMPARE(s.rocket.stages[0].propellant_kg, 9000.0);
        QCOMPARE(s.rocket.stages[0].maxThrust_N, 0.5e6);
    }

    void aNullInitialStatePutsTheRocketBackOnThePad() {
        const Scenario s = parse(R"({"preset": "leo-400", "initial_state": null})");
        QVERIFY(!s.initialState);
    }

    void anInitialStateCanOverrideJustTheVelocity() {
        const Scenario s =
            parse(R"({"preset": "leo-400", "initial_state": {"velocity_kmps": [0, 0, -8]}})");
        QCOMPARE(s.initialState->position_m.x, 6771e3);
        QCOMPARE(s.initialState->velocity_mps.z, -8000.0);
    }

    void aBadNumberNamesTheFileTheFieldAndTheRange() {
        QCOMPARE(errorOf(R"({"rocket": {"dry_mass_t": "abc"}})"),
                 QString(R"(scenario.json: rocket.dry_mass_t: expected a number from 1e-06 to )"
                         R"(1e+09, got "abc")"));
        QCOMPARE(errorOf(R"({"rocket": {"dry_mass_t": -1}})"),
                 QString("scenario.json: rocket.dry_mass_t: expected a number from 1e-06 to "
                         "1e+09, got -1"));
        QCOMPARE(errorOf(R"({"planet": {"mu_m3ps2": 0}})"),
                 QString("scenario.json: planet.mu_m3ps2: expected a number above 0 and at most "
                         "1e+21, got 0"));
    }

    void aMisspeltFieldGetsAHint() {
        QCOMPARE(
            errorOf(R"({"rocket": {"dry_mas_t": 1}})"),
            QString(
                R"(scenario.json: rocket.dry_mas_t: unknown field (did you mean "dry_mass_t"?))"));
    }

    void anUnknownPresetListsTheShippedOnes() {
        const QString e = errorOf(R"({"preset": "mars"})");
        QVERIFY2(e.startsWith(R"(scenario.json: preset: no preset named "mars" (available: )"),
                 qPrintable(e));
        QVERIFY(e.contains("earth") && e.contains("leo-400") && e.contains("ofs-classic"));
    }

    void aChoiceListsItsOptions() {
        QCOMPARE(
            errorOf(R"({"atmosphere": "thick"})"),
            QString(
                R"(scenario.json: atmosphere: expected one of "ussa76" "classic" "none", got "thick")"));
    }

    void theClockMustBeAnIntegerInRange() {
        QCOMPARE(
            errorOf(R"({"vm": {"clock_hz": 10}})"),
            QString(
                "scenario.json: vm.clock_hz: expected an integer from 1000 to 100000000, got 10"));
        QVERIFY(errorOf(R"({"vm": {"clock_hz": 1500.5}})").contains("vm.clock_hz"));
    }

    void aVectorNeedsThreeNumbers() {
        QCOMPARE(
            errorOf(R"({"initial_state": {"position_km": [1, 2], "velocity_kmps": [0, 0, 0]}})"),
            QString("scenario.json: initial_state.position_km: expected an array of three numbers "
                    "[x, y, z], got [1,2]"));
    }

    void anInitialStateNeedsAPositionAboveTheSurface() {
        QVERIFY(
            errorOf(
                R"({"initial_state": {"position_km": [100, 0, 0], "velocity_kmps": [0, 0, 0]}})")
                .startsWith("scenario.json: initial_state.position_km: expected a point above the "
                            "surface"));
        QVERIFY(errorOf(R"({"initial_state": {"velocity_kmps": [0, 0, 0]}})")
                    .contains("initial_state.position_km: missing"));
    }

    void aLatitudeIsWithinNinetyDegrees() {
        QCOMPARE(
            errorOf(R"({"launch_site": {"lat_deg": 91}})"),
            QString(
                "scenario.json: launch_site.lat_deg: expected a number from -90 to 90, got 91"));
    }

    void aSectionMustBeAnObject() {
        QCOMPARE(errorOf(R"({"planet": 5})"),
                 QString("scenario.json: planet: expected an object, got 5"));
    }

    void invalidJsonSaysWhere() {
        const QString e = errorOf("{\"t_max_s\": 5,,}");
        QVERIFY2(e.startsWith("scenario.json: invalid JSON: parse error at line 1, column"),
                 qPrintable(e));
    }

    // Hardening: each of these once crashed, hung or flew nonsense.

    void aNumberBeyondADoubleIsAnErrorThatSaysWhere() {
        // nlohmann's out_of_range escaped the parser: the program aborted.
        const QString e = errorOf(R"({"planet": {"radius_km": 1e400}})");
        QCOMPARE(e, QString("scenario.json: invalid JSON: number out of range at line 1, column "
                            "26 (planet.radius_km): 1e400 does not fit a double"));
        QVERIFY(errorOf("[-1e999]").contains("line 1, column 2 ([0])"));
    }

    void deepNestingIsRefusedWithoutEchoingIt() {
        // 100,000 '[' crashed the stack: the error message dumped the value recursively.
        const QString e = errorOf(std::string(100000, '['));
        QCOMPARE(e, QString("scenario.json: invalid JSON: nesting too deep at line 1, column 33: "
                            "more than 32 levels of arrays and objects"));
        const std::string deep =
            "{\"planet\": " + std::string(40, '[') + std::string(40, ']') + "}";
        QVERIFY(errorOf(deep).contains("nesting too deep at line 1, column 43"));
        // 31 levels inside the top object are still a document (and the wrong type here).
        const std::string fine =
            "{\"planet\": " + std::string(31, '[') + std::string(31, ']') + "}";
        QVERIFY2(errorOf(fine).startsWith("scenario.json: planet: expected an object, got [[["),
                 qPrintable(errorOf(fine)));
    }

    void anEchoedValueIsClipped() {
        std::string list = "[";
        for (int i = 0; i < 10000; ++i)
            list += (i ? ",1" : "1");
        const QString e = errorOf(R"({"planet": )" + list + "]}");
        QVERIFY2(e.startsWith("scenario.json: planet: expected an object, got [1,1,1,"),
                 qPrintable(e));
        QVERIFY2(e.endsWith("…") && e.size() < 150, qPrintable(e));
        // A long unterminated string: the parser's "last read" token is clipped too.
        const QString s = errorOf("{\"name\": \"" + std::string(100000, 'a'));
        QVERIFY2(s.contains("invalid JSON") && s.size() < 400, qPrintable(s));
    }

    void aPresetIsANameNotAPath() {
        // "../x" loaded any JSON file on the machine as a preset.
        QTemporaryDir dir;
        const std::filesystem::path root = dir.path().toStdString();
        std::filesystem::create_directory(root / "presets");
        writeFile(root / "outside.json", R"({"t_max_s": 123})");
        writeFile(root / "presets" / "inside.json", R"({"t_max_s": 7})");
        const auto parseIn = [&](const char* text) {
            return parseScenario(text, "s.json", root / "presets");
        };
        QCOMPARE(parseIn(R"({"preset": "inside"})").tMax_s, 7.0);
        try {
            parseIn(R"({"preset": "../outside"})");
            QFAIL("a path was taken for a preset");
        } catch (const ScenarioError& e) {
            QCOMPARE(QString(e.what()), QString(R"(s.json: preset: expected a preset name )"
                                                "(letters, digits, '_' and '-', such as "
                                                R"("earth"), got "../outside")"));
        }
        QVERIFY(errorOf(R"({"preset": ""})").contains("expected a preset name"));
        QVERIFY(errorOf(R"({"preset": "leo-400/"})").contains("expected a preset name"));
        QVERIFY_THROWS_EXCEPTION(ScenarioError, loadPreset("../scenarios/earth", presetDir()));
        QVERIFY_THROWS_EXCEPTION(ScenarioError, loadScenario("..", presetDir()));
        QVERIFY(isPresetName("leo-400") && isPresetName("ofs_classic2"));
        QVERIFY(!isPresetName("a.b") && !isPresetName("a b") && !isPresetName("é"));
    }

    void aTimeLimitBeyondThirtyYearsIsRefused() {
        QCOMPARE(errorOf(R"({"t_max_s": 1e30})"),
                 QString("scenario.json: t_max_s: expected a number above 0 and at most 1e+09, "
                         "got 1e+30"));
        QCOMPARE(parse(R"({"t_max_s": 1e9})").tMax_s, kMaxFlightTime_s);
    }

    void valuesThatBreakThePhysicsAreRefused_data() {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("error");
        // Each of these flew and printed "-nan km" with exit 0.
        QTest::newRow("radius") << R"({"planet": {"radius_km": 1e308}})"
                                << "planet.radius_km: expected a number from 1 to 1e+06, got "
                                   "1e+308";
        QTest::newRow("propellant")
            << R"({"rocket": {"propellant_t": 1e306}})"
            << "rocket.propellant_t: expected a number from 0 to 1e+09, got 1e+306";
        QTest::newRow("position")
            << R"({"initial_state": {"position_km": [1e300, 0, 0], "velocity_kmps": [0, 0, 0]}})"
            << "initial_state.position_km: expected an array of three numbers [x, y, z], each "
               "number from -1e+09 to 1e+09, got [1e+300,0,0]";
        QTest::newRow("velocity")
            << R"({"preset": "leo-400", "initial_state": {"velocity_kmps": [0, -2e6, 0]}})"
            << "initial_state.velocity_kmps: expected an array of three numbers [x, y, z], each "
               "number from -1e+06 to 1e+06, got [0,-2000000.0,0]";
        QTest::newRow("tiny mass") << R"({"rocket": {"dry_mass_t": 1e-300}})"
                                   << "rocket.dry_mass_t: expected a number from 1e-06 to 1e+09, "
                                      "got 1e-300";
        QTest::newRow("isp") << R"({"rocket": {"isp_vacuum_s": 1e-300}})"
                             << "rocket.isp_vacuum_s: expected a number from 1 to 100000, got "
                                "1e-300";
        QTest::newRow("axis")
            << R"({"preset": "leo-400", "initial_state": {"thrust_axis": [1e200, 1e200, 0]}})"
            << "initial_state.thrust_axis: expected an array of three numbers "
               "[x, y, z], each number from -1e+06 to 1e+06, got "
               "[1e+200,1e+200,0]";
    }
    void valuesThatBreakThePhysicsAreRefused() {
        QFETCH(QString, json);
        QFETCH(QString, error);
        QCOMPARE(errorOf(json.toStdString()), "scenario.json: " + error);
    }

    void theRangesLetThePresetsAndTheirExtremesThrough() {
        QCOMPARE(parse(R"({"planet": {"radius_km": 1e6}, "rocket": {"dry_mass_t": 1e9,
                 "propellant_t": 0}})")
                     .planet.radius_m,
                 1e9);
        QVERIFY(parse(R"({"initial_state": {"position_km": [1e9, -1e9, 0],
                "velocity_kmps": [1e6, 0, -1e6]}})")
                    .initialState);
    }

    void fileProblemsAreScenarioFileErrors() {
        // A directory or an empty file was "cannot read" as a bad scenario (exit 5, not 4),
        // /dev/zero read for ever.
        QTemporaryDir dir;
        const std::filesystem::path root = dir.path().toStdString();
        writeFile(root / "empty.json", "");
        writeFile(root / "big.json", std::string(kMaxScenarioBytes + 1, ' '));
        QCOMPARE(fileErrorOf(root),
                 "cannot read " + QString::fromStdString(root.string()) + ": it is a directory");
        QCOMPARE(fileErrorOf(root / "empty.json"),
                 "cannot read " + QString::fromStdString((root / "empty.json").string()) +
                     ": it is empty");
        QVERIFY(
            fileErrorOf(root / "missing.json").endsWith("missing.json: No such file or directory"));
        QCOMPARE(fileErrorOf("/dev/zero"),
                 QString("cannot read /dev/zero: it is a device, not a regular file"));
        QVERIFY(fileErrorOf(root / "big.json").endsWith("big.json is larger than 4 MiB"));
        // A scenario's own text is held to the same size, wherever it comes from.
        QCOMPARE(errorOf(std::string(kMaxScenarioBytes + 1, ' ')),
                 QString("scenario.json: larger than 4 MiB"));
    }

    void theTopLevelMustBeAnObject() {
        QCOMPARE(errorOf("[1, 2]"),
                 QString("scenario.json: expected a JSON object at the top level, got [1,2]"));
    }

    void loadScenarioTellsFilesFromPresetNames() {
        QCOMPARE(QString::fromStdString(loadScenario("leo-400", presetDir()).name),
                 QString("leo-400"));
        const auto file = presetDir() / "ofs-classic.json";
        QCOMPARE(loadScenario(file.string(), presetDir()).planet.radius_m, 3185e3);
    }

    void aRocketMayBeAListOfStagesBottomFirst() {
        const Scenario s = parse(R"({"rocket": {"name": "two", "stages": [
            {"dry_mass_t": 4, "propellant_t": 40, "max_thrust_mn": 1.0, "isp_vacuum_s": 320,
             "isp_sea_level_s": 290, "gimbal_deg": 5, "length_m": 20, "diameter_m": 2.5,
             "tank_bottom_m": 2, "tank_top_m": 18},
            {"dry_mass_t": 1, "propellant_t": 8, "max_thrust_mn": 0.1, "isp_vacuum_s": 450,
             "length_m": 8, "diameter_m": 2}]}})");
        QCOMPARE(s.rocket.stages.size(), std::size_t{2});
        const StageSpec& bottom = s.rocket.stages[0];
        QCOMPARE(bottom.dryMass_kg, 4000.0);
        QCOMPARE(bottom.propellant_kg, 40000.0);
        QCOMPARE(bottom.maxThrust_N, 1.0e6);
        QCOMPARE(bottom.ispSeaLevel_s, 290.0);
        QCOMPARE(bottom.gimbalRange_deg, 5.0);
        QCOMPARE(bottom.tankBottom_m, 2.0);
        QCOMPARE(bottom.tankTop(), 18.0);
        // Defaults: sea-level Isp as in vacuum, the tank the whole stage, no gimbal.
        const StageSpec& top = s.rocket.stages[1];
        QCOMPARE(top.ispSeaLevel_s, 450.0);
        QCOMPARE(top.tankBottom_m, 0.0);
        QCOMPARE(top.tankTop(), 8.0);
        QCOMPARE(top.gimbalRange_deg, 0.0);
        // The whole stack at lift-off, flying on stage 1's engine.
        QCOMPARE(QString::fromStdString(s.rocket.name), QString("two"));
        QVERIFY(s.rocket.staged);
        const StageSpec whole = s.rocket.stackFrom(0);
        QCOMPARE(whole.dryMass_kg, 4000.0 + 1000.0 + 8000.0);
        QCOMPARE(whole.propellant_kg, 40000.0);
        QCOMPARE(whole.maxThrust_N, 1.0e6);
        QCOMPARE(whole.ispVacuum_s, 320.0);
        QCOMPARE(whole.length_m, 28.0);
        QCOMPARE(whole.diameter_m, 2.5);
        QVERIFY(whole.engine == EngineModel::SpecificImpulse);
        // The upper stack on its own.
        const StageSpec upper = s.rocket.stackFrom(1);
        QCOMPARE(upper.dryMass_kg, 1000.0);
        QCOMPARE(upper.propellant_kg, 8000.0);
        QCOMPARE(upper.ispSeaLevel_s, 450.0);
        QCOMPARE(upper.length_m, 8.0);
    }

    void theDefaultRocketStaysOneStage() {
        QVERIFY(!test::preset("earth").rocket.staged);
        QCOMPARE(test::preset("earth").rocket.stages.size(), std::size_t{1});
        // null goes back to one stage: the stack as it stood at lift-off.
        const Scenario s = parse(R"({"rocket": {"stages": [{"dry_mass_t": 2, "propellant_t": 3,
            "max_thrust_mn": 0.2, "isp_vacuum_s": 300, "length_m": 5, "diameter_m": 1}]}})");
        QCOMPARE(s.rocket.stages.size(), std::size_t{1});
        QCOMPARE(s.rocket.stackFrom(0).dryMass_kg, 2000.0);
    }

    void aStagesCentreOfMassSinksAsItsTankDrains() {
        StageSpec stage;
        stage.dryMass_kg = 1000.0;
        stage.propellant_kg = 9000.0;
        stage.length_m = 10.0;
        stage.tankBottom_m = 0.0;
        stage.tankTop_m = 10.0;
        QCOMPARE(stage.centreOfMass_m(9000.0), 5.0); // full: all at mid-length
        QCOMPARE(stage.centreOfMass_m(0.0), 5.0);    // empty: the dry mass alone
        // Half full: 4500 kg at 2.5 m, 1000 kg at 5 m.
        QCOMPARE(stage.centreOfMass_m(4500.0), (4500.0 * 2.5 + 1000.0 * 5.0) / 5500.0);
        QVERIFY(stage.centreOfMass_m(1000.0) < stage.centreOfMass_m(8000.0));
        RocketSpec rocket;
        rocket.stages = {stage, stage};
        // The second stage sits on the first: two full stages balance at the joint.
        QCOMPARE(rocket.stackCentreOfMass_m(0, 9000.0), 10.0);
        QVERIFY(rocket.stackCentreOfMass_m(0, 1000.0) > 10.0);
        QCOMPARE(rocket.stackCentreOfMass_m(1, 9000.0), 5.0);
    }

    void stageErrorsNameTheStageAndField_data() {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("error");
        const QString good = R"("propellant_t": 3, "max_thrust_mn": 0.2, "isp_vacuum_s": 300,
            "length_m": 5, "diameter_m": 1)";
        QTest::newRow("not a list") << R"({"rocket": {"stages": 5}})"
                                    << "rocket.stages: expected an array of 1 to 8 stage objects "
                                       "(bottom first) or null, got 5";
        QTest::newRow("empty") << R"({"rocket": {"stages": []}})"
                               << "rocket.stages: expected an array of 1 to 8 stage objects "
                                  "(bottom first) or null, got []";
        QTest::newRow("not an object") << R"({"rocket": {"stages": [1]}})"
                                       << "rocket.stages[0]: expected a stage object, got 1";
        QTest::newRow("missing") << R"({"rocket": {"stages": [{"dry_mass_t": 1, )" + good +
                                        R"(}, {"dry_mass_t": 1}]}})"
                                 << "rocket.stages[1].propellant_t: missing (every stage needs it)";
        QTest::newRow("range")
            << R"({"rocket": {"stages": [{"dry_mass_t": -1, )" + good + "}]}}"
            << "rocket.stages[0].dry_mass_t: expected a number from 1e-06 to 1e+09, got -1";
        QTest::newRow("gimbal")
            << R"({"rocket": {"stages": [{"dry_mass_t": 1, "gimbal_deg": 90, )" + good + "}]}}"
            << "rocket.stages[0].gimbal_deg: expected a number from 0 to 45, got 90";
        QTest::newRow("misspelt")
            << R"({"rocket": {"stages": [{"dry_mass_t": 1, "tank_tpo_m": 2, )" + good + "}]}}"
            << R"(rocket.stages[0].tank_tpo_m: unknown field (did you mean "tank_top_m"?))";
        QTest::newRow("tank beyond the stage")
            << R"({"rocket": {"stages": [{"dry_mass_t": 1, "tank_top_m": 6, )" + good + "}]}}"
            << "rocket.stages[0].tank_top_m: expected at most the stage's length_m (5.000000)";
        QTest::newRow("tank upside down")
            << R"({"rocket": {"stages": [{"dry_mass_t": 1, "tank_bottom_m": 4, "tank_top_m": 3, )" +
                   good + "}]}}"
            << "rocket.stages[0].tank_bottom_m: expected below tank_top_m (3.000000)";
        QTest::newRow("isp")
            << R"({"rocket": {"stages": [{"dry_mass_t": 1, "isp_sea_level_s": 400, )" + good +
                   "}]}}"
            << "rocket.stages[0].isp_sea_level_s: expected at most isp_vacuum_s (300.000000)";
        QTest::newRow("rocket field with stages")
            << R"({"rocket": {"dry_mass_t": 2, "stages": [{"dry_mass_t": 1, )" + good + "}]}}"
            << R"(rocket.dry_mass_t: not with rocket.stages (each stage has its own; "stages": )"
               R"(null first for one stage))";
        QTest::newRow("too many")
            << R"({"rocket": {"stages": [{},{},{},{},{},{},{},{},{}]}})"
            << "rocket.stages: expected an array of 1 to 8 stage objects (bottom first) or null, "
               "got [{},{},{},{},{},{},{},{},{}]";
    }
    void stageErrorsNameTheStageAndField() {
        QFETCH(QString, json);
        QFETCH(QString, error);
        QCOMPARE(errorOf(json.toStdString()), "scenario.json: " + error);
    }

    void theLaunchSiteIsOnTheSurfaceWithNorthUp() {
        const glm::dvec3 p = surfacePoint(6371e3, 30.0, 30.0);
        QVERIFY(std::abs(glm::length(p) - 6371e3) < 1e-6);
        QVERIFY(std::abs(p.y - 6371e3 * 0.5) < 1e-6);
        const LatLon back = latLonOf(p);
        QVERIFY(std::abs(back.latitude_deg - 30.0) < 1e-12);
        QVERIFY(std::abs(back.longitude_deg - 30.0) < 1e-12);
    }

    void eastIsAProgradeTurnAboutNorth() {
        // Moving east from longitude 0 heads toward -Z, as in the leo-400 preset's velocity.
        const glm::dvec3 a = surfacePoint(1.0, 0.0, 0.0);
        const glm::dvec3 b = surfacePoint(1.0, 0.0, 1.0);
        QVERIFY(b.z < a.z);
        QVERIFY(glm::cross(a, b).y > 0.0);
    }

    void theSkysEpochAndBodiesAreReadAndTheBodiesSetUp() {
        const Scenario plain = parse("{}");
        QVERIFY(!plain.epochTdb_s);
        QCOMPARE(plain.bodies, SkyBodies::None);
        QVERIFY(!plain.skySetup);
        const Scenario dated = parse(R"({"epoch": "2000-01-01T11:58:55.816Z"})");
        QCOMPARE(dated.epochUtc, std::string("2000-01-01T11:58:55.816Z"));
        QVERIFY(dated.epochTdb_s && std::abs(*dated.epochTdb_s) < 1e-3); // J2000, TDB − TT
        QVERIFY(!dated.skySetup); // an epoch alone sets up no sky
        QCOMPARE(scenarioDifference(plain, dated), std::string("epoch"));
        // With the bodies and no epoch: the default epoch, and the bodies' states at it.
        const Scenario sky = parse(R"({"bodies": "solar-system"})");
        QCOMPARE(sky.bodies, SkyBodies::SolarSystem);
        QCOMPARE(sky.epochUtc, std::string("2027-01-01T00:00:00Z"));
        QVERIFY(sky.skySetup);
        QCOMPARE(sky.skySetup->bodies.size(), std::size_t{11});
        QCOMPARE(sky.skySetup->epoch.sinceJ2000_s, *sky.epochTdb_s);
        QCOMPARE(scenarioDifference(plain, sky), std::string("epoch"));
        const Scenario skyDated =
            parse(R"({"bodies": "solar-system", "epoch": "2000-01-01T11:58:55.816Z"})");
        QCOMPARE(scenarioDifference(dated, skyDated), std::string("bodies"));
        QVERIFY(!parse(R"({"bodies": "none"})").skySetup);
    }

    void skyFieldErrorsNameTheField() {
        QVERIFY(
            errorOf(R"({"epoch": 2027})").contains("scenario.json: epoch: expected a UTC time"));
        QVERIFY(errorOf(R"({"epoch": "2027-02-30T00:00:00Z"})")
                    .contains("scenario.json: epoch: no day 30 in that month"));
        QVERIFY(errorOf(R"({"epoch": "1969-07-20T20:17:40Z"})").contains("from 1972 to 2399"));
        QVERIFY(errorOf(R"({"epoch": "2027-01-01T00:00:00+02:00"})").contains("zone must be Z"));
        QVERIFY(errorOf(R"({"bodies": "planets"})")
                    .contains("bodies: expected one of \"none\" \"solar-system\""));
        QVERIFY(errorOf(R"({"bodys": "solar-system"})").contains("did you mean \"bodies\""));
    }
};

QTEST_GUILESS_MAIN(TestScenario)
#include "test_scenario.moc"
