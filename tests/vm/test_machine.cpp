// SPDX-License-Identifier: GPL-3.0-or-later
// The flight computer's semantics (docs/design.md, "The flight computer"), one behaviour per test.
#include "vm/assembler.h"
#include "vm/fault_report.h"
#include "vm/isa.h"
#include "vm/machine.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <limits>

using namespace ofs::vm;

namespace {

Program assembleOrFail(const char* source) {
    Program program = assemble(source);
    for (const auto& d : program.diagnostics)
        if (d.severity == Diagnostic::Severity::Error)
            qWarning("%s", formatDiagnostic("test.asm", d).c_str());
    return program;
}

// Assembles and runs `source` until it stops (at most `budget` instructions).
struct Run {
    Program program;
    Machine machine;
    RunResult result;
    explicit Run(const char* source, std::uint64_t budget = 1'000'000) {
        program = assembleOrFail(source);
        machine.load(program.image);
        result = machine.run(budget);
    }
    std::uint32_t r(int i) const { return machine.registers().r[i]; }
    double f(int i) const { return machine.registers().f[i]; }
    bool zf() const { return machine.registers().zf; }
    bool cf() const { return machine.registers().cf; }
};

// `info` encoded with operands that run without a fault when r1 = 0x300 and r2 = 0x200: its
// register operands are r1 then r2 (f1, f2), an immediate or address is `word`, a double 2.5.
std::vector<std::uint8_t> encodeRunnable(const InstructionInfo& info, std::uint32_t word) {
    std::vector<std::uint8_t> bytes{static_cast<std::uint8_t>(info.opcode)};
    for (int i = 0; i < info.operandCount; ++i) {
        switch (info.operands[static_cast<std::size_t>(i)]) {
        case OperandKind::IntReg:
        case OperandKind::FloatReg:
            bytes.push_back(static_cast<std::uint8_t>(1 + i));
            break;
        case OperandKind::Imm32:
        case OperandKind::Address:
            for (int k = 0; k < 4; ++k)
                bytes.push_back(static_cast<std::uint8_t>(word >> (8 * k)));
            break;
        case OperandKind::Float64: {
            std::uint8_t raw[8];
            const double value = 2.5;
            std::memcpy(raw, &value, 8);
            bytes.insert(bytes.end(), raw, raw + 8);
            break;
        }
        }
    }
    return bytes;
}

bool isJump(const InstructionInfo& info) {
    return info.operandCount == 1 && info.operands[0] == OperandKind::Address;
}

// Runs `machine` one instruction at a time until it stops for another reason than the budget
// or has run `budget` instructions.
void stepUntilStopped(Machine& machine, std::uint64_t budget) {
    for (std::uint64_t i = 0; i < budget; ++i)
        if (machine.step().reason != StopReason::Budget) return;
}

class RecordingBus : public CommandSink {
public:
    bool offer(std::uint32_t code, double value) override {
        if (full) return false;
        codes.push_back(code);
        values.push_back(value);
        return true;
    }
    bool full = false;
    std::vector<std::uint32_t> codes;
    std::vector<double> values;
};

} // namespace

