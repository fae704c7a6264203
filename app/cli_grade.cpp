// ofs-cli grade and ofs-cli missions: a class's files graded against one mission, and the
// ladder with the user's done marks. The grading itself is engine/io/grading.h.
#include "app/cli.h"
#include "app/cli_common.h"
#include "app/output_file.h"
#include "app/printable.h"

#include "engine/conditions/mission.h"
#include "engine/io/grading.h"
#include "engine/io/mission_file.h"
#include "engine/io/progress.h"
#include "engine/io/resources.h"

#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

namespace ofs::cli {

namespace {

constexpr const char* kGradeAbout = R"(grade a class's programs or recordings against a mission
Flies every FILE (a program, or a .ofsflight recording, which is replayed and checked) against
MISSION (an id such as first-orbit, or a mission file), in parallel on every core, and writes
one row per file: its status (passed, failed, assembly-error, fault, replay-diverged,
file-error), the reason, when each objective was met and the scores. A table on the terminal;
--csv and --json for scripts. Exit 0 when every file was graded, whatever the grades.)";

constexpr const char* kGradeExitCodes =
    R"(Exit codes: 0 every file graded, 3 bad usage, 4 the mission file cannot be read or an
output cannot be written, 5 a bad mission file.)";

constexpr const char* kMissionsAbout = R"(list the missions, in the order of the ladder
Each mission's id, title and whether you have passed it (from your progress file, which
`ofs-cli run --mission ID` updates).)";

struct GradeArgs {
    std::string mission;
    std::vector<std::string> files;
    std::string csvPath;
    std::string jsonPath;
    unsigned jobs = 0;
};

// The cores this process may run on (taskset and cgroups included), at least one.
unsigned coresAvailable() {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    return std::max(1u, std::thread::hardware_concurrency());
}

std::string number(double value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::vector<std::string> objectiveIds(const Mission& m) {
    std::vector<std::string> ids;
    for (const MissionObjective& o : m.objectives)
        ids.push_back(o.id);
    return ids;
}

std::vector<std::string> scoreNames(const Mission& m) {
    std::vector<std::string> names;
    for (const MissionScore& s : m.scores)
        names.emplace_back(scoreMeasureName(s.measure));
    return names;
}

std::string csvText(const Mission& m, const std::vector<GradeRow>& rows) {
    std::string out = "file,status,reason";
    for (const std::string& id : objectiveIds(m))
        out += "," + csvField(id + "_s");
    for (const std::string& name : scoreNames(m))
        out += "," + csvField(name);
    out += "\n";
    for (const GradeRow& row : rows) {
        out += csvField(row.file) + "," + row.status + "," + csvField(row.reason);
        for (std::size_t i = 0; i < m.objectives.size(); ++i)
            out += "," + (i < row.objectiveTimes_s.size() && row.objectiveTimes_s[i]
                              ? number(*row.objectiveTimes_s[i])
                              : std::string());
        for (std::size_t i = 0; i < m.scores.size(); ++i)
            out += "," + (i < row.scores.size() && row.scores[i] ? number(*row.scores[i])
                                                                 : std::string());
        out += "\n";
    }
    return out;
}

nlohmann::json rowsJson(const Mission& m, const std::vector<GradeRow>& rows) {
    nlohmann::json out = nlohmann::json::array();
    for (const GradeRow& row : rows) {
        nlohmann::json objectives = nlohmann::json::object(), scores = nlohmann::json::object();
        for (std::size_t i = 0; i < m.objectives.size(); ++i)
            objectives[m.objectives[i].id] =
                i < row.objectiveTimes_s.size() && row.objectiveTimes_s[i]
                    ? nlohmann::json(*row.objectiveTimes_s[i])
                    : nlohmann::json(nullptr);
        for (std::size_t i = 0; i < m.scores.size(); ++i)
            scores[std::string(scoreMeasureName(m.scores[i].measure))] =
                i < row.scores.size() && row.scores[i] ? nlohmann::json(*row.scores[i])
                                                       : nlohmann::json(nullptr);
        out.push_back({{"file", row.file},
                       {"mission", m.id},
                       {"status", row.status},
                       {"reason", row.reason},
                       {"objectives", objectives},
                       {"scores", scores}});
    }
    return out;
}

std::string pad(std::string text, std::size_t width) {
    if (text.size() < width) text.append(width - text.size(), ' ');
    return text;
}

// The table for people: one line a file, the times to a tenth of a second.
std::string tableText(const Mission& m, const std::vector<GradeRow>& rows) {
    std::vector<std::vector<std::string>> cells;
    std::vector<std::string> header{"file", "status"};
    for (const std::string& id : objectiveIds(m))
        header.push_back(id);
    for (const std::string& name : scoreNames(m))
        header.push_back(name);
    header.emplace_back("reason");
    cells.push_back(header);
    for (const GradeRow& row : rows) {
        std::vector<std::string> line{row.file, row.status};
        char text[40];
        for (std::size_t i = 0; i < m.objectives.size(); ++i) {
            const bool met = i < row.objectiveTimes_s.size() && row.objectiveTimes_s[i];
            if (met) std::snprintf(text, sizeof text, "%.1f s", *row.objectiveTimes_s[i]);
            line.emplace_back(met ? text : "-");
        }
        for (std::size_t i = 0; i < m.scores.size(); ++i) {
            const bool has = i < row.scores.size() && row.scores[i];
            if (has) std::snprintf(text, sizeof text, "%.6g", *row.scores[i]);
            line.emplace_back(has ? text : "-");
        }
        line.push_back(row.reason);
        cells.push_back(line);
    }
    std::vector<std::size_t> widths(header.size(), 0);
    for (const auto& line : cells)
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
            widths[i] = std::max(widths[i], line[i].size());
    std::string out = "Mission " + m.id + ": " + m.title + "\n";
    for (const auto& line : cells) {
        std::string text;
        for (std::size_t i = 0; i < line.size(); ++i)
            text += i + 1 < line.size() ? pad(line[i], widths[i] + 2) : line[i];
        while (!text.empty() && text.back() == ' ')
            text.pop_back();
        out += text + "\n";
    }
    return out;
}

} // namespace

