// SPDX-License-Identifier: GPL-3.0-or-later
// Flight PL/0 as a student meets it: each construct compiled and run on the flight computer,
// with the values it computes checked (not the text of the generated code); the errors a
// student sees; and a differential test against a reference evaluator.
#include "pl0/compiler.h"
#include "pl0/parser.h"
#include "vm/include_files.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

using namespace ofs;

namespace {

struct Run {
    pl0::Pl0Program built;
    vm::Machine machine;
    std::string errors;

    std::int32_t integer(const std::string& name) const {
        const auto it = built.program.symbols.find("v." + name);
        if (it == built.program.symbols.end()) throw std::runtime_error("no variable " + name);
        return static_cast<std::int32_t>(
            machine.readWord(static_cast<std::uint32_t>(it->second.value)));
    }
    double real(const std::string& name) const {
        const auto it = built.program.symbols.find("v." + name);
        if (it == built.program.symbols.end()) throw std::runtime_error("no variable " + name);
        return machine.readDouble(static_cast<std::uint32_t>(it->second.value));
    }
};

struct Commands : vm::CommandSink {
    std::vector<std::pair<std::uint32_t, double>> got;
    bool offer(std::uint32_t code, double value) override {
        got.emplace_back(code, value);
        return true;
    }
};

vm::AssembleOptions options() {
    vm::AssembleOptions o;
    o.fileName = "test.pl0";
    o.resolver = vm::diskIncludes({vm::shippedLibraryDir()});
    return o;
}

std::string allErrors(const vm::Program& p) {
    std::string out;
    for (const auto& d : p.diagnostics)
        out += vm::formatDiagnostic("test.pl0", d) + "\n";
    return out;
}

// Compiles, assembles and runs to the halt (or a fault), at most `budget` instructions.
std::unique_ptr<Run> run(const std::string& source, std::uint64_t budget = 10'000'000,
                         vm::CommandSink* sink = nullptr) {
    auto r = std::make_unique<Run>();
    r->built = pl0::build(source, options());
    r->errors = allErrors(r->built.program);
    if (!r->built.ok()) return r;
    r->machine.load(r->built.program.image);
    r->machine.run(budget, sink);
    return r;
}

#define RUN_OK(var, source)                                                                        \
    auto var = run(source);                                                                        \
    QVERIFY2(var->built.ok(), var->errors.c_str());                                                \
    QVERIFY2(var->machine.state() == vm::MachineState::Halted,                                     \
             (var->built.compiled.assembly).c_str())

std::string compileErrors(const std::string& source) {
    return allErrors(pl0::build(source, options()).program);
}

} // namespace

class TestPl0 : public QObject {
    Q_OBJECT
private slots:
    void integerArithmeticFollowsPrecedence() {
        RUN_OK(p, "var a, b, c, d;\nbegin a := 2 + 3 * 4; b := (2 + 3) * 4; c := 10 - 4 - 3; d := "
                  "-a + 1 end.");
        QCOMPARE(p->integer("a"), 14);
        QCOMPARE(p->integer("b"), 20);
        QCOMPARE(p->integer("c"), 3);
        QCOMPARE(p->integer("d"), -13);
    }

    void integerDivisionTruncatesTowardZeroWithSigns() {
        RUN_OK(p,
               "var a, b, c, d, e, f;\nbegin a := 7 / 2; b := -7 / 2; c := 7 / -2; d := -7 mod 2;"
               " e := 7 mod -2; f := -2147483647 - 1 end.");
        QCOMPARE(p->integer("a"), 3);
        QCOMPARE(p->integer("b"), -3);
        QCOMPARE(p->integer("c"), -3);
        QCOMPARE(p->integer("d"), -1);
        QCOMPARE(p->integer("e"), 1);
        QCOMPARE(p->integer("f"), std::numeric_limits<std::int32_t>::min());
    }

    void divisionByZeroIsAFaultOnItsLine() {
        auto p = run("var a, z;\nbegin\n  z := 0;\n  a := 5 / z\nend.");
        QVERIFY2(p->built.ok(), p->errors.c_str());
        QCOMPARE(p->machine.state(), vm::MachineState::Faulted);
        QCOMPARE(p->built.sourceLineAt(p->machine.fault().pc), 4);
    }

