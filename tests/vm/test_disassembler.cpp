// SPDX-License-Identifier: GPL-3.0-or-later
// The disassembler: one instruction as text, and whole images as text that the assembler turns
// back into exactly the same bytes — for every instruction, the shipped programs and random bytes.
#include "vm/assembler.h"
#include "vm/disassembler.h"
#include "vm/include_files.h"
#include "vm/isa.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

using namespace ofs::vm;

namespace {

using Bytes = std::vector<std::uint8_t>;

std::string allDiagnostics(const Program& program) {
    std::string out;
    for (const Diagnostic& d : program.diagnostics)
        if (d.severity == Diagnostic::Severity::Error) out += formatDiagnostic("disasm", d) + "\n";
    return out;
}

// Empty when `image` round-trips; otherwise what went wrong, for the failure message.
std::string roundTripProblem(const Bytes& image) {
    const std::string text = disassemble(image);
    const Program back = assemble(text);
    if (!back.ok()) return "errors:\n" + allDiagnostics(back) + text;
    if (back.image != image) {
        std::size_t i = 0;
        while (i < image.size() && i < back.image.size() && image[i] == back.image[i])
            ++i;
        return "differs at byte " + std::to_string(i) + " (sizes " + std::to_string(image.size()) +
               " and " + std::to_string(back.image.size()) + ")\n" + text;
    }
    return {};
}

#define REQUIRE_ROUND_TRIP(image)                                                                  \
    do {                                                                                           \
        const std::string problem_ = roundTripProblem(image);                                      \
        QVERIFY2(problem_.empty(), problem_.substr(0, 4000).c_str());                              \
    } while (false)

Bytes assembleOk(const std::string& source) {
    const Program program = assemble(source);
    if (!program.ok()) qWarning("%s", allDiagnostics(program).c_str());
    return program.image;
}

void appendDouble(Bytes& bytes, double value) {
    std::uint8_t raw[8];
    std::memcpy(raw, &value, 8);
    bytes.insert(bytes.end(), raw, raw + 8);
}

// One encoded instruction with the given operands, and its expected text.
struct Sample {
    Bytes bytes;
    std::string text;
};

Sample sample(const InstructionInfo& info, int reg, std::uint32_t word, double value) {
    Sample s;
    s.bytes.push_back(static_cast<std::uint8_t>(info.opcode));
    s.text = std::string(info.mnemonic);
    for (int i = 0; i < info.operandCount; ++i) {
        s.text += i ? ", " : " ";
        switch (info.operands[static_cast<std::size_t>(i)]) {
        case OperandKind::IntReg:
            s.bytes.push_back(static_cast<std::uint8_t>(reg + i));
            s.text += "r" + std::to_string(reg + i);
            break;
        case OperandKind::FloatReg:
            s.bytes.push_back(static_cast<std::uint8_t>(reg + i));
            s.text += "f" + std::to_string(reg + i);
            break;
        case OperandKind::Imm32:
        case OperandKind::Address:
            for (int b = 0; b < 4; ++b)
                s.bytes.push_back(static_cast<std::uint8_t>(word >> (8 * b)));
            if (info.operands[static_cast<std::size_t>(i)] == OperandKind::Imm32) {
                s.text += std::to_string(static_cast<std::int32_t>(word));
            } else {
                char buffer[16];
                std::snprintf(buffer, sizeof buffer, word <= 0xFFFF ? "0x%04X" : "0x%X", word);
                s.text += buffer;
            }
            break;
        case OperandKind::Float64:
            appendDouble(s.bytes, value);
            s.text += "1.5";
            break;
        }
    }
    return s;
}

// Bytes that look like code most of the time: valid opcodes, small register numbers, jumps that
// land inside the image, with now and then a stray byte.
Bytes codeLikeImage(std::mt19937& rng, std::size_t instructionCount) {
    Bytes image;
    const auto table = instructions();
    for (std::size_t n = 0; n < instructionCount; ++n) {
        if (rng() % 10 == 0) {
            image.push_back(static_cast<std::uint8_t>(rng()));
            continue;
        }
        const InstructionInfo& info = table[rng() % table.size()];
        image.push_back(static_cast<std::uint8_t>(info.opcode));
        for (int i = 0; i < info.operandCount; ++i) {
            switch (info.operands[static_cast<std::size_t>(i)]) {
            case OperandKind::IntReg:
            case OperandKind::FloatReg:
                image.push_back(static_cast<std::uint8_t>(rng() % 17));
                break;
            case OperandKind::Imm32:
            case OperandKind::Address: {
                const std::uint32_t word =
                    rng() % 4 ? static_cast<std::uint32_t>(rng() % (instructionCount * 6 + 1))
                              : static_cast<std::uint32_t>(rng());
                for (int b = 0; b < 4; ++b)
                    image.push_back(static_cast<std::uint8_t>(word >> (8 * b)));
                break;
            }
            case OperandKind::Float64: {
                const std::uint64_t bits = (static_cast<std::uint64_t>(rng()) << 32) | rng();
                double value = 0;
                std::memcpy(&value, &bits, 8);
                appendDouble(image, rng() % 2 ? value : static_cast<double>(rng() % 1000) / 8);
                break;
            }
            }
        }
    }
    return image;
}

} // namespace

