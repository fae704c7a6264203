#include "vm/machine.h"

#include "vm/isa.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <limits>

// The interpreter uses GCC/Clang labels-as-values (computed goto), a documented extension.
#pragma GCC diagnostic ignored "-Wpedantic"

namespace ofs::vm {

namespace {

// Dispatch values just past the last real opcode (0x25), so the jump table stays dense.
constexpr std::uint8_t kUndecoded = 0x26; // not decoded yet, or invalidated by a store
constexpr std::uint8_t kBreak = 0x27;     // a breakpoint sits here; the real opcode is in realOp
// Fused "compare, then conditional jump" pairs, the heart of every loop. One dispatch runs both
// (and counts both); 6 jump kinds (jz jnz jc jnc jbe ja) after cmp, then the same after fcmp.
constexpr std::uint8_t kFusedCmp = 0x28;
constexpr std::uint8_t kFusedFcmp = kFusedCmp + 6;
constexpr std::uint8_t kJumpSize = 5; // opcode + 4-byte address
// A polling loop `L: fld fA, rB / fcmp fX, fY / jcc L`, the way flight programs wait on
// telemetry. Within one slice nothing can change what it reads (no store, no cmd in the loop;
// the bus writes between slices), so once an iteration has jumped back every further one is
// identical: the VM counts them instead of running them. Same state, same instruction count.
constexpr std::uint8_t kPoll = kFusedFcmp + 6;
constexpr std::uint32_t kFldSize = 3, kFcmpSize = 3;
constexpr std::uint32_t kPollSize = kFldSize + kFcmpSize + kJumpSize;
// The longest byte run one cache entry depends on: a store there must invalidate it.
constexpr std::uint32_t kMaxDecodedSpan = kPollSize;
static_assert(kMaxDecodedSpan >= static_cast<std::uint32_t>(ofs::vm::kMaxInstructionSize));

// Decode cache entries cover every address plus one past the end, which stays undecoded so
// that falling off the end of memory is reported as a fault by decodeAt().
constexpr std::uint32_t kDecodedEntries = kMemorySize + 1;

std::uint32_t loadWord(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v; // little-endian host (x86-64, ARM64): the byte order of the machine
}

double loadDouble(const std::uint8_t* p) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
}

} // namespace

struct Machine::Decoded {
    std::uint8_t op = kUndecoded; // what the interpreter dispatches on
    std::uint8_t realOp = 0;      // the instruction's opcode (differs from op under kBreak)
    std::uint8_t a = 0;           // first register operand
    std::uint8_t b = 0;           // second register operand
    std::uint32_t next = 0;       // address of the following instruction
    union {
        std::uint32_t imm;
        double fimm = 0.0;
    };
};

bool Registers::operator==(const Registers& other) const {
    return r == other.r && std::memcmp(f.data(), other.f.data(), sizeof f) == 0 && zf == other.zf &&
           cf == other.cf && pc == other.pc;
}

std::string_view faultKindName(FaultKind kind) {
    switch (kind) {
    case FaultKind::None:
        return "none";
    case FaultKind::MemoryOutOfRange:
        return "memory-out-of-range";
    case FaultKind::TelemetryWrite:
        return "telemetry-write";
    case FaultKind::DivisionByZero:
        return "division-by-zero";
    case FaultKind::UnknownOpcode:
        return "unknown-opcode";
    case FaultKind::BadRegister:
        return "bad-register";
    case FaultKind::PcOutOfRange:
        return "pc-out-of-range";
    }
    return "unknown";
}

std::string Fault::message() const {
    const std::string v = std::to_string(value);
    switch (kind) {
    case FaultKind::None:
        return "no fault";
    case FaultKind::MemoryOutOfRange:
        return "memory access out of range: address " + v + " runs past the end of memory (65536)";
    case FaultKind::TelemetryWrite:
        return "store into the read-only telemetry block (65232-65535) at address " + v;
    case FaultKind::DivisionByZero:
        return "integer division by zero (dividend " + v + ")";
    case FaultKind::UnknownOpcode: {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(value));
        return std::string("unknown opcode ") + hex + " (did the program run into data?)";
    }
    case FaultKind::BadRegister:
        return "operand byte " + v + " names no register (registers are 0-15)";
    case FaultKind::PcOutOfRange:
        return "program counter out of range: " + v;
    }
    return "fault";
}

