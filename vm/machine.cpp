#include "vm/machine.h"

#include "vm/isa.h"
#include "vm/operand_decoder.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <limits>

namespace ofs::vm {

namespace {

constexpr const InstructionInfo& infoOf(Opcode opcode) {
    for (const auto& info : kInstructions)
        if (info.opcode == opcode) return info;
    return kInstructions[0]; // unreachable: every Opcode has its row
}
constexpr std::uint32_t sizeOf(Opcode opcode) {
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
constexpr Opcode kConditionalJumps[] = {OFS_CONDITIONAL_JUMPS(OFS_JUMP_OPCODE)};
#undef OFS_JUMP_OPCODE
constexpr std::uint16_t kJumpKinds = std::size(kConditionalJumps);

// A fused jump skips the jump's own decode, so they must all be laid out alike: opcode, address.
constexpr std::uint32_t kJumpSize = sizeOf(Opcode::Jz);
static_assert(std::ranges::all_of(kConditionalJumps, [](Opcode jump) {
    const InstructionInfo& info = infoOf(jump);
    return info.operandCount == 1 && info.operands[0] == OperandKind::Address &&
           static_cast<std::uint32_t>(info.size()) == kJumpSize;
}));

// The index of `byte` in kConditionalJumps, or -1 when it is no conditional jump.
constexpr int conditionalJumpKind(std::uint8_t byte) {
    for (int kind = 0; kind < kJumpKinds; ++kind)
        if (static_cast<std::uint8_t>(kConditionalJumps[kind]) == byte) return kind;
    return -1;
}

// Dispatch values. Every opcode byte dispatches as itself, through an entry of its own (the
// invalid-opcode handler where the table has no row), so the markers that follow can never
// collide with an instruction, whatever opcodes are added.
constexpr std::uint16_t kOpcodeValues = 256;
static_assert(kMaxOpcode < kOpcodeValues);
constexpr std::uint16_t kUndecoded = kOpcodeValues; // not decoded yet, or invalidated by a store
constexpr std::uint16_t kBreak = kUndecoded + 1;    // a breakpoint sits here
// A polling loop `L: fld fA, rB / fcmp fX, fY / jcc L`, the way flight programs wait on
// telemetry. Within one slice nothing can change what it reads (no store, no cmd in the loop;
// the bus writes between slices), so once an iteration has jumped back every further one is
// identical: the VM counts them instead of running them. Same state, same instruction count.
constexpr std::uint16_t kPoll = kBreak + 1;
// Fused "compare, then conditional jump" pairs, the heart of every loop. One dispatch runs both
// (and counts both); one value per conditional jump after cmp, then the same after fcmp.
constexpr std::uint16_t kFusedCmp = kPoll + 1;
constexpr std::uint16_t kFusedFcmp = kFusedCmp + kJumpKinds;
constexpr std::size_t kDispatchValues = kFusedFcmp + kJumpKinds;
static_assert(kUndecoded > kMaxOpcode && kBreak > kMaxOpcode && kPoll > kMaxOpcode &&
              kFusedCmp > kMaxOpcode);

constexpr std::uint32_t kCmpSize = sizeOf(Opcode::Cmp), kFcmpSize = sizeOf(Opcode::Fcmp);
constexpr std::uint32_t kFldSize = sizeOf(Opcode::Fld);
constexpr std::uint32_t kPollSize = kFldSize + kFcmpSize + kJumpSize;
// The longest byte run one cache entry depends on: a store there must invalidate it.
constexpr std::uint32_t kMaxDecodedSpan =
    std::max({kPollSize, kCmpSize + kJumpSize, kFcmpSize + kJumpSize,
              static_cast<std::uint32_t>(kMaxInstructionSize)});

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
    std::uint16_t op = kUndecoded; // what the interpreter dispatches on: an opcode or a marker
    std::uint8_t a = 0;            // operand 0's register
    std::uint8_t b = 0;            // operand 1's register
    std::uint32_t next = 0;        // address of the following instruction
    union {
        std::uint32_t imm;
        double fimm = 0.0;
    };
};

bool Registers::operator==(const Registers& other) const {
    return r == other.r && std::memcmp(f.data(), other.f.data(), sizeof f) == 0 && zf == other.zf &&
           cf == other.cf && pc == other.pc && sp == other.sp;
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
    case FaultKind::StackOverflow:
        return "stack-overflow";
    case FaultKind::StackUnderflow:
        return "stack-underflow";
    }
    return "unknown";
}

std::string Fault::message() const {
    const std::string v = std::to_string(value);
    switch (kind) {
    case FaultKind::None:
        return "no fault";
    case FaultKind::MemoryOutOfRange:
        return "memory access out of range: address " + v + " runs past the end of memory (" +
               std::to_string(kMemorySize) + ")";
    case FaultKind::TelemetryWrite:
        return "store into the read-only telemetry block (" + std::to_string(kTelemetryBase) + "-" +
               std::to_string(kTelemetryEnd - 1) + ") at address " + v;
    case FaultKind::DivisionByZero:
        return "integer division by zero (dividend " + v + ")";
    case FaultKind::UnknownOpcode: {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(value));
        return std::string("unknown opcode ") + hex + " (did the program run into data?)";
    }
    case FaultKind::BadRegister:
        return "operand byte " + v + " names no register (registers are 0-" +
               std::to_string(kRegisterCount - 1) + ")";
    case FaultKind::PcOutOfRange:
        return "program counter out of range: " + v;
    case FaultKind::StackOverflow:
        return "stack overflow: sp would become " + v +
               ", below the end of the program's bytes (too deep a recursion, or a push "
               "without its pop?)";
    case FaultKind::StackUnderflow:
        if (value > kStackTop)
            return "stack underflow: sp would become " + v + ", above the top of the stack (" +
                   std::to_string(kStackTop) + ")";
        return "stack underflow: sp " + v + ": a pop or ret would read at or above " +
               std::to_string(kStackTop) + " (a ret without its call, or a pop without its push?)";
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
      watchpoints_(other.watchpoints_), telemetryDecoded_(other.telemetryDecoded_),
      stackLimit_(other.stackLimit_) {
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
    stackLimit_ = other.stackLimit_;
    // The breakpoint filter belongs to whoever owns this machine: an assignment keeps it.
    return *this;
}

void Machine::reset() {
    regs_ = Registers{};
    state_ = MachineState::Ready;
    fault_ = Fault{};
    instructionCount_ = 0;
    memory_.fill(0);
    stackLimit_ = 0;
    invalidateAll();
}

void Machine::load(std::span<const std::uint8_t> image) {
    reset();
    const std::size_t n = std::min<std::size_t>(image.size(), kMemorySize);
    std::copy_n(image.begin(), n, memory_.begin());
    stackLimit_ = static_cast<std::uint32_t>(n);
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
    return MachineSnapshot{regs_,
                           state_,
                           fault_,
                           instructionCount_,
                           std::vector<std::uint8_t>(memory_.begin(), memory_.end()),
                           stackLimit_};
}

void Machine::restore(const MachineSnapshot& s) {
    regs_ = s.registers;
    state_ = s.state;
    fault_ = s.fault;
    instructionCount_ = s.instructionCount;
    stackLimit_ = s.stackLimit;
    memory_.fill(0);
    std::copy_n(s.memory.begin(), std::min<std::size_t>(s.memory.size(), kMemorySize),
                memory_.begin());
    invalidateAll();
}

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
    if (pc + kMaxDecodedSpan > kTelemetryBase) telemetryDecoded_ = true;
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
// A push: the new top must stay at or above the end of the program. A host may have set any
// sp (setRegisters), so one above the stack's top is refused too, before memory is touched.
#define OFS_PUSH(size, valuePtr, target)                                                           \
    do {                                                                                           \
        const std::uint32_t top = regs_.sp;                                                        \
        if (top > kStackTop) OFS_FAULT(FaultKind::StackUnderflow, top);                            \
        if (top < stackLimit_ + (size)) OFS_FAULT(FaultKind::StackOverflow, top - (size));         \
        const std::uint32_t address = top - (size);                                                \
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
    const std::uint32_t top = regs_.sp;                                                            \
    if (top > kStackTop - (size)) OFS_FAULT(FaultKind::StackUnderflow, top)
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
    const std::uint32_t target = loadWord(mem + top);
    if (target >= kMemorySize) OFS_FAULT(FaultKind::PcOutOfRange, target);
    regs_.sp = top + 4;
    pc = target;
    OFS_DISPATCH();
}
opPush : {
    const std::uint32_t value = r[ins->a];
    OFS_PUSH(4, &value, ins->next);
}
opPop : {
    OFS_POP_CHECK(4);
    r[ins->a] = loadWord(mem + top);
    regs_.sp = top + 4;
    OFS_NEXT();
}
opFpush : {
    const double value = f[ins->a];
    OFS_PUSH(8, &value, ins->next);
}
opFpop : {
    OFS_POP_CHECK(8);
    f[ins->a] = loadDouble(mem + top);
    regs_.sp = top + 8;
    OFS_NEXT();
}
opGetsp:
    r[ins->a] = regs_.sp;
    OFS_NEXT();
opSetsp : {
    const std::uint32_t value = r[ins->a];
    if (value > kStackTop) OFS_FAULT(FaultKind::StackUnderflow, value);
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
