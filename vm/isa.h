// SPDX-License-Identifier: GPL-3.0-or-later
// The instruction set of the flight computer: ONE table that the assembler, the interpreter,
// the disassembler, the IDE's highlighter and completion, and docs/isa.md all read.
//
// Adding an instruction: one row in OFS_INSTRUCTION_TABLE plus its handler, the label
// `op<EnumName>` in Machine::execute (interpreter.cpp), which the dispatch table requires.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace ofs::vm {

// What an operand is in source and how many bytes it takes after the opcode.
enum class OperandKind : std::uint8_t {
    IntReg,   // r0..r15, 1 byte
    FloatReg, // f0..f15, 1 byte
    Imm32,    // integer literal, equ name or label, 4 bytes little-endian
    Float64,  // floating literal or label, 8 bytes IEEE double little-endian
    Address,  // jump target: label or number, 4 bytes little-endian
};

// X(enumName, mnemonic, opcode, operandCount, kind0, kind1, description, example)
// Unused operand kinds are written IntReg and ignored (operandCount says how many count).
#define OFS_INSTRUCTION_TABLE(X)                                                                   \
    X(Mov, "mov", 0x00, 2, IntReg, IntReg, "rD = rS", "mov r1, r2")                                \
    X(Fmov, "fmov", 0x01, 2, FloatReg, FloatReg, "fD = fS", "fmov f1, f2")                         \
    X(Set, "set", 0x03, 2, IntReg, Imm32, "rD = value (label, constant or literal)",               \
      "set r0, TM_ALTITUDE")                                                                       \
    X(Fset, "fset", 0x04, 2, FloatReg, Float64, "fD = value (floating literal)", "fset f0, 0.5")   \
    X(Ld, "ld", 0x05, 2, IntReg, IntReg, "rD = 32-bit word at address rA", "ld r1, r0")            \
    X(Fld, "fld", 0x06, 2, FloatReg, IntReg, "fD = double at address rA", "fld f0, r3")            \
    X(Bld, "bld", 0x07, 2, IntReg, IntReg, "rD = byte at address rA (zero-extended)",              \
      "bld r1, r0")                                                                                \
    X(St, "st", 0x08, 2, IntReg, IntReg, "word at address rA = rS", "st r0, r1")                   \
    X(Fst, "fst", 0x09, 2, IntReg, FloatReg, "double at address rA = fS", "fst r0, f1")            \
    X(Bst, "bst", 0x0A, 2, IntReg, IntReg, "byte at address rA = low byte of rS", "bst r0, r1")    \
    X(Add, "add", 0x0B, 2, IntReg, IntReg, "rD = rD + rS (wraps modulo 2^32)", "add r0, r1")       \
    X(Fadd, "fadd", 0x0C, 2, FloatReg, FloatReg, "fD = fD + fS", "fadd f0, f1")                    \
    X(Sub, "sub", 0x0D, 2, IntReg, IntReg, "rD = rD - rS (wraps modulo 2^32)", "sub r0, r1")       \
    X(Fsub, "fsub", 0x0E, 2, FloatReg, FloatReg, "fD = fD - fS", "fsub f0, f1")                    \
    X(Mul, "mul", 0x0F, 2, IntReg, IntReg, "rD = rD * rS (wraps modulo 2^32)", "mul r0, r1")       \
    X(Fmul, "fmul", 0x10, 2, FloatReg, FloatReg, "fD = fD * fS", "fmul f0, f1")                    \
    X(Div, "div", 0x11, 2, IntReg, IntReg, "rD = rD / rS, unsigned; by zero a fault",              \
      "div r0, r1")                                                                                \
    X(Fdiv, "fdiv", 0x12, 2, FloatReg, FloatReg, "fD = fD / fS (by zero gives an infinity)",       \
      "fdiv f0, f1")                                                                               \
    X(Mod, "mod", 0x13, 2, IntReg, IntReg, "rD = rD mod rS, unsigned; by zero a fault",            \
      "mod r0, r1")                                                                                \
    X(Vor, "vor", 0x14, 2, IntReg, IntReg, "rD = rD | rS", "vor r0, r1")                           \
    X(Vand, "vand", 0x15, 2, IntReg, IntReg, "rD = rD & rS", "vand r0, r1")                        \
    X(Vxor, "vxor", 0x16, 2, IntReg, IntReg, "rD = rD ^ rS", "vxor r0, r0")                        \
    X(Vnot, "vnot", 0x17, 1, IntReg, IntReg, "rD = ~rD", "vnot r0")                                \
    X(Vshl, "vshl", 0x18, 2, IntReg, IntReg, "rD = rD << (rS mod 32), logical", "vshl r0, r1")     \
    X(Vshr, "vshr", 0x19, 2, IntReg, IntReg, "rD = rD >> (rS mod 32), logical", "vshr r0, r1")     \
    X(Cmp, "cmp", 0x1A, 2, IntReg, IntReg, "ZF = (a == b), CF = (a < b) as signed 32-bit",         \
      "cmp r0, r1")                                                                                \
    X(Fcmp, "fcmp", 0x1B, 2, FloatReg, FloatReg,                                                   \
      "ZF = (a == b), CF = (a < b); with a NaN both are 0", "fcmp f0, f1")                         \
    X(Jz, "jz", 0x1C, 1, Address, IntReg, "jump if ZF (equal)", "jz done")                         \
    X(Jnz, "jnz", 0x1D, 1, Address, IntReg, "jump if not ZF (not equal)", "jnz loop")              \
    X(Jc, "jc", 0x1E, 1, Address, IntReg, "jump if CF (less than)", "jc loop")                     \
    X(Jnc, "jnc", 0x1F, 1, Address, IntReg, "jump if not CF (greater or equal)", "jnc done")       \
    X(Jbe, "jbe", 0x20, 1, Address, IntReg, "jump if ZF or CF (less or equal)", "jbe wait")        \
    X(Ja, "ja", 0x21, 1, Address, IntReg, "jump if neither ZF nor CF (greater than)", "ja climb")  \
    X(Jmp, "jmp", 0x22, 1, Address, IntReg, "jump", "jmp loop")                                    \
    X(Jmpr, "jmpr", 0x23, 1, IntReg, IntReg, "jump to the address in rA (also written jmp rA)",    \
      "jmpr r5")                                                                                   \
    X(Halt, "halt", 0x24, 0, IntReg, IntReg, "stop the program; the rocket keeps flying", "halt")  \
    X(Cmd, "cmd", 0x25, 2, IntReg, FloatReg, "put command (code rC, value fV) on the command bus", \
      "cmd r1, f0")                                                                                \
    X(Call, "call", 0x26, 1, Address, IntReg,                                                      \
      "sp -= 4; word at sp = address of the next instruction; jump", "call sqrt")                  \
    X(Ret, "ret", 0x27, 0, IntReg, IntReg, "PC = word at sp; sp += 4", "ret")                      \
    X(Push, "push", 0x28, 1, IntReg, IntReg, "sp -= 4; word at sp = rS", "push r4")                \
    X(Pop, "pop", 0x29, 1, IntReg, IntReg, "rD = word at sp; sp += 4", "pop r4")                   \
    X(Fpush, "fpush", 0x2A, 1, FloatReg, IntReg, "sp -= 8; double at sp = fS", "fpush f4")         \
    X(Fpop, "fpop", 0x2B, 1, FloatReg, IntReg, "fD = double at sp; sp += 8", "fpop f4")            \
    X(Getsp, "getsp", 0x2C, 1, IntReg, IntReg, "rD = sp", "getsp r0")                              \
    X(Setsp, "setsp", 0x2D, 1, IntReg, IntReg,                                                     \
      "sp = rS (from the end of the program to the top of the stack)", "setsp r0")                 \
    X(Sleep, "sleep", 0x2E, 1, FloatReg, IntReg,                                                   \
      "wait fS milliseconds of simulated time; the slice ends here", "sleep f0")                   \
    X(Out, "out", 0x2F, 1, IntReg, IntReg,                                                         \
      "print the NUL-terminated text at address rA (at most 256 bytes) on the console", "out r0")  \
    X(Outi, "outi", 0x30, 1, IntReg, IntReg, "print rS as a signed decimal on the console",        \
      "outi r1")                                                                                   \
    X(Outf, "outf", 0x31, 1, FloatReg, IntReg,                                                     \
      "print fS on the console, shortest text that reads back the same double", "outf f0")