std::string_view stopReasonName(StopReason reason) {
    switch (reason) {
    case StopReason::Budget:
        return "budget";
    case StopReason::Halted:
        return "halted";
    case StopReason::Fault:
        return "fault";
    case StopReason::Breakpoint:
        return "breakpoint";
    case StopReason::Watchpoint:
        return "watchpoint";
    case StopReason::CommandBusFull:
        return "command-bus-full";
    }
    return "unknown";
}

Machine::Machine() : decoded_(new Decoded[kDecodedEntries]), breakpoints_(kMemorySize / 64, 0) {}

Machine::~Machine() = default;

Machine::Machine(const Machine& other)
    : regs_(other.regs_), state_(other.state_), fault_(other.fault_),
      instructionCount_(other.instructionCount_), memory_(other.memory_),
      decoded_(new Decoded[kDecodedEntries]), breakpoints_(other.breakpoints_),
      watchpoints_(other.watchpoints_), sink_(nullptr), telemetryDecoded_(other.telemetryDecoded_) {
    std::copy_n(other.decoded_.get(), kDecodedEntries, decoded_.get());
}

Machine& Machine::operator=(const Machine& other) {
    if (this == &other) return *this;
    regs_ = other.regs_;
    state_ = other.state_;
    fault_ = other.fault_;
    instructionCount_ = other.instructionCount_;
    memory_ = other.memory_;
    std::copy_n(other.decoded_.get(), kDecodedEntries, decoded_.get());
    breakpoints_ = other.breakpoints_;
    watchpoints_ = other.watchpoints_;
    telemetryDecoded_ = other.telemetryDecoded_;
    // The sink belongs to whoever owns this machine; a copy does not steal the original's bus.
    return *this;
}

void Machine::reset() {
    regs_ = Registers{};
    state_ = MachineState::Ready;
    fault_ = Fault{};
    instructionCount_ = 0;
    memory_.fill(0);
    invalidateAll();
}

void Machine::load(std::span<const std::uint8_t> image) {
    reset();
    const std::size_t n = std::min<std::size_t>(image.size(), kMemorySize);
    std::copy_n(image.begin(), n, memory_.begin());
}

void Machine::invalidateAll() {
    for (std::uint32_t i = 0; i < kDecodedEntries; ++i)
        decoded_[i].op = kUndecoded;
    telemetryDecoded_ = false;
}

// A cache entry depends on at most kMaxDecodedSpan bytes from its address, so a write to
// [address, address+size) can change entries starting up to kMaxDecodedSpan - 1 bytes earlier.
void Machine::invalidate(std::uint32_t address, std::uint32_t size) {
    const std::uint32_t first =
        address >= kMaxDecodedSpan - 1 ? address - (kMaxDecodedSpan - 1) : 0;
    const std::uint32_t last = std::min(address + size, kMemorySize);
    for (std::uint32_t i = first; i < last; ++i)
        decoded_[i].op = kUndecoded;
}

void Machine::writeBytes(std::uint32_t address, std::span<const std::uint8_t> bytes) {
    if (address >= kMemorySize) return;
    const std::uint32_t n = std::min<std::uint32_t>(bytes.size(), kMemorySize - address);
    std::memcpy(memory_.data() + address, bytes.data(), n);
    invalidate(address, n);
}

void Machine::writeTelemetryDouble(std::uint32_t address, double value) {
    if (address > kMemorySize - 8) return;
    std::memcpy(memory_.data() + address, &value, 8);
    // The bus writes ~30 doubles a tick; only pay for invalidation if code ever ran up there.
    if (telemetryDecoded_) invalidate(address, 8);
}

double Machine::readDouble(std::uint32_t address) const {
    return address <= kMemorySize - 8 ? loadDouble(memory_.data() + address) : 0.0;
}

std::uint32_t Machine::readWord(std::uint32_t address) const {
    return address <= kMemorySize - 4 ? loadWord(memory_.data() + address) : 0;
}

void Machine::setBreakpoint(std::uint32_t address, bool enabled) {
    if (address >= kMemorySize) return;
    auto& word = breakpoints_[address / 64];
    const std::uint64_t bit = std::uint64_t{1} << (address % 64);
    word = enabled ? (word | bit) : (word & ~bit);
    // Re-decode here and just before (a cmp there may have fused the jump at `address`).
    invalidate(address, 1);
}

