// SPDX-License-Identifier: GPL-3.0-or-later
// The lexical rules of the assembly language, shared by the assembler and the disassembler so
// that what one prints the other reads back bit for bit, and by engine/'s condition and
// watchpoint parsers, so that a number or a "did you mean" reads the same in a breakpoint
// condition as in the program.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ofs::vm::text {

inline constexpr std::int64_t kMinImm32 = -2147483648LL;
inline constexpr std::int64_t kMaxImm32 = 4294967295LL;

bool isBlank(char c);
std::string_view trim(std::string_view s);
std::string toLower(std::string_view s);

// Letters, digits, '_' and '.', not starting with a digit.
bool isLabelName(std::string_view s);

// "r7" / "F12": a register-shaped token. `number` may be out of range (r16); the caller says so.
struct RegisterToken {
    char kind = 'r'; // 'r' or 'f', lower case
    int number = 0;  // capped at 1000 so absurd digit runs do not overflow
};
std::optional<RegisterToken> parseRegister(std::string_view token);

// Whether a token is meant as a number (starts with a digit, a sign or ".digit"), as opposed to a
// name; `.end` is a name, `.5` a number.
bool looksNumeric(std::string_view token);
// looksNumeric, or inf / infinity / nan with an optional sign (floating contexts only).
bool looksFloat(std::string_view token);

enum class NumberStatus { Ok, Bad, OutOfRange };
struct IntegerResult {
    NumberStatus status = NumberStatus::Bad;
    std::int64_t value = 0;
};
// Decimal or 0x hex, optionally signed. OutOfRange beyond what an int64 holds.
IntegerResult parseInteger(std::string_view token);

struct FloatResult {
    NumberStatus status = NumberStatus::Bad;
    double value = 0;
};
// Any C-style floating literal: 1, 1.5, -2e3, .5, 0x1p3, inf, nan, with an optional f/l suffix.
FloatResult parseFloat(std::string_view token);

// Shortest text that parseFloat turns back into the same double (".0" added to integral values
// so that they read as floating literals). NaN payloads do not survive; callers check.
std::string formatDouble(double value);

// Levenshtein distance and the length of the common prefix, for "did you mean" hints.
int editDistance(std::string_view a, std::string_view b);
int commonPrefix(std::string_view a, std::string_view b);
// A suggestion is worth making only when the word is close to the candidate.
bool closeEnough(int distance, std::string_view word);

// `db "..."` string body with the escapes the assembler reads (\n \t \r \0 \\ \" \xHH).
std::string escapeString(std::string_view bytes);

} // namespace ofs::vm::text