enum class Opcode : std::uint8_t {
#define OFS_OPCODE_ENUM(name, mnemonic, code, count, k0, k1, desc, example) name = code,
    OFS_INSTRUCTION_TABLE(OFS_OPCODE_ENUM)
#undef OFS_OPCODE_ENUM
};

struct InstructionInfo {
    Opcode opcode;
    std::string_view mnemonic;
    std::uint8_t operandCount;
    std::array<OperandKind, 2> operands;
    std::string_view description;
    std::string_view example;

    // Bytes after the opcode byte, derived from the operand kinds.
    [[nodiscard]] constexpr int operandBytes() const {
        int bytes = 0;
        for (int i = 0; i < operandCount; ++i)
            bytes += operandSize(operands[i]);
        return bytes;
    }
    [[nodiscard]] constexpr int size() const { return 1 + operandBytes(); }

    static constexpr int operandSize(OperandKind kind) {
        switch (kind) {
        case OperandKind::IntReg:
        case OperandKind::FloatReg:
            return 1;
        case OperandKind::Imm32:
        case OperandKind::Address:
            return 4;
        case OperandKind::Float64:
            return 8;
        }
        return 0;
    }
};

inline constexpr InstructionInfo kInstructions[] = {
#define OFS_OPCODE_INFO(name, mnemonic, code, count, k0, k1, desc, example)                        \
    {Opcode::name, mnemonic, count, {OperandKind::k0, OperandKind::k1}, desc, example},
    OFS_INSTRUCTION_TABLE(OFS_OPCODE_INFO)
#undef OFS_OPCODE_INFO
};

