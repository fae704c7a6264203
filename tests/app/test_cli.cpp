// ofs-cli as a user runs it: the real binary, its exit codes, its JSON and its errors.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "cli_test_support.h"

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void helloWorldShowsGreetingAt256() {
        const CliResult r =
            cli({"exec", "programs/hello_world.asm", "--dump", "256:12", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["state"].toString(), "halted");
        QVERIFY(j["memory"].toObject()["text"].toString().startsWith("Hello world"));
        QCOMPARE(j["memory"].toObject()["addr"].toInt(), 256);
        QVERIFY(j["memory"].toObject()["hex"].toString().startsWith("48 65 6c 6c 6f"));
        QVERIFY(j["fault"].isNull());
    }
    void execJsonHasEveryKey() {
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "p.asm",
                                       "set r1, 0xFFFFFFFF\nfset f0, 1\nfset f1, 0\nfdiv f0, f1\n"
                                       "fset f2, -1\nfdiv f2, f1\nfset f3, 0\nfdiv f3, f1\n"
                                       "set r2, CMD_THRUST\ncmd r2, f0\nhalt\n");
        const CliResult r = cli({"exec", path, "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        for (const char* key :
             {"r", "f", "zf", "cf", "pc", "instructions", "state", "fault", "commands"})
            QVERIFY2(j.contains(key), key);
        QCOMPARE(j["r"].toArray().size(), 16);
        QCOMPARE(j["r"].toArray()[1].toDouble(), 4294967295.0); // unsigned
        QCOMPARE(j["f"].toArray()[0].toString(), "inf");
        QCOMPARE(j["f"].toArray()[2].toString(), "-inf");
        QCOMPARE(j["f"].toArray()[3].toString(), "nan");
        QCOMPARE(j["instructions"].toInt(), 11);
        QCOMPARE(j["commands"].toArray().size(), 1);
        QCOMPARE(j["commands"].toArray()[0].toObject()["code"].toInt(), 1);
    }
    void execBudgetIsStateBudgetExitZero() {
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "loop.asm", "loop: jmp loop\n");
        const CliResult r = cli({"exec", path, "--max-instructions", "1000", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["state"].toString(), "budget");
        QCOMPARE(j["instructions"].toInt(), 1000);
    }
    void execFaultExitsTwoWithLine() {
        QTemporaryDir dir;
        const QString path =
            writeTemp(dir, "fault.asm", "set r0, 1\n; comment\ndiv r0, r1\nhalt\n");
        const CliResult r = cli({"exec", path, "--json", "-"});
        QCOMPARE(r.exitCode, 2);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["state"].toString(), "fault");
        const QJsonObject fault = j["fault"].toObject();
        QCOMPARE(fault["kind"].toString(), "division-by-zero");
        QCOMPARE(fault["line"].toInt(), 3);
        QCOMPARE(fault["pc"].toInt(), 6);
        QVERIFY(!fault["message"].toString().isEmpty());
        QVERIFY2(r.err.contains("fault.asm:3:1: error: VM fault"), r.err.constData());
    }
    void asmErrorsUseFileLineColumnAndExitOne() {
        const CliResult r = cli({"asm", "tests/data/listing_5_3.asm", "-o", "/dev/null"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("tests/data/listing_5_3.asm:"), r.err.constData());
        QVERIFY2(r.err.contains("error:"), r.err.constData());
        QVERIFY2(r.err.contains("did you mean 'vxor'?"), r.err.constData());
    }
    void asmWritesBinaryAndDisasmReadsItBack() {
        QTemporaryDir dir;
        const QString bin = dir.filePath("hello.bin");
        QCOMPARE(cli({"asm", "programs/hello_world.asm", "-o", bin}).exitCode, 0);
        const CliResult d = cli({"disasm", bin});
        QCOMPARE(d.exitCode, 0);
        const QString again = writeTemp(dir, "again.asm", d.out);
        const QString bin2 = dir.filePath("again.bin");
        QCOMPARE(cli({"asm", again, "-o", bin2}).exitCode, 0);
        QFile a(bin), b(bin2);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(b.readAll(), a.readAll());
        const CliResult e = cli({"exec", bin, "--dump", "256:11", "--json", "-"});
        QCOMPARE(parseJson(e.out)["memory"].toObject()["text"].toString(), "Hello world");
    }
    void asmListingShowsAddressesAndSource() {
        const CliResult r =
            cli({"asm", "programs/hello_world.asm", "-o", "/dev/null", "--listing"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("0000"));
        QVERIFY(r.out.contains("halt"));
    }
    void missingFileIsExitFour() {
        const CliResult r = cli({"exec", "no/such/file.asm"});
        QCOMPARE(r.exitCode, 4);
        QVERIFY(r.err.contains("cannot read no/such/file.asm"));
    }
    void badUsageIsExitThree() {
        QCOMPARE(cli({"exec"}).exitCode, 3);
        QCOMPARE(cli({"exec", "programs/hello_world.asm", "--bogus"}).exitCode, 3);
        QCOMPARE(cli({"exec", "programs/hello_world.asm", "--dump", "70000:4"}).exitCode, 3);
        QCOMPARE(cli({"frobnicate"}).exitCode, 3);
        QCOMPARE(cli({}).exitCode, 3);
    }
    void everySubcommandHasHelp() {
        for (const char* command : {"asm", "disasm", "exec"}) {
            const CliResult r = cli({command, "--help"});
            QCOMPARE(r.exitCode, 0);
            QVERIFY2(r.out.startsWith("usage: ofs-cli"), command);
        }
        QCOMPARE(cli({"--help"}).exitCode, 0);
    }
    void humanOutputShowsRegistersAndDump() {
        const CliResult r = cli({"exec", "programs/hello_world.asm", "--dump", "256:12"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("state: halted"), r.out.constData());
        QVERIFY(r.out.contains("r0 "));
        QVERIFY(r.out.contains("|Hello world.|"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
