// SPDX-License-Identifier: GPL-3.0-or-later
// The interpreter: the decode cache's filling (fused pairs, the polling loop) and the hot
// loop, Machine::run/execute (docs/design.md, "The interpreter").
#include "vm/console.h"
#include "vm/decode_cache.h"
#include "vm/machine.h"
#include "vm/operand_decoder.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace ofs::vm {

using namespace detail;

// Decodes the instruction at pc into the cache. On a bad instruction records the fault
// (state Faulted) and returns false.
bool Machine::decodeAt(std::uint32_t pc) {
    static_assert(sizeof(Decoded) == 16, "four entries to a cache line");
    auto raise = [&](FaultKind kind, std::uint32_t value) {
        fault_ = Fault{kind, pc, value};
        state_ = MachineState::Faulted;
        return false;
    };
    if (pc >= kMemorySize) return raise(FaultKind::PcOutOfRange, pc);
    const DecodedInstruction in = decodeInstruction(memory_.data() + pc, kMemorySize - pc);
    switch (in.status) {
    case DecodeStatus::Ok:
        break;
    case DecodeStatus::UnknownOpcode:
        return raise(FaultKind::UnknownOpcode, memory_[pc]);
    case DecodeStatus::Truncated:
        return raise(FaultKind::PcOutOfRange, pc);
    case DecodeStatus::BadRegister:
        return raise(FaultKind::BadRegister, in.badRegister);
    }

    Decoded d{};
    d.a = in.registers[0];
    d.b = in.registers[1];
    d.next = pc + static_cast<std::uint32_t>(in.size);
    const auto& kinds = in.info->operands;
    if (std::find(kinds.begin(), kinds.begin() + in.info->operandCount, OperandKind::Float64) !=
        kinds.begin() + in.info->operandCount)
        d.fimm = in.value;
    else
        d.imm = in.word;
    d.op = hasBreakpoint(pc) ? kBreak : fusedOpcode(pc, d);
    decoded_[pc] = d;
    codePages_[pc >> kCodePageBits] = 1;
    // An entry may depend on up to kMaxDecodedSpan bytes from pc (a fused jump, a polling
    // loop), not only on its own instruction: once any of those lie in the telemetry block, the
    // bus's writes there must invalidate, exactly as invalidate() assumes for stores.
    if (pc + kMaxDecodedSpan > telemetryBase_) telemetryDecoded_ = true;
    return true;
}

// For a cmp/fcmp followed by a conditional jump that has no breakpoint of its own, the fused
// dispatch value, with the jump's target in d.imm; otherwise the plain opcode. A store into
// the jump's bytes invalidates this entry too (they lie within kMaxDecodedSpan of pc).
std::uint16_t Machine::fusedOpcode(std::uint32_t pc, Decoded& d) const {
    const std::uint8_t opcode = memory_[pc];
    if (opcode == static_cast<std::uint8_t>(Opcode::Fld)) return pollOpcode(pc, d);
    if (opcode != static_cast<std::uint8_t>(Opcode::Cmp) &&
        opcode != static_cast<std::uint8_t>(Opcode::Fcmp))
        return dispatchOf(opcode);
    const std::uint32_t jumpPc = d.next;
    if (hasBreakpoint(jumpPc)) return dispatchOf(opcode);
    const DecodedInstruction jump =
        decodeInstruction(memory_.data() + jumpPc, kMemorySize - jumpPc);
    const int kind = jump.ok() ? conditionalJumpKind(memory_[jumpPc]) : -1;
    if (kind < 0 || jump.word >= kMemorySize) return dispatchOf(opcode); // the jump faults
    d.imm = jump.word;
    const std::uint16_t base =
        opcode == static_cast<std::uint8_t>(Opcode::Cmp) ? kFusedCmp : kFusedFcmp;
    return static_cast<std::uint16_t>(base + kind);
}

