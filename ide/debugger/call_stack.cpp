// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/call_stack.h"

#include "vm/isa.h"
#include "vm/memory_map.h"

#include <cstring>

namespace ofs::ide {

namespace {

std::uint32_t wordAt(std::span<const std::uint8_t> memory, std::uint32_t address) {
    std::uint32_t v = 0;
    std::memcpy(&v, memory.data() + address, 4); // little-endian host, as the VM
    return v;
}

} // namespace

std::vector<CallFrame> callStack(const vm::Program& program, std::span<const std::uint8_t> memory,
                                 std::uint32_t sp, std::uint32_t top) {
    std::vector<CallFrame> frames;
    if (memory.size() < vm::kMemorySize) return frames;
    const auto callSize = static_cast<std::uint32_t>(
        vm::instructionByOpcode(static_cast<std::uint8_t>(vm::Opcode::Call))->size());
    for (std::uint32_t slot = sp; slot + 4 <= top && slot + 4 <= vm::kMemorySize; slot += 4) {
        const std::uint32_t back = wordAt(memory, slot);
        if (back < callSize || back > program.image.size()) continue;
        const std::uint32_t call = back - callSize;
        const vm::SourceSpan* span = program.spanAt(call);
        if (!span || !span->isCode || span->address != call || span->size != callSize ||
            memory[call] != static_cast<std::uint8_t>(vm::Opcode::Call))
            continue;
        frames.push_back(CallFrame{slot, back, call, wordAt(memory, call + 1)});
    }
    return frames;
}

} // namespace ofs::ide
