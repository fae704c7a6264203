// SPDX-License-Identifier: GPL-3.0-or-later
// One instruction's operands read from its bytes, as OFS_INSTRUCTION_TABLE lays them out. The
// interpreter's decode cache and the disassembler both call this, so what the VM runs and what
// the disassembler prints cannot disagree about a byte.
#pragma once

#include "vm/isa.h"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace ofs::vm {

enum class DecodeStatus : std::uint8_t {
    Ok,
    UnknownOpcode, // the first byte is no instruction
    Truncated,     // fewer bytes available than the instruction takes
    BadRegister,   // a register operand byte above the last register (see badRegister)
};

struct DecodedInstruction {
    DecodeStatus status = DecodeStatus::Truncated;
    const InstructionInfo* info = nullptr; // set unless UnknownOpcode (or nothing to read)
    int size = 0;                          // bytes, opcode included; set with info
    // registers[i] is operand i's register number; 0 where operand i is not a register.
    std::array<std::uint8_t, 2> registers{};
    std::uint32_t word = 0;       // the Imm32 or Address operand
    double value = 0;             // the Float64 operand
    std::uint8_t badRegister = 0; // the offending byte, for BadRegister
    [[nodiscard]] bool ok() const { return status == DecodeStatus::Ok; }
};

// word and value hold one operand each: no row may have two immediates.
static_assert(
    [] {
        for (const auto& info : kInstructions) {
            int immediates = 0;
            for (int i = 0; i < info.operandCount; ++i)
                immediates += info.operands[static_cast<std::size_t>(i)] != OperandKind::IntReg &&
                              info.operands[static_cast<std::size_t>(i)] != OperandKind::FloatReg;
            if (immediates > 1) return false;
        }
        return true;
    }(),
    "an instruction with two immediate operands needs a second field in DecodedInstruction");

namespace detail {
// Little-endian whatever the host: the machine's byte order is part of the ISA.
inline std::uint64_t readLittleEndian(const std::uint8_t* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
        v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    return v;
}
} // namespace detail

// Reads the instruction starting at bytes[0], with `available` bytes readable from there. The
// checks come in the order the VM reports them: unknown opcode, then truncation, then registers.
inline DecodedInstruction decodeInstruction(const std::uint8_t* bytes, std::size_t available) {
    DecodedInstruction d;
    if (available == 0) return d;
    d.info = instructionByOpcode(bytes[0]);
    if (!d.info) {
        d.status = DecodeStatus::UnknownOpcode;
        return d;
    }
    d.size = d.info->size();
    if (static_cast<std::size_t>(d.size) > available) return d;
    const std::uint8_t* p = bytes + 1;
    for (std::size_t i = 0; i < d.info->operandCount; ++i) {
        switch (d.info->operands[i]) {
        case OperandKind::IntReg:
        case OperandKind::FloatReg:
            if (*p >= kRegisterCount) {
                d.status = DecodeStatus::BadRegister;
                d.badRegister = *p;
                return d;
            }
            d.registers[i] = *p;
            p += 1;
            break;
        case OperandKind::Imm32:
        case OperandKind::Address:
            d.word = static_cast<std::uint32_t>(detail::readLittleEndian(p, 4));
            p += 4;
            break;
        case OperandKind::Float64:
            d.value = std::bit_cast<double>(detail::readLittleEndian(p, 8));
            p += 8;
            break;
        }
    }
    d.status = DecodeStatus::Ok;
    return d;
}

} // namespace ofs::vm
