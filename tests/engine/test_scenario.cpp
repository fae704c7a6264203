// Scenarios: presets, overrides of named fields only, errors that name the field.
#include "engine/scenario.h"
#include "engine_test_support.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;
using ofs::test::presetDir;

namespace {

Scenario parse(const char* json) {
    return parseScenario(json, "scenario.json", presetDir());
}

QString errorOf(const char* json) {
    try {
        parse(json);
    } catch (const ScenarioError& e) {
        return QString::fromStdString(e.what());
    }
    return "(no error)";
}

} // namespace

class TestScenario : public QObject {
    Q_OBJECT
private slots:
    void theEarthPresetIsSpecSection41And42() {
        const Scenario s = test::preset("earth");
        QCOMPARE(QString::fromStdString(s.name), QString("earth"));
        QCOMPARE(s.planet.radius_m, 6371e3);
        QCOMPARE(s.planet.mu_m3ps2, 3.986004418e14);
        QVERIFY(s.planet.gravity == GravityModel::InverseSquare);
        QVERIFY(s.atmosphere == AtmosphereModel::Ussa76);
        QCOMPARE(s.rocket.dryMass_kg, 1000.0);
        QCOMPARE(s.rocket.propellant_kg, 9000.0);
        QCOMPARE(s.rocket.maxThrust_N, 0.5e6);
        QCOMPARE(s.rocket.ispVacuum_s, 450.0);
        QCOMPARE(s.rocket.ispSeaLevel_s, 380.0);
        QCOMPARE(s.rocket.diameter_m, 1.2);
        QCOMPARE(s.rocket.length_m, 12.0);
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
        QCOMPARE(s.rocket.propellant_kg, 9000.0); // tank full
        QCOMPARE(s.planet.radius_m, 6371e3);      // everything else is earth
    }

    void ofsClassicIsASmallPlanetWithConstantGravityAndFlow() {
        const Scenario s = test::preset("ofs-classic");
        QCOMPARE(s.planet.radius_m, 3185e3);
        QVERIFY(s.planet.gravity == GravityModel::Constant);
        QCOMPARE(s.planet.surfaceGravity_mps2, 9.81);
        QVERIFY(s.atmosphere == AtmosphereModel::Classic);
        QCOMPARE(s.rocket.dryMass_kg + s.rocket.propellant_kg, 10000.0);
        QCOMPARE(s.rocket.dryMass_kg, 3000.0);
        QVERIFY(s.rocket.engine == EngineModel::ConstantFlow);
        QCOMPARE(s.rocket.massFlow_kgps, 33.3);
        QCOMPARE(s.rocket.minFlowThrust_N, 0.01e6);
    }

    void aFileWithoutAPresetStartsFromEarth() {
        const Scenario s = parse(R"({"t_max_s": 100})");
        QCOMPARE(s.tMax_s, 100.0);
        QCOMPARE(s.planet.radius_m, 6371e3);
        QCOMPARE(s.rocket.propellant_kg, 9000.0);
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
        QCOMPARE(s.rocket.dryMass_kg, 2500.0);
        QCOMPARE(s.rocket.propellant_kg, 9000.0);
        QCOMPARE(s.rocket.maxThrust_N, 0.5e6);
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

    void aBadNumberNamesTheFileTheFieldAndTheForm() {
        QCOMPARE(
            errorOf(R"({"rocket": {"dry_mass_t": "abc"}})"),
            QString(R"(scenario.json: rocket.dry_mass_t: expected a positive number, got "abc")"));
        QCOMPARE(errorOf(R"({"rocket": {"dry_mass_t": -1}})"),
                 QString("scenario.json: rocket.dry_mass_t: expected a positive number, got -1"));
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
};

QTEST_GUILESS_MAIN(TestScenario)
#include "test_scenario.moc"
