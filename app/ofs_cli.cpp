// SPDX-License-Identifier: GPL-3.0-or-later
// ofs-cli: the headless front door: assemble, disassemble, execute, fly.
#include "app/cli.h"
#include "app/cli_common.h"
#include "app/printable.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace ofs::cli;

constexpr const char* kAbout = R"(the Orbital Flight Simulator, headless
Assembles, disassembles and runs flight programs, and flies them without the IDE.
Run 'ofs-cli COMMAND --help' for a command's options.)";

constexpr const char* kExitCodes =
    "Exit codes: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error,\n"
    "5 bad scenario, 6 the replay diverged from its recording (run --replay).";

// Where parsing ended: the subcommand parsed last, for its help and its usage errors.
const CLI::App& innermost(const CLI::App& app) {
    const auto& parsed = app.get_subcommands();
    return parsed.empty() ? app : innermost(*parsed.front());
}

const Subcommand* named(const std::vector<Subcommand>& commands, const std::string& name) {
    for (const Subcommand& command : commands)
        if (command.app->get_name() == name) return &command;
    return nullptr;
}

// `ofs-cli help [COMMAND]`, as in git.
int help(const CLI::App& root, const std::vector<Subcommand>& commands, int argc, char** argv) {
    if (argc < 3) {
        std::cout << root.help();
        return kOk;
    }
    const Subcommand* command = named(commands, argv[2]);
    if (!command) return usageError(root, "no command named '" + std::string(argv[2]) + "'");
    std::cout << command->app->help(root.get_name());
    return kOk;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App root(kAbout, "ofs-cli");
    configureApp(root, kExitCodes);
    root.require_subcommand(1);
    std::vector<Subcommand> commands{addAsmCommand(root), addCompileCommand(root),
                                     addDisasmCommand(root), addExecCommand(root)};
#ifdef OFS_HAVE_ENGINE
    commands.push_back(addRunCommand(root));
    commands.push_back(addGradeCommand(root));
    commands.push_back(addMissionsCommand(root));
    commands.push_back(addEphemerisCommand(root));
#endif
    for (const Subcommand& command : commands)
        command.app->group("Commands");

    if (argc < 2) {
        std::cerr << root.help();
        return kUsage;
    }
    const std::string first = argv[1];
    if (first == "help") return help(root, commands, argc, argv);
    if (first[0] != '-' && !named(commands, first))
        return usageError(root, "unknown command '" + first + "'");
    try {
        root.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << root.help();
        return kOk;
    } catch (const CLI::ParseError& error) {
        return usageError(innermost(root), error.what());
    }
    for (const Subcommand& command : commands)
        if (command.app->parsed()) return command.run();
    return kUsage;
}
