// SPDX-License-Identifier: GPL-3.0-or-later
// The assembly language, one behaviour per test: what each statement emits, what
// each mistake reports (message, line, column, hint), the source map, symbols and listing.
#include "vm/assembler.h"
#include "vm/include_files.h"
#include "vm/isa.h"
#include "vm/listing.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTest>

#include <cmath>
#include <cstring>
#include <string>

using namespace ofs::vm;

namespace {

using Severity = Diagnostic::Severity;

QByteArray imageOf(const Program& program) {
    return QByteArray(reinterpret_cast<const char*>(program.image.data()),
                      static_cast<qsizetype>(program.image.size()));
}

QByteArray hex(const char* text) {
    return QByteArray::fromHex(text);
}

std::string allDiagnostics(const Program& program) {
    std::string out;
    for (const Diagnostic& d : program.diagnostics)
        out += formatDiagnostic("t.asm", d) + "\n";
    return out;
}

int count(const Program& program, Severity severity) {
    int n = 0;
    for (const Diagnostic& d : program.diagnostics)
        n += d.severity == severity;
    return n;
}

// The one diagnostic whose message contains `text`, or nullptr.
const Diagnostic* find(const Program& program, Severity severity, const std::string& text) {
    for (const Diagnostic& d : program.diagnostics)
        if (d.severity == severity && d.message.find(text) != std::string::npos) return &d;
    return nullptr;
}

std::string readFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    return file.readAll().toStdString();
}

double doubleAt(const Program& program, std::size_t address) {
    double value = 0;
    std::memcpy(&value, program.image.data() + address, sizeof value);
    return value;
}

std::uint32_t wordAt(const Program& program, std::size_t address) {
    std::uint32_t value = 0;
    std::memcpy(&value, program.image.data() + address, sizeof value);
    return value;
}

} // namespace

#define REQUIRE_OK(program) QVERIFY2((program).ok(), allDiagnostics(program).c_str())

#define REQUIRE_DIAGNOSTIC(program, severity, text, atLine, atColumn)                              \
    do {                                                                                           \
        const Diagnostic* found_ = find(program, severity, text);                                  \
        QVERIFY2(found_, ("no diagnostic containing \"" + std::string(text) + "\" in:\n" +         \
                          allDiagnostics(program))                                                 \
                             .c_str());                                                            \
        QCOMPARE(found_->line, atLine);                                                            \
        QCOMPARE(found_->column, atColumn);                                                        \
    } while (false)

class TestAssembler : public QObject {
    Q_OBJECT
private slots:
    // ---- instructions ------------------------------------------------------------------------

    void everyInstructionEncodesAsTheTableSays() {
        for (const InstructionInfo& info : instructions()) {
            std::string source = std::string(info.mnemonic);
            std::vector<std::uint8_t> expected{static_cast<std::uint8_t>(info.opcode)};
            for (int i = 0; i < info.operandCount; ++i) {
                source += i ? ", " : " ";
                switch (info.operands[static_cast<std::size_t>(i)]) {
                case OperandKind::IntReg:
                    source += "r" + std::to_string(3 + i);
                    expected.push_back(static_cast<std::uint8_t>(3 + i));
                    break;
                case OperandKind::FloatReg:
                    source += "f" + std::to_string(14 + i);
                    expected.push_back(static_cast<std::uint8_t>(14 + i));
                    break;
                case OperandKind::Imm32:
                case OperandKind::Address:
                    source += "0x12345678";
                    for (std::uint8_t b : {0x78, 0x56, 0x34, 0x12})
                        expected.push_back(b);
                    break;
                case OperandKind::Float64: {
                    source += "1.5";
                    const double value = 1.5;
                    std::uint8_t bytes[8];
                    std::memcpy(bytes, &value, 8);
                    expected.insert(expected.end(), bytes, bytes + 8);
                    break;
                }
                }
            }
            const Program program = assemble(source);
            QVERIFY2(program.ok(), (source + "\n" + allDiagnostics(program)).c_str());
            QVERIFY2(program.image == expected, source.c_str());
            QCOMPARE(static_cast<int>(program.image.size()), info.size());
        }
    }

