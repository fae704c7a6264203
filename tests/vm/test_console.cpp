// SPDX-License-Identifier: GPL-3.0-or-later
// The console instructions out, outi and outf: what they print, the 256-byte limit, the faults,
// and the line splitting every host shares (vm/console.h).
#include "vm/assembler.h"
#include "vm/console.h"
#include "vm/fault_report.h"
#include "vm/isa.h"
#include "vm/machine.h"

#include <QTest>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace ofs::vm;

namespace {

// Every piece printed, in order.
struct Pieces : ConsoleSink {
    std::vector<std::string> pieces;
    void print(std::string_view text) override { pieces.emplace_back(text); }
    [[nodiscard]] std::string all() const {
        std::string text;
        for (const auto& p : pieces)
            text += p;
        return text;
    }
};

struct Run {
    Program program;
    Machine machine;
    Pieces console;
    RunResult result;
    explicit Run(const std::string& source, std::uint64_t budget = 100'000) {
        program = assemble(source);
        for (const auto& d : program.diagnostics)
            if (d.severity == Diagnostic::Severity::Error)
                qWarning("%s", formatDiagnostic("test.asm", d).c_str());
        machine.load(program.image);
        result = machine.run(budget, nullptr, &console);
    }
};

std::vector<std::string> lines(std::string& pending, std::initializer_list<std::string_view> in) {
    std::vector<std::string> out;
    for (std::string_view piece : in)
        splitConsoleText(pending, piece, [&](std::string line) { out.push_back(std::move(line)); });
    return out;
}

} // namespace

class TestConsole : public QObject {
    Q_OBJECT
private slots:
    void theTableHasTheThreeInstructionsBesideSleep() {
        const InstructionInfo* out = instructionByMnemonic("out");
        const InstructionInfo* outi = instructionByMnemonic("OUTI");
        const InstructionInfo* outf = instructionByMnemonic("outf");
        QVERIFY(out && outi && outf);
        QCOMPARE(static_cast<int>(out->opcode), 0x2F);
        QCOMPARE(static_cast<int>(outi->opcode), 0x30);
        QCOMPARE(static_cast<int>(outf->opcode), 0x31);
        QCOMPARE(out->operands[0], OperandKind::IntReg);
        QCOMPARE(outi->operands[0], OperandKind::IntReg);
        QCOMPARE(outf->operands[0], OperandKind::FloatReg);
        QCOMPARE(out->size(), 2);
        // 0x2E, the byte kept free when they were added, is sleep's.
        QVERIFY(instructionByOpcode(0x2E) != nullptr);
        QCOMPARE(instructionByOpcode(0x2E)->mnemonic, std::string_view("sleep"));
    }

    void outPrintsTheTextUpToItsNul() {
        Run run(R"(
            set r0, msg
            out r0
            halt
        msg: db "Hello, world!"
        )");
        QCOMPARE(run.result.reason, StopReason::Halted);
        QCOMPARE(run.console.pieces.size(), std::size_t{1});
        QCOMPARE(QString::fromStdString(run.console.pieces[0]), QStringLiteral("Hello, world!"));
        QCOMPARE(run.machine.instructionCount(), std::uint64_t{3}); // one instruction each
    }

    void outiPrintsSignedDecimals() {
        Run run(R"(
            set r1, -42
            outi r1
            set r1, 0x7FFFFFFF
            outi r1
            set r1, 0x80000000
            outi r1
            vxor r1, r1
            outi r1
            halt
        )");
        QCOMPARE(run.console.pieces,
                 (std::vector<std::string>{"-42", "2147483647", "-2147483648", "0"}));
    }

    void outfPrintsTheShortestTextThatReadsBackTheSameDouble() {
        Run run(R"(
            fset f0, 0.1
            outf f0
            fset f1, 3.0
            outf f1
            fset f2, -1e-300
            outf f2
            fset f3, 6378137.25
            outf f3
            fset f4, 1.0
            fset f5, 0.0
            fdiv f4, f5
            outf f4
            fset f6, 0.30000000000000004
            outf f6
            halt
        )");
        const std::vector<std::string> expected{"0.1",        "3",   "-1e-300",
                                                "6378137.25", "inf", "0.30000000000000004"};
        QCOMPARE(run.console.pieces, expected);
        // Each reads back bit for bit.
        const double values[] = {0.1, 3.0, -1e-300, 6378137.25, 0.30000000000000004};
        const std::size_t pieces[] = {0, 1, 2, 3, 5};
        for (std::size_t i = 0; i < std::size(values); ++i) {
            double back = 0;
            const std::string& text = run.console.pieces[pieces[i]];
            std::from_chars(text.data(), text.data() + text.size(), back);
            QCOMPARE(back, values[i]);
        }
    }