    void realsWidenIntegersExactly() {
        RUN_OK(p, "var x, y, z: real; n: integer;\nbegin n := -5; x := n; y := n / 2 + 0.25;"
                  " z := 2147483647 * 1.0 end.");
        QCOMPARE(p->real("x"), -5.0);
        QCOMPARE(p->real("y"), -1.75); // n / 2 is integer division: -2
        QCOMPARE(p->real("z"), 2147483647.0);
    }

    // An integer the compiler knows (a literal, a constant, - of one) becomes a real when it
    // compiles, to the value the run-time conversion would give; no conversion code is left.
    void knownIntegersBecomeRealsAtCompileTime() {
        RUN_OK(p, "const k = 7, big = 2147483647;\nvar x, y, z, w: real;\n"
                  "procedure put(v: real); begin w := v end;\n"
                  "begin x := 3; y := -k * 1.5 + big; z := min(x, -(-2)); put(-0) end.");
        QCOMPARE(p->real("x"), 3.0);
        QCOMPARE(p->real("y"), -10.5 + 2147483647.0);
        QCOMPARE(p->real("z"), 2.0);
        const double w = p->real("w"), zero = 0.0;
        QVERIFY(std::memcmp(&w, &zero, sizeof w) == 0); // -0 is the integer 0: +0.0
        QVERIFY2(p->built.compiled.assembly.find("pl0.cvt") == std::string::npos,
                 p->built.compiled.assembly.c_str());
    }

    void truncDropsTheFractionTowardZero() {
        RUN_OK(
            p,
            "var a, b, c, d, e, g: integer; big: real;\nbegin a := trunc(3.99); b := trunc(-3.99);"
            " c := trunc(0.5); big := 1e300; d := trunc(big); e := trunc(-big);"
            " g := trunc(1234567.875) end.");
        QCOMPARE(p->integer("a"), 3);
        QCOMPARE(p->integer("b"), -3);
        QCOMPARE(p->integer("c"), 0);
        QCOMPARE(p->integer("d"), std::numeric_limits<std::int32_t>::max());
        QCOMPARE(p->integer("e"), std::numeric_limits<std::int32_t>::min());
        QCOMPARE(p->integer("g"), 1234567);
    }

    void conditionsIfElseWhileAndOdd() {
        RUN_OK(p, "var i, s, evens, t;\nbegin\n  i := 0; s := 0; evens := 0;\n"
                  "  while i < 10 do begin\n    s := s + i;\n    if odd i then t := t else evens "
                  ":= evens + 1;\n"
                  "    i := i + 1\n  end\nend.");
        QCOMPARE(p->integer("s"), 45);
        QCOMPARE(p->integer("evens"), 5);
    }

    void andOrShortCircuit() {
        // The right side would divide by zero: it must not run.
        RUN_OK(p, "var z, a, b;\nbegin z := 0; a := 0; b := 0;\n"
                  "  if (z # 0) and (10 / z > 1) then a := 1;\n"
                  "  if (z = 0) or (10 / z > 1) then b := 1;\n"
                  "  if not (z = 0) then a := 5\nend.");
        QCOMPARE(p->integer("a"), 0);
        QCOMPARE(p->integer("b"), 1);
    }

    void realComparisonsWithNaNAreFalseButNotEqual() {
        RUN_OK(p, "var n, zero: real; a, b, c, d: integer;\nbegin zero := 0.0; n := zero / zero;"
                  " if n > 1.0 then a := 1; if n >= 1.0 then b := 1; if n < 1.0 then c := 1;"
                  " if n # n then d := 1 end.");
        QCOMPARE(p->integer("a"), 0);
        QCOMPARE(p->integer("b"), 0);
        QCOMPARE(p->integer("c"), 0);
        QCOMPARE(p->integer("d"), 1);
    }

    void everyComparisonBranchesRightForIntegersRealsAndNaN() {
        // Each comparison as a condition (a jump on the flags) and as a value (0 or 1) agree.
        const char* ops[] = {"=", "#", "<", "<=", ">", ">="};
        for (const char* op : ops) {
            for (const char* pair :
                 {"1, 2", "2, 1", "2, 2", "-3, 2", "1.5, 2.5", "2.5, 2.5", "n, 1.0", "1.0, n"}) {
                const std::string args(pair);
                const std::string l = args.substr(0, args.find(',')),
                                  r = args.substr(args.find(',') + 2);
                const std::string src =
                    "var n, zero: real; a, b: integer;\nbegin zero := 0.0; n := zero / zero;"
                    " if " +
                    l + " " + op + " " + r +
                    " then a := 1 else a := 2;"
                    " b := 2; if not (" +
                    l + " " + op + " " + r + ") then b := 2 else b := 1 end.";
                RUN_OK(p, src);
                QVERIFY2(p->integer("a") == p->integer("b"), src.c_str());
                const bool nan = l == "n" || r == "n";
                if (nan) QVERIFY2((p->integer("a") == 1) == (std::string(op) == "#"), src.c_str());
            }
        }
    }