    void jmpWithARegisterAssemblesAsJmpr() {
        const Program program = assemble("jmp r5\njmpr r5\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("2305 2305"));
    }

    void mnemonicsAndRegistersAreCaseInsensitive() {
        const Program program = assemble("ADD R1, r2\nFadd F3, f4\nHALT\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("0B0102 0C0304 24"));
    }

    void labelsAreCaseSensitive() {
        const Program program = assemble("Loop: jmp Loop\nloop: jmp loop\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("2200000000 2205000000"));
        QVERIFY(find(assemble("Loop: jmp loop\n"), Severity::Error, "undefined label 'loop'"));
    }

    void negativeLiteralsAreTwosComplement() {
        const Program program = assemble("set r0, -1\nset r1, -2147483648\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("0300FFFFFFFF 030100000080"));
    }

    void hexLiteralsAreAccepted() {
        const Program program = assemble("set r0, 0xFF50\nset r1, 0X10\njmp 0x0020\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("030050FF0000 030110000000 2220000000"));
    }

    void largestUnsignedImmediateIsAccepted() {
        const Program program = assemble("set r0, 4294967295\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 0xFFFFFFFFu);
    }

    void fsetAcceptsCStyleFloatingLiterals() {
        const Program program =
            assemble("fset f0, 1\nfset f0, 1.5\nfset f0, -2e3\nfset f0, .5\nfset f0, 0x1p3\n"
                     "fset f0, 2.5f\nfset f0, inf\nfset f0, -inf\nfset f0, 1E-3\n");
        REQUIRE_OK(program);
        const double expected[] = {1.0, 1.5, -2000.0, 0.5, 8.0, 2.5, INFINITY, -INFINITY, 0.001};
        for (int i = 0; i < 9; ++i)
            QCOMPARE(doubleAt(program, 10 * i + 2), expected[i]);
    }

    void fsetAcceptsNan() {
        const Program program = assemble("fset f0, nan\n");
        REQUIRE_OK(program);
        QVERIFY(std::isnan(doubleAt(program, 2)));
    }

    void labelsAreUsableAsNumbersAndAddresses() {
        const Program program = assemble("start: set r0, data\n"
                                         "fset f1, data\n"
                                         "jz start\n"
                                         "jmp 3\n"
                                         "data: dw start\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 26u);    // data's address
        QCOMPARE(doubleAt(program, 8), 26.0); // the same, as a double
        QCOMPARE(wordAt(program, 17), 0u);    // jz start
        QCOMPARE(wordAt(program, 22), 3u);    // jmp 3
        QCOMPARE(wordAt(program, 26), 0u);    // dw start
    }

    void labelsMayBeUsedBeforeTheyAreDefined() {
        const Program program = assemble("jmp end\nhalt\nend: halt\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 1), 6u);
    }

    // ---- statements, labels and comments -----------------------------------------------------

    void commentsMayFollowAnything() {
        const Program program = assemble("; a whole-line comment\n"
                                         "start: ; after a label\n"
                                         "  add r0, r1 ; after an instruction\n"
                                         "  set r0, 5; no space before it\n"
                                         "  jmp start;\n"
                                         ";\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("0B0001 030005000000 2200000000"));
    }

    void labelMayStandAloneOrPrecedeAStatement() {
        const Program program = assemble("first:\nsecond: halt\nthird: db x\n");
        REQUIRE_OK(program);
        QCOMPARE(program.symbols.at("first").value, 0);
        QCOMPARE(program.symbols.at("second").value, 0);
        QCOMPARE(program.symbols.at("third").value, 1);
    }

    void labelMayStartWithADot() {
        const Program program = assemble("jmp .end\n.end: halt\n");
        REQUIRE_OK(program);
        QCOMPARE(program.symbols.at(".end").value, 5);
    }

    void labelMayContainDigitsUnderscoresAndDots() {
        const Program program = assemble("_a.b_1: jmp _a.b_1\n");
        REQUIRE_OK(program);
    }

    void operandsMayBeSeparatedWithoutSpaces() {
        const Program program = assemble("add r0,r1\nadd   r2 ,  r3\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("0B0001 0B0203"));
    }

    void windowsLineEndingsAreAccepted() {
        const Program program = assemble("loop: add r0, r1\r\njmp loop\r\n");
        REQUIRE_OK(program);
        QCOMPARE(program.lines.size(), std::size_t(2));
        QCOMPARE(std::string(program.lines[0]), std::string("loop: add r0, r1"));
    }

    void emptySourceGivesAnEmptyImage() {
        const Program program = assemble("");
        REQUIRE_OK(program);
        QVERIFY(program.image.empty());
        QVERIFY(program.spans.empty());
    }

    // ---- directives --------------------------------------------------------------------------

    void dbEmitsTheTextAndAZero() {
        const Program program = assemble("db Hello world\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), QByteArray("Hello world", 12));
    }

    void dbTextIsTrimmedAndEndsAtAComment() {
        const Program program = assemble("db    two  words   ; not part of it\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), QByteArray("two  words", 11));
    }

    void dbQuotedTextKeepsSemicolonsAndSpaces() {
        const Program program = assemble("db \"  a ; b  \" ; comment\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), QByteArray("  a ; b  ", 10));
    }

    void dbQuotedTextUnderstandsEscapes() {
        const Program program = assemble("db \"a\\nb\\tc\\\\d\\\"e\\0f\\x7Fg\"");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), QByteArray("a\nb\tc\\d\"e\0f\x7Fg", 14));
    }

    void dbUnknownEscapeIsAnError() {
        const Program program = assemble("db \"a\\qb\"");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "unknown escape '\\q'", 1, 6);
    }

    void dbUnterminatedStringIsAnError() {
        const Program program = assemble("halt\n  db \"open ; text\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "unterminated string", 2, 6);
    }

    void dbTextAfterTheClosingQuoteIsAnError() {
        const Program program = assemble("db \"a\" b\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "unexpected text after the string", 1, 8);
    }

    void dwEmitsLittleEndianWords() {
        const Program program = assemble("dw 1, -1, 0x12345678, here\nhere:\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("01000000 FFFFFFFF 78563412 10000000"));
    }

    void ddEmitsDoubles() {
        const Program program = assemble("dd 1.5, -2, inf\n");
        REQUIRE_OK(program);
        QCOMPARE(doubleAt(program, 0), 1.5);
        QCOMPARE(doubleAt(program, 8), -2.0);
        QCOMPARE(doubleAt(program, 16), double(INFINITY));
    }

    void byteEmitsSingleBytes() {
        const Program program = assemble("byte 0x05, 255, -1, 0\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("05FFFF00"));
    }

    void byteOutOfRangeIsAnError() {
        const Program program = assemble("byte 1, 256\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "number 256 out of range (-128 to 255)", 1, 9);
    }

    void dataDirectiveWithoutValuesIsAnError() {
        const Program program = assemble("dw\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "'dw' takes at least one value", 1, 1);
    }

    void equDefinesANamedConstant() {
        const Program program = assemble("equ LIMIT, 100\nequ ALIAS, LIMIT\nset r0, ALIAS\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 100u);
        QCOMPARE(program.symbols.at("LIMIT").kind, Symbol::Kind::Constant);
        QCOMPARE(program.symbols.at("LIMIT").value, 100);
        QCOMPARE(program.symbols.at("LIMIT").line, 1);
    }

    void equMayNameALaterLabel() {
        const Program program = assemble("equ ENTRY, main\nset r0, ENTRY\nmain: halt\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 6u);
    }

    void equCircularDefinitionIsAnError() {
        const Program program = assemble("equ A, B\nequ B, A\nset r0, A\n");
        QVERIFY2(find(program, Severity::Error, "circular definition"),
                 allDiagnostics(program).c_str());
    }

    void equTakesIntegers() {
        const Program program = assemble("equ G, 9.81\n");
        const Diagnostic* d = find(program, Severity::Error, "bad number literal '9.81'");
        QVERIFY(d);
        QVERIFY(d->hint.find("integers") != std::string::npos);
    }

    void orgMovesTheLocationCounterForward() {
        const Program program = assemble("halt\norg 4\nhere: halt\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("2400000024"));
        QCOMPARE(program.symbols.at("here").value, 4);
    }

    void orgMayGoBackIntoAGap() {
        const Program program = assemble("org 8\nhalt\norg 2\nhalt\n");
        REQUIRE_OK(program);
        QCOMPARE(imageOf(program), hex("000024000000000024"));
    }

    void orgAcceptsAnEarlierConstant() {
        const Program program = assemble("equ BASE, 16\norg BASE\nhalt\n");
        REQUIRE_OK(program);
        QCOMPARE(program.image.size(), std::size_t(17));
    }

    void orgNeedsAValueKnownAtThatPoint() {
        const Program program = assemble("org later\nlater: halt\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "'org' needs an address known at this point",
                           1, 5);
    }

    void orgOverlapIsAnError() {
        const Program program = assemble("set r0, 1\nset r1, 2\norg 4\nhalt\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "overlaps bytes emitted at line 1", 4, 1);
    }

    void emittingIntoTheTelemetryBlockIsAnError() {
        const Program program = assemble("org 64510\ndw 1\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "read-only telemetry block (64512-65535)", 2,
                           1);
    }

    void emittingBeyondMemoryIsAnError() {
        const Program program = assemble("org 65536\nhalt\nhalt\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "does not fit in memory", 2, 1);
        QCOMPARE(count(program, Severity::Error), 1); // once, not for every line that follows
    }

    void codeEndingJustBelowTelemetryIsAccepted() {
        const Program program = assemble("org 64511\nhalt\n");
        REQUIRE_OK(program);
        QCOMPARE(program.image.size(), std::size_t(kTelemetryBase));
    }

    void directivesAreCaseInsensitive() {
        const Program program = assemble("DB a\nDw 1\nORG 16\nEQU X, 1\n");
        REQUIRE_OK(program);
    }

    void unknownDirectiveIsAnError() {
        const Program program = assemble("  .byte 1\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "unknown directive '.byte'", 1, 3);
        QCOMPARE(find(program, Severity::Error, "unknown directive")->hint,
                 std::string("did you mean 'byte'?"));
    }

    // ---- predefined names --------------------------------------------------------------------

    void telemetryNamesArePredefined() {
        const Program program = assemble("set r3, TM_ALTITUDE\nset r4, TM_ACCEL\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 65440u);
        QCOMPARE(wordAt(program, 8), 65312u);
    }

    void commandCodesArePredefined() {
        const Program program = assemble("set r1, CMD_THRUST\nset r2, CMD_GYRO_Z\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 1u);
        QCOMPARE(wordAt(program, 8), 7u);
    }

    void everyPredefinedNameAssembles() {
        for (const PredefinedName& name : predefinedNames()) {
            const Program program = assemble("set r0, " + std::string(name.name));
            REQUIRE_OK(program);
            QCOMPARE(wordAt(program, 2), name.value);
        }
    }

    void userNameShadowingAPredefinedNameWinsWithAWarning() {
        const Program program = assemble("equ TM_MASS, 7\nset r0, TM_MASS\n");
        REQUIRE_OK(program);
        QCOMPARE(wordAt(program, 2), 7u);
        REQUIRE_DIAGNOSTIC(program, Severity::Warning, "shadows the predefined name", 1, 5);
    }

    void labelShadowingAPredefinedNameWarns() {
        const Program program = assemble("CMD_THRUST: jmp CMD_THRUST\n");
        REQUIRE_OK(program);
        REQUIRE_DIAGNOSTIC(program, Severity::Warning,
                           "label 'CMD_THRUST' shadows the predefined name", 1, 1);
        QCOMPARE(wordAt(program, 1), 0u);
    }

    // ---- errors, with their hints ------------------------------------------------------------

    void unknownMnemonicSuggestsTheNearestByEditDistanceAndPrefix() {
        const Program program = assemble("  vxnz r4, r4\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "unknown instruction 'vxnz'", 1, 3);
        const Diagnostic* d = find(program, Severity::Error, "unknown instruction");
        QCOMPARE(d->hint, std::string("did you mean 'vxor'?"));
        QCOMPARE(d->endColumn, 7);
    }

    void unknownMnemonicWithAnExtraLetterSuggestsTheShorter() {
        const Program program = assemble("addd r0, r1\n");
        QCOMPARE(find(program, Severity::Error, "unknown instruction 'addd'")->hint,
                 std::string("did you mean 'add'?"));
    }

    void unknownMnemonicFarFromAnyGetsNoSuggestion() {
        const Program program = assemble("frobnicate r0\n");
        const Diagnostic* d = find(program, Severity::Error, "unknown instruction 'frobnicate'");
        QVERIFY(d);
        QVERIFY(d->hint.empty());
    }

    void wordWithoutColonBeforeAnInstructionSuggestsALabel() {
        const Program program = assemble("again halt\n");
        const Diagnostic* d = find(program, Severity::Error, "unknown instruction 'again'");
        QVERIFY(d);
        QCOMPARE(d->hint, std::string("a label needs a ':' after it: 'again:'"));
    }

    void wrongRegisterKindSaysWhichKind() {
        const Program program = assemble("fadd f0, r1\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error,
                           "'fadd' takes f registers (f0-f15) here, not 'r1'", 1, 10);
        QCOMPARE(find(program, Severity::Error, "takes f registers")->hint,
                 std::string("did you mean 'f1'?"));
    }

    void intRegisterWhereFloatExpectedSaysWhichKind() {
        const Program program = assemble("fld f0, f1\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error,
                           "'fld' takes r registers (r0-r15) here, not 'f1'", 1, 9);
    }

    void numberWhereARegisterBelongsIsAnError() {
        const Program program = assemble("add r0, 5\n");
        const Diagnostic* d =
            find(program, Severity::Error, "'add' takes r registers (r0-r15) here, not '5'");
        QVERIFY(d);
        QVERIFY(d->hint.find("set") != std::string::npos);
    }

    void registerWhereANumberBelongsSuggestsMov() {
        const Program program = assemble("set r0, r1\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error,
                           "'set' takes a number or label here, not register 'r1'", 1, 9);
        QCOMPARE(find(program, Severity::Error, "not register")->hint,
                 std::string("did you mean 'mov'?"));
    }

    void registerOutOfRangeIsAnError() {
        const Program program = assemble("mov r16, r0\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "register 'r16' out of range (r0-r15)", 1, 5);
    }

    void wrongOperandCountShowsTheSignature() {
        const Program program = assemble("add r0\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "'add' takes 2 operands: rD, rS", 1, 1);
    }

    void tooManyOperandsPointsAtTheFirstExtra() {
        const Program program = assemble("vnot r0, r1\nhalt r2\nst r0\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "'vnot' takes 1 operand: rD", 1, 10);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "'halt' takes no operands", 2, 6);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "'st' takes 2 operands: rA, rS", 3, 1);
    }

    void signaturesNameEachOperandsRole() {
        QVERIFY(find(assemble("set r0\n"), Severity::Error, "'set' takes 2 operands: rD, imm32"));
        QVERIFY(
            find(assemble("fset f0\n"), Severity::Error, "'fset' takes 2 operands: fD, double"));
        QVERIFY(find(assemble("jz\n"), Severity::Error, "'jz' takes 1 operand: label"));
        QVERIFY(find(assemble("cmd r0\n"), Severity::Error, "'cmd' takes 2 operands: rC, fV"));
        QVERIFY(find(assemble("cmp r0\n"), Severity::Error, "'cmp' takes 2 operands: rA, rB"));
    }

    void undefinedLabelSuggestsTheNearestDefined() {
        const Program program = assemble("loop: add r0, r1\n      jnz lop\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "undefined label 'lop'", 2, 11);
        QCOMPARE(find(program, Severity::Error, "undefined label")->hint,
                 std::string("did you mean 'loop'?"));
    }

    void undefinedLabelListsEveryNearestDefined() {
        const Program program =
            assemble("loop1: halt\nloop2: halt\njmp loop\njmp loop1\njmp loop2\n");
        QCOMPARE(find(program, Severity::Error, "undefined label 'loop'")->hint,
                 std::string("did you mean 'loop1' or 'loop2'?"));
    }

    void undefinedLabelSuggestsPredefinedNames() {
        const Program program = assemble("set r0, TM_ALTITUD\n");
        QCOMPARE(find(program, Severity::Error, "undefined label 'TM_ALTITUD'")->hint,
                 std::string("did you mean 'TM_ALTITUDE'?"));
    }

    void duplicateLabelSaysWhereTheFirstWas() {
        const Program program = assemble("here: halt\nnop: halt\n  here: halt\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "duplicate label 'here'", 3, 3);
        QCOMPARE(find(program, Severity::Error, "duplicate")->hint,
                 std::string("first defined at line 1"));
        QCOMPARE(program.symbols.at("here").line, 1);
    }

    void numberOutOfRangeIsAnError() {
        const Program program =
            assemble("set r0, 4294967296\nset r1, -2147483649\njmp -1\norg 70000\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "number 4294967296 out of range", 1, 9);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "number -2147483649 out of range", 2, 9);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "number -1 out of range", 3, 5);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "number 70000 out of range", 4, 5);
    }

    void hugeNumberIsOutOfRangeNotBad() {
        const Program program = assemble("set r0, 99999999999999999999999\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "out of range", 1, 9);
    }

    void badNumberLiteralIsAnError() {
        const Program program = assemble("set r0, 12ab\ndw 0x\nfset f0, 1.2.3\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "bad number literal '12ab'", 1, 9);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "bad number literal '0x'", 2, 4);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "bad number literal '1.2.3'", 3, 10);
    }

    void floatingLiteralInSetSuggestsFset() {
        const Program program = assemble("set r0, 1.5\n");
        const Diagnostic* d = find(program, Severity::Error, "bad number literal '1.5'");
        QVERIFY(d);
        QVERIFY(d->hint.find("fset") != std::string::npos);
    }

    void invalidLabelNameIsAnError() {
        const Program program = assemble("1st: halt\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "invalid label name '1st'", 1, 1);
    }

    void missingCommaIsAnError() {
        const Program program = assemble("add r0 r1\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "missing ',' before 'r1'", 1, 8);
        QCOMPARE(count(program, Severity::Error), 1);
    }

    void missingOperandIsAnError() {
        const Program program = assemble("add r0,\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "missing operand", 1, 8);
    }

    void everyErrorIsReportedNotJustTheFirst() {
        const Program program = assemble("vxnz r0, r0\n"
                                         "fadd f0, r1\n"
                                         "jmp nowhere\n"
                                         "set r0, 1.5\n"
                                         "mov r16, r0\n");
        QCOMPARE(count(program, Severity::Error), 5);
        std::vector<int> errorLines;
        for (const Diagnostic& d : program.diagnostics)
            if (d.severity == Severity::Error) errorLines.push_back(d.line);
        QCOMPARE(errorLines, (std::vector<int>{1, 2, 3, 4, 5}));
        QVERIFY(!program.ok());
        QCOMPARE(program.errorCount(), 5);
    }

    void diagnosticsAreSortedByLine() {
        const Program program = assemble("jmp missing\nvxnz r0\n");
        QCOMPARE(program.diagnostics.size(), std::size_t(2));
        QCOMPARE(program.diagnostics[0].line, 1);
        QCOMPARE(program.diagnostics[1].line, 2);
    }

    void diagnosticEndColumnIsOnePastTheToken() {
        const Program program = assemble("jmp nowhere\n");
        const Diagnostic* d = find(program, Severity::Error, "undefined label");
        QCOMPARE(d->column, 5);
        QCOMPARE(d->endColumn, 12);
    }

    void formatDiagnosticGivesFileLineColumnSeverityMessageAndHint() {
        Diagnostic d;
        d.line = 7;
        d.column = 9;
        d.message = "unknown instruction 'vxnz'";
        d.hint = "did you mean 'vxor'?";
        QCOMPARE(
            formatDiagnostic("hello.asm", d),
            std::string("hello.asm:7:9: error: unknown instruction 'vxnz' (did you mean 'vxor'?)"));
        d.severity = Severity::Warning;
        d.hint.clear();
        d.message = "label 'x' is never used";
        QCOMPARE(formatDiagnostic("a.asm", d),
                 std::string("a.asm:7:9: warning: label 'x' is never used"));
    }

    // ---- warnings ----------------------------------------------------------------------------

    void codeAfterHaltWithoutALabelIsUnreachable() {
        const Program program = assemble("halt\nadd r0, r1\nadd r0, r1\n");
        REQUIRE_OK(program);
        REQUIRE_DIAGNOSTIC(program, Severity::Warning, "unreachable code after 'halt'", 2, 1);
        QCOMPARE(count(program, Severity::Warning), 1); // once per unreachable stretch
    }

    void codeAfterJmpWithoutALabelIsUnreachable() {
        const Program program = assemble("top: jmp top\n  halt\n");
        REQUIRE_DIAGNOSTIC(program, Severity::Warning, "unreachable code after 'jmp'", 2, 3);
    }

    void labelledCodeAfterHaltIsReachable() {
        const Program program = assemble("jz next\nhalt\nnext:\nhalt\n");
        REQUIRE_OK(program);
        QCOMPARE(count(program, Severity::Warning), 0);
    }

    void dataAfterHaltIsNotUnreachableCode() {
        const Program program = assemble("halt\ndb text\n");
        QCOMPARE(count(program, Severity::Warning), 0);
    }

    void unusedLabelWarns() {
        const Program program = assemble("halt\n  spare: halt\n");
        REQUIRE_OK(program);
        REQUIRE_DIAGNOSTIC(program, Severity::Warning, "label 'spare' is never used", 2, 3);
    }

    void jumpTargetOutsideMemoryWarns() {
        const Program program = assemble("jmp 70000\n");
        REQUIRE_OK(program);
        REQUIRE_DIAGNOSTIC(program, Severity::Warning, "jump target 70000 is outside memory", 1, 5);
    }

    // ---- source map, symbols, listing --------------------------------------------------------

    void spansCoverInstructionsAndDataSortedByAddress() {
        const Program program = assemble("org 10\nmsg: db hi ; data\norg 0\nset r0, msg\n  halt\n");
        REQUIRE_OK(program);
        QCOMPARE(program.spans.size(), std::size_t(3));
        QCOMPARE(program.spans[0].address, 0u);
        QCOMPARE(program.spans[0].size, 6u);
        QCOMPARE(program.spans[0].line, 4);
        QVERIFY(program.spans[0].isCode);
        QCOMPARE(program.spans[1].address, 6u);
        QCOMPARE(program.spans[1].line, 5);
        QCOMPARE(program.spans[1].column, 3);
        QCOMPARE(program.spans[1].endColumn, 7);
        QCOMPARE(program.spans[2].address, 10u);
        QCOMPARE(program.spans[2].size, 3u);
        QCOMPARE(program.spans[2].line, 2);
        QCOMPARE(program.spans[2].column, 6);
        QCOMPARE(program.spans[2].endColumn, 11); // the comment is not part of it
        QVERIFY(!program.spans[2].isCode);
    }

    void spanAtFindsTheStatementCoveringAnAddress() {
        const Program program = assemble("set r0, 1\norg 20\ndb abc\n");
        QCOMPARE(program.spanAt(0)->line, 1);
        QCOMPARE(program.spanAt(5)->line, 1);
        QVERIFY(!program.spanAt(6));           // the gap is free memory
        QCOMPARE(program.spanAt(23)->line, 3); // the terminating zero belongs to the db
        QVERIFY(!program.spanAt(24));
        QVERIFY(!program.spanAt(65535));
    }

    void addressOfLineFindsTheInstructionOnALine() {
        const Program program = assemble("; comment\nset r0, 1\nloop: jmp loop\n");
        QCOMPARE(program.addressOfLine(2), std::optional<std::uint32_t>(0));
        QCOMPARE(program.addressOfLine(3), std::optional<std::uint32_t>(6));
        QVERIFY(!program.addressOfLine(1));
    }

    void labelAtNamesTheLabelOfAnAddress() {
        const Program program = assemble("halt\nloop: jmp loop\n");
        QCOMPARE(program.labelAt(1), std::optional<std::string>("loop"));
        QVERIFY(!program.labelAt(0));
    }

    void sourceLineTextQuotesTheLineWithoutItsComment() {
        const Program program = assemble("set r0, 1\n  loop:  fdiv f0, f1   ; why\n");
        QCOMPARE(program.sourceLineText(6), std::string("line 2: loop:  fdiv f0, f1"));
        QCOMPARE(program.sourceLineText(7), std::string("line 2: loop:  fdiv f0, f1"));
        QCOMPARE(program.sourceLineText(100), std::string());
    }

    void symbolsRecordLabelsAndConstantsWithTheirLines() {
        const Program program = assemble("equ N, 3\n\nstart: set r0, N\n  jmp start\n");
        QCOMPARE(program.symbols.size(), std::size_t(2));
        const Symbol& start = program.symbols.at("start");
        QCOMPARE(start.kind, Symbol::Kind::Label);
        QCOMPARE(start.value, 0);
        QCOMPARE(start.line, 3);
        QCOMPARE(start.column, 1);
        const Symbol& n = program.symbols.at("N");
        QCOMPARE(n.kind, Symbol::Kind::Constant);
        QCOMPARE(n.value, 3);
        QCOMPARE(n.line, 1);
        QCOMPARE(n.column, 5);
    }

    void linesKeepTheSource() {
        const Program program = assemble("a: halt\n\n; end");
        QCOMPARE(program.lines.size(), std::size_t(3));
        QCOMPARE(std::string(program.lines[2]), std::string("; end"));
    }

    void listingShowsAddressBytesAndSourceOfEachLine() {
        const Program program =
            assemble("; head\nstart: set r0, 65432\nfset f1, 1.0\n  jmp start\n");
        const std::string text = listing(program);
        const QStringList rows = QString::fromStdString(text).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 4);
        QVERIFY(rows[0].endsWith("; head"));
        QVERIFY(rows[1].startsWith("0000  03 00 98 FF 00 00 "));
        QVERIFY(rows[1].endsWith("start: set r0, 65432"));
        QVERIFY(rows[2].startsWith("0006  04 01 00 00 00 00 00 00 F0 3F "));
        QVERIFY(rows[3].startsWith("0010  22 00 00 00 00 "));
        // The source column lines up.
        QCOMPARE(rows[1].indexOf("start:"), rows[2].indexOf("fset"));
    }

    void listingContinuesLongDataOnFollowingRows() {
        const Program program = assemble("db abcdefghijklmnopqrstuvwxyz\n");
        const QStringList rows =
            QString::fromStdString(listing(program)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 3); // 27 bytes, 10 a row
        QVERIFY(rows[0].endsWith("db abcdefghijklmnopqrstuvwxyz"));
        QVERIFY(rows[1].startsWith("000A  6B 6C"));
        QCOMPARE(rows[2], QString("0014  75 76 77 78 79 7A 00"));
    }

    void listingShowsTheAddressOfALabelAlone() {
        const Program program = assemble("halt\nend:\n");
        const QStringList rows =
            QString::fromStdString(listing(program)).split('\n', Qt::SkipEmptyParts);
        QVERIFY(rows[1].startsWith("0001 "));
        QVERIFY(rows[1].endsWith("end:"));
    }

    // ---- the paper's listings and the shipped programs ---------------------------------------

    void paperListing53ReportsItsTypoWithAHint() {
        const std::string source = readFile(OFS_SOURCE_DIR "/tests/data/listing_5_3.asm");
        QVERIFY(!source.empty());
        const Program program = assemble(source);
        QCOMPARE(program.errorCount(), 1);
        REQUIRE_DIAGNOSTIC(program, Severity::Error, "unknown instruction 'vxnz'", 7, 9);
        const Diagnostic* d = find(program, Severity::Error, "vxnz");
        QCOMPARE(d->hint, std::string("did you mean 'vxor'?"));
        QCOMPARE(formatDiagnostic("listing_5_3.asm", *d),
                 std::string("listing_5_3.asm:7:9: error: unknown instruction 'vxnz' "
                             "(did you mean 'vxor'?)"));
    }

    void helloWorldCopiesItsStringTo256() {
        const std::string source = readFile(OFS_SOURCE_DIR "/programs/hello_world.asm");
        const Program program = assemble(source);
        REQUIRE_OK(program);
        QCOMPARE(count(program, Severity::Warning), 0);
        Machine machine;
        machine.load(program.image);
        const RunResult result = machine.run(10'000);
        QCOMPARE(result.reason, StopReason::Halted);
        const auto memory = machine.memory();
        QCOMPARE(QByteArray(reinterpret_cast<const char*>(memory.data()) + 256, 12),
                 QByteArray("Hello world", 12));
    }

    void ballisticListingAssemblesWithoutErrors() {
        const Program program = assemble(readFile(OFS_SOURCE_DIR "/programs/ballistic.asm"));
        QVERIFY(!program.lines.empty());
        REQUIRE_OK(program);
        QCOMPARE(program.symbols.at("coast").kind, Symbol::Kind::Label);
        QVERIFY(program.diagnostics.empty()); // nor a warning (its unused `.end` label is gone)
    }

    // The programs and the library files, each as ofs-cli assembles it (its includes found).
    void everyShippedProgramAssemblesWithoutErrors() {
        const std::filesystem::path lib = OFS_SOURCE_DIR "/programs/lib";
        for (const char* folder : {OFS_SOURCE_DIR "/programs", OFS_SOURCE_DIR "/programs/lib"}) {
            const QDir dir(folder);
            const QStringList files = dir.entryList({"*.asm"}, QDir::Files);
            QVERIFY(!files.isEmpty());
            for (const QString& file : files) {
                const std::string path = dir.filePath(file).toStdString();
                const Program program = assemble(readFile(path.c_str()), fileOptions(path, {lib}));
                QVERIFY2(program.ok(),
                         (file.toStdString() + "\n" + allDiagnostics(program)).c_str());
            }
        }
    }

    // ---- scale -------------------------------------------------------------------------------

    void tenThousandLinesAssembleQuickly() {
        std::string source;
        for (int i = 0; i < 10'000; ++i) {
            const std::string label = "l" + std::to_string(i);
            source += label + ": set r0, " + label + " ; line " + std::to_string(i) + "\n";
        }
        source += "jmp l0\n";
        QElapsedTimer timer;
        timer.start();
        const Program program = assemble(source);
        const qint64 ms = timer.elapsed();
        REQUIRE_OK(program);
        QCOMPARE(program.spans.size(), std::size_t(10'001));
        QVERIFY2(ms < 2000, qPrintable(QString("took %1 ms").arg(ms)));
    }

    void manyUndefinedNamesStayQuick() {
        std::string source;
        for (int i = 0; i < 3'000; ++i)
            source += "l" + std::to_string(i) + ": jmp m" + std::to_string(i) + "\n";
        QElapsedTimer timer;
        timer.start();
        const Program program = assemble(source);
        // kMaxDiagnostics of them, and one that counts the rest.
        QCOMPARE(program.errorCount(), static_cast<int>(kMaxDiagnostics) + 1);
        // (the rest of the errors, and the 3,000 unused labels' warnings)
        QCOMPARE(program.diagnostics.back().message,
                 "too many errors and warnings: " + std::to_string(6'000 - kMaxDiagnostics) +
                     " more from here on are not shown");
        QVERIFY2(timer.elapsed() < 3000, qPrintable(QString("took %1 ms").arg(timer.elapsed())));
    }

    // A 16 MiB file of typos kept a message a line (1.6 GB): at most kMaxDiagnostics are kept,
    // sorted by line, the last saying how many more there were and where they begin.
    void diagnosticsStopAtTheLimit() {
        std::string source;
        for (int i = 0; i < 5'000; ++i)
            source += "nop\n";
        const Program program = assemble(source);
        QCOMPARE(program.diagnostics.size(), kMaxDiagnostics + 1);
        QCOMPARE(program.diagnostics.front().line, 1);
        QCOMPARE(program.diagnostics.back().line, static_cast<int>(kMaxDiagnostics) + 1);
        QCOMPARE(program.diagnostics.back().message,
                 std::string("too many errors and warnings: 4000 more from here on are not shown"));
        QVERIFY(!program.ok());
    }

    // Comment lines, labels and lines past the end of the memory keep no statement for pass 2;
    // what is left still assembles to the same bytes, source map and diagnostics.
    void linesThatEmitNothingAreNotKept() {
        std::string source = "start: set r0, 1\n";
        for (int i = 0; i < 20'000; ++i)
            source += "; a comment\n\nl" + std::to_string(i) + ":\n";
        source += "  add r0, r0\n  jmp start\n";
        const Program p = assemble(source);
        QVERIFY2(p.ok(), p.diagnostics.empty() ? "" : p.diagnostics[0].message.c_str());
        QCOMPARE(p.spans.size(), std::size_t{3});
        QCOMPARE(p.spans[1].line, 3 * 20'000 + 2);
        QCOMPARE(p.symbols.at("l19999").line, 3 * 20'000 + 1);
        // Past the memory: one error for the overflow, and an undefined name before it is told.
        std::string big = "jmp nowhere\n";
        for (int i = 0; i < 40'000; ++i)
            big += "add r0, r1\n";
        const Program q = assemble(big);
        QCOMPARE(q.errorCount(), 2);
        QVERIFY(q.diagnostics[0].message.find("undefined label 'nowhere'") != std::string::npos);
        QVERIFY(q.diagnostics.back().message.find("telemetry block") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestAssembler)
#include "test_assembler.moc"
