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

// Dispatch values. Every opcode byte dispatches as itself, through an entry of its own (the
// invalid-opcode handler where the table has no row), so the markers that follow can never
// collide with an instruction, whatever opcodes are added.
inline constexpr std::uint16_t kOpcodeValues = 256;
static_assert(kMaxOpcode < kOpcodeValues);
inline constexpr std::uint16_t kUndecoded =
    kOpcodeValues; // not decoded yet, or invalidated by a store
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
inline constexpr std::size_t kDispatchValues = kFusedFcmp + kJumpKinds;
static_assert(kUndecoded > kMaxOpcode && kBreak > kMaxOpcode && kPoll > kMaxOpcode &&
              kFusedCmp > kMaxOpcode);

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

struct Machine::Decoded {
    std::uint16_t op =
        detail::kUndecoded; // what the interpreter dispatches on: an opcode or a marker
    std::uint8_t a = 0;     // operand 0's register
    std::uint8_t b = 0;     // operand 1's register
    std::uint32_t next = 0; // address of the following instruction
    union {
        std::uint32_t imm;
        double fimm = 0.0;
    };
};

} // namespace ofs::vm
