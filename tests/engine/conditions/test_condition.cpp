// SPDX-License-Identifier: GPL-3.0-or-later
// The debugger's expression language (engine/conditions/condition.h): precedence, every kind of
// name, memory reads, and errors that give a column and a hint.
#include "engine/conditions/condition.h"
#include "vm/assembler.h"
#include "vm/memory_map.h"

#include <QTest>

#include <cmath>

using namespace ofs;
using vm::TelemetryAddress;

namespace {

void setTelemetry(vm::Machine& m, TelemetryAddress a, double value) {
    m.writeTelemetryDouble(static_cast<std::uint32_t>(a), value);
}

} // namespace

class TestCondition : public QObject {
    Q_OBJECT

    vm::Machine m_;

    double value(const char* text) {
        ConditionError error;
        const auto c = Condition::compile(text, &error);
        if (!c) qWarning("%s: %s", text, error.text().c_str());
        return c ? c->evaluate(m_) : std::nan("");
    }
    bool holds(const char* text) {
        const auto c = Condition::compile(text);
        return c && c->holds(m_);
    }
    ConditionError errorOf(const char* text) {
        ConditionError error;
        const auto c = Condition::compile(text, &error);
        return c ? ConditionError{0, "compiled", ""} : error;
    }

private slots:
    void init() {
        m_ = vm::Machine{};
        vm::Registers r;
        r.r[3] = 0xFFFFFFFFu; // -1 as cmp sees it
        r.r[4] = 7;
        r.f[1] = 2.5;
        r.f[3] = 0.0;
        r.zf = true;
        r.pc = 0x40;
        m_.setRegisters(r);
        setTelemetry(m_, TelemetryAddress::TM_ALTITUDE, 120.0);
        setTelemetry(m_, TelemetryAddress::TM_TIMESTAMP, 3000.0);
        setTelemetry(m_, TelemetryAddress::TM_VSPEED, -0.25);
        const std::uint8_t bytes[] = {0xFE, 0xFF, 0xFF, 0xFF, 0x2A};
        m_.writeBytes(0x100, bytes);
        const double d = 6.5;
        m_.writeBytes(0x200, {reinterpret_cast<const std::uint8_t*>(&d), sizeof d});
    }

    void arithmeticBindsTighterThanComparisonAndAndTighterThanOr() {
        QCOMPARE(value("1 + 2 * 3"), 7.0);
        QCOMPARE(value("(1 + 2) * 3"), 9.0);
        QCOMPARE(value("10 - 4 - 3"), 3.0); // left to right
        QCOMPARE(value("12 / 4 / 3"), 1.0);
        QCOMPARE(value("-2 * -3"), 6.0);
        QCOMPARE(value("1 || 0 && 0"), 1.0); // && first, as in C
        QCOMPARE(value("(1 || 0) && 0"), 0.0);
        QCOMPARE(value("!0 && 1"), 1.0);
        QCOMPARE(value("!(1 < 2)"), 0.0);
        QCOMPARE(value("1 + 1 == 2"), 1.0);
    }

    void numbersReadDecimalHexFloatsAndExponents() {
        QCOMPARE(value("42"), 42.0);
        QCOMPARE(value("0x2A"), 42.0);
        QCOMPARE(value("0XfF"), 255.0);
        QCOMPARE(value("2.5"), 2.5);
        QCOMPARE(value(".5"), 0.5);
        QCOMPARE(value("1e3"), 1000.0);
        QCOMPARE(value("1.5E-3"), 0.0015);
    }

    void integerRegistersAreSignedLikeCmp() {
        QVERIFY(holds("r3 < 0"));
        QCOMPARE(value("r3"), -1.0);
        QCOMPARE(value("R4 * 2"), 14.0);
        QVERIFY(holds("r15 == 0"));
    }

    void floatRegistersFlagsAndPcRead() {
        QVERIFY(holds("f1 == 2.5"));
        QVERIFY(holds("F3 == 0"));
        QVERIFY(holds("zf && !cf"));
        QCOMPARE(value("pc"), 64.0);
        // The stack pointer, empty stack: the telemetry block's first byte.
        QCOMPARE(value("sp"), static_cast<double>(vm::kTelemetryBase));
        QVERIFY(holds("SP > 64000 && pc == 64"));
    }