// For `pc: fld / fcmp / jcc pc` with no breakpoint inside, kPoll with fcmp's registers and the
// jump's opcode packed in d.imm; otherwise plain fld.
std::uint16_t Machine::pollOpcode(std::uint32_t pc, Decoded& d) const {
    const std::uint16_t fld = dispatchOf(static_cast<std::uint8_t>(Opcode::Fld));
    const std::uint32_t cmpPc = pc + kFldSize, jumpPc = cmpPc + kFcmpSize;
    if (pc + kPollSize > kMemorySize || hasBreakpoint(cmpPc) || hasBreakpoint(jumpPc)) return fld;
    const std::uint8_t* m = memory_.data();
    const DecodedInstruction cmp = decodeInstruction(m + cmpPc, kMemorySize - cmpPc);
    if (!cmp.ok() || cmp.info->opcode != Opcode::Fcmp) return fld;
    const DecodedInstruction jump = decodeInstruction(m + jumpPc, kMemorySize - jumpPc);
    if (!jump.ok() || conditionalJumpKind(m[jumpPc]) < 0 || jump.word != pc) return fld;
    d.imm = static_cast<std::uint32_t>(cmp.registers[0]) |
            static_cast<std::uint32_t>(cmp.registers[1]) << 8 |
            static_cast<std::uint32_t>(m[jumpPc]) << 16;
    return kPoll;
}

namespace {
// The clock a sleep reads and waits on: the telemetry word the bus writes each tick.
constexpr std::uint32_t kClockAddress = static_cast<std::uint32_t>(TelemetryAddress::TM_TIMESTAMP);
} // namespace

RunResult Machine::run(std::uint64_t budget, CommandSink* bus, ConsoleSink* console) {
    if (state_ == MachineState::Halted) return {StopReason::Halted, 0};
    if (state_ == MachineState::Faulted) return {StopReason::Fault, 0};
    if (sleep_.asleep) {
        if (!(readDouble(kClockAddress) >= sleep_.wake_ms)) return {StopReason::Sleeping, 0};
        sleep_ = Sleep{};
    }
    if (budget == 0) return {StopReason::Budget, 0};
    // The hot loop counts down in a signed register; 2^63 instructions is centuries anyway.
    budget = std::min<std::uint64_t>(budget, std::numeric_limits<std::int64_t>::max());
    RunResult result = execute(budget, bus, console);
    instructionCount_ += result.executed;
    return result;
}

namespace {

using DispatchTable = std::array<void*, kDispatchValues>;

// The markers from 0, then every opcode byte at dispatchOf(byte) to its row's handler (`byRow`,
// in table order) or to `invalid`. The array sizes are checked by the parameter types.
DispatchTable makeDispatchTable(void* const (&byRow)[std::size(kInstructions)], void* invalid,
                                void* const (&markers)[kMarkers]) {
    DispatchTable table;
    table.fill(invalid);
    std::copy(std::begin(markers), std::end(markers), table.begin());
    for (std::size_t row = 0; row < std::size(kInstructions); ++row)
        table[dispatchOf(static_cast<std::uint8_t>(kInstructions[row].opcode))] = byRow[row];
    return table;
}

} // namespace

// The interpreter uses GCC/Clang labels-as-values (computed goto), a documented extension; only
// this function needs it, the rest of the file stays -Wpedantic clean.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"

