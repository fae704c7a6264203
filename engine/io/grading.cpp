#include "engine/io/grading.h"
#include "engine/io/mission_file.h"

#include "engine/flight/headless_flight.h"
#include "engine/flight/simulation.h"
#include "engine/io/recording.h"
#include "engine/io/resources.h"
#include "engine/physics/units.h"
#include "pl0/compiler.h"
#include "vm/include_files.h"
#include "vm/program.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

namespace ofs {

namespace {

using json = nlohmann::json;

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    return clipText(text, 300);
}

std::string secondsText(double s) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f s", s);
    return text;
}

// The row of a flight that ran: its mission's verdict, the times, the scores.
void fillResult(GradeRow& row, const Mission& mission, const Simulation& sim) {
    const MissionProgress& p = sim.missionProgress();
    for (std::size_t i = 0; i < mission.objectives.size(); ++i)
        row.objectiveTimes_s.push_back(p.objectives[i].met
                                           ? std::optional(ticksToSeconds(p.objectives[i].metTick))
                                           : std::nullopt);
    const std::size_t bytes = sim.program() ? sim.program()->image.size() : 0;
    for (const MissionScore& score : mission.scores)
        row.scores.push_back(scoreValue(score, p, bytes));
    const vm::Machine& machine = sim.machine();
    if (p.status == MissionStatus::Failed && p.failure == MissionFailureKind::Fault) {
        row.status = "fault";
        std::string where;
        if (sim.program()) where = sim.program()->sourceLineText(machine.fault().pc);
        row.reason =
            oneLine("program fault at " + secondsText(ticksToSeconds(p.decidedTick)) + ": " +
                    machine.fault().message() + (where.empty() ? "" : " (" + where + ")"));
        return;
    }
    if (p.status == MissionStatus::Passed) {
        row.status = "passed";
        return;
    }
    row.status = "failed";
    if (p.status == MissionStatus::Failed) {
        row.reason = oneLine(missionReason(mission, p));
        return;
    }
    std::string unmet;
    for (std::size_t i = 0; i < mission.objectives.size(); ++i)
        if (!p.objectives[i].met && unmet.empty()) unmet = mission.objectives[i].text;
    row.reason = oneLine("the flight ends at " + secondsText(sim.time_s()) + " before '" + unmet +
                         "' was met");
}

GradeRow gradeProgram(const std::shared_ptr<const Mission>& mission, const std::string& file,
                      const std::string& source) {
    GradeRow row{file, "", "", {}, {}};
    // As ofs-cli run reads it: a .pl0 compiled, includes beside the file, then the library.
    auto program =
        std::make_shared<vm::Program>(pl0::assembleProgram(source, vm::fileOptions(file)));
    if (!program->ok()) {
        row.status = "assembly-error";
        for (const vm::Diagnostic& d : program->diagnostics)
            if (d.severity == vm::Diagnostic::Severity::Error) {
                row.reason = oneLine(file + ":" + std::to_string(d.line) + ":" +
                                     std::to_string(d.column) + ": error: " + d.message);
                break;
            }
        return row;
    }
    Simulation sim(mission->scenario, program);
    sim.setMission(mission);
    FlightOptions options;
    options.tMax_s = mission->tMax_s;
    options.keepHistory = false;
    options.stopAtMissionEnd = true;
    fly(sim, options);
    fillResult(row, *mission, sim);
    return row;
}

GradeRow gradeRecording(const std::shared_ptr<const Mission>& mission, const std::string& file,
                        const std::string& text, const std::filesystem::path& presetDir) {
    GradeRow row{file, "", "", {}, {}};
    Recording recording;
    Scenario scenario;
    std::vector<std::shared_ptr<const vm::Program>> programs;
    try {
        recording = parseRecording(text, file);
        scenario = recordedScenario(recording.scenario, presetDir);
    } catch (const std::exception& e) {
        row.status = "file-error";
        row.reason = oneLine(e.what());
        return row;
    }
    if (!recording.mission.empty() && recording.mission != mission->id) {
        row.status = "failed";
        row.reason =
            "a recording of mission '" + recording.mission + "', not '" + mission->id + "'";
        return row;
    }
    if (mission->scenarioSource != "inline" &&
        recording.scenario.source != mission->scenarioSource) {
        row.status = "failed";
        row.reason = oneLine("flown in scenario '" + recording.scenario.source +
                             "'; the mission flies in '" + mission->scenarioSource + "'");
        return row;
    }
    try {
        programs = assemblePrograms(recording);
    } catch (const std::exception& e) {
        row.status = "assembly-error";
        row.reason = oneLine(e.what());
        return row;
    }
    Simulation sim(scenario, programs.front(), recordedTelemetryBase(recording));
    sim.setMission(mission);
    FlightOptions options = recordedOptions(recording);
    options.keepHistory = false;
    ReplayObserver replay(recording, programs, nullptr);
    fly(sim, options, &replay);
    const ReplayCheck check = replay.finish(sim);
    if (!check.reproduced) {
        row.status = "replay-diverged";
        row.reason = oneLine(check.message);
        return row;
    }
    fillResult(row, *mission, sim);
    return row;
}