class TestDisassembler : public QObject {
    Q_OBJECT
private slots:
    // ---- one instruction ---------------------------------------------------------------------

    void disassembleOneFormatsEveryInstruction() {
        for (const InstructionInfo& info : instructions()) {
            const Sample s = sample(info, 3, 0x1234, 1.5);
            const DisassembledInstruction d = disassembleOne(s.bytes.data(), s.bytes.size());
            QCOMPARE(d.text, s.text);
            QCOMPARE(d.size, info.size());
        }
    }

    void disassembleOnePrintsLargeImmediatesAsNegative() {
        const Bytes bytes{0x03, 0x00, 0xFF, 0xFF, 0xFF, 0xFF};
        QCOMPARE(disassembleOne(bytes.data(), bytes.size()).text, std::string("set r0, -1"));
    }

    void disassembleOneReadsOnlyItsInstruction() {
        const Bytes bytes{0x0B, 0x00, 0x01, 0x24, 0x24};
        const DisassembledInstruction d = disassembleOne(bytes.data(), bytes.size());
        QCOMPARE(d.text, std::string("add r0, r1"));
        QCOMPARE(d.size, 3);
    }

    void disassembleOneGivesSizeZeroForAnUnknownOpcode() {
        const Bytes bytes{0x02, 0x00, 0x00};
        const DisassembledInstruction d = disassembleOne(bytes.data(), bytes.size());
        QCOMPARE(d.size, 0);
        QCOMPARE(d.text, std::string("byte 0x02"));
        QCOMPARE(disassembleOne(Bytes{0xFF}.data(), 1).size, 0);
    }

    void disassembleOneGivesSizeZeroForARegisterByteAbove15() {
        const Bytes bytes{0x00, 0x10, 0x01};
        QCOMPARE(disassembleOne(bytes.data(), bytes.size()).size, 0);
    }

    void disassembleOneGivesSizeZeroForATruncatedInstruction() {
        const Bytes bytes{0x03, 0x00, 0x01};
        QCOMPARE(disassembleOne(bytes.data(), bytes.size()).size, 0);
        QCOMPARE(disassembleOne(bytes.data(), 0).size, 0);
    }