int loadCliMission(const std::string& idOrFile, std::shared_ptr<const Mission>& out) {
    try {
        out = std::make_shared<const Mission>(loadMission(idOrFile, scenariosDir()));
    } catch (const MissionFileError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    } catch (const MissionError& e) {
        std::cerr << printable(e.what()) << "\n";
        return kBadScenario;
    }
    return kOk;
}

namespace {

int gradeCommand(const CLI::App& app, const GradeArgs& a) {
    if (a.files.empty()) return usageError(app, "no files to grade");
    if (a.csvPath == "-" && a.jsonPath == "-")
        return usageError(app, "--csv - and --json - cannot both go to standard output");
    OutputCheck outputs;
    for (const std::string& file : a.files)
        outputs.input(file);
    outputs.output("--csv", a.csvPath);
    outputs.output("--json", a.jsonPath);
    if (const int code = outputs.check()) return code;
    std::shared_ptr<const Mission> mission;
    if (const int code = loadCliMission(a.mission, mission)) return code;
    const unsigned threads = a.jobs > 0 ? a.jobs : coresAvailable();
    const std::vector<GradeRow> rows = gradeFiles(mission, a.files, scenariosDir(), threads);
    if (!a.csvPath.empty() && !writeOutput(a.csvPath, csvText(*mission, rows))) return kFileError;
    if (!a.jsonPath.empty() && !writeOutput(a.jsonPath, jsonText(rowsJson(*mission, rows))))
        return kFileError;
    if (a.csvPath != "-" && a.jsonPath != "-")
        std::cout << printableLines(tableText(*mission, rows));
    return kOk;
}

int missionsCommand() {
    std::vector<std::string> ids;
    try {
        ids = missionLadder();
    } catch (const MissionError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    }
    const auto progress = readProgress();
    int n = 0;
    for (const std::string& id : ids) {
        std::string title = "(cannot be read)";
        try {
            title = loadMission(id, scenariosDir()).title;
        } catch (const MissionError& e) {
            title += ": " + std::string(e.what());
        }
        const auto it = progress.find(id);
        const bool done = it != progress.end() && it->second.passed;
        char line[64];
        std::snprintf(line, sizeof line, "%2d  %s  %-14s  ", ++n, done ? "[x]" : "[ ]", id.c_str());
        std::cout << line << printable(title) << "\n";
    }
    std::cout << "\nProgress: " << printable(progressFile().string()) << "\n";
    return kOk;
}

} // namespace

Subcommand addGradeCommand(CLI::App& root) {
    auto a = std::make_shared<GradeArgs>();
    CLI::App* app = root.add_subcommand("grade", kGradeAbout);
    app->footer(kGradeExitCodes);
    app->add_option("MISSION", a->mission, "a mission id (ofs-cli missions) or a mission file")
        ->type_name("")
        ->required();
    app->add_option("FILE", a->files, "programs (.asm) and recordings (.ofsflight)")->type_name("");
    app->add_option("--csv", a->csvPath,
                    "write the rows as CSV to FILE, or to standard output\n"
                    "with -")
        ->type_name("FILE|-");
    app->add_option("--json", a->jsonPath,
                    "write the rows as JSON to FILE, or to standard\n"
                    "output with -")
        ->type_name("FILE|-");
    app->add_option("--jobs", a->jobs, "grade on N threads (default: every core available)")
        ->type_name("N")
        ->check(CLI::Range(1, 1024));
    return {app, [app, a] { return gradeCommand(*app, *a); }};
}

Subcommand addMissionsCommand(CLI::App& root) {
    CLI::App* app = root.add_subcommand("missions", kMissionsAbout);
    return {app, [] { return missionsCommand(); }};
}

} // namespace ofs::cli
