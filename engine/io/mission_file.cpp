// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/mission_file.h"
#include "engine/io/scenario_file.h"

#include "engine/flight/headless_flight.h"
#include "engine/io/resources.h"
#include "engine/physics/units.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace ofs {

namespace {

using json = nlohmann::json;

constexpr std::string_view kFields[] = {"id",      "title",      "briefing", "scenario", "starter",
                                        "t_max_s", "objectives", "failures", "score",    "hints"};
constexpr std::string_view kObjectiveFields[] = {"id", "text", "when", "hold_s", "by_s"};
constexpr std::string_view kFailureFields[] = {"id", "text", "when"};
constexpr std::string_view kScoreFields[] = {"measure", "better"};
constexpr ScoreMeasure kMeasures[] = {ScoreMeasure::PropellantLeft, ScoreMeasure::ProgramBytes,
                                      ScoreMeasure::Instructions, ScoreMeasure::TimeToComplete};

bool isIdCharacter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
}

bool isMissionId(std::string_view id) {
    return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), isIdCharacter);
}

std::string seconds(double s) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f s", s);
    return text;
}

// Reads one mission document, naming the file and the field in every error.
class Reader {
public:
    Reader(std::string source, std::filesystem::path presetDir)
        : source_(std::move(source)), presetDir_(std::move(presetDir)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& message) const {
        throw MissionError(source_ + ": " + (field.empty() ? "" : field + ": ") + message);
    }
    [[noreturn]] void expected(const std::string& field, const std::string& form,
                               const json& got) const {
        fail(field, "expected " + form + ", got " + jsonPreview(got));
    }

    Mission read(const json& doc) {
        if (!doc.is_object()) expected("", "a JSON object at the top level", doc);
        checkKeys(doc, "", kFields);
        Mission m;
        m.id = requiredText(doc, "id");
        if (!isMissionId(m.id))
            fail("id", "expected letters, digits, '-' and '_' (at most 64), got " +
                           clipText(json(m.id).dump()));
        m.title = requiredText(doc, "title");
        m.briefing = readBriefing(doc);
        m.starter = optionalText(doc, "starter");
        if (!m.starter.empty() &&
            (m.starter.find('/') != std::string::npos ||
             m.starter.find('\\') != std::string::npos || m.starter[0] == '.'))
            fail("starter", "expected a file name beside the mission file, got " +
                                clipText(json(m.starter).dump()));
        m.tMax_s = number(doc, "t_max_s", 600.0, kMaxFlightTime_s);
        readScenario(doc, m);
        readObjectives(doc, m);
        readFailures(doc, m);
        readScores(doc, m);
        readHints(doc, m);
        return m;
    }

private:
    template <std::size_t N>
    void checkKeys(const json& object, const std::string& prefix,
                   const std::string_view (&known)[N]) const {
        for (const auto& [key, value] : object.items()) {
            if (std::find(std::begin(known), std::end(known), key) != std::end(known)) continue;
            std::string list;
            for (std::string_view k : known)
                list += (list.empty() ? "" : ", ") + std::string(k);
            fail(prefix + clipText(key), "unknown field; known fields: " + list);
        }
    }

    std::string text(const json& value, const std::string& field) const {
        if (!value.is_string()) expected(field, "a string", value);
        const auto& s = value.get_ref<const std::string&>();
        if (s.size() > kMaxMissionText) fail(field, "longer than " + byteSizeText(kMaxMissionText));
        return s;
    }

    std::string requiredText(const json& object, const std::string& key,
                             const std::string& prefix = {}) const {
        const auto it = object.find(key);
        if (it == object.end()) fail(prefix + key, "missing (a string)");
        std::string s = text(*it, prefix + key);
        if (s.empty()) fail(prefix + key, "is empty");
        return s;
    }

    std::string optionalText(const json& object, const std::string& key) const {
        const auto it = object.find(key);
        return it == object.end() ? std::string() : text(*it, key);
    }

    double number(const json& object, const std::string& key, double fallback, double high,
                  const std::string& prefix = {}) const {
        const auto it = object.find(key);
        if (it == object.end()) return fallback;
        if (!it->is_number()) expected(prefix + key, "a number of seconds", *it);
        const double x = it->get<double>();
        if (!(x > 0.0 && x <= high))
            fail(prefix + key, "expected a number above 0 and at most " + seconds(high) + ", got " +
                                   jsonPreview(*it));
        return x;
    }

