// SPDX-License-Identifier: GPL-3.0-or-later
// The thrust check before a flight (engine/flight/thrust_check.h): a constant thrust above the
// rocket's maximum that straight code hands to a cmd is warned about at that cmd, and nothing
// that a label, a computation or a jump could change is.
#include "engine/flight/thrust_check.h"
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "vm/assembler.h"

#include <QTest>

using namespace ofs;

namespace {

std::vector<vm::Diagnostic> check(const char* source, double max_N = 0.5e6) {
    const vm::Program program = vm::assemble(source);
    if (!program.ok()) qFatal("does not assemble: %s", source);
    return thrustLimitWarnings(program, max_N);
}

} // namespace

class TestThrustCheck : public QObject {
    Q_OBJECT

private slots:
    void aConstantThrustAboveTheMaximumIsWarnedAtItsCmd() {
        const auto warnings = check("        set r1, CMD_THRUST\n"
                                    "        fset f2, 30.0\n"
                                    "        cmd r1, f2\n"
                                    "        halt\n");
        QCOMPARE(warnings.size(), std::size_t{1});
        QCOMPARE(warnings[0].severity, vm::Diagnostic::Severity::Warning);
        QCOMPARE(warnings[0].line, 3);
        QCOMPARE(warnings[0].column, 9);
        QCOMPARE(QString::fromStdString(warnings[0].message),
                 QString("thrust 30 MN is above the rocket's maximum of 0.5 MN: it will be "
                         "clamped to 0.5 MN"));
    }

    // The command code as a number, the sets in either order.
    void theCodeMayBeANumberAndTheSetsInEitherOrder() {
        QCOMPARE(check("fset f0, 0.7\nset r3, 1\ncmd r3, f0\nhalt\n").size(), std::size_t{1});
    }

    void aThrustWithinTheMaximumOrAnotherCommandIsNot() {
        QVERIFY(check("set r1, CMD_THRUST\nfset f2, 0.5\ncmd r1, f2\nhalt\n").empty());
        QVERIFY(check("set r1, CMD_ROT_X\nfset f2, 30.0\ncmd r1, f2\nhalt\n").empty());
        QVERIFY(check("set r1, CMD_THRUST\nfset f2, 30.0\ncmd r1, f2\nhalt\n", 40e6).empty());
        QVERIFY(check("set r1, CMD_THRUST\nfset f2, 30.0\ncmd r1, f2\nhalt\n", 0.0).empty());
    }

    // What a label (a jump may land there), a write or a computation could change is unknown.
    void nothingThatCouldChangeOnTheWayIsWarnedAbout() {
        QVERIFY(check("set r1, CMD_THRUST\nfset f2, 30.0\nthere: cmd r1, f2\njmp there\n").empty());
        QVERIFY(
            check("set r1, CMD_THRUST\nfset f2, 30.0\nfmov f2, f3\ncmd r1, f2\nhalt\n").empty());
        QVERIFY(check("set r1, CMD_THRUST\nfset f2, 30.0\nset r1, 2\ncmd r1, f2\nhalt\n").empty());
        // A set of another register keeps what is known of the others.
        QCOMPARE(check("set r1, CMD_THRUST\nfset f2, 30.0\nset r4, 2\ncmd r1, f2\nhalt\n").size(),
                 std::size_t{1});
    }

    void anIncludedFilesCmdIsNamedByItsFile() {
        vm::AssembleOptions options;
        options.fileName = "main.asm";
        options.resolver = [](std::string_view, std::string_view) {
            vm::IncludeLookup found;
            found.found = true;
            found.path = "lib/burn.asm";
            found.text =
                "burn:   set r1, 1\n        fset f1, 9.0\n        cmd r1, f1\n        ret\n";
            return found;
        };
        const vm::Program program = vm::assemble(
            "        call burn\n        halt\n        include \"burn.asm\"\n", options);
        QVERIFY(program.ok());
        const auto warnings = thrustLimitWarnings(program, 0.5e6);
        QCOMPARE(warnings.size(), std::size_t{1});
        QCOMPARE(warnings[0].file, std::string("lib/burn.asm"));
        QCOMPARE(warnings[0].line, 3);
    }

    // The IDE checks against the scenario's rocket: the earth preset's engine gives 0.5 MN; a
    // staged rocket's limit is its strongest stage's.
    void theLimitIsTheStrongestStagesMaximum() {
        QCOMPARE(greatestMaxThrust_N(loadScenario("earth", scenariosDir()).rocket), 0.5e6);
        RocketSpec rocket;
        rocket.stages = {StageSpec{}, StageSpec{}};
        rocket.stages[0].maxThrust_N = 2e6;
        rocket.stages[1].maxThrust_N = 0.3e6;
        QCOMPARE(greatestMaxThrust_N(rocket), 2e6);
    }
};

QTEST_GUILESS_MAIN(TestThrustCheck)
#include "test_thrust_check.moc"
