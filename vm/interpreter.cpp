// The interpreter: the decode cache's filling (fused pairs, the polling loop) and the hot
// loop, Machine::run/execute (docs/design.md, "The interpreter").
#include "vm/decode_cache.h"
#include "vm/machine.h"
#include "vm/operand_decoder.h"

#include <algorithm>
#include <array>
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

    Decoded d;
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
        return opcode;
    const std::uint32_t jumpPc = d.next;
    if (hasBreakpoint(jumpPc)) return opcode;
    const DecodedInstruction jump =
        decodeInstruction(memory_.data() + jumpPc, kMemorySize - jumpPc);
    const int kind = jump.ok() ? conditionalJumpKind(memory_[jumpPc]) : -1;
    if (kind < 0 || jump.word >= kMemorySize) return opcode; // let the jump itself fault
    d.imm = jump.word;
    const std::uint16_t base =
        opcode == static_cast<std::uint8_t>(Opcode::Cmp) ? kFusedCmp : kFusedFcmp;
    return static_cast<std::uint16_t>(base + kind);
}

// For `pc: fld / fcmp / jcc pc` with no breakpoint inside, kPoll with fcmp's registers and the
// jump's opcode packed in d.imm; otherwise plain fld.
std::uint16_t Machine::pollOpcode(std::uint32_t pc, Decoded& d) const {
    const std::uint8_t fld = static_cast<std::uint8_t>(Opcode::Fld);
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

RunResult Machine::run(std::uint64_t budget, CommandSink* bus) {
    if (state_ == MachineState::Halted) return {StopReason::Halted, 0};
    if (state_ == MachineState::Faulted) return {StopReason::Fault, 0};
    if (budget == 0) return {StopReason::Budget, 0};
    // The hot loop counts down in a signed register; 2^63 instructions is centuries anyway.
    budget = std::min<std::uint64_t>(budget, std::numeric_limits<std::int64_t>::max());
    RunResult result = execute(budget, bus);
    instructionCount_ += result.executed;
    return result;
}

namespace {

using DispatchTable = std::array<void*, kDispatchValues>;

// Every opcode byte to its row's handler (`byRow`, in table order) or to `invalid`, then the
// markers from kOpcodeValues on. The array sizes are checked by the parameter types.
DispatchTable makeDispatchTable(void* const (&byRow)[std::size(kInstructions)], void* invalid,
                                void* const (&markers)[kDispatchValues - kOpcodeValues]) {
    DispatchTable table;
    table.fill(invalid);
    for (std::size_t row = 0; row < std::size(kInstructions); ++row)
        table[static_cast<std::uint8_t>(kInstructions[row].opcode)] = byRow[row];
    std::copy(std::begin(markers), std::end(markers), table.begin() + kOpcodeValues);
    return table;
}

} // namespace

// The interpreter uses GCC/Clang labels-as-values (computed goto), a documented extension; only
// this function needs it, the rest of the file stays -Wpedantic clean.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"

// The hot loop (clox style): registers and PC in locals, one indirect jump per instruction,
// nothing allocated, no lookups. Each handler ends by dispatching the next instruction.
RunResult Machine::execute(const std::uint64_t budget, CommandSink* const bus) {
    static_assert(std::tuple_size_v<decltype(Registers::r)> == kRegisterCount &&
                  std::tuple_size_v<decltype(Registers::f)> == kRegisterCount);
    std::uint32_t r[kRegisterCount];
    double f[kRegisterCount];
    std::copy(regs_.r.begin(), regs_.r.end(), r);
    std::copy(regs_.f.begin(), regs_.f.end(), f);
    bool zf = regs_.zf;
    bool cf = regs_.cf;
    std::uint32_t pc = regs_.pc;
    std::uint8_t* const mem = memory_.data();
    Decoded* const code = decoded_.get();
    const std::uint32_t startPc = pc;
    // The telemetry block's first byte and the stack's top, in a register: stores and the stack
    // compare with it as they compared with a constant.
    const std::uint32_t top = telemetryBase_;
    // Signed, so one decrement-and-branch per instruction does the budget check.
    std::int64_t remaining = static_cast<std::int64_t>(budget);
    const Decoded* ins = nullptr;
    RunResult result;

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

#define OFS_DISPATCH()                                                                             \
    do {                                                                                           \
        if (--remaining < 0) goto stopBudget;                                                      \
        ins = &code[pc];                                                                           \
        goto* kTargets[ins->op];                                                                   \
    } while (0)
#define OFS_NEXT()                                                                                 \
    do {                                                                                           \
        pc = ins->next;                                                                            \
        OFS_DISPATCH();                                                                            \
    } while (0)
// The faulting instruction did not execute: give its budget unit back.
#define OFS_FAULT(kind, value)                                                                     \
    do {                                                                                           \
        fault_ = Fault{kind, pc, static_cast<std::uint32_t>(value)};                               \
        state_ = MachineState::Faulted;                                                            \
        ++remaining;                                                                               \
        result.reason = StopReason::Fault;                                                         \
        goto stop;                                                                                 \
    } while (0)
#define OFS_JUMP_IF(condition)                                                                     \
    do {                                                                                           \
        if (condition) {                                                                           \
            if (ins->imm >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, ins->imm);             \
            pc = ins->imm;                                                                         \
            OFS_DISPATCH();                                                                        \
        }                                                                                          \
        OFS_NEXT();                                                                                \
    } while (0)
#define OFS_STORE(size, valuePtr)                                                                  \
    do {                                                                                           \
        const std::uint32_t address = r[ins->a];                                                   \
        if (address > kMemorySize - (size)) OFS_FAULT(FaultKind::MemoryOutOfRange, address);       \
        if (address + (size) > top) OFS_FAULT(FaultKind::TelemetryWrite, address);                 \
        std::memcpy(mem + address, (valuePtr), (size));                                            \
        invalidate(address, (size));                                                               \
        pc = ins->next;                                                                            \
        if (!watchpoints_.empty() && watched(address, (size))) {                                   \
            result.reason = StopReason::Watchpoint;                                                \
            result.watchAddress = address;                                                         \
            result.watchSize = (size);                                                             \
            goto stop;                                                                             \
        }                                                                                          \
        OFS_DISPATCH();                                                                            \
    } while (0)
// A push: the new top must stay at or above the end of the program. A host may have set any
// sp (setRegisters), so one above the stack's top is refused too, before memory is touched.
#define OFS_PUSH(size, valuePtr, target)                                                           \
    do {                                                                                           \
        const std::uint32_t sp = regs_.sp;                                                         \
        if (sp > top) OFS_FAULT(FaultKind::StackUnderflow, sp);                                    \
        if (sp < stackLimit_ + (size)) OFS_FAULT(FaultKind::StackOverflow, sp - (size));           \
        const std::uint32_t address = sp - (size);                                                 \
        std::memcpy(mem + address, (valuePtr), (size));                                            \
        regs_.sp = address;                                                                        \
        invalidate(address, (size));                                                               \
        pc = (target);                                                                             \
        if (!watchpoints_.empty() && watched(address, (size))) {                                   \
            result.reason = StopReason::Watchpoint;                                                \
            result.watchAddress = address;                                                         \
            result.watchSize = (size);                                                             \
            goto stop;                                                                             \
        }                                                                                          \
        OFS_DISPATCH();                                                                            \
    } while (0)
// A pop or ret reads `size` bytes at sp, all below the stack's top.
#define OFS_POP_CHECK(size)                                                                        \
    const std::uint32_t sp = regs_.sp;                                                             \
    if (sp > top - (size)) OFS_FAULT(FaultKind::StackUnderflow, sp)
#define OFS_LOAD_CHECK(size)                                                                       \
    const std::uint32_t address = r[ins->b];                                                       \
    if (address > kMemorySize - (size)) OFS_FAULT(FaultKind::MemoryOutOfRange, address)

    OFS_DISPATCH();

opMov:
    r[ins->a] = r[ins->b];
    OFS_NEXT();
opFmov:
    f[ins->a] = f[ins->b];
    OFS_NEXT();
opSet:
    r[ins->a] = ins->imm;
    OFS_NEXT();
opFset:
    f[ins->a] = ins->fimm;
    OFS_NEXT();
opLd : {
    OFS_LOAD_CHECK(4);
    r[ins->a] = loadWord(mem + address);
    OFS_NEXT();
}
opFld : {
    OFS_LOAD_CHECK(8);
    f[ins->a] = loadDouble(mem + address);
    OFS_NEXT();
}
opBld : {
    OFS_LOAD_CHECK(1);
    r[ins->a] = mem[address];
    OFS_NEXT();
}
opSt : {
    const std::uint32_t value = r[ins->b];
    OFS_STORE(4, &value);
}
opFst : {
    const double value = f[ins->b];
    OFS_STORE(8, &value);
}
opBst : {
    const std::uint8_t value = static_cast<std::uint8_t>(r[ins->b]);
    OFS_STORE(1, &value);
}
opAdd:
    r[ins->a] += r[ins->b];
    OFS_NEXT();
opFadd:
    f[ins->a] += f[ins->b];
    OFS_NEXT();
opSub:
    r[ins->a] -= r[ins->b];
    OFS_NEXT();
opFsub:
    f[ins->a] -= f[ins->b];
    OFS_NEXT();
opMul:
    r[ins->a] *= r[ins->b];
    OFS_NEXT();
opFmul:
    f[ins->a] *= f[ins->b];
    OFS_NEXT();
opDiv:
    if (r[ins->b] == 0) OFS_FAULT(FaultKind::DivisionByZero, r[ins->a]);
    r[ins->a] /= r[ins->b];
    OFS_NEXT();
opFdiv:
    f[ins->a] /= f[ins->b];
    OFS_NEXT();
opMod:
    if (r[ins->b] == 0) OFS_FAULT(FaultKind::DivisionByZero, r[ins->a]);
    r[ins->a] %= r[ins->b];
    OFS_NEXT();
opVor:
    r[ins->a] |= r[ins->b];
    OFS_NEXT();
opVand:
    r[ins->a] &= r[ins->b];
    OFS_NEXT();
opVxor:
    r[ins->a] ^= r[ins->b];
    OFS_NEXT();
opVnot:
    r[ins->a] = ~r[ins->a];
    OFS_NEXT();
opVshl:
    r[ins->a] <<= (r[ins->b] & 31u);
    OFS_NEXT();
opVshr:
    r[ins->a] >>= (r[ins->b] & 31u);
    OFS_NEXT();
opCmp : {
    const auto a = static_cast<std::int32_t>(r[ins->a]);
    const auto b = static_cast<std::int32_t>(r[ins->b]);
    zf = a == b;
    cf = a < b;
    OFS_NEXT();
}
opFcmp : {
    const double a = f[ins->a];
    const double b = f[ins->b];
    zf = a == b; // both false when either is NaN
    cf = a < b;
    OFS_NEXT();
}
// Fused pairs, cmp<Jump> and fcmp<Jump>. With budget for only one instruction left, run the
// plain compare.
#define OFS_FUSED(label, plain, compareType, regs, condition)                                      \
    label : {                                                                                      \
        if (remaining == 0) goto plain;                                                            \
        --remaining;                                                                               \
        const auto a = static_cast<compareType>(regs[ins->a]);                                     \
        const auto b = static_cast<compareType>(regs[ins->b]);                                     \
        zf = a == b;                                                                               \
        cf = a < b;                                                                                \
        pc = (condition) ? ins->imm : ins->next + kJumpSize;                                       \
        OFS_DISPATCH();                                                                            \
    }
#define OFS_FUSED_CMP(name, condition) OFS_FUSED(cmp##name, opCmp, std::int32_t, r, condition)
#define OFS_FUSED_FCMP(name, condition) OFS_FUSED(fcmp##name, opFcmp, double, f, condition)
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
        pc += kPollSize;
        OFS_DISPATCH();
    }
    // Back at pc with the same state: the whole iterations left in the budget change nothing.
    remaining -= (remaining / 3) * 3;
    OFS_DISPATCH();
}
#define OFS_CONDITIONAL_JUMP(name, condition) op##name : OFS_JUMP_IF(condition);
    OFS_CONDITIONAL_JUMPS(OFS_CONDITIONAL_JUMP)
