// The subcommands of ofs-cli. Each takes the arguments after its name and returns the exit code
// of ofs-cli: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error, 5 bad scenario;
// and 6 when `run --replay` does not reproduce its recording.
#pragma once

#include <string>
#include <vector>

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

using Args = std::vector<std::string>;

int asmCommand(const Args& args);
int disasmCommand(const Args& args);
int execCommand(const Args& args);
int runCommand(const Args& args); // cli_run.cpp (engine)

} // namespace ofs::cli