    void disassembleOneAcceptsExactlyWhatTheMachineDecodes() {
        // Both read bytes through decodeInstruction(): for every opcode byte and the register
        // bytes either side of the last register, an instruction here is one the machine runs
        // (or faults while executing), and "no instruction" here is an unknown-opcode,
        // bad-register or truncation fault there (the bytes sit at the end of memory).
        Machine m;
        for (int opcode = 0; opcode < 256; ++opcode)
            for (const int operand : {0, 1, kRegisterCount - 1, kRegisterCount, 0xFF})
                for (const std::uint32_t room : {1u, 2u, 16u}) {
                    Bytes image(kMemorySize, 0);
                    const std::uint32_t at = kMemorySize - room;
                    image[at] = static_cast<std::uint8_t>(opcode);
                    if (room > 1) image[at + 1] = static_cast<std::uint8_t>(operand);
                    const DisassembledInstruction d = disassembleOne(image.data() + at, room);
                    m.load(image);
                    Registers start;
                    start.pc = at;
                    m.setRegisters(start);
                    m.step();
                    const FaultKind fault = m.fault().kind;
                    const bool refused = fault == FaultKind::UnknownOpcode ||
                                         fault == FaultKind::BadRegister ||
                                         (fault == FaultKind::PcOutOfRange && m.fault().pc == at &&
                                          m.fault().value == at);
                    QVERIFY2(refused == (d.size == 0),
                             (d.text + " with " + std::to_string(room) + " bytes left").c_str());
                }
    }

    void disassembleOnePrintsFloatsThatReadBackExactly() {
        for (double value : {0.1, 1.0 / 3.0, -2e-308, 1e300, 5e-324, -0.0}) {
            Bytes bytes{0x04, 0x02};
            appendDouble(bytes, value);
            const std::string text = disassembleOne(bytes.data(), bytes.size()).text;
            QCOMPARE(assembleOk(text), bytes);
        }
    }

    // ---- whole images ------------------------------------------------------------------------

    void everyInstructionRoundTrips() {
        for (const InstructionInfo& info : instructions()) {
            for (const auto& [reg, word, value] :
                 {std::tuple{0, 0u, 0.0}, std::tuple{14, 0xFFFFFFFFu, -1.25e-300},
                  std::tuple{7, 0x80000000u, 1e308}, std::tuple{1, 6u, 0.1}}) {
                const Sample s = sample(info, reg, word, value);
                REQUIRE_ROUND_TRIP(s.bytes);
            }
        }
    }

    void allInstructionsInOneImageRoundTrip() {
        Bytes image;
        for (const InstructionInfo& info : instructions()) {
            const Sample s = sample(info, 2, static_cast<std::uint32_t>(image.size()), 2.5);
            image.insert(image.end(), s.bytes.begin(), s.bytes.end());
        }
        REQUIRE_ROUND_TRIP(image);
    }

    void shippedProgramsRoundTrip() {
        const QDir dir(OFS_SOURCE_DIR "/programs");
        const QStringList files = dir.entryList({"*.asm"}, QDir::Files);
        QVERIFY(!files.isEmpty());
        for (const QString& file : files) {
            QFile f(dir.filePath(file));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const std::string path = dir.filePath(file).toStdString();
            const Program program = assemble(f.readAll().toStdString(),
                                             fileOptions(path, {OFS_SOURCE_DIR "/programs/lib"}));
            QVERIFY2(program.ok(), qPrintable(file));
            REQUIRE_ROUND_TRIP(program.image);
        }
    }

    void randomImagesRoundTrip() {
        std::mt19937 rng(20240611);
        for (int n = 0; n < 2000; ++n) {
            Bytes image(rng() % 200);
            for (auto& b : image)
                b = static_cast<std::uint8_t>(rng() % 4 ? rng() % 0x28 : rng());
            REQUIRE_ROUND_TRIP(image);
        }
    }

    void randomCodeLikeImagesRoundTrip() {
        std::mt19937 rng(7);
        for (int n = 0; n < 500; ++n)
            REQUIRE_ROUND_TRIP(codeLikeImage(rng, rng() % 80));
    }

    void largestLoadableRandomImageRoundTrips() {
        std::mt19937 rng(65232);
        Bytes image(kTelemetryBase);
        for (auto& b : image)
            b = static_cast<std::uint8_t>(rng());
        REQUIRE_ROUND_TRIP(image);
    }

    void imagesOfZerosAndEndingInZerosRoundTrip() {
        REQUIRE_ROUND_TRIP(Bytes{0});
        REQUIRE_ROUND_TRIP(Bytes(100, 0));
        REQUIRE_ROUND_TRIP((Bytes{0x24, 0, 0, 0}));
        REQUIRE_ROUND_TRIP((Bytes{'a', 'b', 'c', 0, 0}));
        REQUIRE_ROUND_TRIP((Bytes{'a', 'b', 'c'}));
    }