// The hot loop (clox style): registers and PC in locals, one indirect jump per instruction,
// nothing allocated, no lookups. Each handler ends by dispatching the next instruction.
RunResult Machine::execute(const std::uint64_t budget, CommandSink* const bus,
                           ConsoleSink* const console) {
    static_assert(std::tuple_size_v<decltype(Registers::r)> == kRegisterCount &&
                  std::tuple_size_v<decltype(Registers::f)> == kRegisterCount);
    std::uint32_t r[kRegisterCount];
    double f[kRegisterCount];
    std::copy(regs_.r.begin(), regs_.r.end(), r);
    std::copy(regs_.f.begin(), regs_.f.end(), f);
    bool zf = regs_.zf;
    bool cf = regs_.cf;
    std::uint8_t* const mem = memory_.data();
    Decoded* const code = decoded_.get();
    // The PC is `ins`, the entry of the instruction about to run: pc = ins - code. A host may
    // have set any PC; past the end it is the entry one past memory, which faults.
    const Decoded* ins = code + std::min(regs_.pc, kMemorySize);
    const Decoded* const startIns = ins;
    // The stack pointer in a local too: call/ret/push/pop chain through it.
    std::uint32_t sp = regs_.sp;
    // Neither changes while the loop runs: no instruction sets them, and the bus cannot reach
    // the machine (a breakpoint filter is asked again below, in case it could).
    bool watching = !watchpoints_.empty();
    const std::uint32_t stackLimit = stackLimit_;
    // The telemetry block's first byte and the stack's top, in a register: stores and the stack
    // compare with it as they compared with a constant.
    const std::uint32_t top = telemetryBase_;
    // Signed, so one decrement-and-branch per instruction does the budget check.
    std::int64_t remaining = static_cast<std::int64_t>(budget);
    RunResult result;
    if (regs_.pc > kMemorySize) {
        fault_ = Fault{FaultKind::PcOutOfRange, regs_.pc, regs_.pc};
        state_ = MachineState::Faulted;
        result.reason = StopReason::Fault;
        return result;
    }

    // GCC/Clang "labels as values": one indirect jump per handler predicts far better than a
    // single switch. Each row's handler is the label `op` + its enum name, so a row without a
    // handler does not compile; the table puts it at the row's opcode, whatever the order.
#define OFS_HANDLER_ADDRESS(name, mnemonic, code, count, k0, k1, desc, example) &&op##name,
    static void* const kInstructionHandlers[] = {OFS_INSTRUCTION_TABLE(OFS_HANDLER_ADDRESS)};
#undef OFS_HANDLER_ADDRESS
#define OFS_FUSED_CMP_ADDRESS(name, condition) &&cmp##name,
#define OFS_FUSED_FCMP_ADDRESS(name, condition) &&fcmp##name,
    // In the order of the marker values: kUndecoded, kBreak, kPoll, kFusedCmp.., kFusedFcmp..
    // clang-format off
    static void* const kMarkerHandlers[] = {&&opUndecoded, &&opBreak, &&opPoll,
        OFS_CONDITIONAL_JUMPS(OFS_FUSED_CMP_ADDRESS) OFS_CONDITIONAL_JUMPS(OFS_FUSED_FCMP_ADDRESS)};
    // clang-format on
#undef OFS_FUSED_CMP_ADDRESS
#undef OFS_FUSED_FCMP_ADDRESS
    static const DispatchTable kTargets =
        makeDispatchTable(kInstructionHandlers, &&opInvalid, kMarkerHandlers);

#define OFS_PC() static_cast<std::uint32_t>(ins - code)
#define OFS_DISPATCH()                                                                             \
    do {                                                                                           \
        if (--remaining < 0) goto stopBudget;                                                      \
        goto* kTargets[ins->op];                                                                   \
    } while (0)
// The next instruction of the handler for `name`: its entry is kSizeOf<name> entries on.
#define OFS_NEXT(name)                                                                             \
    do {                                                                                           \
        ins += kSizeOf<Opcode::name>;                                                              \
        OFS_DISPATCH();                                                                            \
    } while (0)
// The faulting instruction did not execute: give its budget unit back.
#define OFS_FAULT(kind, value)                                                                     \
    do {                                                                                           \
        fault_ = Fault{kind, OFS_PC(), static_cast<std::uint32_t>(value)};                         \
        state_ = MachineState::Faulted;                                                            \
        ++remaining;                                                                               \
        result.reason = StopReason::Fault;                                                         \
        goto stop;                                                                                 \
    } while (0)
#define OFS_JUMP_IF(name, condition)                                                               \
    do {                                                                                           \
        if (condition) {                                                                           \
            if (ins->imm >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, ins->imm);             \
            ins = code + ins->imm;                                                                 \
            OFS_DISPATCH();                                                                        \
        }                                                                                          \
        OFS_NEXT(name);                                                                            \
    } while (0)
// A store's bytes at [address, address+size): only entries in pages that hold code need
// invalidating, which for the stack and most data is none.
#define OFS_INVALIDATE(address, size)                                                              \
    do {                                                                                           \
        const std::uint32_t low =                                                                  \
            (address) >= kMaxDecodedSpan - 1 ? (address) - (kMaxDecodedSpan - 1) : 0;              \
        if (codePages_[low >> kCodePageBits] |                                                     \
            codePages_[((address) + (size)-1) >> kCodePageBits])                                   \
            invalidate((address), (size));                                                         \
    } while (0)
// After a store or a push: a watchpoint over the bytes just written stops the run there.
#define OFS_STOP_IF_WATCHED(address, size)                                                         \
    if (watching && watched((address), (size))) {                                                  \
        result.reason = StopReason::Watchpoint;                                                    \
        result.watchAddress = (address);                                                           \
        result.watchSize = (size);                                                                 \
        goto stop;                                                                                 \
    }
#define OFS_STORE(name, size, valuePtr)                                                            \
    do {                                                                                           \
        const std::uint32_t address = r[ins->a];                                                   \
        if (address > kMemorySize - (size)) OFS_FAULT(FaultKind::MemoryOutOfRange, address);       \
        if (address + (size) > top) OFS_FAULT(FaultKind::TelemetryWrite, address);                 \
        std::memcpy(mem + address, (valuePtr), (size));                                            \
        OFS_INVALIDATE(address, (size));                                                           \
        ins += kSizeOf<Opcode::name>;                                                              \
        OFS_STOP_IF_WATCHED(address, (size));                                                      \
        OFS_DISPATCH();                                                                            \
    } while (0)
// A push: the new top must stay at or above the end of the program. A host may have set any
// sp (setRegisters), so one above the stack's top is refused too, before memory is touched.
#define OFS_PUSH(size, valuePtr, target)                                                           \
    do {                                                                                           \
        if (sp > top) OFS_FAULT(FaultKind::StackUnderflow, sp);                                    \
        if (sp < stackLimit + (size)) OFS_FAULT(FaultKind::StackOverflow, sp - (size));            \
        const std::uint32_t address = sp - (size);                                                 \
        std::memcpy(mem + address, (valuePtr), (size));                                            \
        sp = address;                                                                              \
        OFS_INVALIDATE(address, (size));                                                           \
        ins = (target);                                                                            \
        OFS_STOP_IF_WATCHED(address, (size));                                                      \
        OFS_DISPATCH();                                                                            \
    } while (0)
// A pop or ret reads `size` bytes at sp, all below the stack's top.
#define OFS_POP_CHECK(size)                                                                        \
    if (sp > top - (size)) OFS_FAULT(FaultKind::StackUnderflow, sp)
#define OFS_LOAD_CHECK(size)                                                                       \
    const std::uint32_t address = r[ins->b];                                                       \
    if (address > kMemorySize - (size)) OFS_FAULT(FaultKind::MemoryOutOfRange, address)

    OFS_DISPATCH();

opMov:
    r[ins->a] = r[ins->b];
    OFS_NEXT(Mov);
opFmov:
    f[ins->a] = f[ins->b];
    OFS_NEXT(Fmov);
opSet:
    r[ins->a] = ins->imm;
    OFS_NEXT(Set);
opFset:
    f[ins->a] = ins->fimm;
    OFS_NEXT(Fset);
opLd : {
    OFS_LOAD_CHECK(4);
    r[ins->a] = loadWord(mem + address);
    OFS_NEXT(Ld);
}
opFld : {
    OFS_LOAD_CHECK(8);
    f[ins->a] = loadDouble(mem + address);
    OFS_NEXT(Fld);
}
opBld : {
    OFS_LOAD_CHECK(1);
    r[ins->a] = mem[address];
    OFS_NEXT(Bld);
}
opSt : {
    const std::uint32_t value = r[ins->b];
    OFS_STORE(St, 4, &value);
}
opFst : {
    const double value = f[ins->b];
    OFS_STORE(Fst, 8, &value);
}
opBst : {
    const std::uint8_t value = static_cast<std::uint8_t>(r[ins->b]);
    OFS_STORE(Bst, 1, &value);
}
opAdd:
    r[ins->a] += r[ins->b];
    OFS_NEXT(Add);
opFadd:
    f[ins->a] += f[ins->b];
    OFS_NEXT(Fadd);
opSub:
    r[ins->a] -= r[ins->b];
    OFS_NEXT(Sub);
opFsub:
    f[ins->a] -= f[ins->b];
    OFS_NEXT(Fsub);
opMul:
    r[ins->a] *= r[ins->b];
    OFS_NEXT(Mul);
opFmul:
    f[ins->a] *= f[ins->b];
    OFS_NEXT(Fmul);
opDiv:
    if (r[ins->b] == 0) OFS_FAULT(FaultKind::DivisionByZero, r[ins->a]);
    r[ins->a] /= r[ins->b];
    OFS_NEXT(Div);
opFdiv:
    f[ins->a] /= f[ins->b];
    OFS_NEXT(Fdiv);
opMod:
    if (r[ins->b] == 0) OFS_FAULT(FaultKind::DivisionByZero, r[ins->a]);
    r[ins->a] %= r[ins->b];
    OFS_NEXT(Mod);
opVor:
    r[ins->a] |= r[ins->b];
    OFS_NEXT(Vor);
opVand:
    r[ins->a] &= r[ins->b];
    OFS_NEXT(Vand);
opVxor:
    r[ins->a] ^= r[ins->b];
    OFS_NEXT(Vxor);
opVnot:
    r[ins->a] = ~r[ins->a];
    OFS_NEXT(Vnot);
opVshl:
    r[ins->a] <<= (r[ins->b] & 31u);
    OFS_NEXT(Vshl);
opVshr:
    r[ins->a] >>= (r[ins->b] & 31u);
    OFS_NEXT(Vshr);
opCmp : {
    const auto a = static_cast<std::int32_t>(r[ins->a]);
    const auto b = static_cast<std::int32_t>(r[ins->b]);
    zf = a == b;
    cf = a < b;
    OFS_NEXT(Cmp);
}
opFcmp : {
    const double a = f[ins->a];
    const double b = f[ins->b];
    zf = a == b; // both false when either is NaN
    cf = a < b;
    OFS_NEXT(Fcmp);
}
// Fused pairs, cmp<Jump> and fcmp<Jump>. With budget for only one instruction left, run the
// plain compare.
#define OFS_FUSED(label, plain, compareType, regs, condition)                                      \
    label : {                                                                                      \
        if (remaining == 0) goto op##plain;                                                        \
        --remaining;                                                                               \
        const auto a = static_cast<compareType>(regs[ins->a]);                                     \
        const auto b = static_cast<compareType>(regs[ins->b]);                                     \
        zf = a == b;                                                                               \
        cf = a < b;                                                                                \
        ins = (condition) ? code + ins->imm : ins + (kSizeOf<Opcode::plain> + kJumpSize);          \
        OFS_DISPATCH();                                                                            \
    }
#define OFS_FUSED_CMP(name, condition) OFS_FUSED(cmp##name, Cmp, std::int32_t, r, condition)
#define OFS_FUSED_FCMP(name, condition) OFS_FUSED(fcmp##name, Fcmp, double, f, condition)
    OFS_CONDITIONAL_JUMPS(OFS_FUSED_CMP)
    OFS_CONDITIONAL_JUMPS(OFS_FUSED_FCMP)
#undef OFS_FUSED_CMP
#undef OFS_FUSED_FCMP
#undef OFS_FUSED

opPoll : {
    // One real iteration (fld, fcmp, jump) needs 3 budget units; with less run plain fld.
    if (remaining < 2) goto opFld;
    OFS_LOAD_CHECK(8);
    remaining -= 2;
    f[ins->a] = loadDouble(mem + address);
    const double a = f[ins->imm & 0xFF];
    const double b = f[(ins->imm >> 8) & 0xFF];
    zf = a == b;
    cf = a < b;
    bool taken = false;
    switch (static_cast<Opcode>(ins->imm >> 16)) {
#define OFS_POLL_JUMP(name, condition)                                                             \
    case Opcode::name:                                                                             \
        taken = (condition);                                                                       \
        break;
        OFS_CONDITIONAL_JUMPS(OFS_POLL_JUMP)
#undef OFS_POLL_JUMP
    default:
        break; // pollOpcode() packs only conditional jumps
    }
    if (!taken) {
        ins += kPollSize;
        OFS_DISPATCH();
    }
    // Back at pc with the same state: the whole iterations left in the budget change nothing.
    remaining -= (remaining / 3) * 3;
    OFS_DISPATCH();
}
#define OFS_CONDITIONAL_JUMP(name, condition) op##name : OFS_JUMP_IF(name, condition);
    OFS_CONDITIONAL_JUMPS(OFS_CONDITIONAL_JUMP)
#undef OFS_CONDITIONAL_JUMP
opJmp:
    OFS_JUMP_IF(Jmp, true);
opJmpr : {
    const std::uint32_t target = r[ins->a];
    if (target >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, target);
    ins = code + target;
    OFS_DISPATCH();
}
opHalt:
    // PC stays on the halt; it counts as executed.
    state_ = MachineState::Halted;
    result.reason = StopReason::Halted;
    goto stop;
opCmd:
    if (bus && !bus->offerFrom(OFS_PC(), r[ins->a], f[ins->b])) {
        ++remaining; // stalled: the cmd did not execute and will be retried
        result.reason = StopReason::CommandBusFull;
        goto stop;
    }
    OFS_NEXT(Cmd);
opCall : {
    if (ins->imm >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, ins->imm);
    const std::uint32_t back = OFS_PC() + kSizeOf<Opcode::Call>;
    OFS_PUSH(4, &back, code + ins->imm);
}
opRet : {
    OFS_POP_CHECK(4);
    const std::uint32_t target = loadWord(mem + sp);
    if (target >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, target);
    sp += 4;
    ins = code + target;
    OFS_DISPATCH();
}
opPush : {
    const std::uint32_t value = r[ins->a];
    OFS_PUSH(4, &value, ins + kSizeOf<Opcode::Push>);
}
opPop : {
    OFS_POP_CHECK(4);
    r[ins->a] = loadWord(mem + sp);
    sp += 4;
    OFS_NEXT(Pop);
}
opFpush : {
    const double value = f[ins->a];
    OFS_PUSH(8, &value, ins + kSizeOf<Opcode::Fpush>);
}
opFpop : {
    OFS_POP_CHECK(8);
    f[ins->a] = loadDouble(mem + sp);
    sp += 8;
    OFS_NEXT(Fpop);
}
opGetsp:
    r[ins->a] = sp;
    OFS_NEXT(Getsp);
opSetsp : {
    const std::uint32_t value = r[ins->a];
    if (value > top) OFS_FAULT(FaultKind::StackUnderflow, value);
    if (value < stackLimit) OFS_FAULT(FaultKind::StackOverflow, value);
    sp = value;
    OFS_NEXT(Setsp);
}
opSleep : {
    // The wake time is the telemetry clock now plus fS; the rest of the slice is given up (the
    // sleep itself counts as executed). Negative, infinite and NaN times are faults.
    const double ms = f[ins->a];
    if (!(ms >= 0.0) || !std::isfinite(ms)) OFS_FAULT(FaultKind::BadSleep, ins->a);
    sleep_ = Sleep{true, loadDouble(mem + kClockAddress) + ms};
    ins += kSizeOf<Opcode::Sleep>;
    result.reason = StopReason::Sleeping;
    goto stop;
}
opOut : {
    // The text runs to its NUL, at most kMaxOutBytes bytes (a longer one is cut there); memory
    // must hold it: an address past the end, or a text that reaches the end before its NUL and
    // its limit, is a memory fault at the text's address.
    const std::uint32_t address = r[ins->a];
    if (address >= kMemorySize) OFS_FAULT(FaultKind::MemoryOutOfRange, address);
    const std::uint32_t window = std::min<std::uint32_t>(kMaxOutBytes, kMemorySize - address);
    const void* nul = std::memchr(mem + address, 0, window);
    std::uint32_t length = window;
    if (nul != nullptr)
        length =
            static_cast<std::uint32_t>(static_cast<const std::uint8_t*>(nul) - (mem + address));
    else if (window < kMaxOutBytes)
        OFS_FAULT(FaultKind::MemoryOutOfRange, address);
    if (console)
        console->print(std::string_view(reinterpret_cast<const char*>(mem + address), length));
    OFS_NEXT(Out);
}
opOuti : {
    if (console) {
        char text[16];
        const auto end =
            std::to_chars(text, text + sizeof text, static_cast<std::int32_t>(r[ins->a]));
        console->print(std::string_view(text, static_cast<std::size_t>(end.ptr - text)));
    }
    OFS_NEXT(Outi);
}
opOutf : {
    if (console) {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, f[ins->a]);
        console->print(std::string_view(text, static_cast<std::size_t>(end.ptr - text)));
    }
    OFS_NEXT(Outf);
}
opUndecoded:
    ++remaining; // decoding is not an instruction
    if (!decodeAt(OFS_PC())) {
        result.reason = StopReason::Fault;
        goto stop;
    }
    OFS_DISPATCH();
