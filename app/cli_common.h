// Small helpers shared by the ofs-cli subcommands: file I/O with clear errors, option parsing.
#pragma once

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

} // namespace ofs::cli