    void emptyImageGivesAnEmptyProgram() {
        const Program program = assemble(disassemble({}));
        QVERIFY(program.ok());
        QVERIFY(program.image.empty());
    }

    // ---- what the text looks like ------------------------------------------------------------

    void jumpTargetsGetLabels() {
        const std::string text =
            disassemble(assembleOk("set r0, 1\nloop: add r0, r0\njnz loop\nhalt\n"));
        QVERIFY2(text.find("L_0006:\n") != std::string::npos, text.c_str());
        QVERIFY2(text.find("jnz L_0006") != std::string::npos, text.c_str());
    }

    void jumpIntoTheMiddleOfAnInstructionKeepsANumericTarget() {
        // jmp 2 lands inside the set it follows.
        const Bytes image = assembleOk("set r0, 0x22\njmp 2\n");
        const std::string text = disassemble(image);
        QVERIFY2(text.find("jmp 0x0002") != std::string::npos, text.c_str());
        REQUIRE_ROUND_TRIP(image);
    }

    void stringsAfterHaltReadAsDb() {
        QFile f(OFS_SOURCE_DIR "/programs/hello_world.asm");
        QVERIFY(f.open(QIODevice::ReadOnly));
        const std::string text = disassemble(assemble(f.readAll().toStdString()).image);
        QVERIFY2(text.find("db \"Hello world\"") != std::string::npos, text.c_str());
        QVERIFY2(text.find("vxor r4, r4") != std::string::npos, text.c_str());
    }

    void bytesThatAreNoInstructionReadAsByteDirectives() {
        const std::string text = disassemble({0x02, 0x05, 0xFF});
        QVERIFY2(text.find("byte 0x02, 0x05, 0xFF") != std::string::npos, text.c_str());
    }

    void stringsWithQuotesAndControlsAreEscaped() {
        const Bytes image = assembleOk("halt\ndb \"say \\\"hi\\\"\\n;\\r\"\n");
        const std::string text = disassemble(image);
        QVERIFY2(text.find("db \"say \\\"hi\\\"\\n;\\r\"") != std::string::npos, text.c_str());
        REQUIRE_ROUND_TRIP(image);
    }

    void telemetryAddressesReadAsTheirNames() {
        const std::string text = disassemble(assembleOk("set r1, 65440\nhalt\n"));
        QVERIFY2(text.find("set r1, TM_ALTITUDE") != std::string::npos, text.c_str());
    }

    void floatsWithANanPayloadAreWrittenAsData() {
        Bytes image{0x04, 0x00};
        const std::uint64_t bits = 0x7FF0000000000123ULL; // a signalling NaN with a payload
        for (int b = 0; b < 8; ++b)
            image.push_back(static_cast<std::uint8_t>(bits >> (8 * b)));
        image.push_back(0x24);
        const std::string text = disassemble(image);
        QVERIFY2(text.find("byte 0x04, 0x00") != std::string::npos, text.c_str());
        REQUIRE_ROUND_TRIP(image);
    }

    void codeReachedOnlyThroughAJumpIsDisassembled() {
        const std::string text =
            disassemble(assembleOk("jmp there\ndb data\nthere: add r1, r2\nhalt\n"));
        QVERIFY2(text.find("add r1, r2") != std::string::npos, text.c_str());
        QVERIFY2(text.find("db \"data\"") != std::string::npos, text.c_str());
    }

    void jumpToTheEndOfTheImageIsLabelled() {
        const Bytes image = assembleOk("jz end\nhalt\nend:\n");
        const std::string text = disassemble(image);
        QVERIFY2(text.find("jz L_0006") != std::string::npos, text.c_str());
        REQUIRE_ROUND_TRIP(image);
    }
};

QTEST_GUILESS_MAIN(TestDisassembler)
#include "test_disassembler.moc"