// Register operands name r0..r15 and f0..f15; a byte above that is a bad-register fault.
inline constexpr int kRegisterCount = 16;

// Derived from the table so that a new row cannot outgrow what the interpreter assumes.
inline constexpr int kMaxInstructionSize = [] {
    int size = 0;
    for (const auto& info : kInstructions)
        size = info.size() > size ? info.size() : size;
    return size;
}();
inline constexpr std::uint8_t kMaxOpcode = [] {
    std::uint8_t highest = 0;
    for (const auto& info : kInstructions)
        highest = static_cast<std::uint8_t>(info.opcode) > highest
                      ? static_cast<std::uint8_t>(info.opcode)
                      : highest;
    return highest;
}();
// Two rows with one opcode would leave one of them unreachable.
static_assert(
    [] {
        bool seen[256] = {};
        for (const auto& info : kInstructions) {
            if (seen[static_cast<std::uint8_t>(info.opcode)]) return false;
            seen[static_cast<std::uint8_t>(info.opcode)] = true;
        }
        return true;
    }(),
    "two rows of OFS_INSTRUCTION_TABLE share an opcode");

// All instructions, in opcode order.
std::span<const InstructionInfo> instructions();
// Lookup by opcode byte; nullptr for a byte that is no instruction. O(1).
const InstructionInfo* instructionByOpcode(std::uint8_t opcode);
// Lookup by mnemonic, case-insensitive; nullptr when unknown.
const InstructionInfo* instructionByMnemonic(std::string_view mnemonic);
// A one-line operand signature for docs and tooltips, e.g. "rD, imm32|label".
std::string_view operandKindName(OperandKind kind);

} // namespace ofs::vm