    void constantsOfBothTypes() {
        RUN_OK(p, "const g = 9.81, n = -3;\nvar x: real; k;\nbegin x := g * 2; k := n * n end.");
        QCOMPARE(p->real("x"), 19.62);
        QCOMPARE(p->integer("k"), 9);
    }

    void functionsWithParametersAndRecursion() {
        RUN_OK(p, "var f, g: integer; h: real;\n"
                  "function fact(n: integer): integer;\nbegin if n <= 1 then return 1; return n * "
                  "fact(n - 1) end;\n"
                  "function fib(n: integer): integer;\nbegin if n < 2 then return n; return fib(n "
                  "- 1) + fib(n - 2) end;\n"
                  "function mix(a: real; k: integer; b: real): real;\nvar t: real;\nbegin t := a - "
                  "b; return t * k end;\n"
                  "begin f := fact(10); g := fib(15); h := mix(2.5, 3, 0.5) end.");
        QCOMPARE(p->integer("f"), 3628800);
        QCOMPARE(p->integer("g"), 610);
        QCOMPARE(p->real("h"), 6.0);
    }

    void nestedProceduresSeeTheirEnclosingLocals() {
        RUN_OK(p, "var out;\n"
                  "procedure outer(k: integer);\n  var total;\n"
                  "  procedure add(n: integer);\n  begin total := total + n * k end;\n"
                  "begin total := 0; add(1); add(2); call add(3); out := total end;\n"
                  "begin outer(10) end.");
        QCOMPARE(p->integer("out"), 60);
    }

    void localsStartAtZeroAndRecursionKeepsThemApart() {
        RUN_OK(p, "var r;\nfunction depth(n: integer): integer;\n  var mine;\n"
                  "begin if mine # 0 then return -1000; mine := n; if n > 0 then mine := mine + "
                  "depth(n - 1);"
                  " return mine end;\nbegin r := depth(20) end.");
        QCOMPARE(p->integer("r"), 210);
    }

    void manyTemporariesSpillAndComeBack() {
        // 40 nested parentheses keep 40 partial sums alive: more than the registers.
        std::string e = "1";
        for (int i = 2; i <= 40; ++i)
            e = std::to_string(i) + " * 1 + (" + e + ")";
        std::string fe = "1.5";
        for (int i = 2; i <= 40; ++i)
            fe = std::to_string(i) + ".5 - (" + fe + ")";
        RUN_OK(p, "var a; x: real;\nbegin a := " + e + "; x := " + fe + " end.");
        QCOMPARE(p->integer("a"), 820);
        double ref = 1.5;
        for (int i = 2; i <= 40; ++i)
            ref = (i + 0.5) - ref;
        QCOMPARE(p->real("x"), ref);
    }

    void callsInsideExpressionsKeepTheOperandsAround() {
        RUN_OK(p, "var a; x: real;\nfunction sq(n: integer): integer; begin return n * n end;\n"
                  "function half(v: real): real; begin return v / 2 end;\n"
                  "begin a := 1 + 2 * (3 + sq(4 + sq(2)) * 5); x := 1.0 + half(3.0) * "
                  "half(half(8.0)) end.");
        QCOMPARE(p->integer("a"), 1 + 2 * (3 + 64 * 5));
        QCOMPARE(p->real("x"), 4.0);
    }

    void minMaxAbs() {
        RUN_OK(p, "var a, b, c; x, y: real;\nbegin a := min(3, -4); b := max(3, -4); c := abs(-7);"
                  " x := max(2, 2.5); y := abs(-1.25) end.");
        QCOMPARE(p->integer("a"), -4);
        QCOMPARE(p->integer("b"), 3);
        QCOMPARE(p->integer("c"), 7);
        QCOMPARE(p->real("x"), 2.5);
        QCOMPARE(p->real("y"), 1.25);
    }