opBreak:
    // The entry's operands are the plain instruction's; its opcode is the byte at pc (a store
    // there would have invalidated this entry). The breakpoint where this run started is
    // stepped over, so Continue makes progress.
    if (ins == startIns && static_cast<std::uint64_t>(remaining) + 1 == budget)
        goto* kTargets[dispatchOf(mem[OFS_PC()])];
    if (breakpointFilter_) {
        std::copy(r, r + kRegisterCount, regs_.r.begin());
        std::copy(f, f + kRegisterCount, regs_.f.begin());
        regs_.zf = zf;
        regs_.cf = cf;
        regs_.pc = OFS_PC();
        regs_.sp = sp;
        const bool stops = breakpointFilter_->stopsAt(*this);
        watching = !watchpoints_.empty();
        if (!stops) goto* kTargets[dispatchOf(mem[OFS_PC()])];
    }
    ++remaining;
    result.reason = StopReason::Breakpoint;
    goto stop;
opInvalid:
    OFS_FAULT(FaultKind::UnknownOpcode, mem[OFS_PC()]);

stopBudget:
    remaining = 0; // the failed check decremented past zero
    result.reason = StopReason::Budget;
stop:
    result.executed = budget - static_cast<std::uint64_t>(remaining);
    std::copy(r, r + kRegisterCount, regs_.r.begin());
    std::copy(f, f + kRegisterCount, regs_.f.begin());
    regs_.zf = zf;
    regs_.cf = cf;
    regs_.pc = OFS_PC();
    regs_.sp = sp;
    return result;

#undef OFS_PC
#undef OFS_DISPATCH
#undef OFS_INVALIDATE
#undef OFS_NEXT
#undef OFS_FAULT
#undef OFS_JUMP_IF
#undef OFS_STORE
#undef OFS_STOP_IF_WATCHED
#undef OFS_LOAD_CHECK
#undef OFS_PUSH
#undef OFS_POP_CHECK
}

#pragma GCC diagnostic pop

} // namespace ofs::vm
