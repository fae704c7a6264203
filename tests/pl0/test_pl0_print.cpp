// SPDX-License-Identifier: GPL-3.0-or-later
// Flight PL/0's print: strings and numbers on the flight computer's console, one line a print;
// the strings compiled into data; the errors a student sees.
#include "pl0/compiler.h"
#include "vm/console.h"
#include "vm/include_files.h"
#include "vm/machine.h"

#include <QtTest>

#include <string>
#include <vector>

using namespace ofs;

namespace {

// The lines printed, split as every host splits them.
struct Lines : vm::ConsoleSink {
    std::vector<std::string> lines;
    std::string pending;
    void print(std::string_view text) override {
        vm::splitConsoleText(pending, text, [&](std::string l) { lines.push_back(std::move(l)); });
    }
};

vm::AssembleOptions options() {
    vm::AssembleOptions o;
    o.fileName = "test.pl0";
    o.resolver = vm::diskIncludes({vm::shippedLibraryDir()});
    return o;
}

std::string errorsOf(const std::string& source) {
    std::string out;
    for (const auto& d : pl0::build(source, options()).program.diagnostics)
        out += vm::formatDiagnostic("test.pl0", d) + "\n";
    return out;
}

// Compiles, runs to the halt, and returns the lines.
std::vector<std::string> printed(const std::string& source, std::string* assembly = nullptr) {
    const pl0::Pl0Program built = pl0::build(source, options());
    if (!built.ok()) qFatal("does not compile: %s", errorsOf(source).c_str());
    if (assembly) *assembly = built.compiled.assembly;
    vm::Machine machine;
    machine.load(built.program.image);
    Lines console;
    machine.run(10'000'000, nullptr, &console);
    if (machine.state() != vm::MachineState::Halted) qFatal("did not halt");
    if (!console.pending.empty()) qFatal("a line was left unfinished");
    return console.lines;
}

} // namespace

class TestPl0Print : public QObject {
    Q_OBJECT
private slots:
    void printJoinsStringsAndNumbersIntoOneLine() {
        const auto lines = printed(R"(
            var apogee: real; n: integer;
            begin
              apogee := 123.5; n := -7;
              print("apogee ", apogee, " km");
              print("n = ", n, ", n * 3 = ", n * 3, ", half = ", n / 2.0)
            end.)");
        QCOMPARE(lines,
                 (std::vector<std::string>{"apogee 123.5 km", "n = -7, n * 3 = -21, half = -3.5"}));
    }

    void realsPrintInTheirShortestExactForm() {
        const auto lines = printed("begin print(0.1 + 0.2); print(1e21); print(3.0) end.");
        QCOMPARE(lines, (std::vector<std::string>{"0.30000000000000004", "1e+21", "3"}));
    }

    void anEmptyPrintIsAnEmptyLine() {
        const auto lines = printed("begin print(\"a\"); print(); print; print(\"\") end.");
        QCOMPARE(lines, (std::vector<std::string>{"a", "", "", ""}));
    }

    void escapesInStrings() {
        const auto lines = printed("begin print(\"say \\\"hi\\\"\\tand\\\\or\\nnext\") end.");
        QCOMPARE(lines, (std::vector<std::string>{"say \"hi\"\tand\\or", "next"}));
    }

    void stringsAreDataAfterTheCodeOncePerText() {
        std::string assembly;
        const auto lines = printed("var i; begin i := 0; while i < 3 do begin print(\"step \", i); "
                                   "i := i + 1 end; print(\"step \") end.",
                                   &assembly);
        QCOMPARE(lines.size(), std::size_t{4});
        QCOMPARE(QString::fromStdString(lines[2]), QStringLiteral("step 2"));
        // One db for "step " however often printed, one for the newline, both after the halt.
        QCOMPARE(QString::fromStdString(assembly).count(QStringLiteral("db \"step \"")), 1);
        QCOMPARE(QString::fromStdString(assembly).count(QStringLiteral("db \"\\n\"")), 1);
        QVERIFY(assembly.find("db \"step \"") > assembly.find("halt"));
        QVERIFY(assembly.find("outi ") != std::string::npos);
    }

    void printInsideProceduresWithParametersAndLocals() {
        const auto lines = printed(R"(
            procedure show(x: real; k: integer);
              var twice: real;
            begin
              twice := 2 * x;
              print("x=", x, " twice=", twice, " k+1=", k + 1, " sum=",
                    ((((k + 1) * 2 + 3) * 4 + 5) * 6 + 7) * 8)
            end;
            begin show(1.25, 4); show(-0.5, -1) end.)");
        QCOMPARE(lines, (std::vector<std::string>{"x=1.25 twice=2.5 k+1=5 sum=2792",
                                                  "x=-0.5 twice=-1 k+1=0 sum=872"}));
    }

    void aStringOutsidePrintIsAnError() {
        const std::string e = errorsOf("var a; begin a := \"text\" end.");
        QVERIFY2(e.find("test.pl0:1:19: error: a string can only be printed") != std::string::npos,
                 e.c_str());
        const std::string e2 = errorsOf("begin thrust(\"full\") end.");
        QVERIFY2(e2.find("a string can only be printed") != std::string::npos, e2.c_str());
    }

    void aConditionCannotBePrinted() {
        const std::string e = errorsOf("begin print(1 < 2) end.");
        QVERIFY2(e.find("error: 'print' takes strings and numbers, not boolean") !=
                     std::string::npos,
                 e.c_str());
        QVERIFY2(e.find("if c then print(\"yes\") else print(\"no\")") != std::string::npos,
                 e.c_str());
    }

    void printHasNoValue() {
        const std::string e = errorsOf("var a; begin a := print(1) end.");
        QVERIFY2(e.find("'print' is a procedure and has no value") != std::string::npos, e.c_str());
    }

    void anUnclosedOrBadStringSaysSo() {
        const std::string e = errorsOf("begin print(\"no end\n) end.");
        QVERIFY2(e.find("test.pl0:1:13: error: string not closed") != std::string::npos, e.c_str());
        const std::string e2 = errorsOf("begin print(\"bad \\q\") end.");
        QVERIFY2(e2.find("unknown escape '\\q' in a string") != std::string::npos, e2.c_str());
        const std::string e3 = errorsOf("begin print(\"" + std::string(300, 'x') + "\") end.");
        QVERIFY2(e3.find("string longer than 255 bytes") != std::string::npos, e3.c_str());
        QVERIFY2(e3.find("print it in pieces") != std::string::npos, e3.c_str());
    }

    void aProgramsOwnPrintStillWins() {
        // A procedure named print, from before print was built in, is called as it was.
        const auto lines = printed(R"(
            var n;
            procedure print(x: integer); begin n := x end;
            begin print(5); if n = 5 then halt end.)");
        QVERIFY(lines.empty());
    }
};

QTEST_GUILESS_MAIN(TestPl0Print)
#include "test_pl0_print.moc"
