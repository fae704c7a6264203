// SPDX-License-Identifier: GPL-3.0-or-later
// ofs-cli ephemeris: the sky's bodies at a moment, as the engine integrated them from the epoch
// (engine/sky/ephemeris.h), in the ICRF from the solar system's barycentre, km and km/s, TDB.
// Only argument parsing and output live here.
#include "app/cli.h"
#include "app/cli_common.h"
#include "app/cli_values.h"
#include "app/output_file.h"
#include "app/printable.h"

#include "engine/io/bodies_file.h"
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/units.h"
#include "engine/sky/ephemeris.h"
#include "engine/sky/solar_system.h"
#include "engine/sky/swiss_ephemeris.h"
#include "engine/sky/time_scale.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace ofs::cli {

namespace {

constexpr const char* kAbout = R"(the sky's bodies at a moment, as the engine integrates them
The Sun, the planets, the Moon and Pluto from their DE431 states at the epoch (the Swiss
Ephemeris), integrated by the engine's n-body ephemeris to the moment asked: positions and
velocities in the ICRF (J2000 equatorial axes) from the solar system's barycentre, km and km/s,
TDB. A readable table, or JSON with --json.)";

constexpr const char* kExitCodes =
    R"(Exit codes: 0 done, 3 bad usage, 4 file error (also the ephemeris' data files missing),
5 bad scenario.)";

constexpr const char* kDefaultEpoch = "2027-01-01T00:00:00Z";

struct EphemerisArgs {
    std::string scenario;
    std::string epoch;
    std::string at;
    std::optional<double> afterS;
    std::string bodies;
    std::string jsonPath;
};

std::string parseAfter(std::string_view text, double& out) {
    double value = 0.0;
    if (std::string error = parseReal(text, value); !error.empty()) return error;
    if (value < 0.0 || value > kMaxFlightTime_s)
        return "expected seconds from 0 to 1e9 after the epoch, got " + std::string(text);
    out = value;
    return {};
}

// The scenario's epoch and bodies; the exit code after saying why when it cannot be had.
int scenarioSky(const std::string& nameOrFile, std::string& epoch, SkyBodies& bodies) {
    Scenario scenario;
    try {
        scenario = loadScenario(nameOrFile, scenariosDir());
    } catch (const ScenarioFileError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    } catch (const ScenarioError& e) {
        std::cerr << printable(e.what()) << "\n";
        return kBadScenario;
    }
    if (!scenario.epochUtc.empty()) epoch = scenario.epochUtc;
    bodies = scenario.bodies;
    if (bodies == SkyBodies::None) {
        std::cerr << "ofs-cli: " << printable(nameOrFile)
                  << ": the scenario has no sky (no \"bodies\": \"solar-system\")\n";
        return kBadScenario;
    }
    return kOk;
}

// The bodies --bodies names (names or ids, comma-separated), as indices into the ephemeris'.
int chosenBodies(const CLI::App& app, const std::string& list, const sky::BodyCatalogue& catalogue,
                 const sky::Ephemeris& ephemeris, std::vector<std::size_t>& out) {
    if (list.empty()) {
        for (std::size_t i = 0; i < ephemeris.bodyCount(); ++i)
            out.push_back(i);
        return kOk;
    }
    std::stringstream items(list);
    std::string item;
    while (std::getline(items, item, ',')) {
        const sky::BodySpec* body = sky::findBody(catalogue, item);
        const std::size_t index = body ? ephemeris.indexOf(body->id) : ephemeris.bodyCount();
        if (index == ephemeris.bodyCount()) {
            std::string known;
            for (const sky::BodySpec& b : ephemeris.setup().bodies)
                known += (known.empty() ? "" : ", ") + b.name;
            return usageError(app, "--bodies: no body '" + clipText(item) + "' (known: " + known +
                                       ", or their ids)");
        }
        out.push_back(index);
    }
    return kOk;
}

nlohmann::json bodiesJson(const sky::Ephemeris& e, const std::vector<std::size_t>& chosen,
                          double t_s, const std::string& epochUtc) {
    nlohmann::json doc{{"frame", "ICRF"},       {"center", "SSB"},
                       {"time_scale", "TDB"},   {"jd_tdb", e.at(t_s).julianDate()},
                       {"epoch_utc", epochUtc}, {"epoch_jd_tdb", e.setup().epoch.julianDate()},
                       {"after_s", t_s},        {"integrator", std::string(e.setup().method->name)},
                       {"step_s", e.step_s()}};
    nlohmann::json bodies = nlohmann::json::array();
    for (const std::size_t i : chosen) {
        const sky::BodyState s = e.state(i, t_s);
        const glm::dvec3 p = s.position_m / kMetresPerKm;
        const glm::dvec3 v = s.velocity_mps / kMetresPerKm;
        bodies.push_back({{"id", e.setup().bodies[i].id},
                          {"name", e.setup().bodies[i].name},
                          {"position_km", {p.x, p.y, p.z}},
                          {"velocity_kmps", {v.x, v.y, v.z}}});
    }
    doc["bodies"] = std::move(bodies);
    return doc;
}

