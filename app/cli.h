// SPDX-License-Identifier: GPL-3.0-or-later
// The subcommands of ofs-cli. Each adds itself, with its options, to the command line that
// main() parses (CLI11), and runs once its options are parsed, returning the exit code of
// ofs-cli: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error, 5 bad scenario;
// and 6 when `run --replay` does not reproduce its recording.
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace CLI {
class App;
}

namespace ofs {
struct Mission;
}

namespace ofs::cli {

enum ExitCode {
    kOk = 0,
    kAsmErrors = 1,
    kVmFault = 2,
    kUsage = 3,
    kFileError = 4,
    kBadScenario = 5,
    kReplayDiverged = 6
};

struct Subcommand {
    CLI::App* app;            // owned by the root command line
    std::function<int()> run; // the command itself, once `app` has parsed its options
};

Subcommand addAsmCommand(CLI::App& root);
Subcommand addDisasmCommand(CLI::App& root);
Subcommand addCompileCommand(CLI::App& root);
Subcommand addExecCommand(CLI::App& root);
Subcommand addRunCommand(CLI::App& root);       // cli_run.cpp (engine)
Subcommand addGradeCommand(CLI::App& root);     // cli_grade.cpp (engine)
Subcommand addMissionsCommand(CLI::App& root);  // cli_grade.cpp (engine)
Subcommand addEphemerisCommand(CLI::App& root); // cli_ephemeris.cpp (engine)

// The mission `idOrFile` names (a ladder id or a mission file) into `out`, or the exit code
// after saying why not: 4 for a file that cannot be read, 5 for a bad mission (cli_grade.cpp).
int loadCliMission(const std::string& idOrFile, std::shared_ptr<const Mission>& out);

} // namespace ofs::cli
