// SPDX-License-Identifier: GPL-3.0-or-later
// The decode cache's entry and the dispatch values, shared by the machine's state side
// (vm/machine.cpp: invalidation, breakpoints) and the interpreter (vm/interpreter.cpp). Internal
// to vm/: nothing outside the machine needs it.
#pragma once

#include "vm/isa.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <type_traits>

namespace ofs::vm {

namespace detail {

inline constexpr const InstructionInfo& infoOf(Opcode opcode) {
    for (const auto& info : kInstructions)
        if (info.opcode == opcode) return info;
    return kInstructions[0]; // unreachable: every Opcode has its row
}
inline constexpr std::uint32_t sizeOf(Opcode opcode) {
    return static_cast<std::uint32_t>(infoOf(opcode).size());
}

// The conditional jumps and when each is taken, in one list: the plain jump handlers, the fused
// compare-and-jump handlers and the polling loop are all generated from it, so they cannot
// disagree, and nothing depends on where the jumps sit among the opcodes.
// X(enumName, condition on the locals zf and cf)
#define OFS_CONDITIONAL_JUMPS(X)                                                                   \
    X(Jz, zf)                                                                                      \
    X(Jnz, !zf)                                                                                    \
    X(Jc, cf)                                                                                      \
    X(Jnc, !cf)                                                                                    \
    X(Jbe, zf || cf)                                                                               \
    X(Ja, !zf && !cf)

#define OFS_JUMP_OPCODE(name, condition) Opcode::name,
inline constexpr Opcode kConditionalJumps[] = {OFS_CONDITIONAL_JUMPS(OFS_JUMP_OPCODE)};
#undef OFS_JUMP_OPCODE
inline constexpr std::uint16_t kJumpKinds = std::size(kConditionalJumps);

// A fused jump skips the jump's own decode, so they must all be laid out alike: opcode, address.
inline constexpr std::uint32_t kJumpSize = sizeOf(Opcode::Jz);
static_assert(std::ranges::all_of(kConditionalJumps, [](Opcode jump) {
    const InstructionInfo& info = infoOf(jump);
    return info.operandCount == 1 && info.operands[0] == OperandKind::Address &&
           static_cast<std::uint32_t>(info.size()) == kJumpSize;
}));

// The index of `byte` in kConditionalJumps, or -1 when it is no conditional jump.
inline constexpr int conditionalJumpKind(std::uint8_t byte) {
    for (int kind = 0; kind < kJumpKinds; ++kind)
        if (static_cast<std::uint8_t>(kConditionalJumps[kind]) == byte) return kind;
    return -1;
}

// Dispatch values: the markers first, from 0, so that a zeroed cache entry reads "undecoded"
// (the cache is allocated zeroed and never touched where no code runs), then every opcode byte
// at kOpcodeBase + byte, through an entry of its own (the invalid-opcode handler where the
// table has no row), so a marker can never collide with an instruction, whatever opcodes are
// added.
inline constexpr std::uint16_t kUndecoded = 0; // not decoded yet, or invalidated by a store
inline constexpr std::uint16_t kBreak = kUndecoded + 1; // a breakpoint sits here
// A polling loop `L: fld fA, rB / fcmp fX, fY / jcc L`, the way flight programs wait on
// telemetry. Within one slice nothing can change what it reads (no store, no cmd in the loop;
// the bus writes between slices), so once an iteration has jumped back every further one is
// identical: the VM counts them instead of running them. Same state, same instruction count.
inline constexpr std::uint16_t kPoll = kBreak + 1;
// Fused "compare, then conditional jump" pairs, the heart of every loop. One dispatch runs both
// (and counts both); one value per conditional jump after cmp, then the same after fcmp.
inline constexpr std::uint16_t kFusedCmp = kPoll + 1;
inline constexpr std::uint16_t kFusedFcmp = kFusedCmp + kJumpKinds;
inline constexpr std::uint16_t kMarkers = kFusedFcmp + kJumpKinds;
inline constexpr std::uint16_t kOpcodeBase = kMarkers;
inline constexpr std::size_t kDispatchValues = kOpcodeBase + 256;
static_assert(kMaxOpcode < 256);

// The dispatch value of the plain instruction whose opcode is `byte`.
inline constexpr std::uint16_t dispatchOf(std::uint8_t byte) {
    return static_cast<std::uint16_t>(kOpcodeBase + byte);
}

// Each handler knows its instruction's size, so the next one is found by adding a constant
// rather than by loading an address from the entry: the chain from one instruction to the next
// has no load on it.
template <Opcode opcode>
inline constexpr std::uint32_t kSizeOf = sizeOf(opcode);

inline constexpr std::uint32_t kCmpSize = sizeOf(Opcode::Cmp), kFcmpSize = sizeOf(Opcode::Fcmp);
inline constexpr std::uint32_t kFldSize = sizeOf(Opcode::Fld);
inline constexpr std::uint32_t kPollSize = kFldSize + kFcmpSize + kJumpSize;
// The longest byte run one cache entry depends on: a store there must invalidate it.
inline constexpr std::uint32_t kMaxDecodedSpan =
    std::max({kPollSize, kCmpSize + kJumpSize, kFcmpSize + kJumpSize,
              static_cast<std::uint32_t>(kMaxInstructionSize)});

// Decode cache entries cover every address plus one past the end, which stays undecoded so
// that falling off the end of memory is reported as a fault by decodeAt().
inline constexpr std::uint32_t kDecodedEntries = kMemorySize + 1;

// The cache is watched in pages: a page's flag is set when an entry starting in it is decoded
// and cleared when all are invalidated. A store whose bytes no decoded entry can depend on (the
// stack, data far from code) then costs two byte reads instead of clearing 11 to 18 entries,
// and reset, restore and copies touch only the pages that held code.
inline constexpr std::uint32_t kCodePageBits = 8;
inline constexpr std::uint32_t kCodePageSize = 1u << kCodePageBits;
inline constexpr std::uint32_t kCodePages = kMemorySize / kCodePageSize;
static_assert(kMaxDecodedSpan + 8 <= kCodePageSize, "a store's entries span at most two pages");

inline std::uint32_t loadWord(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v; // little-endian host (x86-64, ARM64): the byte order of the machine
}

inline double loadDouble(const std::uint8_t* p) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
}

} // namespace detail

// All zero is an undecoded entry: the cache is allocated with calloc.
struct Machine::Decoded {
    std::uint16_t op;   // what the interpreter dispatches on: a marker or dispatchOf(opcode)
    std::uint8_t a;     // operand 0's register
    std::uint8_t b;     // operand 1's register
    std::uint32_t next; // address of the following instruction (for the decoder)
    union {
        std::uint32_t imm;
        double fimm;
    };
};

// Clears the entries that a write to [address, address+size) may have changed: those starting
// up to kMaxDecodedSpan - 1 bytes before it, in pages that hold decoded entries.
inline void Machine::invalidate(std::uint32_t address, std::uint32_t size) {
    using namespace detail;
    const std::uint32_t first =
        address >= kMaxDecodedSpan - 1 ? address - (kMaxDecodedSpan - 1) : 0;
    const std::uint32_t last = std::min(address + size, kMemorySize);
    if (first >= last) return;
    for (std::uint32_t page = first >> kCodePageBits; page <= (last - 1) >> kCodePageBits; ++page) {
        if (!codePages_[page]) continue;
        const std::uint32_t end = std::min(last, (page + 1) << kCodePageBits);
        for (std::uint32_t i = std::max(first, page << kCodePageBits); i < end; ++i)
            decoded_[i].op = kUndecoded;
    }
}

} // namespace ofs::vm
