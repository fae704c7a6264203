// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/headless_report.h"

#include "engine/flight/readout_meaning.h"
#include "engine/physics/place_text.h"
#include "engine/physics/units.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <optional>
#include <utility>

namespace ofs {

namespace {

using json = nlohmann::json;

double km(double metres) {
    return metres / kMetresPerKm;
}
double apoapsis_km(double metres) {
    return std::isfinite(metres) ? km(metres) : kUnboundApoapsis_km;
}

std::string vmStateName(vm::MachineState state) {
    switch (state) {
    case vm::MachineState::Ready:
        return "running";
    case vm::MachineState::Halted:
        return "halted";
    case vm::MachineState::Faulted:
        return "fault";
    }
    return "?";
}

std::string printf1(const char* pattern, double value) {
    char text[96];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

// 1234567 -> "1,234,567": instruction counts are long.
std::string grouped(std::uint64_t n) {
    std::string digits = std::to_string(n);
    for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3)
        digits.insert(static_cast<std::size_t>(i), ",");
    return digits;
}

// The summary's places to about a kilometre: two decimals.
std::string place(double latitude_deg, double longitude_deg) {
    return formatLatLon(latitude_deg, longitude_deg, 2);
}

std::string_view failureKindName(MissionFailureKind kind) {
    switch (kind) {
    case MissionFailureKind::None:
        return "none";
    case MissionFailureKind::Condition:
        return "condition";
    case MissionFailureKind::Impact:
        return "impact";
    case MissionFailureKind::Fault:
        return "fault";
    case MissionFailureKind::Deadline:
        return "deadline";
    case MissionFailureKind::TimeUp:
        return "t-max";
    case MissionFailureKind::Stopped:
        return "stopped";
    }
    return "?";
}

std::string faultText(const Simulation& sim) {
    return sim.machine().state() == vm::MachineState::Faulted ? sim.machine().fault().message()
                                                              : std::string();
}

} // namespace

json missionJson(const Simulation& sim) {
    const Mission* mission = sim.mission();
    if (!mission) return nullptr;
    const MissionProgress& p = sim.missionProgress();
    const bool decided = p.status != MissionStatus::Flying;
    json out;
    out["id"] = mission->id;
    out["title"] = mission->title;
    out["status"] = std::string(missionStatusName(p.status));
    out["reason"] = missionReason(*mission, p, faultText(sim));
    out["t_s"] = decided ? json(ticksToSeconds(p.decidedTick)) : json(nullptr);
    json objectives = json::array();
    for (std::size_t i = 0; i < mission->objectives.size(); ++i)
        objectives.push_back(
            {{"id", mission->objectives[i].id},
             {"text", mission->objectives[i].text},
             {"met_s", p.objectives[i].met ? json(ticksToSeconds(p.objectives[i].metTick))
                                           : json(nullptr)}});
    out["objectives"] = objectives;
    if (p.status == MissionStatus::Failed) {
        json failure{{"kind", std::string(failureKindName(p.failure))},
                     {"t_s", ticksToSeconds(p.decidedTick)}};
        if (p.failure == MissionFailureKind::Condition)
            failure["id"] = mission->failures[p.failureIndex].id;
        else if (p.failure == MissionFailureKind::Deadline)
            failure["id"] = mission->objectives[p.failureIndex].id;
        out["failure"] = failure;
    } else {
        out["failure"] = nullptr;
    }
    json scores = json::object();
    const std::size_t bytes = sim.program() ? sim.program()->image.size() : 0;
    for (const MissionScore& score : mission->scores) {
        const auto value = scoreValue(score, p, bytes);
        scores[std::string(scoreMeasureName(score.measure))] = value ? json(*value) : json(nullptr);
    }
    out["scores"] = scores;
    return out;
}

std::string missionLine(const Simulation& sim) {
    const Mission* mission = sim.mission();
    if (!mission) return {};
    const MissionProgress& p = sim.missionProgress();
    switch (p.status) {
    case MissionStatus::Passed:
        return "passed at " + printf1("%.3f s", ticksToSeconds(p.decidedTick));
    case MissionStatus::Failed:
        return "FAILED: " + missionReason(*mission, p, faultText(sim));
    case MissionStatus::Flying:
        break;
    }
    return "not decided when the flight ended";
}

namespace {

// Every stage's fate, bottom first: [{stage, fate: "impact" | "flying" (released) | "active"
// | "attached", altitude_km (now), impact: {t_s, speed_kmps, lat_deg, lon_deg} or null}].
json stagesJson(const Simulation& sim, const StackState& stack) {
    json stages = json::array();
    for (const SpentStage& spent : stack.spent) {
        json impact = nullptr;
        if (spent.impact)
            impact = {{"t_s", spent.impact->time_s},
                      {"speed_kmps", km(spent.impact->speed_mps)},
                      {"lat_deg", spent.impact->latitude_deg},
                      {"lon_deg", spent.impact->longitude_deg}};
        stages.push_back({{"stage", spent.number},
                          {"fate", spent.impact ? "impact" : "flying"},
                          {"altitude_km", km(sim.model().altitude(spent.position_m))},
                          {"impact", impact}});
    }
    for (std::size_t i = stack.active; i < sim.scenario().rocket.stages.size(); ++i)
        stages.push_back({{"stage", i + 1},
                          {"fate", i == stack.active ? "active" : "attached"},
                          {"altitude_km", km(sim.readout().altitude_m)},
                          {"impact", nullptr}});
    return stages;
}

} // namespace

json summaryJson(const Simulation& sim, const FlightReport& report) {
    const vm::Machine& machine = sim.machine();
    const Readout end = sim.readout();
    json summary;
    summary["program"] = report.programName;
    summary["scenario"] = report.scenarioName.empty() ? sim.scenario().name : report.scenarioName;
    summary["outcome"] = std::string(outcomeName(report.outcome));
    if (report.outcome == Outcome::Watch) summary["stopped_by"] = report.stoppedBy;
    summary["t_end_s"] = sim.time_s();

    json vmJson;
    vmJson["state"] = vmStateName(machine.state());
    vmJson["instructions"] = machine.instructionCount();
    if (machine.state() == vm::MachineState::Faulted) {
        const vm::Fault& fault = machine.fault();
        json f;
        f["kind"] = std::string(vm::faultKindName(fault.kind));
        f["message"] = fault.message();
        f["pc"] = fault.pc;
        const vm::SourceSpan* span = sim.program() ? sim.program()->spanAt(fault.pc) : nullptr;
        f["line"] = span ? json(span->line) : json(nullptr);
        vmJson["fault"] = f;
    } else {
        vmJson["fault"] = nullptr;
    }
    summary["vm"] = vmJson;

    // The computer alone has no rocket: no altitude, orbit, speed or mass to report.
    if (!sim.scenario().computerOnly) {
        summary["max_altitude_km"] = km(sim.maxAltitude_m());
        summary["altitude_km"] = km(end.altitude_m);
        summary["apogee_km"] = apoapsis_km(end.apoapsisAltitude_m);
        summary["perigee_km"] = km(end.periapsisAltitude_m);
        summary["eccentricity"] = end.eccentricity;
        // null where the path has no orbit plane (a vertical climb: engine/flight/readout_meaning).
        summary["inclination_deg"] = hasOrbitPlane(end.position_m, end.velocity_mps)
                                         ? json(toDegrees(end.inclination_rad))
                                         : json(nullptr);
        summary["period_s"] = end.period_s;
        summary["speed_kmps"] = km(end.speed_mps);
        summary["mass_t"] = end.mass_kg / kKgPerTonne;
        summary["propellant_t"] = end.propellant_kg / kKgPerTonne;
    }
    // All commands carried out; "commands" lists the first Bus::kMaxLoggedCommands of them.
    summary["commands_executed"] = sim.bus().loggedTotal();
    summary["commands_dropped"] = sim.bus().logDropped();

    json events = json::array();
    for (const Event& e : sim.history().events())
        events.push_back(
            {{"t_s", e.time_s}, {"kind", std::string(eventKindName(e.kind))}, {"text", e.text}});
    summary["events"] = events;

    json commands = json::array();
    for (const CommandLogEntry& c : sim.bus().log())
        commands.push_back(
            {{"t_s", c.time_s}, {"code", c.code}, {"value", c.value}, {"text", c.text}});
    summary["commands"] = commands;

    // The lines the program printed (the first ConsoleLog::kMaxKeptLines), how many more, and
    // what it printed after its last newline.
    json console = json::array();
    for (const ConsoleLine& line : sim.consoleLines())
        console.push_back({{"t_s", line.time_s}, {"text", line.text}});
    summary["console"] = console;
    summary["console_dropped"] = sim.consoleLineCount() - sim.consoleLines().size();
    summary["console_pending"] = std::string(sim.consolePending());

    if (const auto& impact = sim.impact()) {
        summary["impact"] = {{"t_s", impact->time_s},
                             {"speed_kmps", km(impact->speed_mps)},
                             {"lat_deg", impact->latitude_deg},
                             {"lon_deg", impact->longitude_deg}};
    } else {
        summary["impact"] = nullptr;
    }
    // Only a contact-mode flight has the key: {landings, resting, last: {t_s, vertical_mps,
    // horizontal_mps, tilt_deg, lat_deg, lon_deg} or null}.
    if (const GroundState* ground = sim.ground()) {
        json last = nullptr;
        if (const auto& l = ground->lastLanding)
            last = {{"t_s", l->time_s},
                    {"vertical_mps", l->verticalSpeed_mps},
                    {"horizontal_mps", l->horizontalSpeed_mps},
                    {"tilt_deg", l->tilt_deg},
                    {"lat_deg", l->latitude_deg},
                    {"lon_deg", l->longitude_deg}};
        summary["landing"] = {
            {"landings", ground->landings}, {"resting", ground->resting}, {"last", last}};
    }
    // Only a staged rocket has the key, so that the JSON of other flights stays as it was.
    if (const StackState* stack = sim.stack()) summary["stages"] = stagesJson(sim, *stack);
    if (sim.mission()) summary["mission"] = missionJson(sim);
    return summary;
}

namespace {

// A staged rocket: where each released stage came down (or is still), then the stack.
std::string stageLines(const Simulation& sim, const StackState& stack) {
    std::string out;
    for (const SpentStage& spent : stack.spent) {
        out += "  Stage " + std::to_string(spent.number) + "       ";
        if (spent.impact)
            out += printf1("impact at %.3f s, ", spent.impact->time_s) +
                   printf1("%.3f km/s, ", km(spent.impact->speed_mps)) +
                   place(spent.impact->latitude_deg, spent.impact->longitude_deg) + "\n";
        else
            out += printf1("released, still flying at %.3f km\n",
                           km(sim.model().altitude(spent.position_m)));
    }
    const std::size_t stages = sim.scenario().rocket.stages.size();
    out += "  Stack         stage " + std::to_string(stack.active + 1) + " of " +
           std::to_string(stages) + " active\n";
    return out;
}

// Where the rocket ended and how: impact or position, orbit, speed, mass.
std::string rocketLines(const Simulation& sim, const Readout& end) {
    std::string out;
    if (const auto& impact = sim.impact())
        out += "  Impact        " + printf1("at %.3f s, ", impact->time_s) +
               printf1("%.3f km/s, ", km(impact->speed_mps)) +
               place(impact->latitude_deg, impact->longitude_deg) + "\n";
    else
        out += "  Position      " + printf1("altitude %.3f km, ", km(end.altitude_m)) +
               place(end.latitude_deg, end.longitude_deg) + "\n";
    if (const GroundState* ground = sim.ground(); ground && ground->lastLanding) {
        const Landing& l = *ground->lastLanding;
        out += "  Landed        " + printf1("at %.3f s, ", l.time_s) +
               printf1("%.2f m/s down, ", l.verticalSpeed_mps) +
               printf1("%.2f m/s across, ", l.horizontalSpeed_mps) +
               printf1("tilt %.1f°, ", l.tilt_deg) + place(l.latitude_deg, l.longitude_deg) +
               (ground->resting ? ", on the ground" : ", lifted off again") + "\n";
    }
    std::string orbit;
    if (sim.impact() || (sim.ground() && sim.ground()->resting))
        orbit.clear(); // on the ground: the osculating orbit of the wreck (or of the standing
                       // rocket) means nothing
    else if (std::isfinite(end.apoapsisAltitude_m))
        orbit = printf1("apogee %.3f km, ", km(end.apoapsisAltitude_m)) +
                printf1("perigee %.3f km, ", km(end.periapsisAltitude_m)) +
                printf1("e %.5f, ", end.eccentricity) +
                (hasOrbitPlane(end.position_m, end.velocity_mps)
                     ? printf1("i %.2f°, ", toDegrees(end.inclination_rad))
                     : std::string("i —, ")) +
                printf1("period %.1f s", end.period_s);
    else
        orbit = printf1("unbound (escape), perigee %.3f km, ", km(end.periapsisAltitude_m)) +
                printf1("e %.5f", end.eccentricity);
    if (!orbit.empty() && end.periapsisAltitude_m < 0.0 && std::isfinite(end.apoapsisAltitude_m))
        orbit += "  (perigee below ground: no orbit)";
    if (!orbit.empty()) out += "  Orbit at end  " + orbit + "\n";
    if (const StackState* stack = sim.stack()) out += stageLines(sim, *stack);
    out += "  Speed         " + printf1("%.4f km/s", km(end.speed_mps)) + "\n";
    out += "  Mass          " + printf1("%.4f t, ", end.mass_kg / kKgPerTonne) +
           printf1("of which propellant %.4f t", end.propellant_kg / kKgPerTonne) + "\n";
    return out;
}

} // namespace

std::string summaryText(const Simulation& sim, const FlightReport& report) {
    const vm::Machine& machine = sim.machine();
    const Readout end = sim.readout();
    std::string out;
    const std::string scenario =
        report.scenarioName.empty() ? sim.scenario().name : report.scenarioName;
    std::string ending;
    switch (report.outcome) {
    case Outcome::Impact:
        ending = "impact after " + printf1("%.1f s", sim.impact()->time_s);
        break;
    case Outcome::TMax:
        ending =
            (sim.ground() && sim.ground()->resting ? "landed, on the ground at the time limit, "
                                                   : "still flying at the time limit, ") +
            printf1("%.1f s", sim.time_s());
        break;
    case Outcome::Halt:
        ending = "program halted at " + printf1("%.1f s", sim.time_s());
        break;
    case Outcome::Fault:
        ending = "program FAULT at " + printf1("%.1f s", sim.time_s());
        break;
    case Outcome::Watch:
        ending = "stopped by '" + report.stoppedBy + "' at " + printf1("%.3f s", sim.time_s());
        break;
    case Outcome::Invalid:
        ending = "the state stopped being finite at " + printf1("%.3f s", sim.time_s()) +
                 ": the simulation stopped";
        break;
    case Outcome::Mission:
        ending = "the mission was decided at " + printf1("%.3f s", sim.time_s());
        break;
    }
    out += "Flight of " + report.programName + " in scenario " + scenario + ": " + ending + "\n\n";

    std::string program;
    if (machine.state() == vm::MachineState::Faulted) {
        program = "FAULT: " + machine.fault().message();
        if (sim.program()) {
            const std::string line = sim.program()->sourceLineText(machine.fault().pc);
            if (!line.empty()) program += " (" + line + ")";
        }
    } else {
        program = machine.state() == vm::MachineState::Halted ? "halted" : "still running";
    }
    program += ", " + grouped(machine.instructionCount()) + " instructions executed";
    out += "  Program       " + program + "\n";
    if (sim.mission())
        out += "  Mission       " + sim.mission()->id + ": " + missionLine(sim) + "\n";
    // The computer alone has no rocket: no height, place, orbit, speed or mass to print.
    if (!sim.scenario().computerOnly) {
        out += "  Highest       " + printf1("%.3f km", km(sim.maxAltitude_m())) + "\n";
        // A state no longer finite has no place, orbit, speed or mass to print ("nan km").
        out += sim.stateFinite()
                   ? rocketLines(sim, end)
                   : "  State         no longer finite: the simulation stopped (see the events)\n";
    }
    std::string commands = grouped(sim.bus().loggedTotal()) + " executed";
    if (sim.bus().logDropped() > 0)
        commands += " (the log keeps the first " + grouped(sim.bus().log().size()) + ")";
    out += "  Commands      " + commands + "\n";

    out += "\nEvents\n";
    for (const Event& e : sim.history().events()) {
        char line[512];
        std::snprintf(line, sizeof line, "  %10.3f s  %-21s %s\n", e.time_s,
                      std::string(eventKindName(e.kind)).c_str(), e.text.c_str());
        out += line;
    }
    return out;
}

std::string csvHeader() {
    return "t_s,altitude_km,pos_x_km,pos_y_km,pos_z_km,vel_x_kmps,vel_y_kmps,vel_z_kmps,speed_kmps,"
           "vspeed_kmps,mass_t,propellant_t,thrust_MN,apogee_km,perigee_km,eccentricity,"
           "inclination_deg,"
           "qbar_kPa,mach,accel_mps2,dir_x,dir_y,dir_z\n";
}

std::string csvRow(const Readout& r, AtmosphereModel atmosphere) {
    const ReadoutMeaning meaning = readoutMeaning(r, atmosphere);
    // A quantity without meaning has no value: its cell stays empty.
    const auto unless = [](bool meaningful, double v) {
        return meaningful ? std::optional<double>(v) : std::nullopt;
    };
    const std::optional<double> values[] = {
        r.time_s,
        km(r.altitude_m),
        km(r.position_m.x),
        km(r.position_m.y),
        km(r.position_m.z),
        km(r.velocity_mps.x),
        km(r.velocity_mps.y),
        km(r.velocity_mps.z),
        km(r.speed_mps),
        km(r.verticalSpeed_mps),
        r.mass_kg / kKgPerTonne,
        r.propellant_kg / kKgPerTonne,
        r.thrust_N / kNewtonsPerMN,
        apoapsis_km(r.apoapsisAltitude_m),
        km(r.periapsisAltitude_m),
        r.eccentricity,
        unless(meaning.orbitPlane, toDegrees(r.inclination_rad)),
        unless(meaning.air, r.dynamicPressure_Pa / kPascalsPerKPa),
        unless(meaning.air, r.mach),
        r.nonGravitationalAccel_mps2,
        r.thrustAxis.x,
        r.thrustAxis.y,
        r.thrustAxis.z,
    };
    std::string row;
    row.reserve(23 * 24);
    char number[40];
    for (std::size_t i = 0; i < std::size(values); ++i) {
        if (i) row += ',';
        if (!values[i]) continue;
        std::snprintf(number, sizeof number, "%.17g", *values[i]);
        row += number;
    }
    row += '\n';
    return row;
}

} // namespace ofs
