// SPDX-License-Identifier: GPL-3.0-or-later
// What the ofs-cli subcommands share: reading input files with clear errors and a size cap,
// assembling a program, and the CLI11 setup that gives every command the same help layout and
// the same usage errors (exit code 3).
#pragma once

#include "vm/program.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace ofs::cli {

// The most ofs-cli reads of a program (.asm or .bin): far beyond any flight program, and a
// bound on what a mistaken argument (/dev/zero, a disk image) can cost.
inline constexpr std::size_t kMaxProgramBytes = std::size_t{16} << 20;

// Reads a whole file of at most `maxBytes`, and never more than that from a stream; on failure
// (missing, a directory, too large) prints "ofs-cli: cannot read FILE: reason", returns nullopt.
std::optional<std::string> readFile(const std::string& path,
                                    std::size_t maxBytes = kMaxProgramBytes);

// Assembles `source`, read from `path`, printing every diagnostic as FILE:LINE:COL.
vm::Program assembleSource(const std::string& path, const std::string& source);
// Reads and assembles FILE. nullopt when the file could not be read (the reason is printed).
std::optional<vm::Program> assembleFile(const std::string& path);

// JSON as ofs-cli writes it: indented, and a file name that is not UTF-8 replaced rather than
// thrown over.
std::string jsonText(const nlohmann::json& value);
// What --json holds when the program does not assemble: the file, "state": "assembly-errors"
// and every diagnostic ({severity, line, column, message, hint}), so a grading script sees why.
nlohmann::json assemblyErrorsJson(const std::string& path, const vm::Program& program);

// The help layout, usage errors and help flag of ofs-cli; subcommands added to `root` after
// this inherit them. `footer` ends the help (the exit codes).
void configureApp(CLI::App& root, const std::string& footer);

// Prints "ofs-cli COMMAND: MESSAGE" and where the help is, on stderr; returns kUsage. For the
// usage errors found after parsing.
int usageError(const CLI::App& command, const std::string& message);

// Parses an option's value and stores it (cli_values.h); an error string for a bad value.
using ValueParser = std::function<std::string(const std::string&)>;

template <class T>
ValueParser storeInto(T& out, std::string (*parse)(std::string_view, T&)) {
    return [&out, parse](const std::string& text) { return parse(text, out); };
}
template <class T>
ValueParser storeInto(std::optional<T>& out, std::string (*parse)(std::string_view, T&)) {
    return [&out, parse](const std::string& text) {
        T value{};
        std::string error = parse(text, value);
        if (error.empty()) out = value;
        return error;
    };
}

// An option taking one value, given at most once, checked by `parse`: a bad value is a usage
// error that names the option.
CLI::Option* addValueOption(CLI::App& app, const std::string& name, ValueParser parse,
                            const std::string& valueName, const std::string& description);

} // namespace ofs::cli