std::string bodiesText(const sky::Ephemeris& e, const std::vector<std::size_t>& chosen, double t_s,
                       const std::string& epochUtc) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line,
                  "epoch %s (JD %.6f TDB), %.3f s later: JD %.6f TDB\n"
                  "ICRF from the solar system barycentre; integrated by %s in %.0f s steps\n\n",
                  epochUtc.c_str(), e.setup().epoch.julianDate(), t_s, e.at(t_s).julianDate(),
                  std::string(e.setup().method->name).c_str(), e.step_s());
    out += line;
    std::snprintf(line, sizeof line, "%3s  %-8s %18s %18s %18s %12s %12s %12s\n", "id", "body",
                  "x (km)", "y (km)", "z (km)", "vx (km/s)", "vy (km/s)", "vz (km/s)");
    out += line;
    for (const std::size_t i : chosen) {
        const sky::BodyState s = e.state(i, t_s);
        const glm::dvec3 p = s.position_m / kMetresPerKm;
        const glm::dvec3 v = s.velocity_mps / kMetresPerKm;
        std::snprintf(line, sizeof line, "%3d  %-8s %18.3f %18.3f %18.3f %12.6f %12.6f %12.6f\n",
                      e.setup().bodies[i].id, e.setup().bodies[i].name.c_str(), p.x, p.y, p.z, v.x,
                      v.y, v.z);
        out += line;
    }
    return out;
}

int ephemerisCommand(const CLI::App& app, const EphemerisArgs& a) {
    if (a.at.empty() == !a.afterS)
        return usageError(app, "give the moment: --at ISO or --after-s SECONDS (one of them)");
    OutputCheck outputs;
    if (!a.scenario.empty() && namesScenarioFile(a.scenario)) outputs.input(a.scenario);
    outputs.input(bodiesFile().string());
    outputs.output("--json", a.jsonPath);
    if (const int code = outputs.check()) return code;

    std::string epochText = kDefaultEpoch;
    SkyBodies bodies = SkyBodies::SolarSystem;
    if (!a.scenario.empty())
        if (const int code = scenarioSky(a.scenario, epochText, bodies)) return code;
    if (!a.epoch.empty()) epochText = a.epoch;
    std::string why;
    const std::optional<sky::Tdb> epoch = sky::tdbFromIso(epochText, &why);
    if (!epoch) return usageError(app, "epoch '" + clipText(epochText) + "': " + why);
    double t_s = a.afterS.value_or(0.0);
    if (!a.at.empty()) {
        const std::optional<sky::Tdb> at = sky::tdbFromIso(a.at, &why);
        if (!at) return usageError(app, "--at '" + clipText(a.at) + "': " + why);
        t_s = at->sinceJ2000_s - epoch->sinceJ2000_s;
        if (t_s < 0.0)
            return usageError(app, "--at " + a.at + " is before the epoch " + epochText +
                                       " (the sky is integrated forward from it)");
        if (t_s > kMaxFlightTime_s)
            return usageError(app, "--at " + a.at + " is more than 1e9 s after the epoch");
    }

    try {
        const sky::BodyCatalogue catalogue = loadBodies();
        sky::Ephemeris ephemeris(sky::solarSystemSetup(catalogue, *epoch, sky::solarSystemIds()));
        std::vector<std::size_t> chosen;
        if (const int code = chosenBodies(app, a.bodies, catalogue, ephemeris, chosen)) return code;
        ephemeris.integrateTo(t_s);
        if (!a.jsonPath.empty() &&
            !writeOutput(a.jsonPath, jsonText(bodiesJson(ephemeris, chosen, t_s, epochText))))
            return kFileError;
        if (a.jsonPath != "-") std::cout << bodiesText(ephemeris, chosen, t_s, epochText);
    } catch (const BodiesFileError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    } catch (const sky::EphemerisDataError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    }
    return kOk;
}

} // namespace

Subcommand addEphemerisCommand(CLI::App& root) {
    auto a = std::make_shared<EphemerisArgs>();
    CLI::App* app = root.add_subcommand("ephemeris", kAbout);
    app->footer(kExitCodes);
    app->add_option("--scenario", a->scenario,
                    "take the epoch and the bodies from a scenario (a preset or\n"
                    "a JSON file with \"bodies\": \"solar-system\")")
        ->type_name("NAME|FILE");
    app->add_option("--epoch", a->epoch,
                    "the UTC moment the integration starts from (default: the\n"
                    "scenario's, else 2027-01-01T00:00:00Z)")
        ->type_name("ISO");
    app->add_option("--at", a->at, "the UTC moment asked, at or after the epoch")->type_name("ISO");
    addValueOption(*app, "--after-s", storeInto(a->afterS, parseAfter), "T",
                   "or the moment as seconds (TDB) after the epoch, 0 to 1e9");
    app->add_option("--bodies", a->bodies,
                    "only these bodies, by name or id, comma-separated\n"
                    "(Earth,Moon or 3,4; default: all)")
        ->type_name("LIST");
    app->add_option("--json", a->jsonPath,
                    "write the states as JSON to FILE, or to standard output\nwith -")
        ->type_name("FILE|-");
    return {app, [app, a] { return ephemerisCommand(*app, *a); }};
}

} // namespace ofs::cli
