// SPDX-License-Identifier: GPL-3.0-or-later
// The disassembler: byte-code back to text that the assembler turns into the same bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ofs::vm {

// Text that `assemble` turns back into exactly `image` (any image of at most 64,512 bytes, the
// most that fits below the telemetry block). Code is followed from address 0 through fall-through
// and jump targets (labelled `L_XXXX`); everything else is data: `db "..."` for printable text
// ending in a zero byte, `byte 0x.., ...` lines (the one directive added for this: db always
// appends a zero and dw/dd come in 4 or 8 bytes, so neither can end an image on any byte).
std::string disassemble(const std::vector<std::uint8_t>& image);

// One instruction at `address` as text ("add r0, r1"; jump targets in hex, "jz 0x0012"), and its
// size; size 0 (and text "byte 0xNN") when the bytes there are no valid instruction.
struct DisassembledInstruction {
    std::string text;
    int size = 0;
};
DisassembledInstruction disassembleOne(const std::uint8_t* bytes, std::size_t available);

} // namespace ofs::vm
