// SPDX-License-Identifier: GPL-3.0-or-later
// ofs-cli as a user runs it: the real binary, its exit codes, its JSON and its errors.
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "cli_test_support.h"

#include <unistd.h>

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
             {"r", "f", "zf", "cf", "pc", "sp", "instructions", "state", "fault", "commands"})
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
    void execJsonShowsTheStackPointer() {
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "s.asm", "set r0, 7\npush r0\npush r0\nhalt\n");
        const CliResult r = cli({"exec", path, "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(parseJson(r.out)["sp"].toInt(), 64504); // two pushes below the block, 64512
    }
    void aStackFaultExitsTwoWithLineAndSp() {
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "deep.asm", "set r0, 1\nloop: call loop\n");
        const CliResult r = cli({"exec", path, "--json", "-"});
        QCOMPARE(r.exitCode, 2);
        const QJsonObject fault = parseJson(r.out)["fault"].toObject();
        QCOMPARE(fault["kind"].toString(), "stack-overflow");
        QCOMPARE(fault["line"].toInt(), 2);
        QCOMPARE(fault["sp"].toInt(), 12); // the program ends at 11: one more push would pass it
        QCOMPARE(fault["file"].toString(), path);
        QVERIFY2(r.err.contains("deep.asm:2:7: error: VM fault (stack-overflow)"),
                 r.err.constData());
        const CliResult empty = cli({"exec", writeTemp(dir, "ret.asm", "ret\n")});
        QCOMPARE(empty.exitCode, 2);
        QVERIFY2(empty.err.contains("ret.asm:1:1: error: VM fault (stack-underflow)"),
                 empty.err.constData());
    }
    void execEndsASleepAtOnceAndABadSleepFaults() {
        QTemporaryDir dir;
        const QString path =
            writeTemp(dir, "nap.asm", "fset f0, 1e12\nsleep f0\nset r1, 5\nhalt\n");
        const CliResult r = cli({"exec", path, "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["state"].toString(), "halted");
        QCOMPARE(j["r"].toArray()[1].toInt(), 5);
        const CliResult bad = cli({"exec", writeTemp(dir, "bad.asm", "fset f0, -1.0\nsleep f0\n")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("bad.asm:2:1: error: VM fault (bad-sleep)"), bad.err.constData());
    }
    void includesAreFoundBesideTheProgramAndNamedInTheListing() {
        QTemporaryDir dir;
        writeTemp(dir, "util.asm", "twice: add r0, r0\nret\n");
        const QString path =
            writeTemp(dir, "main.asm", "set r0, 4\ncall twice\nhalt\ninclude \"util.asm\"\n");
        const CliResult r = cli({"exec", path, "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(parseJson(r.out)["r"].toArray()[0].toInt(), 8);
        const CliResult listed = cli({"asm", path, "-o", dir.filePath("m.bin"), "--listing"});
        QCOMPARE(listed.exitCode, 0);
        QVERIFY2(listed.out.contains((dir.filePath("util.asm") + ":1  twice: add r0, r0").toUtf8()),
                 listed.out.constData());
        QVERIFY2(listed.out.contains((path + ":2  call twice").toUtf8()), listed.out.constData());
    }
    void aMissingIncludeIsAnErrorAtItsLine() {
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "main.asm", "halt\ninclude \"gone.asm\"\n");
        const CliResult r = cli({"asm", path, "-o", dir.filePath("m.bin")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(
                     (path + ":2:9: error: cannot include \"gone.asm\": no such file").toUtf8()),
                 r.err.constData());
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

    // ---- Hardening: what a careless or hostile command line or file must not do ----------

    void dumpRangeIsCheckedWithoutWrapping() {
        // ADDR + LEN used to wrap around to a small number and read far past memory.
        const CliResult wrap =
            cli({"exec", "programs/hello_world.asm", "--dump", "1:18446744073709551615"});
        QCOMPARE(wrap.exitCode, 3);
        QVERIFY2(wrap.err.contains("past the end of memory"), wrap.err.constData());
        const CliResult empty = cli({"exec", "programs/hello_world.asm", "--dump", "0:0"});
        QCOMPARE(empty.exitCode, 3);
        QVERIFY2(empty.err.contains("LEN must be at least 1"), empty.err.constData());
        QCOMPARE(cli({"exec", "programs/hello_world.asm", "--dump", "65535:2"}).exitCode, 3);
        QCOMPARE(cli({"exec", "programs/hello_world.asm", "--dump", "4294967296:1"}).exitCode, 3);
        QCOMPARE(cli({"exec", "programs/hello_world.asm", "--dump", "256"}).exitCode, 3);
        const CliResult last =
            cli({"exec", "programs/hello_world.asm", "--dump", "65535:1", "--json", "-"});
        QCOMPARE(last.exitCode, 0);
        QCOMPARE(parseJson(last.out)["memory"].toObject()["hex"].toString(), "00");
        const CliResult all =
            cli({"exec", "programs/hello_world.asm", "--dump", "0:65536", "--json", "-"});
        QCOMPARE(all.exitCode, 0);
        QCOMPARE(parseJson(all.out)["memory"].toObject()["text"].toString().size(), 65536);
    }
    void maxInstructionsIsRangeChecked() {
        // More than the VM's signed 64-bit budget can count.
        const CliResult r =
            cli({"exec", "programs/hello_world.asm", "--max-instructions", "9223372036854775808"});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("--max-instructions"), r.err.constData());
        QCOMPARE(cli({"exec", "programs/hello_world.asm", "--max-instructions", "-1"}).exitCode, 3);
        const CliResult none =
            cli({"exec", "programs/hello_world.asm", "--max-instructions", "0", "--json", "-"});
        QCOMPARE(none.exitCode, 0);
        QCOMPARE(parseJson(none.out)["instructions"].toInt(), 0);
    }
    void aDirectoryIsNoProgram() {
        // `asm DIR` used to succeed and write an empty DIR.bin.
        QTemporaryDir dir;
        const QString folder = dir.filePath("prog");
        QVERIFY(QDir().mkdir(folder));
        const CliResult a = cli({"asm", folder});
        QCOMPARE(a.exitCode, 4);
        QVERIFY2(a.err.contains("is a directory"), a.err.constData());
        QVERIFY(!QFileInfo::exists(folder + ".bin"));
        QCOMPARE(cli({"exec", folder}).exitCode, 4);
        QCOMPARE(cli({"disasm", folder}).exitCode, 4);
    }
    void byteCodeMustFitBelowTheTelemetryBlock() {
        // A 70 KB image used to be cut to 64 KiB without a word.
        QTemporaryDir dir;
        const QString big = writeTemp(dir, "big.bin", QByteArray(70'000, '\0'));
        const CliResult r = cli({"exec", big});
        QCOMPARE(r.exitCode, 4);
        QVERIFY2(r.err.contains("70000 bytes of byte-code do not fit"), r.err.constData());
        // The block starts at 64512 (it grew from 65232): an image must end below it.
        const CliResult over = cli({"exec", writeTemp(dir, "over.bin", QByteArray(64'513, '\0'))});
        QCOMPARE(over.exitCode, 4);
        QVERIFY2(over.err.contains("below the telemetry block at address 64512"),
                 over.err.constData());
        QCOMPARE(cli({"exec", writeTemp(dir, "old.bin", QByteArray(65'232, '\0'))}).exitCode, 4);
        const CliResult fits = cli({"exec", writeTemp(dir, "fits.bin", QByteArray(64'512, '\0')),
                                    "--max-instructions", "3", "--json", "-"});
        QCOMPARE(fits.exitCode, 0);
        QCOMPARE(parseJson(fits.out)["instructions"].toInt(), 3);
    }
    void endlessOrHugeProgramsStopAtTheCap() {
        // /dev/zero as a program used to be read until memory ran out.
        const CliResult zero = cliWithin({"exec", "/dev/zero"}, 20'000);
        QCOMPARE(zero.exitCode, 4);
        QVERIFY2(zero.err.contains("larger than 16 MiB"), zero.err.constData());
        QTemporaryDir dir;
        const QString out = dir.filePath("zero.bin");
        QCOMPARE(cliWithin({"asm", "/dev/zero", "-o", out}, 20'000).exitCode, 4);
        QVERIFY(!QFileInfo::exists(out));
        const QString huge = dir.filePath("huge.asm");
        {
            QFile f(huge);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.resize((16 << 20) + 1));
        }
        const CliResult h = cli({"exec", huge});
        QCOMPARE(h.exitCode, 4);
        QVERIFY2(h.err.contains("larger than 16 MiB"), h.err.constData());
    }
    void execCommandLogIsBounded() {
        // 10^7 instructions of this loop used to keep 5 million commands (1.7 GB, a 245 MB JSON).
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "cmds.asm", "loop: cmd r0, f0\n jmp loop\n");
        const CliResult r = cli({"exec", path, "--max-instructions", "1000000", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["commands"].toArray().size(), 10000);
        QCOMPARE(j["commands_dropped"].toInt(), 490000);
        const CliResult text = cli({"exec", path, "--max-instructions", "1000000"});
        QVERIFY(text.out.contains("commands: 500000\n"));
        QVERIFY2(text.out.contains("… and 490000 more\n"), text.out.right(200).constData());
        const CliResult small = cli({"exec", "programs/hello_world.asm", "--json", "-"});
        QCOMPARE(parseJson(small.out)["commands_dropped"].toInt(), 0);
    }
    void asmNeverOverwritesItsInput() {
        QTemporaryDir dir;
        const QByteArray source = readAll(OFS_SOURCE_DIR "/programs/hello_world.asm");
        const QString program = writeTemp(dir, "p.asm", source);
        const CliResult self = cli({"asm", program, "-o", program});
        QCOMPARE(self.exitCode, 3);
        QVERIFY2(self.err.contains("input"), self.err.constData());
        // The same file under another name: a symlink, a hard link.
        const QString link = dir.filePath("link.asm");
        QVERIFY(QFile::link(program, link));
        QCOMPARE(cli({"asm", program, "-o", link}).exitCode, 3);
        const QString hard = dir.filePath("hard.asm");
        QVERIFY(::link(QFile::encodeName(program).constData(),
                       QFile::encodeName(hard).constData()) == 0);
        QCOMPARE(cli({"exec", program, "--json", hard}).exitCode, 3);
        QCOMPARE(cli({"asm", program, "--listing", "-o", "-"}).exitCode, 3); // both on stdout
        QCOMPARE(readAll(program), source);
    }
    void outputsAreCheckedBeforeAssembling() {
        // The listing used to be printed, and only then the output found unwritable.
        QTemporaryDir dir;
        const CliResult r = cli({"asm", "programs/hello_world.asm", "--listing", "-o",
                                 dir.filePath("no/such/folder/p.bin")});
        QCOMPARE(r.exitCode, 4);
        QVERIFY2(r.err.contains("cannot write"), r.err.constData());
        QVERIFY(r.out.isEmpty());
        const CliResult d = cli({"asm", "programs/hello_world.asm", "--listing", "-o", dir.path()});
        QCOMPARE(d.exitCode, 4);
        QVERIFY2(d.err.contains("is a directory"), d.err.constData());
        QVERIFY(d.out.isEmpty());
    }
    void asmWritesThroughASymlink() {
        // The rename used to replace the link itself with a regular file.
        QTemporaryDir dir;
        QVERIFY(QDir().mkdir(dir.filePath("real")) && QDir().mkdir(dir.filePath("links")));
        const QString target = writeTemp(dir, "real/p.bin", "old");
        const QString link = dir.filePath("links/p.bin");
        QVERIFY(QFile::link("../real/p.bin", link));
        QCOMPARE(cli({"asm", "programs/hello_world.asm", "-o", link}).exitCode, 0);
        QVERIFY(QFileInfo(link).isSymLink());
        const QString direct = dir.filePath("direct.bin");
        QCOMPARE(cli({"asm", "programs/hello_world.asm", "-o", direct}).exitCode, 0);
        QCOMPARE(readAll(target), readAll(direct));
        QCOMPARE(QDir(dir.filePath("links")).entryList(QDir::Files | QDir::System | QDir::Hidden),
                 QStringList{"p.bin"});
        QCOMPARE(QDir(dir.filePath("real")).entryList(QDir::Files | QDir::Hidden),
                 QStringList{"p.bin"});
    }
    void controlCharactersAreEscapedInMessages() {
        // A label with an ESC sequence used to reach the terminal raw.
        QTemporaryDir dir;
        const QString label = writeTemp(dir, "esc.asm", "halt\n\x1b[31mred: nop\n");
        const CliResult a = cli({"asm", label, "-o", dir.filePath("esc.bin")});
        QCOMPARE(a.exitCode, 1);
        QVERIFY(!a.err.contains('\x1b'));
        QVERIFY2(a.err.contains("\\x1B[31mred"), a.err.constData());
        const QString fault =
            writeTemp(dir, "fault.asm", "set r0, 1\ndiv r0, r1 ; \x1b]0;title\x07\nhalt\n");
        const CliResult f = cli({"exec", fault});
        QCOMPARE(f.exitCode, 2);
        QVERIFY(!f.err.contains('\x1b') && !f.err.contains('\x07'));
        QVERIFY2(f.err.contains("\\x1B]0;title\\x07"), f.err.constData());
        QVERIFY(!f.out.contains('\x1b'));
        const QString comment = writeTemp(dir, "c.asm", "halt ; \x1b[2J\n");
        const CliResult l = cli({"asm", comment, "--listing", "-o", dir.filePath("c.bin")});
        QCOMPARE(l.exitCode, 0);
        QVERIFY(!l.out.contains('\x1b'));
        QVERIFY(l.out.contains("\\x1B[2J"));
    }
    void helpListsEveryExitCode() {
        const CliResult r = cli({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.startsWith("usage: ofs-cli"));
        for (const char* text :
             {"asm", "disasm", "exec", "0 done", "1 assembly errors", "2 VM fault", "3 bad usage",
              "4 file error", "5 bad scenario", "6 the replay diverged"})
            QVERIFY2(r.out.contains(text), text);
        const CliResult exec = cli({"help", "exec"});
        QCOMPARE(exec.exitCode, 0);
        QVERIFY(exec.out.startsWith("usage: ofs-cli exec"));
        QVERIFY(exec.out.contains("--dump ADDR:LEN"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
