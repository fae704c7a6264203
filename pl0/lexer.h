// SPDX-License-Identifier: GPL-3.0-or-later
// Flight PL/0's tokens: names (keywords are names the parser knows), numbers, punctuation.
// Comments `{ … }` and `// …` are skipped; names are case-insensitive and kept in lower case.
#pragma once

#include "pl0/diagnostics.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::pl0 {

struct Token {
    enum class Kind { Name, Integer, Real, String, Symbol, End };
    Kind kind = Kind::End;
    std::string text; // a name in lower case; a symbol as written (":=", "<=", "(" …); a
                      // string's bytes, its escapes decoded
    std::int64_t intValue = 0;
    double realValue = 0.0;
    int line = 1;
    int column = 1;
    int length = 0;
};

// Longest source the compiler reads, and the longest name or number it keeps.
inline constexpr std::size_t kMaxSourceBytes = 4 * 1024 * 1024;
inline constexpr std::size_t kMaxTokenLength = 256;
// The most tokens a program may have. A program that fits in the flight computer's memory has
// far fewer (every statement is bytes of code); the limit bounds the compiler's memory, which
// grows with the tokens and the tree (`x:=1;` over 4 MiB needed 818 MB).
inline constexpr std::size_t kMaxTokens = 262'144;
// The longest string literal, in bytes after its escapes: what one `out` prints whole.
inline constexpr std::size_t kMaxStringBytes = 255;
// The hint of every "does not fit in 32 bits".
inline constexpr std::string_view kMaxIntegerHint =
    "the largest integer is 2147483647; write 2147483648.0 for a real";

std::vector<Token> tokenize(std::string_view source, Diagnostics& diagnostics);

} // namespace ofs::pl0
