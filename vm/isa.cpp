// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/isa.h"

#include <algorithm>
#include <cctype>

namespace ofs::vm {

namespace {

// Opcode byte -> table entry, built once; the interpreter never searches.
struct OpcodeIndex {
    std::array<const InstructionInfo*, 256> byOpcode{};
    constexpr OpcodeIndex() {
        for (const auto& info : kInstructions)
            byOpcode[static_cast<std::uint8_t>(info.opcode)] = &info;
    }
};
constexpr OpcodeIndex kIndex;

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

} // namespace

std::span<const InstructionInfo> instructions() {
    return kInstructions;
}

const InstructionInfo* instructionByOpcode(std::uint8_t opcode) {
    return kIndex.byOpcode[opcode];
}

const InstructionInfo* instructionByMnemonic(std::string_view mnemonic) {
    for (const auto& info : kInstructions)
        if (equalsIgnoreCase(info.mnemonic, mnemonic)) return &info;
    return nullptr;
}

std::string_view operandKindName(OperandKind kind) {
    switch (kind) {
    case OperandKind::IntReg:
        return "rN";
    case OperandKind::FloatReg:
        return "fN";
    case OperandKind::Imm32:
        return "imm32|label";
    case OperandKind::Float64:
        return "double";
    case OperandKind::Address:
        return "label|address";
    }
    return "?";
}

} // namespace ofs::vm