    void theMathLibraryIsCalled() {
        auto p = run("var a, b, c: real;\nbegin a := sqrt(2.0); b := atan2(1.0, 1.0) * 4; c := "
                     "pow(2, 10) end.");
        if (p->errors.find("math.asm") != std::string::npos)
            QSKIP("programs/lib/math.asm not here");
        QVERIFY2(p->built.ok(), p->errors.c_str());
        QCOMPARE(p->machine.state(), vm::MachineState::Halted);
        QCOMPARE(p->real("a"), std::sqrt(2.0));
        QVERIFY(std::abs(p->real("b") - M_PI) < 1e-15);
        QCOMPARE(p->real("c"), 1024.0);
        // Operands around the calls, and arguments that are themselves expressions and calls.
        auto q = run("var a, b: real; n: integer;\nbegin n := 3; a := 1.5 + n * pow(n + 0.5, "
                     "sqrt(4.0) + 1) * 2; b := 10 - atan2(n, pow(2, n)) end.");
        QVERIFY2(q->built.ok(), q->errors.c_str());
        QCOMPARE(q->machine.state(), vm::MachineState::Halted);
        QVERIFY(std::abs(q->real("a") - (1.5 + 3 * std::pow(3.5, 3.0) * 2)) < 1e-12);
        QVERIFY(std::abs(q->real("b") - (10 - std::atan2(3.0, 8.0))) < 1e-15);
    }