    // A string, or an array of lines (easier to write in JSON).
    std::string readBriefing(const json& doc) const {
        const auto it = doc.find("briefing");
        if (it == doc.end()) fail("briefing", "missing (Markdown: a string or an array of lines)");
        if (it->is_string()) return text(*it, "briefing");
        if (!it->is_array()) expected("briefing", "a string or an array of lines", *it);
        std::string out;
        for (std::size_t i = 0; i < it->size(); ++i) {
            out += text((*it)[i], "briefing[" + std::to_string(i) + "]") + "\n";
            if (out.size() > kMaxMissionText)
                fail("briefing", "longer than " + byteSizeText(kMaxMissionText));
        }
        return out;
    }

    void readScenario(const json& doc, Mission& m) const {
        const auto it = doc.find("scenario");
        try {
            if (it == doc.end() || it->is_string()) {
                m.scenarioSource = it == doc.end() ? "earth" : it->get<std::string>();
                m.scenario = m.scenarioSource == computerOnlyScenario().name
                                 ? computerOnlyScenario()
                                 : loadPreset(m.scenarioSource, presetDir_);
            } else if (it->is_object()) {
                m.scenarioSource = "inline";
                m.scenarioText = it->dump();
                m.scenario = parseScenario(m.scenarioText, source_ + ": scenario", presetDir_);
            } else {
                expected("scenario", "a preset name or a scenario object", *it);
            }
        } catch (const ScenarioError& e) {
            const std::string what = e.what();
            if (what.rfind(source_, 0) == 0) throw MissionError(what);
            fail("scenario", what);
        }
        m.scenario.tMax_s = m.tMax_s;
    }

    // A condition on a quantity the mission's scenario does not have reads a constant (0 for
    // the Moon's distance without a Moon, the rates with commanded attitude, everything but
    // the clock without a rocket) or can never hold (`landed` without a surface to land on):
    // a mission that means nothing, refused.
    Condition condition(const json& object, const std::string& prefix, const Mission& m) const {
        const std::string when = requiredText(object, "when", prefix);
        ConditionError error;
        auto c = Condition::compile(when, &error, nullptr, ConditionNames::Mission);
        if (!c) fail(prefix + "when", error.text());
        if (const std::string why = missingQuantity(*c, m); !why.empty())
            fail(prefix + "when", why);
        return std::move(*c);
    }

    static std::string missingQuantity(const Condition& c, const Mission& m) {
        const Scenario& s = m.scenario;
        const std::string in = "scenario '" + m.scenarioSource + "'";
        for (const Condition::Instruction& i : c.code()) {
            using Op = Condition::Op;
            if (i.op == Op::Landed && (s.computerOnly || s.ground != GroundModel::Contact))
                return "'landed' can never hold: " + in +
                       " has no ground to land on (it needs \"ground\": \"contact\")";
            if (i.op == Op::Impacted && s.computerOnly)
                return "'impacted' can never hold: " + in + " is the computer alone, no rocket";
            if (i.op != Op::Telemetry) continue;
            const auto address = static_cast<vm::TelemetryAddress>(i.index);
            const std::string name = telemetryShortName(i.index);
            if (s.computerOnly && address != vm::TelemetryAddress::TM_TIMESTAMP)
                return "'" + name + "' is the rocket's, and " + in +
                       " is the computer alone (no rocket: only `time` reads)";
            if (address == vm::TelemetryAddress::TM_MOON_DIST && !s.moon)
                return "'" + name + "' reads 0: " + in + " has no Moon (\"moon\")";
            if ((address == vm::TelemetryAddress::TM_RATE_X ||
                 address == vm::TelemetryAddress::TM_RATE_Y ||
                 address == vm::TelemetryAddress::TM_RATE_Z) &&
                s.attitude != AttitudeModel::Dynamic)
                return "'" + name + "' reads 0: the attitude of " + in +
                       " is commanded (rates need \"attitude\": \"dynamic\")";
            if (address == vm::TelemetryAddress::TM_STAGE && !s.rocket.staged)
                return "'" + name + "' reads 0: the rocket of " + in +
                       " has one stage (no \"stages\")";
        }
        return {};
    }