#undef OFS_CONDITIONAL_JUMP
opJmp:
    OFS_JUMP_IF(true);
opJmpr : {
    const std::uint32_t target = r[ins->a];
    if (target >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, target);
    pc = target;
    OFS_DISPATCH();
}
opHalt:
    // PC stays on the halt; it counts as executed.
    state_ = MachineState::Halted;
    result.reason = StopReason::Halted;
    goto stop;
opCmd:
    if (bus && !bus->offer(r[ins->a], f[ins->b])) {
        ++remaining; // stalled: the cmd did not execute and will be retried
        result.reason = StopReason::CommandBusFull;
        goto stop;
    }
    OFS_NEXT();
// The stack lives in regs_.sp, not in a local: only these handlers touch it, and the loop's
// other instructions keep their registers.
opCall : {
    if (ins->imm >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, ins->imm);
    const std::uint32_t back = ins->next;
    OFS_PUSH(4, &back, ins->imm);
}
opRet : {
    OFS_POP_CHECK(4);
    const std::uint32_t target = loadWord(mem + sp);
    if (target >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, target);
    regs_.sp = sp + 4;
    pc = target;
    OFS_DISPATCH();
}
opPush : {
    const std::uint32_t value = r[ins->a];
    OFS_PUSH(4, &value, ins->next);
}
opPop : {
    OFS_POP_CHECK(4);
    r[ins->a] = loadWord(mem + sp);
    regs_.sp = sp + 4;
    OFS_NEXT();
}
opFpush : {
    const double value = f[ins->a];
    OFS_PUSH(8, &value, ins->next);
}
opFpop : {
    OFS_POP_CHECK(8);
    f[ins->a] = loadDouble(mem + sp);
    regs_.sp = sp + 8;
    OFS_NEXT();
}
opGetsp:
    r[ins->a] = regs_.sp;
    OFS_NEXT();