bool Machine::hasBreakpoint(std::uint32_t address) const {
    return address < kMemorySize && (breakpoints_[address / 64] >> (address % 64)) & 1;
}

void Machine::clearBreakpoints() {
    for (std::uint32_t word = 0; word < breakpoints_.size(); ++word)
        while (breakpoints_[word] != 0) {
            const auto bit = static_cast<std::uint32_t>(std::countr_zero(breakpoints_[word]));
            setBreakpoint(word * 64 + bit, false);
        }
}

void Machine::addWatchpoint(WatchRange range) {
    if (range.end > range.begin) watchpoints_.push_back(range);
}

void Machine::clearWatchpoints() {
    watchpoints_.clear();
}

bool Machine::watched(std::uint32_t address, std::uint32_t size) const {
    for (const auto& w : watchpoints_)
        if (address < w.end && address + size > w.begin) return true;
    return false;
}

MachineSnapshot Machine::snapshot() const {
    return MachineSnapshot{regs_, state_, fault_, instructionCount_,
                           std::vector<std::uint8_t>(memory_.begin(), memory_.end())};
}

void Machine::restore(const MachineSnapshot& s) {
    regs_ = s.registers;
    state_ = s.state;
    fault_ = s.fault;
    instructionCount_ = s.instructionCount;
    memory_.fill(0);
    std::copy_n(s.memory.begin(), std::min<std::size_t>(s.memory.size(), kMemorySize),
                memory_.begin());
    invalidateAll();
}

// Decodes the instruction at pc into the cache. On a bad instruction records the fault
// (state Faulted) and returns false.
bool Machine::decodeAt(std::uint32_t pc) {
    auto raise = [&](FaultKind kind, std::uint32_t value) {
        fault_ = Fault{kind, pc, value};
        state_ = MachineState::Faulted;
        return false;
    };
    if (pc >= kMemorySize) return raise(FaultKind::PcOutOfRange, pc);
    const std::uint8_t opcode = memory_[pc];
    const InstructionInfo* info = instructionByOpcode(opcode);
    if (!info) return raise(FaultKind::UnknownOpcode, opcode);
    if (pc + static_cast<std::uint32_t>(info->size()) > kMemorySize)
        return raise(FaultKind::PcOutOfRange, pc);

    Decoded d;
    d.realOp = opcode;
    d.next = pc + static_cast<std::uint32_t>(info->size());
    const std::uint8_t* p = memory_.data() + pc + 1;
    std::uint8_t* regSlots[2] = {&d.a, &d.b};
    int regIndex = 0;
    for (int i = 0; i < info->operandCount; ++i) {
        switch (info->operands[i]) {
        case OperandKind::IntReg:
        case OperandKind::FloatReg:
            if (*p > 15) return raise(FaultKind::BadRegister, *p);
            *regSlots[regIndex++] = *p;
            p += 1;
            break;
        case OperandKind::Imm32:
        case OperandKind::Address:
            d.imm = loadWord(p);
            p += 4;
            break;
        case OperandKind::Float64:
            d.fimm = loadDouble(p);
            p += 8;
            break;
        }
    }
    d.op = hasBreakpoint(pc) ? kBreak : fusedOpcode(pc, d);
    decoded_[pc] = d;
    if (d.next > kTelemetryBase) telemetryDecoded_ = true;
    return true;
}

// For a cmp/fcmp followed by a conditional jump that has no breakpoint of its own, the fused
// dispatch value, with the jump's target in d.imm; otherwise the plain opcode. A store into
// the jump's bytes invalidates this entry too (they lie within kMaxInstructionSize of pc).
std::uint8_t Machine::fusedOpcode(std::uint32_t pc, Decoded& d) const {
    const std::uint8_t opcode = d.realOp;
    if (opcode == static_cast<std::uint8_t>(Opcode::Fld)) return pollOpcode(pc, d);
    if (opcode != static_cast<std::uint8_t>(Opcode::Cmp) &&
        opcode != static_cast<std::uint8_t>(Opcode::Fcmp))
        return opcode;
    const std::uint32_t jumpPc = d.next;
    if (jumpPc + kJumpSize > kMemorySize || hasBreakpoint(jumpPc)) return opcode;
    const std::uint8_t jump = memory_[jumpPc];
    if (jump < static_cast<std::uint8_t>(Opcode::Jz) ||
        jump > static_cast<std::uint8_t>(Opcode::Ja))
        return opcode;
    const std::uint32_t target = loadWord(memory_.data() + jumpPc + 1);
    if (target >= kMemorySize) return opcode; // let the jump itself fault
    d.imm = target;
    const std::uint8_t base =
        opcode == static_cast<std::uint8_t>(Opcode::Cmp) ? kFusedCmp : kFusedFcmp;
    return static_cast<std::uint8_t>(base + (jump - static_cast<std::uint8_t>(Opcode::Jz)));
}