    // "moon_dist" for TM_MOON_DIST: the word's name in the condition language (the table's).
    static std::string telemetryShortName(std::uint32_t address) {
        std::string name = "telemetry";
#define OFS_TM_NAME(tm, at, unit, desc, readout, conversion, condition, dock, version)             \
    if (address == (at)) name = condition;
        OFS_TELEMETRY_TABLE(OFS_TM_NAME)
#undef OFS_TM_NAME
        return name;
    }

    const json* array(const json& doc, const std::string& key, std::size_t most,
                      bool required) const {
        const auto it = doc.find(key);
        if (it == doc.end()) {
            if (required) fail(key, "missing (an array)");
            return nullptr;
        }
        if (!it->is_array()) expected(key, "an array", *it);
        if (it->size() > most) fail(key, "more than " + std::to_string(most) + " entries");
        return &*it;
    }

    template <typename Entry>
    void checkId(const std::vector<Entry>& so, const std::string& id,
                 const std::string& field) const {
        if (!isMissionId(id)) fail(field, "expected letters, digits, '-' and '_'");
        for (const Entry& e : so)
            if (e.id == id) fail(field, "a second entry with the id \"" + id + "\"");
    }

    void readObjectives(const json& doc, Mission& m) const {
        const json* list = array(doc, "objectives", kMaxMissionObjectives, true);
        if (list->empty()) fail("objectives", "a mission needs at least one objective");
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string prefix = "objectives[" + std::to_string(i) + "].";
            const json& o = (*list)[i];
            if (!o.is_object()) expected(prefix.substr(0, prefix.size() - 1), "an object", o);
            checkKeys(o, prefix, kObjectiveFields);
            MissionObjective objective;
            objective.id = requiredText(o, "id", prefix);
            checkId(m.objectives, objective.id, prefix + "id");
            objective.text = requiredText(o, "text", prefix);
            objective.when = condition(o, prefix, m);
            objective.hold_s = number(o, "hold_s", 0.0, kMaxFlightTime_s, prefix);
            objective.holdTicks = endTickOf(objective.hold_s);
            if (o.contains("by_s")) {
                objective.by_s = number(o, "by_s", 0.0, kMaxFlightTime_s, prefix);
                objective.byTick = static_cast<std::uint64_t>(
                    std::floor(*objective.by_s * kTicksPerSecond + 1e-9));
            }
            const double latest = objective.by_s.value_or(m.tMax_s);
            if (objective.hold_s > latest)
                fail(prefix + "hold_s", "a hold of " + seconds(objective.hold_s) +
                                            " cannot end by " + seconds(latest) +
                                            (objective.by_s ? " (its by_s)" : " (t_max_s)"));
            if (objective.by_s && *objective.by_s > m.tMax_s)
                fail(prefix + "by_s",
                     seconds(*objective.by_s) + " is after t_max_s (" + seconds(m.tMax_s) + ")");
            m.needsTelemetry = m.needsTelemetry || objective.when.readsTelemetry();
            m.objectives.push_back(std::move(objective));
        }
    }

    void readFailures(const json& doc, Mission& m) const {
        const json* list = array(doc, "failures", kMaxMissionFailures, false);
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string prefix = "failures[" + std::to_string(i) + "].";
            const json& f = (*list)[i];
            if (!f.is_object()) expected(prefix.substr(0, prefix.size() - 1), "an object", f);
            checkKeys(f, prefix, kFailureFields);
            MissionFailure failure;
            failure.id = requiredText(f, "id", prefix);
            checkId(m.failures, failure.id, prefix + "id");
            failure.text = requiredText(f, "text", prefix);
            failure.when = condition(f, prefix, m);
            m.needsTelemetry = m.needsTelemetry || failure.when.readsTelemetry();
            m.failures.push_back(std::move(failure));
        }
    }

    void readScores(const json& doc, Mission& m) const {
        const json* list = array(doc, "score", kMaxMissionScores, false);
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string prefix = "score[" + std::to_string(i) + "].";
            const json& s = (*list)[i];
            if (!s.is_object()) expected(prefix.substr(0, prefix.size() - 1), "an object", s);
            checkKeys(s, prefix, kScoreFields);
            const std::string name = requiredText(s, "measure", prefix);
            MissionScore score;
            const auto* found =
                std::find_if(std::begin(kMeasures), std::end(kMeasures),
                             [&](ScoreMeasure x) { return scoreMeasureName(x) == name; });
            if (found == std::end(kMeasures))
                fail(prefix + "measure", "expected one of propellant_t, program_bytes, "
                                         "instructions, time_s, got " +
                                             clipText(json(name).dump()));
            score.measure = *found;
            for (const MissionScore& other : m.scores)
                if (other.measure == score.measure) fail(prefix + "measure", "counted twice");
            const std::string better = s.contains("better") ? text(s["better"], prefix + "better")
                                       : score.measure == ScoreMeasure::PropellantLeft ? "higher"
                                                                                       : "lower";
            if (better != "higher" && better != "lower")
                fail(prefix + "better",
                     "expected \"higher\" or \"lower\", got " + clipText(json(better).dump()));
            score.higherIsBetter = better == "higher";
            m.scores.push_back(score);
        }
    }

    void readHints(const json& doc, Mission& m) const {
        const json* list = array(doc, "hints", kMaxMissionHints, false);
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i)
            m.hints.push_back(text((*list)[i], "hints[" + std::to_string(i) + "]"));
    }

    std::string source_;
    std::filesystem::path presetDir_;
};

} // namespace