    void telemetryIsReadAndCommandsAreSent() {
        auto r = std::make_unique<Run>();
        r->built =
            pl0::build("var h, t: real;\nbegin h := altitude; t := time; thrust(0.3); rotate_x(-2);"
                       " cmd(7, h) end.",
                       options());
        QVERIFY2(r->built.ok(), allErrors(r->built.program).c_str());
        r->machine.load(r->built.program.image);
        r->machine.writeTelemetryDouble(
            static_cast<std::uint32_t>(vm::TelemetryAddress::TM_ALTITUDE), 123.5);
        r->machine.writeTelemetryDouble(
            static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP), 2500);
        Commands commands;
        r->machine.run(100000, &commands);
        QCOMPARE(r->machine.state(), vm::MachineState::Halted);
        QCOMPARE(r->real("h"), 123.5);
        QCOMPARE(r->real("t"), 2.5);
        QCOMPARE(commands.got.size(), std::size_t{3});
        QCOMPARE(commands.got[0], std::make_pair(std::uint32_t{1}, 0.3));
        QCOMPARE(commands.got[1], std::make_pair(std::uint32_t{2}, -2.0));
        QCOMPARE(commands.got[2], std::make_pair(std::uint32_t{7}, 123.5));
    }

    void waitUntilChecksOncePerTick() {
        auto r = std::make_unique<Run>();
        r->built = pl0::build("var n;\nbegin wait until time >= 1.0; n := 1 end.", options());
        QVERIFY2(r->built.ok(), allErrors(r->built.program).c_str());
        r->machine.load(r->built.program.image);
        const auto clock = static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP);
        int ticks = 0;
        std::uint64_t executed = 0;
        for (; ticks < 1000 && r->machine.state() == vm::MachineState::Ready; ++ticks) {
            r->machine.writeTelemetryDouble(clock, ticks * 4.0);
            executed += r->machine.run(400).executed;
        }
        QCOMPARE(r->machine.state(), vm::MachineState::Halted);
        QCOMPARE(ticks, 251); // the check at T+1.000 (tick 250) holds
        QCOMPARE(r->integer("n"), 1);
        // Waiting costs the budget of each tick (the VM sleeps in the polling loop), but the
        // check itself runs once a tick: far fewer instructions than a busy loop would count.
        QVERIFY(executed <= 251u * 400u);
    }

    void deepRecursionIsAStackOverflowFault() {
        auto p = run("var r;\nfunction down(n: integer): integer;\nbegin return down(n + 1) "
                     "end;\nbegin r := down(0) end.");
        QVERIFY2(p->built.ok(), p->errors.c_str());
        QCOMPARE(p->machine.state(), vm::MachineState::Faulted);
    }

    // ---- what a student reads ---------------------------------------------------------------
    void errorsComeAllAtOnceWithHints() {
        const std::string e =
            compileErrors("var speed: real; n;\nbegin\n  sped := 1;\n  n := speed;\n"
                          "  n := nope + 1\nend.");
        QVERIFY2(e.find("test.pl0:3:3: error: 'sped' is not declared (did you mean 'speed'?)") !=
                     std::string::npos,
                 e.c_str());
        QVERIFY2(e.find("test.pl0:4:8: error: type mismatch: 'n' is integer, the value is real "
                        "(use trunc(...) to drop the fraction)") != std::string::npos,
                 e.c_str());
        QVERIFY2(e.find("test.pl0:5:8: error: 'nope' is not declared") != std::string::npos,
                 e.c_str());
    }

    void aWrongCallNamesTheParameters() {
        const std::string e = compileErrors(
            "var x: real;\nfunction f(a: real; n: integer): real;\nbegin return a * n end;\n"
            "begin x := f(1.0) end.");
        QVERIFY2(
            e.find(
                "'f' takes 2 arguments, not 1 (it is declared as f(a: real; n: integer): real)") !=
                std::string::npos,
            e.c_str());
    }

    void syntaxErrorsSayWhatWasExpected() {
        const std::string e = compileErrors("var a\nbegin a := 1 end.");
        QVERIFY2(e.find("test.pl0:2:1: error: expected ';' after the variables, found 'begin'") !=
                     std::string::npos,
                 e.c_str());
        const std::string e2 = compileErrors("var a;\nbegin a = 1 end.");
        QVERIFY2(e2.find("assignment is ':='") != std::string::npos, e2.c_str());
        const std::string e3 = compileErrors("var a;\nbegin a := 1 end");
        QVERIFY2(e3.find("must end with '.'") != std::string::npos, e3.c_str());
    }

    void warningsForUnusedAndUnreachable() {
        const std::string e = compileErrors("var a, unused;\nbegin a := 1; halt; a := 2 end.");
        QVERIFY2(e.find("warning: variable 'unused' is never used") != std::string::npos,
                 e.c_str());
        QVERIFY2(e.find("warning: unreachable code") != std::string::npos, e.c_str());
    }

    void telemetryIsReadOnly() {
        const std::string e = compileErrors("begin altitude := 3 end.");
        QVERIFY2(e.find("'altitude' is read-only") != std::string::npos, e.c_str());
    }

    void nestingTooDeepIsAnErrorNotACrash() {
        std::string deep(5000, '(');
        const std::string e = compileErrors("var a;\nbegin a := " + deep + "1 end.");
        QVERIFY2(e.find("nested too deeply") != std::string::npos, e.c_str());
    }

    // `x := 1+1+…+1`: every pass over the tree recurses once a level, so a long flat chain
    // crashed the compiler (and with it asm, run, grade and the IDE) from 17,500 terms.
    static std::string chain(int terms, const std::string& op, const std::string& term) {
        std::string out = term;
        out.reserve(static_cast<std::size_t>(terms) * (op.size() + term.size()));
        for (int i = 1; i < terms; ++i)
            out += op + term;
        return out;
    }

    void longChainsAreAnErrorNotACrash() {
        struct Case {
            int terms;
            std::string declarations, target, op, term;
        };
        const Case cases[] = {
            {20000, "var x;", "x", "+", "1"},          {60000, "var x;", "x", "+", "1"},
            {60000, "var x: real;", "x", "*", "1.5"},  {50000, "var b;", "b", " and ", "(1 = 1)"},
            {50000, "var b;", "b", " or ", "(1 = 1)"}, {50000, "var b;", "b", " and not ", "b"},
        };
        for (const Case& c : cases) {
            const std::string source = c.declarations + "\nbegin\n  " + c.target +
                                       " := " + chain(c.terms, c.op, c.term) + "\nend.";
            const std::string e = compileErrors(source);
            QVERIFY2(e.find("test.pl0:3:") != std::string::npos, e.substr(0, 300).c_str());
            QVERIFY2(e.find("error: expression too long: more than " +
                            std::to_string(pl0::kMaxExpressionHeight) + " levels of operators") !=
                         std::string::npos,
                     e.substr(0, 300).c_str());
            QVERIFY2(e.find("split the expression with a variable") != std::string::npos,
                     e.c_str());
            // One error, not one a term; first (past kMaxTokens, the lexer's comes after it).
            QVERIFY2(e.substr(0, e.find('\n')).find("expression too long") != std::string::npos,
                     e.substr(0, 300).c_str());
            QVERIFY2(std::count(e.begin(), e.end(), '\n') <= 3, e.c_str());
        }
        // In a condition, an argument, a nested statement: the same.
        const std::string sum = chain(30000, "+", "1");
        for (const std::string& source :
             {"var x;\nbegin if " + sum + " > 0 then x := 1 end.",
              "var x;\nbegin while 0 < " + sum + " do x := 1 end.",
              "var x;\nbegin x := abs(" + sum + ") end.",
              "var x;\nbegin if 1 = 1 then begin x := -(" + sum + ") end end."}) {
            const std::string e = compileErrors(source);
            QVERIFY2(e.find("expression too long") != std::string::npos, e.substr(0, 300).c_str());
        }
        // The deepest a program may be: statements nested to the limit around expressions as
        // high as the limit, each pass recursing through both (this must hold under ASan too).
        for (const std::string& op :
             {std::string("+"), std::string(" and "), std::string(" or ")}) {
            const int levels = pl0::kMaxNesting - 8;
            std::string source = "var x;\nbegin\n";
            for (int i = 0; i < levels; ++i)
                source += "if x = 0 then\n";
            const int height = pl0::kMaxExpressionHeight - 1; // and one for '>' or the '='
            source += "if " +
                      (op == "+" ? chain(height, op, "x") + " > 0" : chain(height, op, "(x = 0)")) +
                      " then\n";
            source += "x := " + chain(pl0::kMaxExpressionHeight, "+", "1") + "\nend.";
            const pl0::Compiled c = pl0::compile(source);
            QVERIFY2(c.ok(), c.diagnostics.empty() ? "" : c.diagnostics[0].message.c_str());
        }
        // Up to the limit a chain compiles, and computes what it says.
        RUN_OK(p, "var x;\nbegin x := " + chain(pl0::kMaxExpressionHeight, "+", "1") + " end.");
        QCOMPARE(p->integer("x"), pl0::kMaxExpressionHeight);
    }

    // 2147483648 was stored as -2147483648 (and -2147483648.0 in a real): only -2147483648
    // may be written, the rest is refused with the way out.
    void integersBeyond32BitsAreRefused() {
        for (const std::string& source :
             {std::string("var x;\nbegin x := 2147483648 end."),
              std::string("var x: real;\nbegin x := 2147483648 end."),
              std::string("var x;\nbegin x := 1 - 2147483648 end."),
              std::string("const c = 2147483648;\nvar x;\nbegin x := c end."),
              std::string("var x;\nbegin x := 99999999999 end.")}) {
            const std::string e = compileErrors(source);
            QVERIFY2(e.find("does not fit in 32 bits (the largest integer is 2147483647; write "
                            "2147483648.0 for a real)") != std::string::npos,
                     (source + "\n" + e).c_str());
        }
        RUN_OK(p, "const c = -2147483648;\nvar x, y; z: real;\n"
                  "begin x := -2147483648; y := c; z := -2147483648 end.");
        QCOMPARE(p->integer("x"), std::numeric_limits<std::int32_t>::min());
        QCOMPARE(p->integer("y"), std::numeric_limits<std::int32_t>::min());
        QCOMPARE(p->real("z"), -2147483648.0);
        RUN_OK(q, "var x: real;\nbegin x := 2147483648.0 end.");
        QCOMPARE(q->real("x"), 2147483648.0);
    }

    // A million digits made a 2 MB message: a value is echoed at most 80 bytes.
    void aHugeNumberIsEchoedClipped() {
        const std::string digits(1'000'000, '7');
        const std::string e = compileErrors("var x;\nbegin x := " + digits + " end.");
        QVERIFY2(e.find("does not fit in 32 bits") != std::string::npos, e.substr(0, 300).c_str());
        QVERIFY2(e.find(std::string(80, '7') + "…") != std::string::npos, e.substr(0, 300).c_str());
        QVERIFY2(e.size() < 1000, e.substr(0, 300).c_str());
    }

    // A program over the memory below the telemetry block is told its size, not "emits into the
    // read-only telemetry block" at a line of the generated assembly.
    void aProgramTooLargeIsToldItsSize() {
        std::string body;
        for (int i = 0; i < 7000; ++i)
            body += "  x := x + 1;\n";
        const std::string e = compileErrors("var x;\nbegin\n" + body + "  x := 0\nend.");
        QVERIFY2(e.find("test.pl0:1:1: error: the program is ") != std::string::npos,
                 e.substr(0, 400).c_str());
        QVERIFY2(e.find(" bytes, the most is " + std::to_string(vm::kTelemetryBase)) !=
                     std::string::npos,
                 e.substr(0, 400).c_str());
        QVERIFY2(e.find("telemetry block (") == std::string::npos, e.substr(0, 400).c_str());
        QVERIFY2(e.find("generated assembly") == std::string::npos, e.substr(0, 400).c_str());
    }

    // `x:=1;` over 4 MiB needed 818 MB (64 bytes a token, a tree node a token, a line of
    // generated assembly a node): past kMaxTokens the lexer stops, with an error.
    void tooManyTokensIsAnError() {
        std::string body;
        for (std::size_t i = 0; i < pl0::kMaxTokens / 4 + 10; ++i)
            body += "x:=1;";
        const pl0::Compiled c = pl0::compile("var x;\nbegin\n" + body + "x := 1\nend.");
        QVERIFY(!c.ok());
        QCOMPARE(c.diagnostics.front().message, "the program has more than " +
                                                    std::to_string(pl0::kMaxTokens) +
                                                    " names, numbers and symbols");
    }

    // Three million stray characters made three million errors (10 s under the sanitizers):
    // each counts as an item, so the lexer stops at the limit there too.
    void strayCharactersCountTowardTheItemLimit() {
        const pl0::Compiled c =
            pl0::compile("begin\n" + std::string(pl0::kMaxTokens + 5000, '$') + "\nend.");
        QVERIFY(!c.ok());
        // The stray characters up to the limit and the limit's own error: the rest unread.
        const std::string omitted = std::to_string(pl0::kMaxTokens + 1 - vm::kMaxDiagnostics);
        const std::string& last = c.diagnostics.back().message;
        QVERIFY2(last.find(" " + omitted + " more") != std::string::npos, last.c_str());
    }

    // Past vm::kMaxDiagnostics the rest are counted in one last message.
    void diagnosticsStopAtTheLimit() {
        const pl0::Compiled c = pl0::compile("begin\n" + std::string(5000, '$') + "\nend.");
        QCOMPARE(c.diagnostics.size(), vm::kMaxDiagnostics + 1);
        QCOMPARE(c.diagnostics.back().message,
                 std::string("too many errors and warnings: 4000 more from here on are not shown"));
    }

    void everyLineMapsToItsCode() {
        RUN_OK(p, "var a;\nbegin\n  a := 1;\n  a := a + 1\nend.");
        QVERIFY(p->built.addressOfSourceLine(3).has_value());
        QVERIFY(p->built.addressOfSourceLine(4).has_value());
        QVERIFY(*p->built.addressOfSourceLine(3) < *p->built.addressOfSourceLine(4));
        QCOMPARE(p->built.sourceLineAt(*p->built.addressOfSourceLine(4)), 4);
        QVERIFY(p->built.compiled.assembly.find("; 4: a := a + 1") != std::string::npos);
    }

    void theLanguageReferencesProgramsCompile() {
        QFile doc(QStringLiteral(OFS_SOURCE_DIR "/docs/pl0.md"));
        QVERIFY(doc.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(doc.readAll());
        int programs = 0;
        for (qsizetype at = text.indexOf("```pascal"); at >= 0;
             at = text.indexOf("```pascal", at + 1)) {
            const qsizetype start = text.indexOf('\n', at) + 1;
            const QString block = text.mid(start, text.indexOf("```", start) - start);
            if (!block.trimmed().endsWith(QLatin1String("end."))) continue; // a fragment
            ++programs;
            const std::string e = compileErrors(block.toStdString());
            QVERIFY2(e.find("error") == std::string::npos, (block.toStdString() + e).c_str());
        }
        QVERIFY(programs >= 2);
    }

    // ---- differential: random expressions, compiled vs a reference evaluator ---------------
    void randomIntegerExpressionsAgreeExactly() {
        std::mt19937 rng(12345);
        for (int round = 0; round < 150; ++round) {
            std::int32_t value = 0;
            const std::string e = randomInt(rng, 6, value);
            RUN_OK(p, "var a;\nbegin a := " + e + " end.");
            QVERIFY2(p->integer("a") == value, e.c_str());
        }
    }

    void randomRealExpressionsAgreeBitForBit() {
        std::mt19937 rng(777);
        for (int round = 0; round < 150; ++round) {
            Value v;
            const std::string e = randomReal(rng, 6, v);
            RUN_OK(p, "var x: real;\nbegin x := " + e + " end.");
            const double got = p->real("x"), value = v.asReal();
            QVERIFY2(std::memcmp(&got, &value, sizeof got) == 0 ||
                         (std::isnan(got) && std::isnan(value)),
                     (e + " = " + std::to_string(value) + ", got " + std::to_string(got)).c_str());
        }
    }

private:
    // A random integer expression and its value (wrapping 32-bit, division truncating toward
    // zero, no division by zero: a zero divisor becomes 7).
    static std::string randomInt(std::mt19937& rng, int depth, std::int32_t& value) {
        std::uniform_int_distribution<int> pick(0, 9);
        if (depth == 0 || pick(rng) < 2) {
            const std::int32_t v =
                std::uniform_int_distribution<std::int32_t>(-100000, 100000)(rng);
            value = v;
            return v < 0 ? "(" + std::to_string(v) + ")" : std::to_string(v);
        }
        std::int32_t a = 0, b = 0;
        const std::string l = randomInt(rng, depth - 1, a);
        std::string rtext = randomInt(rng, depth - 1, b);
        const int op = pick(rng) % 5;
        const auto wrap = [](std::int64_t v) {
            return static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
        };
        if ((op == 3 || op == 4) && b == 0) {
            rtext = "7";
            b = 7;
        }
        switch (op) {
        case 0:
            value = wrap(std::int64_t{a} + b);
            return "(" + l + " + " + rtext + ")";
        case 1:
            value = wrap(std::int64_t{a} - b);
            return "(" + l + " - " + rtext + ")";
        case 2:
            value = wrap(std::int64_t{a} * b);
            return "(" + l + " * " + rtext + ")";
        case 3:
            value = b == -1 ? wrap(-std::int64_t{a}) : a / b;
            return "(" + l + " / " + rtext + ")";
        default:
            value = b == -1 ? 0 : a % b;
            return "(" + l + " mod " + rtext + ")";
        }
    }

    // A random mixed expression: integer leaves stay integers until they meet a real, as in
    // the language (so 7 / 2 is 3, 7 / 2.0 is 3.5).
    struct Value {
        bool real = false;
        std::int32_t i = 0;
        double d = 0;
        double asReal() const { return real ? d : i; }
    };
    static std::string randomReal(std::mt19937& rng, int depth, Value& value) {
        std::uniform_int_distribution<int> pick(0, 9);
        if (depth == 0 || pick(rng) < 2) {
            if (pick(rng) < 3) {
                const int v = std::uniform_int_distribution<int>(-50, 50)(rng);
                value = Value{false, v, 0};
                return v < 0 ? "(" + std::to_string(v) + ")" : std::to_string(v);
            }
            const double v = std::uniform_real_distribution<double>(-1000, 1000)(rng);
            char text[64];
            std::snprintf(text, sizeof text, "%.17g", v);
            value = Value{true, 0, std::strtod(text, nullptr)};
            return v < 0 ? std::string("(") + text + ")" : text;
        }
        Value a, b;
        const std::string l = randomReal(rng, depth - 1, a);
        std::string rt = randomReal(rng, depth - 1, b);
        const int op = pick(rng) % 5;
        if (op == 4) {
            value = a.real ? Value{true, 0, -a.d} : Value{false, -a.i, 0};
            return "(-" + l + ")";
        }
        if (!a.real && !b.real) {
            if (op == 3 && b.i == 0) {
                rt = "7";
                b.i = 7;
            }
            const std::int64_t x = a.i, y = b.i;
            const std::int64_t v = op == 0 ? x + y : op == 1 ? x - y : op == 2 ? x * y : x / y;
            value = Value{false, static_cast<std::int32_t>(static_cast<std::uint32_t>(v)), 0};
        } else {
            const double x = a.asReal(), y = b.asReal();
            value = Value{true, 0, op == 0 ? x + y : op == 1 ? x - y : op == 2 ? x * y : x / y};
        }
        static const char* const kOps[] = {" + ", " - ", " * ", " / "};
        return "(" + l + kOps[op] + rt + ")";
    }
};

QTEST_GUILESS_MAIN(TestPl0)
#include "test_pl0.moc"