// For `pc: fld / fcmp / jcc pc` with no breakpoint inside, kPoll with fcmp's registers and the
// jump kind packed in d.imm; otherwise plain fld.
std::uint8_t Machine::pollOpcode(std::uint32_t pc, Decoded& d) const {
    const std::uint8_t fld = static_cast<std::uint8_t>(Opcode::Fld);
    const std::uint32_t cmpPc = pc + kFldSize, jumpPc = cmpPc + kFcmpSize;
    if (pc + kPollSize > kMemorySize || hasBreakpoint(cmpPc) || hasBreakpoint(jumpPc)) return fld;
    const std::uint8_t* m = memory_.data();
    if (m[cmpPc] != static_cast<std::uint8_t>(Opcode::Fcmp) || m[cmpPc + 1] > 15 ||
        m[cmpPc + 2] > 15)
        return fld;
    const std::uint8_t jump = m[jumpPc];
    if (jump < static_cast<std::uint8_t>(Opcode::Jz) ||
        jump > static_cast<std::uint8_t>(Opcode::Ja) || loadWord(m + jumpPc + 1) != pc)
        return fld;
    d.imm = static_cast<std::uint32_t>(m[cmpPc + 1]) |
            static_cast<std::uint32_t>(m[cmpPc + 2]) << 8 |
            static_cast<std::uint32_t>(jump - static_cast<std::uint8_t>(Opcode::Jz)) << 16;
    return kPoll;
}

RunResult Machine::run(std::uint64_t budget) {
    if (state_ == MachineState::Halted) return {StopReason::Halted, 0};
    if (state_ == MachineState::Faulted) return {StopReason::Fault, 0};
    if (budget == 0) return {StopReason::Budget, 0};
    // The hot loop counts down in a signed register; 2^63 instructions is centuries anyway.
    budget = std::min<std::uint64_t>(budget, std::numeric_limits<std::int64_t>::max());
    RunResult result = execute(budget);
    instructionCount_ += result.executed;
    return result;
}