class TestMachine : public QObject {
    Q_OBJECT
private slots:
    void resetStateIsAllZero() {
        Machine m;
        QCOMPARE(m.registers(), Registers{});
        QCOMPARE(m.state(), MachineState::Ready);
        for (auto b : m.memory())
            QCOMPARE(b, std::uint8_t{0});
        QCOMPARE(m.memory().size(), std::size_t{65536});
    }
    void tableSizesMatchSpec() {
        // Bytes after the opcode, as docs/isa.md lists them.
        QCOMPARE(instructionByMnemonic("mov")->operandBytes(), 2);
        QCOMPARE(instructionByMnemonic("set")->operandBytes(), 5);
        QCOMPARE(instructionByMnemonic("fset")->operandBytes(), 9);
        QCOMPARE(instructionByMnemonic("vnot")->operandBytes(), 1);
        QCOMPARE(instructionByMnemonic("jz")->operandBytes(), 4);
        QCOMPARE(instructionByMnemonic("jmpr")->operandBytes(), 1);
        QCOMPARE(instructionByMnemonic("halt")->operandBytes(), 0);
        QCOMPARE(instructionByMnemonic("cmd")->operandBytes(), 2);
        QCOMPARE(int(instructionByMnemonic("cmd")->opcode), 0x25);
        QCOMPARE(instructionByOpcode(0x02), nullptr);
    }
    void everyOpcodeDispatchesToItsHandlerOrFaults() {
        // Every byte runs as the table's instruction for it, or faults as an unknown opcode
        // with the byte as the value; nothing is added to the table. Also when a breakpoint
        // sits on it (run() steps over the one it starts on, through the plain handler).
        constexpr std::uint32_t kTarget = 0x100;
        Registers start;
        start.r[1] = 0x300; // jmpr's target, and the address st/fst/bst write to
        start.r[2] = 0x200; // the address ld/fld/bld read, and a non-zero divisor
        start.sp = 0x400;   // a stack with room to push and words to pop (zeros: ret goes to 0)
        for (int byte = 0; byte < 256; ++byte) {
            const InstructionInfo* info = instructionByOpcode(static_cast<std::uint8_t>(byte));
            const std::vector<std::uint8_t> image =
                info ? encodeRunnable(*info, kTarget)
                     : std::vector<std::uint8_t>{static_cast<std::uint8_t>(byte)};
            for (const bool breakpoint : {false, true}) {
                Machine m;
                m.load(image);
                m.setRegisters(start);
                if (breakpoint) m.setBreakpoint(0);
                const RunResult result = m.run(1);
                const QByteArray what =
                    QStringLiteral("byte 0x%1 (%2)%3")
                        .arg(byte, 2, 16, QLatin1Char('0'))
                        .arg(info ? QString::fromUtf8(info->mnemonic.data(), info->mnemonic.size())
                                  : QStringLiteral("no instruction"))
                        .arg(breakpoint ? " under a breakpoint" : "")
                        .toUtf8();
                const std::uint32_t pc = m.registers().pc;
                if (!info) {
                    QVERIFY2(result.reason == StopReason::Fault, what);
                    QVERIFY2(m.fault().kind == FaultKind::UnknownOpcode, what);
                    QVERIFY2(m.fault().value == static_cast<std::uint32_t>(byte), what);
                    QVERIFY2(m.fault().pc == 0 && pc == 0, what);
                    QVERIFY2(m.instructionCount() == 0, what);
                    continue;
                }
                QVERIFY2(result.executed == 1 && m.instructionCount() == 1, what);
                const auto next = static_cast<std::uint32_t>(info->size());
                if (info->opcode == Opcode::Halt) {
                    QVERIFY2(result.reason == StopReason::Halted, what);
                    QVERIFY2(m.state() == MachineState::Halted && pc == 0, what);
                    continue;
                }
                if (info->opcode == Opcode::Sleep) {
                    // f1 is 0: a sleep of no time, which still ends the run.
                    QVERIFY2(result.reason == StopReason::Sleeping, what);
                    QVERIFY2(m.sleeping() && pc == next, what);
                    continue;
                }
                QVERIFY2(result.reason == StopReason::Budget, what);
                QVERIFY2(m.state() == MachineState::Ready, what);
                if (info->opcode == Opcode::Jmpr)
                    QVERIFY2(pc == start.r[1], what);
                else if (info->opcode == Opcode::Ret)
                    QVERIFY2(pc == 0 && m.registers().sp == start.sp + 4, what);
                else if (info->opcode == Opcode::Jmp)
                    QVERIFY2(pc == kTarget, what);
                else if (isJump(*info))
                    QVERIFY2(pc == kTarget || pc == next, what); // taken or not, by the flags
                else
                    QVERIFY2(pc == next, what);
            }
        }
    }
    void movCopiesRegister() {
        Run t("set r2, 77\nmov r1, r2\nhalt");
        QCOMPARE(t.r(1), 77u);
    }
    void fmovCopiesFloatRegister() {
        Run t("fset f2, 2.5\nfmov f1, f2\nhalt");
        QCOMPARE(t.f(1), 2.5);
    }
    void setNegativeIsTwosComplement() {
        Run t("set r0, -1\nset r1, 0x7fffffff\nhalt");
        QCOMPARE(t.r(0), 0xFFFFFFFFu);
        QCOMPARE(t.r(1), 0x7FFFFFFFu);
    }
    void setLabelGivesItsAddress() {
        Run t("set r0, data\nhalt\ndata: dw 5");
        QCOMPARE(t.r(0), 7u); // set is 6 bytes, halt 1
    }
    void fsetLoadsDouble() {
        Run t("fset f3, -1.25e3\nhalt");
        QCOMPARE(t.f(3), -1250.0);
    }
    void ldReadsLittleEndianWord() {
        Run t("set r0, w\nld r1, r0\nhalt\nw: dw 0x11223344");
        QCOMPARE(t.r(1), 0x11223344u);
        QCOMPARE(t.machine.memory()[t.r(0)], std::uint8_t{0x44});
    }
    void fldReadsDouble() {
        Run t("set r0, d\nfld f1, r0\nhalt\nd: dd 6.02e23");
        QCOMPARE(t.f(1), 6.02e23);
    }
    void bldZeroExtendsByte() {
        Run t("set r0, b\nset r1, -1\nbld r1, r0\nhalt\nb: dw 0xF0");
        QCOMPARE(t.r(1), 0xF0u);
    }
    void stWritesWord() {
        Run t("set r0, 300\nset r1, 0xA1B2C3D4\nst r0, r1\nhalt");
        QCOMPARE(t.machine.readWord(300), 0xA1B2C3D4u);
    }
    void fstWritesDouble() {
        Run t("set r0, 400\nfset f1, 3.5\nfst r0, f1\nhalt");
        QCOMPARE(t.machine.readDouble(400), 3.5);
    }
    void bstWritesLowByte() {
        Run t("set r0, 500\nset r1, 0x1234\nbst r0, r1\nhalt");
        QCOMPARE(t.machine.memory()[500], std::uint8_t{0x34});
        QCOMPARE(t.machine.memory()[501], std::uint8_t{0});
    }
    void addWrapsModulo2To32() {
        Run t("set r0, -1\nset r1, 2\nadd r0, r1\nhalt");
        QCOMPARE(t.r(0), 1u);
    }
    void subWrapsAtZeroMinusOne() {
        Run t("set r0, 0\nset r1, 1\nsub r0, r1\nhalt");
        QCOMPARE(t.r(0), 0xFFFFFFFFu);
    }
    void mulWraps() {
        Run t("set r0, 0x10000\nset r1, 0x10001\nmul r0, r1\nhalt");
        QCOMPARE(t.r(0), 0x10000u);
    }
    void divIsUnsigned() {
        Run t("set r0, -2\nset r1, 2\ndiv r0, r1\nhalt");
        QCOMPARE(t.r(0), 0x7FFFFFFFu);
    }
    void modIsUnsigned() {
        Run t("set r0, -1\nset r1, 10\nmod r0, r1\nhalt");
        QCOMPARE(t.r(0), 0xFFFFFFFFu % 10u);
    }
    void floatArithmetic() {
        Run t("fset f0, 1.5\nfset f1, 2\nfadd f0, f1\nfset f2, 10\nfsub f2, f1\n"
              "fset f3, 3\nfmul f3, f1\nfset f4, 1\nfdiv f4, f1\nhalt");
        QCOMPARE(t.f(0), 3.5);
        QCOMPARE(t.f(2), 8.0);
        QCOMPARE(t.f(3), 6.0);
        QCOMPARE(t.f(4), 0.5);
    }
    void fdivByZeroGivesInfinityNotFault() {
        Run t("fset f0, 1\nfset f1, 0\nfdiv f0, f1\nhalt");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QVERIFY(std::isinf(t.f(0)) && t.f(0) > 0);
    }
    void bitwiseOperations() {
        Run t("set r0, 0xF0\nset r1, 0x3C\nmov r2, r0\nvor r2, r1\nmov r3, r0\nvand r3, r1\n"
              "mov r4, r0\nvxor r4, r1\nmov r5, r0\nvnot r5\nhalt");
        QCOMPARE(t.r(2), 0xFCu);
        QCOMPARE(t.r(3), 0x30u);
        QCOMPARE(t.r(4), 0xCCu);
        QCOMPARE(t.r(5), 0xFFFFFF0Fu);
    }
    void shiftsAreLogicalModulo32() {
        Run t("set r0, -1\nset r1, 36\nvshr r0, r1\nset r2, 1\nset r3, 33\nvshl r2, r3\nhalt");
        QCOMPARE(t.r(0), 0x0FFFFFFFu); // 36 mod 32 = 4, zeros shifted in
        QCOMPARE(t.r(2), 2u);
    }
    void cmpEqualSetsZeroFlag() {
        Run t("set r0, 5\nset r1, 5\ncmp r0, r1\nhalt");
        QVERIFY(t.zf());
        QVERIFY(!t.cf());
    }
    void cmpLessSetsCarryFlag() {
        Run t("set r0, 4\nset r1, 5\ncmp r0, r1\nhalt");
        QVERIFY(!t.zf());
        QVERIFY(t.cf());
    }
    void cmpIsSigned() {
        Run t("set r0, -1\nset r1, 1\ncmp r0, r1\nhalt");
        QVERIFY(t.cf()); // -1 < 1 although 0xFFFFFFFF > 1 unsigned
    }
    void cmpGreaterClearsBothFlags() {
        Run t("set r0, 9\nset r1, -9\ncmp r0, r1\nhalt");
        QVERIFY(!t.zf());
        QVERIFY(!t.cf());
    }
    void fcmpOrdersDoubles() {
        Run t("fset f0, -0.5\nfset f1, 0.25\nfcmp f0, f1\nhalt");
        QVERIFY(t.cf());
        QVERIFY(!t.zf());
    }
    void fcmpWithNanClearsBothFlags() {
        Run t("fset f0, 0\nfdiv f0, f0\nfset f1, 1\ncmp r0, r1\nfcmp f0, f1\nhalt");
        QVERIFY(std::isnan(t.f(0)));
        QVERIFY(!t.zf());
        QVERIFY(!t.cf());
    }
    void conditionalJumpsFollowFlags_data() {
        QTest::addColumn<QString>("jump");
        QTest::addColumn<int>("a");
        QTest::addColumn<int>("b");
        QTest::addColumn<bool>("taken");
        const struct {
            const char* j;
            int a, b;
            bool taken;
        } cases[] = {
            {"jz", 3, 3, true},  {"jz", 3, 4, false}, {"jnz", 3, 4, true},  {"jnz", 3, 3, false},
            {"jc", -2, 1, true}, {"jc", 1, 1, false}, {"jnc", 1, 1, true},  {"jnc", 0, 1, false},
            {"jbe", 1, 1, true}, {"jbe", 0, 1, true}, {"jbe", 2, 1, false}, {"ja", 2, 1, true},
            {"ja", 1, 1, false}, {"ja", 0, 1, false},
        };
        for (const auto& c : cases)
            QTest::addRow("%s %d,%d", c.j, c.a, c.b) << c.j << c.a << c.b << c.taken;
    }
    void conditionalJumpsFollowFlags() {
        QFETCH(QString, jump);
        QFETCH(int, a);
        QFETCH(int, b);
        QFETCH(bool, taken);
        const QByteArray src =
            QStringLiteral("set r0, %1\nset r1, %2\ncmp r0, r1\n%3 yes\nset r5, 1\n"
                           "halt\nyes: set r5, 2\nhalt")
                .arg(a)
                .arg(b)
                .arg(jump)
                .toUtf8();
        Run t(src.constData());
        QCOMPARE(t.r(5), taken ? 2u : 1u);
    }
    void conditionalJumpsAfterFcmp() {
        Run t("fset f0, 2\nfset f1, 1\nfcmp f0, f1\nja yes\nhalt\nyes: set r5, 9\nhalt");
        QCOMPARE(t.r(5), 9u);
    }
    void jaIsGreaterThanNotCarryClear() {
        // ja means "greater than" (neither ZF nor CF): equal values must not jump.
        Run t(
            "set r0, 7\nset r1, 7\ncmp r0, r1\nja wrong\nset r5, 1\nhalt\nwrong: set r5, 2\nhalt");
        QCOMPARE(t.r(5), 1u);
    }
    void jmpAndJmpr() {
        Run t("jmp over\nhalt\nover: set r1, target\njmpr r1\nset r2, 1\nhalt\ntarget: set r2, "
              "5\nhalt");
        QCOMPARE(t.r(2), 5u);
    }
    void haltStaysOnHaltAndCounts() {
        Run t("set r0, 1\nhalt\nset r0, 2");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.result.executed, std::uint64_t{2});
        QCOMPARE(t.machine.registers().pc, 6u);
        QCOMPARE(t.r(0), 1u);
        QCOMPARE(t.machine.run(10).reason, StopReason::Halted);
        QCOMPARE(t.machine.instructionCount(), std::uint64_t{2});
    }
    void cmdGoesToTheSink() {
        Program p = assembleOrFail("set r1, CMD_THRUST\nfset f0, 0.25\ncmd r1, f0\nhalt");
        Machine m;
        RecordingBus bus;
        m.load(p.image);
        QCOMPARE(m.run(100, &bus).reason, StopReason::Halted);
        QCOMPARE(bus.codes, std::vector<std::uint32_t>{1});
        QCOMPARE(bus.values, std::vector<double>{0.25});
    }
    void fullBusStallsWithoutLoss() {
        Program p = assembleOrFail("set r1, 7\nfset f0, 1\ncmd r1, f0\nhalt");
        Machine m;
        RecordingBus bus;
        bus.full = true;
        m.load(p.image);
        const RunResult stalled = m.run(100, &bus);
        QCOMPARE(stalled.reason, StopReason::CommandBusFull);
        QCOMPARE(stalled.executed, std::uint64_t{2});
        QCOMPARE(m.registers().pc, 16u); // still on the cmd (set is 6 bytes, fset 10)
        QCOMPARE(m.run(100, &bus).reason, StopReason::CommandBusFull);
        bus.full = false;
        QCOMPARE(m.run(100, &bus).reason, StopReason::Halted);
        QCOMPARE(bus.codes.size(), std::size_t{1});
    }
    void budgetStopsExactly() {
        Run t("loop: add r0, r1\njmp loop", 1001);
        QCOMPARE(t.result.reason, StopReason::Budget);
        QCOMPARE(t.result.executed, std::uint64_t{1001});
        QCOMPARE(t.machine.instructionCount(), std::uint64_t{1001});
    }
    void fusedCompareAndJumpCountsTwoInstructions() {
        // cmp+jc run as one dispatch but count and step as two instructions.
        Program p =
            assembleOrFail("set r2, 1\nset r3, 10\nloop: add r1, r2\ncmp r1, r3\njc loop\nhalt");
        Machine a, b;
        a.load(p.image);
        b.load(p.image);
        a.run(1'000'000);
        std::uint64_t steps = 0;
        while (b.step().reason == StopReason::Budget)
            ++steps;
        QCOMPARE(b.registers(), a.registers());
        QCOMPARE(b.instructionCount(), a.instructionCount());
        QCOMPARE(steps + 1, a.instructionCount());
    }
    void fusedCompareAndJumpMatchesSteppingForEveryJump() {
        // The fused handlers are generated apart from the plain jumps; a run (fused) and single
        // steps (never fused: each has budget for one instruction) must agree for every jump
        // in the table, after cmp and fcmp, on less, equal, greater and unordered.
        const struct {
            int a, b;
            bool nan; // f1 = a / 0 with a = 0: unordered
        } pairs[] = {{1, 2, false}, {2, 2, false}, {3, 2, false}, {-1, 2, false}, {0, 2, true}};
        for (const InstructionInfo& jump : instructions()) {
            if (!isJump(jump)) continue;
            for (const char* compare : {"cmp r1, r2", "fcmp f1, f2"})
                for (const auto& pair : pairs) {
                    const std::string a = std::to_string(pair.a), b = std::to_string(pair.b);
                    const std::string source =
                        "set r1, " + a + "\nset r2, " + b + "\nfset f1, " + a + "\nfset f2, " + b +
                        (pair.nan ? "\nfdiv f1, f0\n" : "\n") + compare + "\n" +
                        std::string(jump.mnemonic) + " yes\nset r5, 1\nhalt\nyes: set r5, 2\nhalt";
                    const Program p = assembleOrFail(source.c_str());
                    Machine fused, stepped;
                    fused.load(p.image);
                    stepped.load(p.image);
                    QCOMPARE(fused.run(1000).reason, StopReason::Halted);
                    stepUntilStopped(stepped, 1000);
                    QVERIFY2(fused.registers() == stepped.registers(), source.c_str());
                    QCOMPARE(fused.instructionCount(), stepped.instructionCount());
                }
        }
    }
    void pollingLoopMatchesSteppingForEveryJump() {
        // `wait: fld / fcmp / jcc wait` with each conditional jump of the table: some wait
        // (budget), some fall through (halt); counting iterations must equal running them.
        for (const InstructionInfo& jump : instructions()) {
            if (!isJump(jump) || jump.opcode == Opcode::Jmp) continue;
            for (const char* limit : {"-1", "0", "1"}) {
                const std::string source = std::string("set r0, 1000\nfset f1, ") + limit +
                                           "\nwait: fld f0, r0\nfcmp f0, f1\n" +
                                           std::string(jump.mnemonic) + " wait\nset r5, 1\nhalt";
                const Program p = assembleOrFail(source.c_str());
                for (std::uint64_t budget : {2, 3, 4, 100, 101}) {
                    Machine fast, slow;
                    fast.load(p.image);
                    slow.load(p.image);
                    fast.run(budget);
                    stepUntilStopped(slow, budget);
                    QVERIFY2(fast.registers() == slow.registers(), source.c_str());
                    QCOMPARE(fast.instructionCount(), slow.instructionCount());
                    QCOMPARE(fast.state(), slow.state());
                }
            }
        }
    }
    void pollingLoopCountsEveryIterationExactly() {
        // `wait: fld / fcmp / jc wait` is skipped ahead, not run; the result must be the same
        // as stepping every single instruction, whatever the budget.
        Program p = assembleOrFail("set r0, TM_ALTITUDE\nfset f1, 100\n"
                                   "wait: fld f0, r0\nfcmp f0, f1\njc wait\nset r5, 1\nhalt");
        const auto altitude = static_cast<std::uint32_t>(TelemetryAddress::TM_ALTITUDE);
        for (std::uint64_t budget : {1, 2, 3, 4, 5, 399, 400, 401, 1000}) {
            Machine fast, slow;
            fast.load(p.image);
            slow.load(p.image);
            fast.run(budget);
            for (std::uint64_t i = 0; i < budget; ++i)
                slow.step();
            QCOMPARE(fast.registers(), slow.registers());
            QCOMPARE(fast.instructionCount(), slow.instructionCount());
            // Then the telemetry changes between slices and the loop exits in both.
            fast.writeTelemetryDouble(altitude, 150.0);
            slow.writeTelemetryDouble(altitude, 150.0);
            QCOMPARE(fast.run(100).reason, StopReason::Halted);
            while (slow.step().reason == StopReason::Budget) {
            }
            QCOMPARE(fast.registers(), slow.registers());
            QCOMPARE(fast.instructionCount(), slow.instructionCount());
            QCOMPARE(fast.registers().r[5], 1u);
        }
    }
    void breakpointInsidePollingLoopHits() {
        // The loop polls (f0 = 0 never equals f1 = 1) and is counted, not run, until a
        // breakpoint is set inside it without reloading: the next run must stop there.
        Program p = assembleOrFail("set r0, 1000\nfset f1, 1\n"
                                   "wait: fld f0, r0\nfcmp f0, f1\njnz wait\nhalt");
        const std::uint32_t wait = *p.addressOfLine(3);
        for (const int line : {3, 4, 5}) {
            const std::uint32_t address = *p.addressOfLine(line);
            Machine m;
            m.load(p.image);
            QCOMPARE(m.run(1000).reason, StopReason::Budget);
            QCOMPARE(m.instructionCount(), std::uint64_t{1000});
            QVERIFY(m.registers().pc >= wait && m.registers().pc < *p.addressOfLine(6));
            m.setBreakpoint(address);
            QCOMPARE(m.run(1000).reason, StopReason::Breakpoint);
            QCOMPARE(m.registers().pc, address);
            // Continue: one more iteration and the same breakpoint again.
            const std::uint64_t before = m.instructionCount();
            QCOMPARE(m.run(1000).reason, StopReason::Breakpoint);
            QCOMPARE(m.registers().pc, address);
            QCOMPARE(m.instructionCount(), before + 3);
            // Cleared, the loop polls on to the end of the budget.
            m.setBreakpoint(address, false);
            QCOMPARE(m.run(1000).reason, StopReason::Budget);
        }
    }
    void storeIntoPollingLoopJumpIsSeen() {
        // The loop's jc is rewritten to jnc (0x1E -> 0x1F) by the program after it ran once.
        Program p = assembleOrFail("set r0, 2000\nfset f1, 5\nset r2, 0\n"
                                   "wait: fld f0, r0\nfcmp f0, f1\njc wait\nhalt");
        Machine m;
        m.load(p.image);
        m.run(50);
        QCOMPARE(m.instructionCount(), std::uint64_t{50});
        const std::uint32_t jc = *p.addressOfLine(6);
        const std::uint8_t jnc = 0x1F;
        m.writeBytes(jc, std::span(&jnc, 1));
        QCOMPARE(m.run(100).reason, StopReason::Halted);
    }
    void slicedRunsEqualOneRun() {
        Program p = assembleOrFail("set r2, 3\nset r3, 100000\nloop: add r0, r2\nadd r1, r2\n"
                                   "cmp r1, r3\njc loop\nhalt");
        Machine whole, sliced;
        whole.load(p.image);
        sliced.load(p.image);
        whole.run(10'000'000);
        while (sliced.run(7).reason == StopReason::Budget) {
        }
        QCOMPARE(sliced.registers(), whole.registers());
        QCOMPARE(sliced.instructionCount(), whole.instructionCount());
    }
    void breakpointStopsBeforeInstruction() {
        Program p = assembleOrFail("set r0, 1\ntarget: set r0, 2\nhalt");
        Machine m;
        m.load(p.image);
        m.setBreakpoint(6);
        RunResult r = m.run(100);
        QCOMPARE(r.reason, StopReason::Breakpoint);
        QCOMPARE(m.registers().pc, 6u);
        QCOMPARE(m.registers().r[0], 1u);
        r = m.run(100); // continue steps over it
        QCOMPARE(r.reason, StopReason::Halted);
        QCOMPARE(m.registers().r[0], 2u);
    }
    void breakpointOnFusedJumpStillHits() {
        // cmp+jc has run fused for a few iterations when the breakpoint is set on the jc,
        // without reloading: every further iteration must stop on it, before it jumps.
        Program p =
            assembleOrFail("set r2, 1\nset r3, 5\nloop: add r1, r2\ncmp r1, r3\njc loop\nhalt");
        const std::uint32_t jcAddress = *p.addressOfLine(5);
        Machine m;
        m.load(p.image);
        QCOMPARE(m.run(8).reason, StopReason::Budget); // set, set, 3 x (add, cmp+jc)
        QCOMPARE(m.registers().pc, *p.addressOfLine(3));
        QCOMPARE(m.registers().r[1], 2u);
        m.setBreakpoint(jcAddress);
        for (std::uint32_t r1 = 3; r1 <= 5; ++r1) {
            QCOMPARE(m.run(100).reason, StopReason::Breakpoint);
            QCOMPARE(m.registers().pc, jcAddress);
            QCOMPARE(m.registers().r[1], r1);
        }
        m.setBreakpoint(jcAddress, false);
        QCOMPARE(m.run(1000).reason, StopReason::Halted);
        QCOMPARE(m.instructionCount(), std::uint64_t{2 + 5 * 3 + 1});
    }
    void breakpointOnAFusedCompareStopsBeforeIt() {
        // The other half of the pair: a breakpoint on the cmp itself, set after it fused.
        Program p =
            assembleOrFail("set r2, 1\nset r3, 5\nloop: add r1, r2\ncmp r1, r3\njc loop\nhalt");
        const std::uint32_t cmpAddress = *p.addressOfLine(4);
        Machine m;
        m.load(p.image);
        QCOMPARE(m.run(8).reason, StopReason::Budget);
        m.setBreakpoint(cmpAddress);
        QCOMPARE(m.run(100).reason, StopReason::Breakpoint);
        QCOMPARE(m.registers().pc, cmpAddress);
        QCOMPARE(m.registers().r[1], 3u);
        QCOMPARE(m.instructionCount(), std::uint64_t{9});
    }
    void aBreakpointFilterDecidesInsideTheRunWithRegistersUpToDate() {
        // A loop counting r1 up to 10 with a breakpoint on its add; the filter stops only at 7.
        Program p =
            assembleOrFail("set r2, 1\nset r3, 10\nloop: add r1, r2\ncmp r1, r3\njc loop\nhalt");
        struct AtSeven final : BreakpointFilter {
            int asked = 0;
            bool stopsAt(const Machine& m) override {
                ++asked;
                return m.registers().r[1] == 7 && m.registers().pc == 12;
            }
        } filter;
        Machine m;
        m.load(p.image);
        m.setBreakpointFilter(&filter);
        m.setBreakpoint(12);
        const RunResult stop = m.run(1000);
        QCOMPARE(stop.reason, StopReason::Breakpoint);
        QCOMPARE(m.registers().r[1], 7u);
        QCOMPARE(filter.asked, 8);
        // The same instruction count as a run that never had the breakpoint.
        Machine plain;
        plain.load(p.image);
        const RunResult runOn = m.run(1000);
        QCOMPARE(runOn.reason, StopReason::Halted);
        QCOMPARE(m.instructionCount(), plain.run(1000).executed);
        QCOMPARE(m.registers(), plain.registers());
        // A copy does not take the filter: it stops at every breakpoint.
        Machine copy(m);
        copy.load(p.image);
        copy.setBreakpoint(12);
        QCOMPARE(copy.run(1000).reason, StopReason::Breakpoint);
        QCOMPARE(copy.registers().r[1], 0u);
    }
    void watchpointStopsAfterStore() {
        Program p = assembleOrFail("set r0, 1000\nset r1, 5\nst r0, r1\nset r2, 1\nhalt");
        Machine m;
        m.load(p.image);
        m.addWatchpoint({1002, 1003});
        const RunResult r = m.run(100);
        QCOMPARE(r.reason, StopReason::Watchpoint);
        QCOMPARE(r.watchAddress, 1000u);
        QCOMPARE(m.readWord(1000), 5u);
        QCOMPARE(m.registers().r[2], 0u);
        QCOMPARE(m.run(100).reason, StopReason::Halted);
    }
    void selfModifyingCodeIsSeen() {
        // The loop's first instruction runs once as `set r5, 1`, is then rewritten to
        // `set r5, 9` by the program, and must run as such on the second pass.
        Program q = assembleOrFail("loop: set r5, 1\nset r0, 2\nset r2, 9\nbst r0, r2\n"
                                   "add r6, r7\nset r7, 1\ncmp r6, r7\njc loop\nhalt");
        Machine m;
        m.load(q.image);
        m.run(1000);
        QCOMPARE(m.registers().r[5], 9u);
    }
    // The decode cache is invalidated by 256-byte pages that hold code: an instruction at 254
    // whose immediate lies at 256-259, in the next page, is still re-decoded after a store
    // there; so are copies of a machine, which copy only those pages.
    void storeIntoAnInstructionAcrossAPageBoundaryIsSeen() {
        Program q = assembleOrFail(R"(
                set r2, 256
                set r3, 7
                set r5, 1
                jmp code
                org 254
        code:   set r1, 1       ; its immediate is bytes 256-259
                add r4, r5
                cmp r4, r5
                jnz done
                bst r2, r3      ; now set r1, 7
                jmp code
        done:   halt
        )");
        Machine m;
        m.load(q.image);
        QCOMPARE(m.run(8).reason, StopReason::Budget); // up to the bst, the set decoded
        Machine copy(m);
        QCOMPARE(m.run(100).reason, StopReason::Halted);
        QCOMPARE(m.registers().r[1], 7u);
        QCOMPARE(copy.run(100).reason, StopReason::Halted);
        QCOMPARE(copy.registers(), m.registers());
        QCOMPARE(copy.instructionCount(), m.instructionCount());
        Machine assigned;
        assigned.load(q.image);
        assigned.run(3);
        assigned = copy;
        QCOMPARE(assigned.registers(), m.registers());
    }
    // A host may set any PC: one past the end of memory faults without running anything.
    void aHostSetPcOutsideMemoryFaults() {
        for (const std::uint32_t pc : {kMemorySize, kMemorySize + 1, 0xFFFFFFFFu}) {
            Machine m;
            const std::uint8_t image[] = {0x24};
            m.load(image);
            Registers regs = m.registers();
            regs.pc = pc;
            m.setRegisters(regs);
            const RunResult r = m.run(10);
            QCOMPARE(r.reason, StopReason::Fault);
            QCOMPARE(r.executed, std::uint64_t{0});
            QCOMPARE(m.fault().kind, FaultKind::PcOutOfRange);
            QCOMPARE(m.fault().value, pc);
        }
    }
    void storeIntoLastByteOfDecodedFsetIsSeen() {
        // fset is the longest instruction (10 bytes); its last byte is the double's top byte.
        // 1.0 = 0x3FF0000000000000; writing 0x40 there gives 0x40F0000000000000 = 65536.0.
        Program q = assembleOrFail("loop: fset f0, 1.0\nset r0, 9\nset r1, 0x40\nbst r0, r1\n"
                                   "add r6, r7\nset r7, 1\ncmp r6, r7\njc loop\nhalt");
        Machine m;
        m.load(q.image);
        m.run(1000);
        QCOMPARE(m.registers().f[0], 65536.0);
    }
    void telemetryWriteIntoAFusedJumpJustBelowTheBlockIsSeen() {
        // cmp at 64506, jz at 64509: the jump's address bytes 64510-64513 straddle the
        // telemetry block (64512). Fused, the jz is never decoded on its own, yet a host
        // write at 64512 changes its target and must be seen: it now lies past memory.
        constexpr std::uint32_t kCmp = kTelemetryBase - 6, kJz = kCmp + 3, kBack = 0x100;
        std::vector<std::uint8_t> image(kMemorySize, 0);
        const std::uint8_t cmp[] = {0x1A, 1, 2};
        const std::uint8_t jz[] = {0x1C, kBack & 0xFF, kBack >> 8}; // upper bytes in telemetry
        const std::uint8_t jmp[] = {0x22, kCmp & 0xFF, kCmp >> 8, 0, 0};
        std::copy(std::begin(cmp), std::end(cmp), image.begin() + kCmp);
        std::copy(std::begin(jz), std::end(jz), image.begin() + kJz);
        std::copy(std::begin(jmp), std::end(jmp), image.begin() + kBack);
        Machine m;
        m.load(image);
        Registers regs;
        regs.pc = kCmp;
        m.setRegisters(regs);
        // r1 == r2: jz always taken. Whole iterations (cmp+jz, jmp), so the run ends back on
        // the cmp, whose fused entry holds the jump's target.
        QCOMPARE(m.run(99).reason, StopReason::Budget);
        QCOMPARE(m.registers().pc, kCmp);
        m.writeTelemetryDouble(kTelemetryBase, 0.1); // 0x3FB999999999999A, low bytes 9A 99
        QCOMPARE(m.run(100).reason, StopReason::Fault);
        QCOMPARE(m.fault().kind, FaultKind::PcOutOfRange);
        QCOMPARE(m.fault().pc, kJz);
        QCOMPARE(m.fault().value, 0x999A0000u | kBack);
    }
    void telemetryIsReadableByTheProgram() {
        Program p = assembleOrFail("set r0, TM_ALTITUDE\nfld f0, r0\nhalt");
        Machine m;
        m.load(p.image);
        m.writeTelemetryDouble(static_cast<std::uint32_t>(TelemetryAddress::TM_ALTITUDE), 123.5);
        m.run(10);
        QCOMPARE(m.registers().f[0], 123.5);
    }
    void registersCompareBitForBitSoNanEqualsItself() {
        Registers a;
        a.f[3] = std::numeric_limits<double>::quiet_NaN();
        Registers b = a;
        QVERIFY(a == b);
        b.f[3] = -std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!(a == b));
    }
    void snapshotRestoreIsExact() {
        Program p = assembleOrFail("loop: add r0, r1\nset r1, 3\nfset f1, 0.1\nfadd f0, f1\n"
                                   "set r2, 600\nst r2, r0\njmp loop");
        Machine m;
        m.load(p.image);
        m.run(500);
        const MachineSnapshot s = m.snapshot();
        m.run(777);
        const Registers later = m.registers();
        const auto laterCount = m.instructionCount();
        m.restore(s);
        QCOMPARE(m.registers(), s.registers);
        m.run(777);
        QCOMPARE(m.registers(), later);
        QCOMPARE(m.instructionCount(), laterCount);
        Machine copy(m);
        QCOMPARE(copy.registers(), m.registers());
        QVERIFY(std::equal(copy.memory().begin(), copy.memory().end(), m.memory().begin()));
    }

    // Faults: kind, PC, the source line, the offending value.
    void faultMemoryOutOfRange() {
        Run t("set r0, 65533\nld r1, r0\nhalt");
        QCOMPARE(t.result.reason, StopReason::Fault);
        QCOMPARE(t.machine.fault().kind, FaultKind::MemoryOutOfRange);
        QCOMPARE(t.machine.fault().pc, 6u);
        QCOMPARE(t.machine.fault().value, 65533u);
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 2);
        QCOMPARE(t.machine.instructionCount(), std::uint64_t{1});
    }
    void faultLastByteIsInRangeForByteLoad() {
        Run t("set r0, 65535\nbld r1, r0\nhalt");
        QCOMPARE(t.result.reason, StopReason::Halted);
    }
    void faultStoreIntoTelemetry() {
        Run t("set r0, TM_ALTITUDE\nfset f0, 1\nfst r0, f0\nhalt");
        QCOMPARE(t.machine.fault().kind, FaultKind::TelemetryWrite);
        QCOMPARE(t.machine.fault().value, 65440u);
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 3);
        QCOMPARE(t.machine.state(), MachineState::Faulted);
    }
    void faultStoreStraddlingTelemetryBase() {
        Run t("set r0, 64510\nst r0, r0\nhalt");
        QCOMPARE(t.machine.fault().kind, FaultKind::TelemetryWrite);
    }
    // The block is 64512-65535: its first byte faults, the byte below it does not.
    void faultStoreAtTheTelemetryBase() {
        QCOMPARE(kTelemetryBase, std::uint32_t{64512});
        Run t("set r0, 64512\nbst r0, r0\nhalt");
        QCOMPARE(t.machine.fault().kind, FaultKind::TelemetryWrite);
        QCOMPARE(t.machine.fault().value, 64512u);
        QCOMPARE(t.machine.fault().pc, 6u);
        const std::string message = t.machine.fault().message();
        QVERIFY2(message.find("(64512-65535)") != std::string::npos, message.c_str());
        Run below("set r0, 64511\nbst r0, r0\nhalt");
        QCOMPARE(below.result.reason, StopReason::Halted);
        QCOMPARE(below.machine.memory()[64511], std::uint8_t{0xFF});
    }
    // A recording made before the block grew runs with the old map: sp starts at 65232, the
    // stack and stores may use 64512-65231, and 65232 on is read-only.
    void legacyTelemetryBase() {
        const Program p = assembleOrFail("set r0, 64512\nst r0, r0\npush r0\ngetsp r1\n"
                                         "set r2, 65232\nbst r2, r0\nhalt");
        Machine m;
        QCOMPARE(m.telemetryBase(), kTelemetryBase);
        m.setTelemetryBase(kLegacyTelemetryBase);
        QCOMPARE(m.telemetryBase(), std::uint32_t{65232});
        m.load(p.image);
        QCOMPARE(m.registers().sp, 65232u);
        QCOMPARE(m.run(100).reason, StopReason::Fault);
        QCOMPARE(m.readWord(64512), 64512u); // the st ran
        QCOMPARE(m.registers().r[1], 65228u);
        QCOMPARE(m.fault().kind, FaultKind::TelemetryWrite);
        QCOMPARE(m.fault().value, 65232u);
        QCOMPARE(m.fault().pc, 19u);
        const std::string message = m.fault().message(m.telemetryBase());
        QVERIFY2(message.find("(65232-65535)") != std::string::npos, message.c_str());
        // reset() keeps the host's base; so do a copy and a restored snapshot.
        m.reset();
        QCOMPARE(m.registers().sp, 65232u);
        Machine copy(m);
        QCOMPARE(copy.telemetryBase(), kLegacyTelemetryBase);
        m.load(p.image);
        m.run(3);
        const MachineSnapshot s = m.snapshot();
        m.restore(s);
        QCOMPARE(m.telemetryBase(), kLegacyTelemetryBase);
        QCOMPARE(m.registers().sp, 65228u);
        // Underflow is judged against the machine's base: two pops from one push.
        const Program pops = assembleOrFail("push r0\npop r1\npop r1\nhalt");
        m.load(pops.image);
        QCOMPARE(m.run(100).reason, StopReason::Fault);
        QCOMPARE(m.fault().kind, FaultKind::StackUnderflow);
        QCOMPARE(m.fault().value, 65232u);
        const std::string underflow = m.fault().message(m.telemetryBase());
        QVERIFY2(underflow.find("at or above 65232") != std::string::npos, underflow.c_str());
        // Back to the default: 64512 is read-only again.
        m.setTelemetryBase(kTelemetryBase);
        m.load(p.image);
        QCOMPARE(m.registers().sp, 64512u);
        QCOMPARE(m.run(100).reason, StopReason::Fault);
        QCOMPARE(m.fault().value, 64512u);
        QCOMPARE(m.fault().pc, 6u);
    }
    void faultDivisionByZero() {
        Run t("set r0, 5\ndiv r0, r1\nhalt");
        QCOMPARE(t.machine.fault().kind, FaultKind::DivisionByZero);
        QCOMPARE(t.machine.fault().value, 5u);
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 2);
        Run m("set r0, 5\nmod r0, r1\nhalt");
        QCOMPARE(m.machine.fault().kind, FaultKind::DivisionByZero);
    }
    void faultUnknownOpcodeWhenRunningIntoData() {
        Run t("set r0, 1\ndw 0xFF");
        QCOMPARE(t.machine.fault().kind, FaultKind::UnknownOpcode);
        QCOMPARE(t.machine.fault().pc, 6u);
        QCOMPARE(t.machine.fault().value, 0xFFu);
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 2);
    }
    void faultBadRegisterByte() {
        const std::uint8_t image[] = {0x00, 0x01, 0x10}; // mov r1, <16>
        Machine m;
        m.load(image);
        QCOMPARE(m.run(10).reason, StopReason::Fault);
        QCOMPARE(m.fault().kind, FaultKind::BadRegister);
        QCOMPARE(m.fault().value, 16u);
    }
    void faultPcOutOfRangeByJump() {
        Run t("set r0, 70000\njmpr r0");
        QCOMPARE(t.machine.fault().kind, FaultKind::PcOutOfRange);
        QCOMPARE(t.machine.fault().value, 70000u);
        QCOMPARE(t.machine.fault().pc, 6u);
        Run j("jmp 65536");
        QCOMPARE(j.machine.fault().kind, FaultKind::PcOutOfRange);
    }
    void faultPcOutOfRangeWhenInstructionCrossesEnd() {
        std::vector<std::uint8_t> image(65536, 0);
        image[65534] = 0x03; // set needs 6 bytes; only 2 remain
        Machine m;
        m.load(image);
        m.setRegisters([] {
            Registers r;
            r.pc = 65534;
            return r;
        }());
        QCOMPARE(m.run(10).reason, StopReason::Fault);
        QCOMPARE(m.fault().kind, FaultKind::PcOutOfRange);
    }
    void faultMessagesNameTheMemoryMap() {
        const std::string end = std::to_string(kMemorySize);
        const std::string block =
            std::to_string(kTelemetryBase) + "-" + std::to_string(kTelemetryEnd - 1);
        const std::string outOfRange = Fault{FaultKind::MemoryOutOfRange, 0, 65533}.message();
        QVERIFY2(outOfRange.find("(" + end + ")") != std::string::npos, outOfRange.c_str());
        const std::string telemetry = Fault{FaultKind::TelemetryWrite, 0, 65440}.message();
        QVERIFY2(telemetry.find("(" + block + ")") != std::string::npos, telemetry.c_str());
        QVERIFY2(telemetry.find("65440") != std::string::npos, telemetry.c_str());
        const std::string bad = Fault{FaultKind::BadRegister, 0, 16}.message();
        QVERIFY2(bad.find("0-" + std::to_string(kRegisterCount - 1)) != std::string::npos,
                 bad.c_str());
    }
    void faultReportNamesLineAndText() {
        Run t("set r0, 5\n  div r0, r1   ; boom\nhalt");
        const std::string report = formatFault("prog.asm", t.machine.fault(), &t.program);
        QVERIFY2(report.find("prog.asm:2:") == 0, report.c_str());
        QVERIFY(report.find("division-by-zero") != std::string::npos);
        QVERIFY(report.find("0x0006") != std::string::npos);
        QVERIFY(report.find("div r0, r1") != std::string::npos);
    }
    // The stack: sp beside the registers, call/ret/push/pop/fpush/fpop/getsp/setsp.
    void stackPointerStartsAtTheTopOfTheStack() {
        Machine m;
        QCOMPARE(m.registers().sp, kStackTop);
        QCOMPARE(kStackTop, std::uint32_t{64512});
        const std::uint8_t image[] = {0x24};
        m.load(image);
        QCOMPARE(m.registers().sp, 64512u);
        QCOMPARE(m.stackLimit(), 1u);
    }
    void callPushesTheReturnAddressAndJumps() {
        Run t("call sub\nhalt\nsub: getsp r0\nhalt");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.r(0), 64508u);
        QCOMPARE(t.machine.readWord(64508), 5u); // call is 5 bytes: back to the halt at 5
        QCOMPARE(t.machine.registers().sp, 64508u);
    }
    void retReturnsToTheInstructionAfterTheCall() {
        Run t("set r1, 0\ncall sub\nset r2, 7\nhalt\nsub: set r1, 3\nret");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.r(1), 3u);
        QCOMPARE(t.r(2), 7u);
        QCOMPARE(t.machine.registers().sp, 64512u);
        QCOMPARE(t.machine.instructionCount(), std::uint64_t{6});
    }
    void nestedCallsReturnInOrder() {
        Run t(R"(
            call a
            halt
        a:  set r3, 1
            call b
            set r4, 2
            ret
        b:  set r5, 3
            ret
        )");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.r(3), 1u);
        QCOMPARE(t.r(4), 2u);
        QCOMPARE(t.r(5), 3u);
        QCOMPARE(t.machine.registers().sp, 64512u);
    }
    void recursionComputesFactorial() {
        Run t(R"(
            set r0, 10
            call fact
            halt
        ; r1 = r0!, by recursion: each level pushes its n
        fact: set r2, 1
            cmp r0, r2
            jnc deeper
            set r1, 1
            ret
        deeper: push r0
            sub r0, r2
            call fact
            pop r0
            mul r1, r0
            ret
        )");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.r(1), 3628800u);
        QCOMPARE(t.machine.registers().sp, 64512u);
    }
    void pushAndPopAreLastInFirstOut() {
        Run t("set r0, 11\nset r1, 22\npush r0\npush r1\ngetsp r5\npop r2\npop r3\nhalt");
        QCOMPARE(t.r(2), 22u);
        QCOMPARE(t.r(3), 11u);
        QCOMPARE(t.r(5), 64504u);
        QCOMPARE(t.machine.readWord(64508), 11u); // little-endian words below the top
        QCOMPARE(t.machine.registers().sp, 64512u);
    }
    void fpushAndFpopMoveDoubles() {
        Run t("fset f0, -2.5\nfset f1, 1e300\nfpush f0\nfpush f1\ngetsp r0\nfpop f2\nfpop f3\n"
              "halt");
        QCOMPARE(t.f(2), 1e300);
        QCOMPARE(t.f(3), -2.5);
        QCOMPARE(t.r(0), 64496u);
        QCOMPARE(t.machine.readDouble(64504), -2.5);
        QCOMPARE(t.machine.registers().sp, 64512u);
    }
    void getspAndSetspMoveTheStackPointer() {
        Run t("getsp r0\nset r1, 16\nsub r0, r1\nsetsp r0\ngetsp r2\nhalt");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.r(2), 64496u);
        QCOMPARE(t.machine.registers().sp, 64496u);
    }
    void setspAcceptsTheWholeStack() {
        // From one past the program's last byte up to the top of the stack (empty).
        Run t("set r0, end\nsetsp r0\nset r0, 64512\nsetsp r0\nhalt\nend:");
        QCOMPARE(t.result.reason, StopReason::Halted);
        QCOMPARE(t.machine.stackLimit(), 17u);
        Run low("set r0, 9\nsetsp r0\nhalt\nend:");
        QCOMPARE(low.result.reason, StopReason::Halted);
        QCOMPARE(low.machine.registers().sp, 9u);
        Run below("set r0, 8\nsetsp r0\nhalt\nend:");
        QCOMPARE(below.machine.fault().kind, FaultKind::StackOverflow);
    }
    void faultStackOverflowByRecursion() {
        Run t("loop: call loop");
        QCOMPARE(t.result.reason, StopReason::Fault);
        QCOMPARE(t.machine.fault().kind, FaultKind::StackOverflow);
        QCOMPARE(t.machine.fault().pc, 0u);
        // The lowest word the stack may hold starts at 5, one past the call: sp stops above it.
        QCOMPARE(t.machine.registers().sp, 8u);
        QCOMPARE(t.machine.fault().value, 4u);
        QCOMPARE(t.machine.readWord(8), 5u);
        QCOMPARE(t.machine.memory()[0], std::uint8_t{0x26}); // the program is intact
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 1);
    }
    void faultStackOverflowByPushIntoTheProgram() {
        Run t("loop: push r0\njmp loop");
        QCOMPARE(t.machine.fault().kind, FaultKind::StackOverflow);
        QCOMPARE(t.machine.fault().pc, 0u);
        QVERIFY(t.machine.registers().sp >= 7u && t.machine.registers().sp < 11u);
        Run f("loop: fpush f0\njmp loop");
        QCOMPARE(f.machine.fault().kind, FaultKind::StackOverflow);
        QVERIFY(f.machine.registers().sp >= 7u && f.machine.registers().sp < 15u);
    }
    void faultStackOverflowBySetspBelowTheProgram() {
        Run t("set r0, 0\nsetsp r0\nhalt");
        QCOMPARE(t.machine.fault().kind, FaultKind::StackOverflow);
        QCOMPARE(t.machine.fault().value, 0u);
        QCOMPARE(t.machine.fault().pc, 6u);
        QCOMPARE(t.machine.registers().sp, 64512u); // unchanged: the setsp did not run
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 2);
        const std::string report = formatFault("prog.asm", t.machine.fault(), &t.program);
        QVERIFY2(report.find("prog.asm:2:") == 0, report.c_str());
        QVERIFY2(report.find("stack-overflow") != std::string::npos, report.c_str());
        QVERIFY2(report.find("sp would become 0") != std::string::npos, report.c_str());
    }
    void faultStackUnderflowBySetspAboveTheTop() {
        Run t("set r0, 70000\nsetsp r0\nhalt");
        QCOMPARE(t.machine.fault().kind, FaultKind::StackUnderflow);
        QCOMPARE(t.machine.fault().value, 70000u);
        QCOMPARE(t.machine.registers().sp, 64512u);
        const std::string message = t.machine.fault().message();
        QVERIFY2(message.find("70000") != std::string::npos, message.c_str());
        QVERIFY2(message.find("above the top of the stack (64512)") != std::string::npos,
                 message.c_str());
        Run one("set r0, 64513\nsetsp r0\nhalt");
        QCOMPARE(one.machine.fault().kind, FaultKind::StackUnderflow);
    }
    void faultStackUnderflowByRetOnAnEmptyStack() {
        Run t("set r0, 1\nret");
        QCOMPARE(t.result.reason, StopReason::Fault);
        QCOMPARE(t.machine.fault().kind, FaultKind::StackUnderflow);
        QCOMPARE(t.machine.fault().pc, 6u);
        QCOMPARE(t.machine.fault().value, 64512u);
        QCOMPARE(t.machine.registers().pc, 6u);
        QCOMPARE(locateFault(t.machine.fault(), &t.program).line, 2);
        const std::string message = t.machine.fault().message();
        QVERIFY2(message.find("sp 64512") != std::string::npos, message.c_str());
    }
    void faultStackUnderflowByPopOnAnEmptyStack() {
        Run t("pop r0");
        QCOMPARE(t.machine.fault().kind, FaultKind::StackUnderflow);
        Run f("fpop f0");
        QCOMPARE(f.machine.fault().kind, FaultKind::StackUnderflow);
        // Four bytes on the stack are not a double.
        Run half("push r0\nfpop f0");
        QCOMPARE(half.machine.fault().kind, FaultKind::StackUnderflow);
        QCOMPARE(half.machine.fault().value, 64508u);
        QCOMPARE(half.machine.fault().pc, 2u);
    }
    void faultRetToAnAddressOutsideMemory() {
        Run t("set r0, 70000\npush r0\nret");
        QCOMPARE(t.machine.fault().kind, FaultKind::PcOutOfRange);
        QCOMPARE(t.machine.fault().value, 70000u);
        QCOMPARE(t.machine.registers().sp, 64508u);
    }
    void stackFaultsOnAHostSetStackPointer() {
        // A debugger may set any sp: the stack instructions refuse one above the top, never
        // reading or writing outside memory.
        const std::uint8_t image[] = {0x28, 0x00, 0x29, 0x00}; // push r0, pop r0
        for (const std::uint32_t sp : {65536u, 0xFFFFFFFFu, 0xFFFFFFFCu}) {
            for (const std::uint32_t pc : {0u, 2u}) {
                Machine m;
                m.load(image);
                Registers regs;
                regs.sp = sp;
                regs.pc = pc;
                m.setRegisters(regs);
                QCOMPARE(m.run(10).reason, StopReason::Fault);
                QCOMPARE(m.fault().kind, FaultKind::StackUnderflow);
            }
        }
    }
    void pushUnderAWatchpointStops() {
        Program p = assembleOrFail("set r0, 9\npush r0\nhalt");
        Machine m;
        m.load(p.image);
        m.addWatchpoint({64508, 64512});
        const RunResult stop = m.run(100);
        QCOMPARE(stop.reason, StopReason::Watchpoint);
        QCOMPARE(stop.watchAddress, 64508u);
        QCOMPARE(stop.watchSize, 4u);
        QCOMPARE(m.registers().pc, 8u);
    }
    void stackStateSurvivesSnapshotAndRestore() {
        Program p = assembleOrFail("call sub\nhalt\nsub: push r0\npush r0\npop r0\npop r0\nret");
        Machine m;
        m.load(p.image);
        m.run(3);
        const MachineSnapshot s = m.snapshot();
        QCOMPARE(s.registers.sp, 64500u);
        m.run(100);
        QCOMPARE(m.registers().sp, 64512u);
        Machine other;
        other.restore(s);
        QCOMPARE(other.registers().sp, 64500u);
        QCOMPARE(other.stackLimit(), m.stackLimit());
        QCOMPARE(other.run(100).reason, StopReason::Halted);
        QCOMPARE(other.registers(), m.registers());
        Registers a = m.registers();
        Registers b = a;
        b.sp -= 4;
        QVERIFY(!(a == b));
    }
    void stackInstructionsHaveTheirDocumentedSizes() {
        QCOMPARE(int(instructionByMnemonic("call")->opcode), 0x26);
        QCOMPARE(instructionByMnemonic("call")->operandBytes(), 4);
        QCOMPARE(int(instructionByMnemonic("ret")->opcode), 0x27);
        QCOMPARE(instructionByMnemonic("ret")->operandBytes(), 0);
        const char* oneRegister[] = {"push", "pop", "fpush", "fpop", "getsp", "setsp"};
        for (int i = 0; i < 6; ++i) {
            QCOMPARE(int(instructionByMnemonic(oneRegister[i])->opcode), 0x28 + i);
            QCOMPARE(instructionByMnemonic(oneRegister[i])->operandBytes(), 1);
        }
        QCOMPARE(instructionByMnemonic("fpush")->operands[0], OperandKind::FloatReg);
        QCOMPARE(instructionByMnemonic("fpop")->operands[0], OperandKind::FloatReg);
        QCOMPARE(instructionByMnemonic("push")->operands[0], OperandKind::IntReg);
    }

    void faultNeverEscapesAfterwards() {
        Run t("div r0, r1");
        QCOMPARE(t.machine.run(100).reason, StopReason::Fault);
        QCOMPARE(t.machine.run(100).executed, std::uint64_t{0});
    }
};

QTEST_GUILESS_MAIN(TestMachine)
#include "test_machine.moc"