opSetsp : {
    const std::uint32_t value = r[ins->a];
    if (value > top) OFS_FAULT(FaultKind::StackUnderflow, value);
    if (value < stackLimit_) OFS_FAULT(FaultKind::StackOverflow, value);
    regs_.sp = value;
    OFS_NEXT();
}
opUndecoded:
    ++remaining; // decoding is not an instruction
    if (!decodeAt(pc)) {
        result.reason = StopReason::Fault;
        goto stop;
    }
    OFS_DISPATCH();
opBreak:
    // The entry's operands are the plain instruction's; its opcode is the byte at pc (a store
    // there would have invalidated this entry). The breakpoint where this run started is
    // stepped over, so Continue makes progress.
    if (pc == startPc && static_cast<std::uint64_t>(remaining) + 1 == budget)
        goto* kTargets[mem[pc]];
    if (breakpointFilter_) {
        std::copy(r, r + kRegisterCount, regs_.r.begin());
        std::copy(f, f + kRegisterCount, regs_.f.begin());
        regs_.zf = zf;
        regs_.cf = cf;
        regs_.pc = pc;
        if (!breakpointFilter_->stopsAt(*this)) goto* kTargets[mem[pc]];
    }
    ++remaining;
    result.reason = StopReason::Breakpoint;
    goto stop;
opInvalid:
    OFS_FAULT(FaultKind::UnknownOpcode, mem[pc]);

stopBudget:
    remaining = 0; // the failed check decremented past zero
    result.reason = StopReason::Budget;
stop:
    result.executed = budget - static_cast<std::uint64_t>(remaining);
    std::copy(r, r + kRegisterCount, regs_.r.begin());
    std::copy(f, f + kRegisterCount, regs_.f.begin());
    regs_.zf = zf;
    regs_.cf = cf;
    regs_.pc = pc;
    return result;

#undef OFS_DISPATCH
#undef OFS_NEXT
#undef OFS_FAULT
#undef OFS_JUMP_IF
#undef OFS_STORE
#undef OFS_LOAD_CHECK
#undef OFS_PUSH
#undef OFS_POP_CHECK
}

#pragma GCC diagnostic pop

} // namespace ofs::vm