    void aTextOfMoreThan256BytesIsCutAt256() {
        const std::string longText(300, 'x');
        Run run("set r0, msg\nout r0\nhalt\nmsg: db \"" + longText + "\"\n");
        QCOMPARE(run.result.reason, StopReason::Halted);
        QCOMPARE(run.console.all().size(), std::size_t{kMaxOutBytes});
        QCOMPARE(run.console.all(), std::string(256, 'x'));
        // Exactly 256 bytes before the NUL: all of it.
        Run exact("set r0, msg\nout r0\nhalt\nmsg: db \"" + std::string(256, 'y') + "\"\n");
        QCOMPARE(exact.console.all(), std::string(256, 'y'));
    }

    void outOfAnAddressPastMemoryFaults() {
        Run run(R"(
            set r0, 65536
            out r0
            halt
        )");
        QCOMPARE(run.result.reason, StopReason::Fault);
        QCOMPARE(run.machine.fault().kind, FaultKind::MemoryOutOfRange);
        QCOMPARE(run.machine.fault().value, 65536u);
        QCOMPARE(run.machine.fault().pc, 6u); // the out, after the 6-byte set
        QVERIFY(run.console.pieces.empty());
        QCOMPARE(run.machine.instructionCount(), std::uint64_t{1}); // the out did not execute
        QVERIFY(QString::fromStdString(run.machine.fault().message()).contains("65536"));
    }

    void aTextRunningOffTheEndOfMemoryFaults() {
        // The telemetry block's last bytes, all 0xFF: no NUL before the end of memory.
        Machine machine;
        Program program = assemble("set r0, 65530\nout r0\nhalt\n");
        machine.load(program.image);
        const std::uint8_t ones[6] = {0x41, 0x41, 0x41, 0x41, 0x41, 0x41};
        machine.writeBytes(65530, ones);
        Pieces console;
        const RunResult result = machine.run(10, nullptr, &console);
        QCOMPARE(result.reason, StopReason::Fault);
        QCOMPARE(machine.fault().kind, FaultKind::MemoryOutOfRange);
        QCOMPARE(machine.fault().value, 65530u);
        QVERIFY(console.pieces.empty());
        // With a NUL before the end it prints.
        machine.load(program.image);
        const std::uint8_t text[6] = {'o', 'k', 0, 0, 0, 0};
        machine.writeBytes(65530, text);
        machine.run(10, nullptr, &console);
        QCOMPARE(machine.state(), MachineState::Halted);
        QCOMPARE(console.all(), std::string("ok"));
    }

    void withoutAConsoleTheInstructionsStillRunAndFault() {
        Program program = assemble("set r0, msg\nout r0\nouti r0\nfset f0, 1.5\noutf f0\n"
                                   "set r0, 70000\nout r0\nhalt\nmsg: db hi\n");
        Machine machine;
        machine.load(program.image);
        const RunResult result = machine.run(100);
        QCOMPARE(result.reason, StopReason::Fault);
        QCOMPARE(machine.fault().kind, FaultKind::MemoryOutOfRange);
        QCOMPARE(machine.instructionCount(), std::uint64_t{6});
    }

    void theDisassemblerAndTheAssemblerAgreeOnTheNewRows() {
        Program program = assemble("out r3\nouti r15\noutf f7\n");
        QVERIFY(program.ok());
        QCOMPARE(program.image, (std::vector<std::uint8_t>{0x2F, 3, 0x30, 15, 0x31, 7}));
        Program wrongKind = assemble("outf r1\n");
        QVERIFY(!wrongKind.ok());
    }

    void aNewlineEndsALineAndPiecesAccumulate() {
        std::string pending;
        auto done = lines(pending, {"apogee ", "123", " km\nnext", " line\n", "\n", "tail"});
        QCOMPARE(done, (std::vector<std::string>{"apogee 123 km", "next line", ""}));
        QCOMPARE(QString::fromStdString(pending), QStringLiteral("tail"));
    }

    void aLineWithoutANewlineIsEndedAtItsBound() {
        std::string pending;
        std::vector<std::string> done;
        for (int i = 0; i < 200; ++i)
            splitConsoleText(pending, "12345",
                             [&](std::string l) { done.push_back(std::move(l)); });
        QCOMPARE(done.size(), std::size_t{1});
        QCOMPARE(done[0].size(), kMaxConsoleLineBytes);
        QCOMPARE(pending.size(), std::size_t{1000 - kMaxConsoleLineBytes});
        // A newline right at the bound ends the line there, with no empty line after it.
        std::string exact(kMaxConsoleLineBytes - 1, 'a');
        done.clear();
        splitConsoleText(exact, "b\n", [&](std::string l) { done.push_back(std::move(l)); });
        QCOMPARE(done.size(), std::size_t{1});
        QCOMPARE(done[0].size(), kMaxConsoleLineBytes);
        QVERIFY(exact.empty());
    }
};

QTEST_GUILESS_MAIN(TestConsole)
#include "test_console.moc"
