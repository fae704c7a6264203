// Small helpers shared by the ofs-cli subcommands: file I/O with clear errors, option parsing.
#pragma once

#include "vm/assembler.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ofs::cli {

// Reads a whole file; on failure prints "ofs-cli: cannot read FILE: reason" and returns nullopt.
std::optional<std::string> readFile(const std::string& path);
// Writes atomically (temporary file + rename) so a failed write never leaves half a file.
bool writeFileAtomic(const std::string& path, const std::string& data);
// "-" means standard output.
bool writeOutput(const std::string& path, const std::string& data);

// Parses an unsigned number (decimal or 0x hex); nullopt on anything else.
std::optional<std::uint64_t> parseUnsigned(const std::string& text);

bool isHelp(const std::string& arg);

// Prints "PREFIX: MESSAGE", a blank line and the subcommand's help on stderr; returns kUsage.
int usageError(const std::string& prefix, const std::string& message, const char* help);

// Reads and assembles FILE, printing every diagnostic as FILE:LINE:COL. nullopt when the file
// could not be read (the reason is printed).
std::optional<vm::Program> assembleFile(const std::string& path);

} // namespace ofs::cli