Mission parseMission(std::string_view jsonText, std::string_view sourceName,
                     const std::filesystem::path& presetDir) {
    const std::string source(sourceName);
    if (jsonText.size() > kMaxMissionBytes)
        throw MissionError(source + ": larger than " + byteSizeText(kMaxMissionBytes));
    json doc;
    try {
        doc = parseJsonText(jsonText, kMaxMissionDepth);
    } catch (const JsonTextError& e) {
        throw MissionError(source + ": invalid JSON: " + e.what());
    }
    try {
        Mission mission = Reader(source, presetDir).read(doc);
        mission.sourceText = std::string(jsonText);
        return mission;
    } catch (const json::exception& e) {
        // Every read checks its type first; this only keeps the promise of MissionError alone.
        throw MissionError(source + ": " + clipText(e.what(), 200));
    }
}

Mission loadMissionFile(const std::filesystem::path& file, const std::filesystem::path& presetDir) {
    std::string text;
    try {
        text = readFileText(file, kMaxMissionBytes);
    } catch (const FileReadError& e) {
        throw MissionFileError(e.what());
    }
    if (text.empty()) throw MissionFileError("cannot read " + file.string() + ": it is empty");
    return parseMission(text, file.filename().string(), presetDir);
}

std::filesystem::path missionsDir() {
    return resourcesDir() / "missions";
}

std::vector<std::string> missionLadder(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "ladder.json";
    std::vector<std::string> ids;
    try {
        const json doc = parseJsonText(readFileText(file, kMaxMissionBytes), 4);
        if (!doc.is_array()) throw MissionError(file.string() + ": expected an array of ids");
        for (const json& id : doc) {
            if (!id.is_string() || !isMissionId(id.get<std::string>()))
                throw MissionError(file.string() + ": expected mission ids, got " +
                                   jsonPreview(id));
            ids.push_back(id.get<std::string>());
        }
    } catch (const FileReadError& e) {
        throw MissionFileError(e.what());
    } catch (const JsonTextError& e) {
        throw MissionError(file.string() + ": invalid JSON: " + e.what());
    }
    return ids;
}

Mission loadMission(std::string_view idOrFile, const std::filesystem::path& presetDir,
                    const std::filesystem::path& dir) {
    if (isMissionId(idOrFile) && !idOrFile.ends_with(".json")) {
        const std::filesystem::path file = dir / (std::string(idOrFile) + ".json");
        if (!std::filesystem::exists(file))
            throw MissionFileError("no mission named '" + std::string(idOrFile) + "' (in " +
                                   dir.string() + "; `ofs-cli missions` lists them)");
        return loadMissionFile(file, presetDir);
    }
    return loadMissionFile(std::filesystem::path(idOrFile), presetDir);
}

std::filesystem::path missionFilePath(std::string_view idOrFile, const std::filesystem::path& dir) {
    if (isMissionId(idOrFile) && !idOrFile.ends_with(".json"))
        return dir / (std::string(idOrFile) + ".json");
    return std::filesystem::path(idOrFile);
}

} // namespace ofs