// The hot loop (clox style): registers and PC in locals, one indirect jump per instruction,
// nothing allocated, no lookups. Each handler ends by dispatching the next instruction.
RunResult Machine::execute(const std::uint64_t budget) {
    std::uint32_t r[16];
    double f[16];
    std::copy(regs_.r.begin(), regs_.r.end(), r);
    std::copy(regs_.f.begin(), regs_.f.end(), f);
    bool zf = regs_.zf;
    bool cf = regs_.cf;
    std::uint32_t pc = regs_.pc;
    std::uint8_t* const mem = memory_.data();
    Decoded* const code = decoded_.get();
    const std::uint32_t startPc = pc;
    // Signed, so one decrement-and-branch per instruction does the budget check.
    std::int64_t remaining = static_cast<std::int64_t>(budget);
    const Decoded* ins = nullptr;
    RunResult result;

    // GCC/Clang "labels as values": one indirect jump per handler predicts far better than a
    // single switch. Indexed by opcode; 0x02 is no instruction (decodeAt never caches it).
    static void* const kTargets[] = {
        &&op_mov,   &&op_fmov,  &&op_invalid, &&op_set,       &&op_fset,  &&op_ld,    &&op_fld,
        &&op_bld,   &&op_st,    &&op_fst,     &&op_bst,       &&op_add,   &&op_fadd,  &&op_sub,
        &&op_fsub,  &&op_mul,   &&op_fmul,    &&op_div,       &&op_fdiv,  &&op_mod,   &&op_vor,
        &&op_vand,  &&op_vxor,  &&op_vnot,    &&op_vshl,      &&op_vshr,  &&op_cmp,   &&op_fcmp,
        &&op_jz,    &&op_jnz,   &&op_jc,      &&op_jnc,       &&op_jbe,   &&op_ja,    &&op_jmp,
        &&op_jmpr,  &&op_halt,  &&op_cmd,     &&op_undecoded, &&op_break, &&cmp_jz,   &&cmp_jnz,
        &&cmp_jc,   &&cmp_jnc,  &&cmp_jbe,    &&cmp_ja,       &&fcmp_jz,  &&fcmp_jnz, &&fcmp_jc,
        &&fcmp_jnc, &&fcmp_jbe, &&fcmp_ja,    &&op_poll};
    static_assert(sizeof(kTargets) / sizeof(kTargets[0]) == kPoll + 1);

#define OFS_DISPATCH()                                                                             \
    do {                                                                                           \
        if (--remaining < 0) goto stop_budget;                                                     \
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
        if (address + (size) > kTelemetryBase) OFS_FAULT(FaultKind::TelemetryWrite, address);      \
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
#define OFS_LOAD_CHECK(size)                                                                       \
    const std::uint32_t address = r[ins->b];                                                       \
    if (address > kMemorySize - (size)) OFS_FAULT(FaultKind::MemoryOutOfRange, address)

    OFS_DISPATCH();

op_mov:
    r[ins->a] = r[ins->b];
    OFS_NEXT();
op_fmov:
    f[ins->a] = f[ins->b];
    OFS_NEXT();
op_set:
    r[ins->a] = ins->imm;
    OFS_NEXT();
op_fset:
    f[ins->a] = ins->fimm;
    OFS_NEXT();
op_ld : {
    OFS_LOAD_CHECK(4);
    r[ins->a] = loadWord(mem + address);
    OFS_NEXT();
}
op_fld : {
    OFS_LOAD_CHECK(8);
    f[ins->a] = loadDouble(mem + address);
    OFS_NEXT();
}
op_bld : {
    OFS_LOAD_CHECK(1);
    r[ins->a] = mem[address];
    OFS_NEXT();
}
op_st : {
    const std::uint32_t value = r[ins->b];
    OFS_STORE(4, &value);
}
op_fst : {
    const double value = f[ins->b];
    OFS_STORE(8, &value);
}
op_bst : {
    const std::uint8_t value = static_cast<std::uint8_t>(r[ins->b]);
    OFS_STORE(1, &value);
}
op_add:
    r[ins->a] += r[ins->b];
    OFS_NEXT();
op_fadd:
    f[ins->a] += f[ins->b];
    OFS_NEXT();
op_sub:
    r[ins->a] -= r[ins->b];
    OFS_NEXT();
op_fsub:
    f[ins->a] -= f[ins->b];
    OFS_NEXT();
op_mul:
    r[ins->a] *= r[ins->b];
    OFS_NEXT();
op_fmul:
    f[ins->a] *= f[ins->b];
    OFS_NEXT();
op_div:
    if (r[ins->b] == 0) OFS_FAULT(FaultKind::DivisionByZero, r[ins->a]);
    r[ins->a] /= r[ins->b];
    OFS_NEXT();
op_fdiv:
    f[ins->a] /= f[ins->b];
    OFS_NEXT();
op_mod:
    if (r[ins->b] == 0) OFS_FAULT(FaultKind::DivisionByZero, r[ins->a]);
    r[ins->a] %= r[ins->b];
    OFS_NEXT();
op_vor:
    r[ins->a] |= r[ins->b];
    OFS_NEXT();
op_vand:
    r[ins->a] &= r[ins->b];
    OFS_NEXT();
op_vxor:
    r[ins->a] ^= r[ins->b];
    OFS_NEXT();
op_vnot:
    r[ins->a] = ~r[ins->a];
    OFS_NEXT();
op_vshl:
    r[ins->a] <<= (r[ins->b] & 31u);
    OFS_NEXT();
op_vshr:
    r[ins->a] >>= (r[ins->b] & 31u);
    OFS_NEXT();
op_cmp : {
    const auto a = static_cast<std::int32_t>(r[ins->a]);
    const auto b = static_cast<std::int32_t>(r[ins->b]);
    zf = a == b;
    cf = a < b;
    OFS_NEXT();
}
op_fcmp : {
    const double a = f[ins->a];
    const double b = f[ins->b];
    zf = a == b; // both false when either is NaN
    cf = a < b;
    OFS_NEXT();
}
// Fused pairs. With budget for only one instruction left, run the plain compare.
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
    OFS_FUSED(cmp_jz, op_cmp, std::int32_t, r, zf)
    OFS_FUSED(cmp_jnz, op_cmp, std::int32_t, r, !zf)
    OFS_FUSED(cmp_jc, op_cmp, std::int32_t, r, cf)
    OFS_FUSED(cmp_jnc, op_cmp, std::int32_t, r, !cf)
    OFS_FUSED(cmp_jbe, op_cmp, std::int32_t, r, zf || cf)
    OFS_FUSED(cmp_ja, op_cmp, std::int32_t, r, !zf && !cf)
    OFS_FUSED(fcmp_jz, op_fcmp, double, f, zf)
    OFS_FUSED(fcmp_jnz, op_fcmp, double, f, !zf)
    OFS_FUSED(fcmp_jc, op_fcmp, double, f, cf)
    OFS_FUSED(fcmp_jnc, op_fcmp, double, f, !cf)
    OFS_FUSED(fcmp_jbe, op_fcmp, double, f, zf || cf)
    OFS_FUSED(fcmp_ja, op_fcmp, double, f, !zf && !cf)
#undef OFS_FUSED

op_poll : {
    // One real iteration (fld, fcmp, jump) needs 3 budget units; with less run plain fld.
    if (remaining < 2) goto op_fld;
    OFS_LOAD_CHECK(8);
    remaining -= 2;
    f[ins->a] = loadDouble(mem + address);
    const double a = f[ins->imm & 0xFF];
    const double b = f[(ins->imm >> 8) & 0xFF];
    zf = a == b;
    cf = a < b;
    bool taken = false;
    switch (ins->imm >> 16) {
    case 0:
        taken = zf;
        break;
    case 1:
        taken = !zf;
        break;
    case 2:
        taken = cf;
        break;
    case 3:
        taken = !cf;
        break;
    case 4:
        taken = zf || cf;
        break;
    case 5:
        taken = !zf && !cf;
        break;
    }
    if (!taken) {
        pc += kPollSize;
        OFS_DISPATCH();
    }
    // Back at pc with the same state: the whole iterations left in the budget change nothing.
    remaining -= (remaining / 3) * 3;
    OFS_DISPATCH();
}
op_jz:
    OFS_JUMP_IF(zf);
op_jnz:
    OFS_JUMP_IF(!zf);
op_jc:
    OFS_JUMP_IF(cf);
op_jnc:
    OFS_JUMP_IF(!cf);
op_jbe:
    OFS_JUMP_IF(zf || cf);
op_ja:
    OFS_JUMP_IF(!zf && !cf);
op_jmp:
    OFS_JUMP_IF(true);
op_jmpr : {
    const std::uint32_t target = r[ins->a];
    if (target >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, target);
    pc = target;
    OFS_DISPATCH();
}
op_halt:
    // PC stays on the halt; it counts as executed.
    state_ = MachineState::Halted;
    result.reason = StopReason::Halted;
    goto stop;
op_cmd:
    if (sink_ && !sink_->offer(r[ins->a], f[ins->b])) {
        ++remaining; // stalled: the cmd did not execute and will be retried
        result.reason = StopReason::CommandBusFull;
        goto stop;
    }
    OFS_NEXT();
op_undecoded:
    ++remaining; // decoding is not an instruction
    if (!decodeAt(pc)) {
        result.reason = StopReason::Fault;
        goto stop;
    }
    OFS_DISPATCH();
op_break:
    // The breakpoint where this run started is stepped over, so Continue makes progress.
    if (pc == startPc && static_cast<std::uint64_t>(remaining) + 1 == budget)
        goto* kTargets[ins->realOp];
    if (breakpointFilter_) {
        std::copy(r, r + 16, regs_.r.begin());
        std::copy(f, f + 16, regs_.f.begin());
        regs_.zf = zf;
        regs_.cf = cf;
        regs_.pc = pc;
        if (!breakpointFilter_->stopsAt(*this)) goto* kTargets[ins->realOp];
    }
    ++remaining;
    result.reason = StopReason::Breakpoint;
    goto stop;
op_invalid:
    OFS_FAULT(FaultKind::UnknownOpcode, mem[pc]);

stop_budget:
    remaining = 0; // the failed check decremented past zero
    result.reason = StopReason::Budget;
stop:
    result.executed = budget - static_cast<std::uint64_t>(remaining);
    std::copy(r, r + 16, regs_.r.begin());
    std::copy(f, f + 16, regs_.f.begin());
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
}

} // namespace ofs::vm
