// SPDX-License-Identifier: GPL-3.0-or-later
// The compiler's debug info (pl0/debug_info.h): each variable found where the program keeps it
// and read back with the value the program gave it, at every instruction of a run, through
// calls, recursion, prologues and epilogues; each frame named after its routine.
#include "pl0/compiler.h"
#include "vm/include_files.h"
#include "vm/machine.h"

#include <QtTest>

using namespace ofs;

namespace {

vm::AssembleOptions options() {
    vm::AssembleOptions o;
    o.fileName = "test.pl0";
    o.resolver = vm::diskIncludes({vm::shippedLibraryDir()});
    return o;
}

const char* const kProgram = R"(var total: integer;
    scale: real;
function fact(n: integer): integer;
  var below: integer;
begin
  if n <= 1 then return 1;
  below := fact(n - 1);
  return n * below
end;
procedure Spread(K: integer; x: real);
  var half: real;
begin
  half := x / 2;
  scale := sqrt(half) + k
end;
begin
  total := fact(4);
  spread(3, 8.0)
end.
)";

const pl0::VariableInfo* named(const std::vector<pl0::VariableInfo>& vars, const char* name) {
    for (const auto& v : vars)
        if (v.name == name) return &v;
    return nullptr;
}

std::vector<std::string> routineNames(const std::vector<pl0::FrameInfo>& frames) {
    std::vector<std::string> names;
    for (const auto& f : frames)
        names.push_back(f.routine ? f.routine->name : "(main)");
    return names;
}

} // namespace

class TestPl0DebugInfo : public QObject {
    Q_OBJECT

private slots:
    void namesTypesAndPlacesComeFromTheChecker() {
        const pl0::Pl0Program p = pl0::build(kProgram, options());
        QVERIFY(p.ok());
        const pl0::DebugInfo& info = p.compiled.debug;
        QVERIFY(info.located);
        QCOMPARE(info.globals.size(), std::size_t(2));
        QCOMPARE(info.globals[1].name, std::string("scale"));
        QCOMPARE(info.globals[1].type, pl0::Type::Real);
        QCOMPARE(info.globals[0].address,
                 static_cast<std::uint32_t>(p.program.symbols.at("v.total").value));
        QCOMPARE(info.routines.size(), std::size_t(2));
        const pl0::RoutineInfo& fact = info.routines[0];
        QCOMPARE(fact.signature, std::string("fact(n: integer): integer"));
        QCOMPARE(fact.line, 3);
        QCOMPARE(fact.parameters.size(), std::size_t(1));
        QCOMPARE(fact.locals.size(), std::size_t(1));
        // As written, though names are the same in any case.
        QCOMPARE(info.routines[1].signature, std::string("Spread(K: integer; x: real)"));
        QVERIFY(fact.entry < fact.frameReady && fact.frameReady <= fact.body &&
                fact.body < fact.exit && fact.exit < fact.ret && fact.ret < fact.end);
        QCOMPARE(info.routineAt(fact.entry), &fact);
        QCOMPARE(info.routineAt(fact.end - 1), &fact);
        QVERIFY(info.routineAt(0) == nullptr);
        // The body starts at its first statement's line.
        QCOMPARE(p.sourceLineAt(fact.body), 6);
        for (const char* name : {"total", "scale", "fact", "n", "below", "Spread", "K", "x"})
            QVERIFY2(std::find(info.names.begin(), info.names.end(), name) != info.names.end(),
                     name);
    }

    // Instruction by instruction: the frames always read as the calls the program is in, and
    // the parameters as the arguments, also inside a prologue, an epilogue and sqrt.
    void everyInstructionReadsItsFramesAndValues() {
        const pl0::Pl0Program p = pl0::build(kProgram, options());
        QVERIFY(p.ok());
        const pl0::DebugInfo& info = p.compiled.debug;
        vm::Machine m;
        m.load(p.program.image);
        std::size_t deepest = 0;
        bool sawSqrt = false, sawHalf = false;
        for (int i = 0; i < 100000 && m.state() == vm::MachineState::Ready; ++i) {
            const auto frames = pl0::frames(info, p.program, m.memory(), m.registers());
            QVERIFY2(!frames.empty(), qPrintable(QString::number(m.registers().pc)));
            QVERIFY(frames.back().routine == nullptr);
            deepest = std::max(deepest, frames.size());
            // fact(4) calls fact(3), ... : each frame's n is one less than its caller's.
            int expected = 0;
            for (auto f = frames.rbegin(); f != frames.rend(); ++f) {
                if (!f->routine || f->routine->name != "fact") continue;
                const int n =
                    std::stoi(pl0::formatValue(f->routine->parameters[0], *f, m.memory()));
                QCOMPARE(n, expected == 0 ? 4 : expected - 1);
                expected = n;
            }
            if (frames.front().routine && frames.front().routine->name == "Spread") {
                const auto& f = frames.front();
                QCOMPARE(pl0::formatValue(f.routine->parameters[0], f, m.memory()),
                         std::string("3"));
                QCOMPARE(pl0::formatValue(f.routine->parameters[1], f, m.memory()),
                         std::string("8"));
                sawHalf |= pl0::formatValue(f.routine->locals[0], f, m.memory()) == "4";
                sawSqrt |= p.program.spanAt(m.registers().pc)->file != 0;
            }
            m.step();
        }
        QCOMPARE(m.state(), vm::MachineState::Halted);
        QCOMPARE(deepest, std::size_t(5)); // fact(4) .. fact(1) and the main program
        QVERIFY(sawSqrt);
        QVERIFY(sawHalf);
        const pl0::FrameInfo main{};
        QCOMPARE(pl0::formatValue(info.globals[0], main, m.memory()), std::string("24"));
        QCOMPARE(pl0::formatValue(info.globals[1], main, m.memory()), std::string("5"));
    }

    void aStopInsideTheRecursionNamesEachCall() {
        const pl0::Pl0Program p = pl0::build(kProgram, options());
        const pl0::DebugInfo& info = p.compiled.debug;
        vm::Machine m;
        m.load(p.program.image);
        // The third time line 6 runs: fact(2), called by fact(3), by fact(4), by the program.
        const auto at = p.addressOfSourceLine(6);
        QVERIFY(at);
        m.setBreakpoint(*at);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(m.run(100000).reason, vm::StopReason::Breakpoint);
        const auto frames = pl0::frames(info, p.program, m.memory(), m.registers());
        QCOMPARE(routineNames(frames),
                 (std::vector<std::string>{"fact", "fact", "fact", "(main)"}));
        QCOMPARE(p.sourceLineAt(frames[1].pc), 7); // below := fact(n - 1)
        QCOMPARE(p.sourceLineAt(frames[3].pc), 17);
        QVERIFY(named(frames[0].routine->locals, "below"));
        QCOMPARE(pl0::formatValue(frames[0].routine->parameters[0], frames[0], m.memory()),
                 std::string("2"));
    }
};

QTEST_GUILESS_MAIN(TestPl0DebugInfo)
#include "test_pl0_debug_info.moc"