bool endsWith(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

} // namespace

GradeRow gradeFile(const std::shared_ptr<const Mission>& mission, const std::string& file,
                   const std::filesystem::path& presetDir) {
    const bool recording = endsWith(file, ".ofsflight");
    std::string text;
    try {
        text = readFileText(file, recording ? kMaxRecordingBytes : kMaxProgramBytes);
    } catch (const FileReadError& e) {
        return GradeRow{file, "file-error", oneLine(e.what()), {}, {}};
    }
    if (text.empty())
        return GradeRow{file, "file-error", "cannot read " + file + ": it is empty", {}, {}};
    try {
        return recording ? gradeRecording(mission, file, text, presetDir)
                         : gradeProgram(mission, file, text);
    } catch (const std::exception& e) {
        // Nothing above should throw past its own checks; a row still says what happened.
        return GradeRow{file, "file-error", oneLine(e.what()), {}, {}};
    }
}

std::vector<GradeRow> gradeFiles(const std::shared_ptr<const Mission>& mission,
                                 const std::vector<std::string>& files,
                                 const std::filesystem::path& presetDir, unsigned threads) {
    std::vector<GradeRow> rows(files.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < files.size(); i = next++)
            rows[i] = gradeFile(mission, files[i], presetDir);
    };
    const unsigned count =
        std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(files.size())));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < count; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
    return rows;
}

std::filesystem::path progressFile() {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    if (xdg && *xdg) return std::filesystem::path(xdg) / "ofs" / "progress.json";
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home && *home ? home : ".") / ".local" / "share" / "ofs" /
           "progress.json";
}

std::map<std::string, MissionRecord> readProgress(const std::filesystem::path& file) {
    std::map<std::string, MissionRecord> out;
    try {
        const json doc = parseJsonText(readFileText(file, kMaxMissionBytes), 8);
        if (!doc.is_object() || !doc.contains("missions") || !doc["missions"].is_object())
            return out;
        for (const auto& [id, entry] : doc["missions"].items()) {
            if (!entry.is_object()) continue;
            MissionRecord record;
            record.passed = entry.value("passed", false);
            if (entry.contains("best") && entry["best"].is_object())
                for (const auto& [name, value] : entry["best"].items())
                    if (value.is_number()) record.best[name] = value.get<double>();
            out[id] = record;
        }
    } catch (const std::exception&) {
        // A missing or damaged file is no progress yet, not an error.
    }
    return out;
}

bool recordPass(const Mission& mission, const std::vector<std::optional<double>>& scores,
                const std::filesystem::path& file) {
    std::map<std::string, MissionRecord> all = readProgress(file);
    MissionRecord& record = all[mission.id];
    record.passed = true;
    for (std::size_t i = 0; i < mission.scores.size() && i < scores.size(); ++i) {
        if (!scores[i]) continue;
        const std::string name(scoreMeasureName(mission.scores[i].measure));
        const auto old = record.best.find(name);
        const bool better = old == record.best.end() ||
                            (mission.scores[i].higherIsBetter ? *scores[i] > old->second
                                                              : *scores[i] < old->second);
        if (better) record.best[name] = *scores[i];
    }
    json missions = json::object();
    for (const auto& [id, r] : all) {
        json best = json::object();
        for (const auto& [name, value] : r.best)
            best[name] = value;
        missions[id] = {{"passed", r.passed}, {"best", best}};
    }
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    const std::filesystem::path temporary = file.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << json{{"missions", missions}}.dump(1) << "\n";
        if (!out) return false;
    }
    std::filesystem::rename(temporary, file, error);
    return !error;
}

} // namespace ofs