    // Every word of the telemetry table by its condition name and its predefined name, in any
    // case: each reads its own word.
    void everyTelemetryWordHasItsConditionName() {
        int words = 0;
#define OFS_TM_CHECK(name, address, unit, desc, readout, conversion, condition, ...)               \
    ++words;                                                                                       \
    m_.writeTelemetryDouble(address, 1000.0 + address);                                            \
    QCOMPARE(value(condition), 1000.0 + address);                                                  \
    QCOMPARE(value(#name), 1000.0 + address);                                                      \
    QCOMPARE(value(QByteArray(condition).toUpper().constData()), 1000.0 + address);
        OFS_TELEMETRY_TABLE(OFS_TM_CHECK)
#undef OFS_TM_CHECK
        QCOMPARE(words, 51);
        QCOMPARE(value("vspeed"), 1000.0 + 65416);
        QCOMPARE(value("moon_dist"), 1000.0 + 65280);
        QCOMPARE(value("body"), 1000.0 + 65240);
        QCOMPARE(value("tgt_dist"), 1000.0 + 65224);
        QCOMPARE(value("sunlit"), 1000.0 + 65136);
        QCOMPARE(value("epoch_jd"), 1000.0 + 65128);
    }

    void telemetryNamesReadInTheirUnitsInFullAndShortForm() {
        QVERIFY(holds("altitude > 100"));
        QVERIFY(holds("TM_ALTITUDE > 100"));
        QVERIFY(holds("tm_altitude == 120"));
        QVERIFY(holds("Altitude == 120"));
        QVERIFY(holds("TM_VSPEED < 0"));
        QVERIFY(holds("vspeed == -0.25"));
        QVERIFY(!holds("TM_ALTITUDE <= 100"));
        QCOMPARE(value("timestamp"), 3000.0);
    }

    void whereTheRocketIsReadsLatLonAndDownrange() {
        setTelemetry(m_, TelemetryAddress::TM_LAT, 28.5);
        setTelemetry(m_, TelemetryAddress::TM_LON, -80.5);
        setTelemetry(m_, TelemetryAddress::TM_DOWNRANGE, 512.0);
        QVERIFY(holds("lat == 28.5 && lon == -80.5"));
        QVERIFY(holds("downrange >= 400 && TM_DOWNRANGE <= 600"));
    }

    void textComparesTheZeroEndedTextAtAnAddress() {
        const std::uint8_t hello[] = {'H', 'i', 0, 'H', 'i', '!', 0};
        m_.writeBytes(0x300, hello);
        QVERIFY(holds("text(0x300) == \"Hi\""));
        QVERIFY(holds("text(768) = \"Hi\" && altitude > 100"));
        QVERIFY(!holds("text(0x303) == \"Hi\"")); // "Hi!" goes on past the string
        QVERIFY(holds("text(0x303) != \"Hi\""));
        QVERIFY(holds("text(0x302) == \"\""));
        QVERIFY(!holds("text(65535) == \"long\"")); // past the end of memory: false
        QCOMPARE(errorOf("text(1) > \"a\"").message,
                 std::string("text(…) is compared with a string"));
        QCOMPARE(errorOf("text(1) == 5").message,
                 std::string("expected a string in double quotes"));
        QCOMPARE(errorOf("text(1) == \"open").message,
                 std::string("the string has no closing '\"'"));
    }

    void missionNamesAndTheBlockAreTheMissionsOnly() {
        QCOMPARE(errorOf("impacted").message, std::string("unknown name 'impacted'"));
        const auto c = Condition::compile("impacted && !halted && altitude > 200", nullptr, nullptr,
                                          ConditionNames::Mission);
        QVERIFY(c);
        // The telemetry comes from the block given, not from the memory (which says 120).
        TelemetryBlock block;
        block.write(static_cast<std::uint32_t>(TelemetryAddress::TM_ALTITUDE), 250.0);
        ConditionContext context{&block, true, false};
        QVERIFY(c->holds(m_, &context));
        context.halted = true;
        QVERIFY(!c->holds(m_, &context));
        QVERIFY(!c->holds(m_));
        QVERIFY(c->readsTelemetry());
        QVERIFY(!Condition::compile("r3 == 1")->readsTelemetry());
    }

    void timeIsTheClockInSeconds() {
        QCOMPARE(value("time"), 3.0);
        QVERIFY(holds("time >= 3"));
    }

    void commandNamesAreTheirCodes() {
        QCOMPARE(value("CMD_THRUST"), 1.0);
        QCOMPARE(value("cmd_rot_z"), 4.0);
    }

    void compoundConditionsCombineRegistersAndTelemetry() {
        QVERIFY(holds("altitude > 100 && f3 == 0"));
        QVERIFY(!holds("altitude > 200 && f3 == 0"));
        QVERIFY(holds("altitude > 200 || r4 == 7"));
        QVERIFY(holds("r4 = 7")); // the old single '=' still compares
    }

    void memoryReadsWordsBytesAndDoubles() {
        QCOMPARE(value("[0x100]"), -2.0); // signed 32-bit, little-endian
        QCOMPARE(value("word[256]"), -2.0);
        QCOMPARE(value("byte[0x104]"), 42.0);
        QCOMPARE(value("byte[0x100 + 4]"), 42.0);
        QCOMPARE(value("double[0x200]"), 6.5);
        QVERIFY(std::isnan(value("double[65530]"))); // past the end
        QVERIFY(!holds("double[65530] == 0"));
        QVERIFY(std::isnan(value("byte[1.5]")));
    }

    void theProgramsLabelsAndConstantsAreNames() {
        const vm::Program program = vm::assemble("        halt\n"
                                                 "        equ LIMIT, 7\n"
                                                 "        org 0x100\n"
                                                 "count:  dw -2\n");
        QVERIFY(program.ok());
        const auto at = [&](const char* text) {
            ConditionError error;
            const auto c = Condition::compile(text, &error, &program);
            if (!c) qWarning("%s: %s", text, error.text().c_str());
            return c ? c->evaluate(m_) : std::nan("");
        };
        QCOMPARE(at("count"), 256.0);
        QCOMPARE(at("[count]"), -2.0); // init() put -2 at 0x100 too
        QCOMPARE(at("r4 == LIMIT"), 1.0);
        QVERIFY(!Condition::compile("Count > 0", nullptr, &program)); // case-sensitive, as labels
        ConditionError e;
        QVERIFY(!Condition::compile("[cuont] > 0", &e, &program));
        QCOMPARE(e.hint, std::string("did you mean 'count'?"));
        QVERIFY(!Condition::compile("[count] > 0")); // without the program, no labels
    }

    void divisionByZeroAndNanAreFalseNotFaults() {
        QVERIFY(std::isinf(value("1 / 0")));
        QVERIFY(!holds("0 / 0"));
        QVERIFY(!holds("0 / 0 == 0 / 0"));
    }

    void anEmptyConditionAlwaysHolds() {
        QVERIFY(Condition{}.holds(m_));
    }

    void theTextIsKeptTrimmed() {
        QCOMPARE(Condition::compile("  r3 == 0  ")->text(), std::string("r3 == 0"));
    }

    void anUnknownNameGivesItsColumnAndTheNearestName() {
        const ConditionError e = errorOf("r3 == 0 && altitud > 100");
        QCOMPARE(e.column, 12);
        QCOMPARE(e.message, std::string("unknown name 'altitud'"));
        QCOMPARE(e.hint, std::string("did you mean 'altitude'?"));
        QCOMPARE(e.text(),
                 std::string("column 12: unknown name 'altitud'; did you mean 'altitude'?"));
        QCOMPARE(errorOf("TM_VSPED < 0").hint, std::string("did you mean 'TM_VSPEED'?"));
        QCOMPARE(errorOf("r16 == 0").hint, std::string("did you mean 'r1'?"));
        QVERIFY(errorOf("height > 1").hint.find("names are") != std::string::npos);
    }

    void aMissingOperandOrParenthesisSaysWhere() {
        QCOMPARE(errorOf("r3 >").column, 5);
        QCOMPARE(errorOf("r3 >").message, std::string("the condition ends too early"));
        const ConditionError paren = errorOf("(r3 == 0 && zf");
        QCOMPARE(paren.column, 15);
        QCOMPARE(paren.message, std::string("missing ')' for the one at column 1"));
        QCOMPARE(errorOf("byte[3").message, std::string("missing ']' for the one at column 5"));
        QCOMPARE(errorOf("r3 == 0 zf").column, 9);
        QCOMPARE(errorOf("").message, std::string("the condition is empty"));
    }

    void badTokensSayWhatIsWrong() {
        const ConditionError number = errorOf("altitude > 100km");
        QCOMPARE(number.column, 12);
        QCOMPARE(number.message, std::string("'100km' is not a number"));
        QCOMPARE(errorOf("zf & cf").hint, std::string("write &&"));
        QCOMPARE(errorOf("r3 == $").column, 7);
        QCOMPARE(errorOf("byte 3").message,
                 std::string("'byte' reads memory: write byte[ADDRESS]"));
    }

    void comparisonsDoNotChain() {
        const ConditionError e = errorOf("0 < r4 < 10");
        QCOMPARE(e.column, 8);
        QCOMPARE(e.hint, std::string("write a < b && b < c"));
    }

    void absurdNestingIsAnErrorNotACrash() {
        QCOMPARE(errorOf(std::string(500, '(').c_str()).message, std::string("too deeply nested"));
        std::string longSum = "1";
        for (int i = 0; i < 40; ++i)
            longSum = "1 + (" + longSum + ")";
        QVERIFY(errorOf(longSum.c_str()).message.find("too") != std::string::npos);
        std::string flat = "1";
        for (int i = 0; i < 1000; ++i)
            flat += " + 1";
        QCOMPARE(value(flat.c_str()), 1001.0); // long but flat: the stack stays at two
    }
};

QTEST_GUILESS_MAIN(TestCondition)
#include "test_condition.moc"
