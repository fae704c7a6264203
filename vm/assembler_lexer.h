// SPDX-License-Identifier: GPL-3.0-or-later
// Pass 1's lexing, inside the assembler (vm/assembler.cpp): one source line split into a
// Statement (labels, the mnemonic or directive, operands, db's text, include's path) with the
// errors it has, and the small helpers the assembler's messages share. Not a public interface.
#pragma once

#include "vm/isa.h"
#include "vm/program.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::vm::assembly {

struct Token {
    std::string_view text;
    int column = 0;    // 1-based
    int endColumn = 0; // one past the last character
};

enum class StatementKind { Empty, Instruction, Db, Dw, Dd, Byte, Equ, Org, Include, Invalid };

struct Directive {
    std::string_view name;
    StatementKind kind;
};

// `byte` is our extension: the only way to write a lone arbitrary byte, which the disassembler
// needs to reproduce any image exactly (db always appends a zero).
inline constexpr Directive kDirectives[] = {
    {"db", StatementKind::Db},           {"dw", StatementKind::Dw},   {"dd", StatementKind::Dd},
    {"byte", StatementKind::Byte},       {"equ", StatementKind::Equ}, {"org", StatementKind::Org},
    {"include", StatementKind::Include},
};

struct Statement {
    int line = 0;
    std::vector<Token> labels;
    StatementKind kind = StatementKind::Empty;
    Token word; // the mnemonic or directive as written
    const InstructionInfo* info = nullptr;
    std::vector<Token> operands;
    std::string data; // db's bytes, without the terminating zero; include's path
    int column = 0;
    int endColumn = 0;
    std::int64_t address = 0;
    std::int64_t size = 0;
    bool emits = false;  // placed in memory without overlap
    bool broken = false; // a syntax error is already reported; encode zeros, say nothing more
};

// Splits `text` (line `line`, numbered across all files) into a statement; its errors are
// appended to `diagnostics`.
Statement parseLine(std::string_view text, int line, std::vector<Diagnostic>& diagnostics);

// 'name', for messages.
std::string quoted(std::string_view s);
// The operands as the instruction's description names them: "rD, rS".
std::string signature(const InstructionInfo& info);
// "did you mean 'a', 'b' or 'c'?"; empty for no names.
std::string didYouMean(const std::vector<std::string>& names);

} // namespace ofs::vm::assembly
