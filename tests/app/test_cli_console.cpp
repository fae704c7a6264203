// SPDX-License-Identifier: GPL-3.0-or-later
// The console through ofs-cli: exec and run print the program's lines as [T+12.345] text (not
// when the JSON goes to standard output), their JSON lists them, control bytes cannot reach the
// terminal, and a replayed recording prints the same lines.
#include "cli_test_support.h"

#include <QJsonArray>
#include <QTest>

namespace {

const QStringList kHelloLines = {"[T+0.000] Hello, world!", "[T+0.000] T minus 3",
                                 "[T+0.000] T minus 2", "[T+0.000] T minus 1",
                                 "[T+0.000] pi is about 3.141592653589793"};

// The lines of `out` that are console lines, in order.
QStringList consoleLines(const QByteArray& out) {
    QStringList lines;
    for (const QString& line : QString::fromUtf8(out).split(u'\n'))
        if (line.startsWith(QStringLiteral("[T+"))) lines << line;
    return lines;
}

} // namespace

class TestCliConsole : public QObject {
    Q_OBJECT
private slots:
    void execPrintsTheLinesBeforeTheMachine() {
        const CliResult r = cli({"exec", "programs/hello_console.asm"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(consoleLines(r.out), kHelloLines);
        QVERIFY(r.out.startsWith("[T+0.000] Hello, world!\n"));
        QVERIFY(r.out.contains("state: halted"));
    }

    void execStampsLinesWithTheTimeAtTheDefaultClock() {
        // 400 instructions a 4 ms tick: the second out is instruction 3,007 (five, then 1,000
        // rounds of three, then a set), in the eighth tick.
        QTemporaryDir dir;
        const QString program = writeTemp(dir, "late.asm", R"(
        set r0, first
        out r0
        set r1, 1000
        set r2, 1
        vxor r3, r3
spin:   sub r1, r2
        cmp r1, r3
        jnz spin
        set r0, second
        out r0
        halt
first:  db "one\n"
second: db "two\n"
)");
        const CliResult r = cli({"exec", program});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(consoleLines(r.out), (QStringList{"[T+0.000] one", "[T+0.028] two"}));
    }

    void execJsonHasTheConsole() {
        const CliResult r = cli({"exec", "programs/hello_console.asm", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(consoleLines(r.out).isEmpty()); // only the JSON on standard output
        const QJsonObject j = parseJson(r.out);
        const QJsonArray console = j["console"].toArray();
        QCOMPARE(console.size(), 5);
        QCOMPARE(console[0].toObject()["text"].toString(), QStringLiteral("Hello, world!"));
        QCOMPARE(console[0].toObject()["t_s"].toDouble(), 0.0);
        QCOMPARE(console[4].toObject()["text"].toString(),
                 QStringLiteral("pi is about 3.141592653589793"));
        QCOMPARE(j["console_dropped"].toInt(), 0);
        QCOMPARE(j["console_pending"].toString(), QString());
    }

    void anUnfinishedLineIsShownAtTheEnd() {
        QTemporaryDir dir;
        const QString program =
            writeTemp(dir, "half.asm", "set r1, -12\nouti r1\nfset f0, 0.5\noutf f0\nhalt\n");
        const CliResult r = cli({"exec", program});
        QCOMPARE(consoleLines(r.out), (QStringList{"[T+0.000] -120.5"}));
        const QJsonObject j = parseJson(cli({"exec", program, "--json", "-"}).out);
        QCOMPARE(j["console"].toArray().size(), 0);
        QCOMPARE(j["console_pending"].toString(), QStringLiteral("-120.5"));
    }

    void controlBytesAreEscapedForTheTerminal() {
        QTemporaryDir dir;
        const QString program = writeTemp(
            dir, "esc.asm", "set r0, t\nout r0\nhalt\nt: db \"\\x1B[31mred\\x07\\ttab\\n\"\n");
        const CliResult r = cli({"exec", program});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!r.out.contains('\x1B'));
        QVERIFY(!r.out.contains('\x07'));
        QCOMPARE(consoleLines(r.out), (QStringList{"[T+0.000] \\x1B[31mred\\x07\ttab"}));
        // The JSON keeps the bytes, escaped the JSON way.
        const QJsonObject j = parseJson(cli({"exec", program, "--json", "-"}).out);
        QCOMPARE(j["console"].toArray()[0].toObject()["text"].toString(),
                 QStringLiteral("\x1B[31mred\x07\ttab"));
    }

    void aBadOutAddressIsAFaultWithItsLine() {
        QTemporaryDir dir;
        const QString program = writeTemp(dir, "bad.asm", "set r0, 70000\nout r0\nhalt\n");
        const CliResult r = cli({"exec", program});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("bad.asm:2") && r.err.contains("memory access out of range"),
                 r.err.constData());
    }

    void runPrintsTheFlightsLinesWithTheirTimes() {
        const CliResult r = cli({"run", "programs/hello_console.pl0"});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = consoleLines(r.out);
        QCOMPARE(lines.size(), 4);
        QCOMPARE(lines[0], QStringLiteral("[T+0.000] Hello from the flight computer"));
        QCOMPARE(lines[1], QStringLiteral("[T+1.000] ignition: 9 t of propellant"));
        QVERIFY2(lines[2].contains("] cut-off at 100."), qPrintable(lines[2]));
        QVERIFY2(lines[3].contains("] apogee "), qPrintable(lines[3]));
        // Before the summary.
        QVERIFY(r.out.indexOf("[T+0.000]") < r.out.indexOf("Flight of"));
    }

    void runJsonHasTheConsoleAndNoTextLines() {
        const CliResult r = cli({"run", "programs/hello_console.pl0", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(consoleLines(r.out).isEmpty());
        const QJsonObject j = parseJson(r.out);
        const QJsonArray console = j["console"].toArray();
        QCOMPARE(console.size(), 4);
        QCOMPARE(console[1].toObject()["t_s"].toDouble(), 1.0);
        QCOMPARE(console[1].toObject()["text"].toString(),
                 QStringLiteral("ignition: 9 t of propellant"));
        QCOMPARE(j["console_dropped"].toInt(), 0);
    }

    void aReplayedRecordingPrintsTheSameLines() {
        QTemporaryDir dir;
        const QString recording = dir.filePath("hello.ofsflight");
        const CliResult flown = cli({"run", "programs/hello_console.pl0", "--record", recording});
        QCOMPARE(flown.exitCode, 0);
        const CliResult replayed = cli({"run", "--replay", recording});
        QCOMPARE(replayed.exitCode, 0);
        QCOMPARE(consoleLines(replayed.out), consoleLines(flown.out));
        QCOMPARE(consoleLines(replayed.out).size(), 4);
    }
};

QTEST_GUILESS_MAIN(TestCliConsole)
#include "test_cli_console.moc"
