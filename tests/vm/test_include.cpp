// SPDX-License-Identifier: GPL-3.0-or-later
// `include "PATH"`: the named file's statements in place, found relative to the including file
// and then in the library; once per file; cycles, missing files, folders, binary files and deep
// nesting as clear errors; every diagnostic, span, listing row and fault naming its file. The
// assembler is pure: these tests give it files in memory, and the disk lookup a temporary tree.
#include "vm/assembler.h"
#include "vm/fault_report.h"
#include "vm/include_files.h"
#include "vm/listing.h"
#include "vm/machine.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <map>
#include <string>

using namespace ofs::vm;

namespace {

using Files = std::map<std::string, std::string>;

Program assembleIn(const Files& files, const std::string& main = "prog/main.asm") {
    AssembleOptions options;
    options.fileName = main;
    options.resolver = memoryIncludes(files);
    return assemble(files.at(main), options);
}

std::string allDiagnostics(const Program& program) {
    std::string out;
    for (const Diagnostic& d : program.diagnostics)
        out += formatDiagnostic(program.fileName, d) + "\n";
    return out;
}

const Diagnostic* findError(const Program& program, const std::string& text) {
    for (const Diagnostic& d : program.diagnostics)
        if (d.severity == Diagnostic::Severity::Error && d.message.find(text) != std::string::npos)
            return &d;
    return nullptr;
}

#define REQUIRE_OK(program) QVERIFY2((program).ok(), allDiagnostics(program).c_str())

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

} // namespace

class TestInclude : public QObject {
    Q_OBJECT
private slots:
    void includePlacesTheFilesStatementsInPlace() {
        const Program p = assembleIn({{"prog/main.asm", "set r0, 1\ninclude \"a.asm\"\nhalt\n"},
                                      {"prog/a.asm", "set r1, 2\n"}});
        REQUIRE_OK(p);
        const Program flat = assemble("set r0, 1\nset r1, 2\nhalt\n");
        QCOMPARE(p.image, flat.image);
        QCOMPARE(p.includes.size(), std::size_t{1});
        QCOMPARE(p.includes[0].path, std::string("prog/a.asm"));
        QCOMPARE(p.inclusions.size(), std::size_t{1});
        QCOMPARE(p.inclusions[0].line, 2);
        QCOMPARE(p.inclusions[0].included, 1);
    }
    void labelsAreGlobalAcrossFiles() {
        const Program p =
            assembleIn({{"prog/main.asm", "include \"lib.asm\"\nstart: set r0, 5\njmp start\n"},
                        {"prog/lib.asm", "jmp start\nlimit: dw 7\n"}});
        REQUIRE_OK(p);
        QCOMPARE(p.symbols.at("limit").file, 1);
        QCOMPARE(p.symbols.at("limit").line, 2);
        QCOMPARE(p.symbols.at("start").file, 0);
    }
    void callsAnIncludedSubroutine() {
        const Program p =
            assembleIn({{"prog/main.asm", "set r0, 6\ncall double\nhalt\ninclude \"d.asm\"\n"},
                        {"prog/d.asm", "double: add r0, r0\nret\n"}});
        REQUIRE_OK(p);
        Machine m;
        m.load(p.image);
        QCOMPARE(m.run(100).reason, StopReason::Halted);
        QCOMPARE(m.registers().r[0], 12u);
    }
    void lookupIsRelativeToTheIncludingFileThenTheLibrary() {
        const Program p = assembleIn({{"prog/main.asm", "include \"sub/a.asm\"\nhalt\n"},
                                      {"prog/sub/a.asm", "include \"b.asm\"\ninclude \"m.asm\"\n"},
                                      {"prog/sub/b.asm", "b: dw 1\n"},
                                      {"prog/b.asm", "wrong: dw 2\n"},
                                      {"lib/m.asm", "m: dw 3\n"}});
        REQUIRE_OK(p);
        QCOMPARE(p.includes.size(), std::size_t{3});
        QCOMPARE(p.includes[1].path, std::string("prog/sub/b.asm"));
        QCOMPARE(p.includes[2].path, std::string("lib/m.asm"));
        QVERIFY(p.symbols.count("b") && !p.symbols.count("wrong"));
    }
    void theSameFileIsIncludedOnce() {
        const Program p = assembleIn(
            {{"prog/main.asm", "include \"a.asm\"\ninclude \"b.asm\"\ninclude \"./a.asm\"\nhalt\n"},
             {"prog/a.asm", "a: dw 1\n"},
             {"prog/b.asm", "include \"a.asm\"\nb: dw 2\n"}});
        REQUIRE_OK(p); // `a` defined once: no duplicate label
        QCOMPARE(p.includes.size(), std::size_t{2});
        QCOMPARE(p.inclusions.size(), std::size_t{4});
        QCOMPARE(p.image.size(), std::size_t{9});
    }
    void aCycleIsAnErrorThatNamesTheChain() {
        const Program p = assembleIn({{"prog/main.asm", "include \"a.asm\"\nhalt\n"},
                                      {"prog/a.asm", "include \"b.asm\"\n"},
                                      {"prog/b.asm", "nop: dw 0\ninclude \"a.asm\"\n"}});
        QVERIFY(!p.ok());
        const Diagnostic* d = findError(p, "include cycle");
        QVERIFY2(d, allDiagnostics(p).c_str());
        QCOMPARE(d->file, std::string("prog/b.asm"));
        QCOMPARE(d->line, 2);
        QCOMPARE(d->column, 9);
        QVERIFY2(d->message.find("prog/main.asm -> prog/a.asm -> prog/b.asm -> prog/a.asm") !=
                     std::string::npos,
                 d->message.c_str());
        QVERIFY(formatDiagnostic("main", *d).starts_with("prog/b.asm:2:9: error: "));
    }
    void aFileIncludingItselfIsAnError() {
        const Program p = assembleIn({{"prog/main.asm", "include \"main.asm\"\nhalt\n"}});
        const Diagnostic* d = findError(p, "cannot include itself");
        QVERIFY2(d, allDiagnostics(p).c_str());
        QCOMPARE(d->line, 1);
        QVERIFY(d->file.empty());
        const Program inner = assembleIn({{"prog/main.asm", "include \"a.asm\"\nhalt\n"},
                                          {"prog/a.asm", "\ninclude \"a.asm\"\n"}});
        const Diagnostic* e = findError(inner, "cannot include itself");
        QVERIFY2(e, allDiagnostics(inner).c_str());
        QCOMPARE(e->file, std::string("prog/a.asm"));
        QCOMPARE(e->line, 2);
    }
    void aMissingFileIsAnErrorAtTheInclude() {
        const Program p = assembleIn({{"prog/main.asm", "halt\n  include \"nope.asm\" ; x\n"}});
        QCOMPARE(p.errorCount(), 1);
        const std::string text = formatDiagnostic("prog/main.asm", p.diagnostics.front());
        QVERIFY2(text.starts_with("prog/main.asm:2:11: error: cannot include \"nope.asm\": no "
                                  "such file (looked in prog, lib)"),
                 text.c_str());
    }
    void aDirectoryIsAnError() {
        const Program p = assembleIn(
            {{"prog/main.asm", "include \"sub\"\nhalt\n"}, {"prog/sub/x.asm", "halt\n"}});
        QVERIFY2(findError(p, "prog/sub is a directory"), allDiagnostics(p).c_str());
    }
    void aBinaryFileIsAnError() {
        const Program p = assembleIn({{"prog/main.asm", "include \"x.bin\"\nhalt\n"},
                                      {"prog/x.bin", std::string("\x03\x00\x01\x00", 4)}});
        QVERIFY2(findError(p, "prog/x.bin is not a text file"), allDiagnostics(p).c_str());
    }
    void aThousandLevelsDeepIsAnErrorNotACrash() {
        Files files{{"prog/main.asm", "include \"f1.asm\"\nhalt\n"}};
        for (int i = 1; i <= 1000; ++i)
            files["prog/f" + std::to_string(i) + ".asm"] =
                "l" + std::to_string(i) + ": include \"f" + std::to_string(i + 1) + ".asm\"\n";
        const Program p = assembleIn(files);
        QCOMPARE(p.errorCount(), 1);
        const Diagnostic* d = findError(p, "nest more than 64 files deep");
        QVERIFY2(d, allDiagnostics(p).c_str());
        QCOMPARE(d->file, std::string("prog/f63.asm"));
        QVERIFY2(d->message.find("prog/main.asm -> prog/f1.asm") != std::string::npos,
                 d->message.c_str());
        QVERIFY2(d->message.size() < 400, d->message.c_str());
    }
    void includeSyntaxErrors() {
        const Program p =
            assembleIn({{"prog/main.asm", "include a.asm\ninclude \"a.asm\ninclude \"a.asm\" b\n"
                                          "include\ninclude \"\"\nhalt\n"},
                        {"prog/a.asm", "dw 1\n"}});
        QCOMPARE(p.errorCount(), 5);
        QVERIFY(findError(p, "'include' takes a file name in double quotes"));
        QVERIFY(findError(p, "unterminated file name"));
        QVERIFY(findError(p, "unexpected text after the file name"));
        QVERIFY(findError(p, "empty file name"));
        QVERIFY(p.includes.empty());
    }
    void withoutALookupAnIncludeIsAnError() {
        const Program p = assemble("include \"a.asm\"\nhalt\n");
        QVERIFY2(findError(p, "no include lookup"), allDiagnostics(p).c_str());
    }
    void diagnosticsInAnIncludedFileNameIt() {
        const Program p = assembleIn({{"prog/main.asm", "include \"a.asm\"\nadd r0\nhalt\n"},
                                      {"prog/a.asm", "; a library\n\n  fset f0, r1\n"}});
        QCOMPARE(p.errorCount(), 2);
        const std::string text = allDiagnostics(p);
        QVERIFY2(text.find("prog/a.asm:3:12: error: 'fset' takes a number or label here") == 0,
                 text.c_str());
        QVERIFY2(text.find("\nprog/main.asm:2:1: error: 'add' takes 2 operands") !=
                     std::string::npos,
                 text.c_str());
    }
    void duplicateLabelsNameTheFileOfTheFirst() {
        const Program p = assembleIn(
            {{"prog/main.asm", "include \"a.asm\"\nx: halt\n"}, {"prog/a.asm", "x: dw 1\n"}});
        const Diagnostic* d = findError(p, "duplicate label 'x'");
        QVERIFY(d);
        QCOMPARE(d->hint, std::string("first defined at line 1 of prog/a.asm"));
    }
    void unusedLabelsInAnIncludeAreNotWarned() {
        const Program p = assembleIn({{"prog/main.asm", "include \"a.asm\"\nmine: halt\n"},
                                      {"prog/a.asm", "unused_routine: ret\n"}});
        REQUIRE_OK(p);
        QCOMPARE(p.diagnostics.size(), std::size_t{1});
        QVERIFY(p.diagnostics[0].message.find("'mine'") != std::string::npos);
    }
    void theSourceMapNamesTheFileOfEachSpan() {
        const Program p = assembleIn({{"prog/main.asm", "set r0, 1\ninclude \"a.asm\"\nhalt\n"},
                                      {"prog/a.asm", "\nset r1, 2\n"}});
        REQUIRE_OK(p);
        const SourceSpan* span = p.spanAt(6);
        QVERIFY(span);
        QCOMPARE(span->file, 1);
        QCOMPARE(span->line, 2);
        QCOMPARE(p.spanAt(12)->file, 0);
        QCOMPARE(p.spanAt(12)->line, 3);
        QCOMPARE(p.addressOfLine(1, 2), std::optional<std::uint32_t>(6));
        QCOMPARE(p.addressOfLine(2), std::nullopt); // the include itself emits nothing
        QCOMPARE(p.fileNameOf(1), std::string("prog/a.asm"));
        QCOMPARE(p.fileIndexOf("prog/a.asm"), std::optional<int>(1));
        QCOMPARE(std::string(p.linesOf(1)[1]), std::string("set r1, 2"));
        QCOMPARE(p.sourceLineText(6), std::string("line 2 of prog/a.asm: set r1, 2"));
    }
    void theListingNamesTheFileOfEachLine() {
        const Program p = assembleIn({{"prog/main.asm", "set r0, 1\ninclude \"a.asm\"\nhalt\n"},
                                      {"prog/a.asm", "set r1, 2\n"}});
        const std::string text = listing(p);
        const std::string expected =
            "0000  03 00 01 00 00 00              prog/main.asm:1  set r0, 1\n"
            "                                     prog/main.asm:2  include \"a.asm\"\n"
            "0006  03 01 02 00 00 00              prog/a.asm:1  set r1, 2\n"
            "000C  24                             prog/main.asm:3  halt\n";
        QCOMPARE(QString::fromStdString(text), QString::fromStdString(expected));
    }
    void aFaultInAnIncludedFileNamesIt() {
        const Program p = assembleIn({{"prog/main.asm", "call boom\nhalt\ninclude \"a.asm\"\n"},
                                      {"prog/a.asm", "boom: set r0, 1\n  div r0, r1\n"}});
        REQUIRE_OK(p);
        Machine m;
        m.load(p.image);
        QCOMPARE(m.run(100).reason, StopReason::Fault);
        const std::string report = formatFault("prog/main.asm", m.fault(), &p);
        QVERIFY2(report.starts_with("prog/a.asm:2:3: error: VM fault (division-by-zero)"),
                 report.c_str());
        QVERIFY2(report.find("div r0, r1") != std::string::npos, report.c_str());
    }
    void theDiskLookupFindsFilesAndRefusesWhatIsNoProgram() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString root = dir.path();
        QVERIFY(QDir(root).mkpath("prog/sub"));
        QVERIFY(QDir(root).mkpath("lib"));
        writeFile(root + "/prog/main.asm", "include \"near.asm\"\ninclude \"far.asm\"\nhalt\n");
        writeFile(root + "/prog/near.asm", "near: dw 1\n");
        writeFile(root + "/lib/far.asm", "far: dw 2\n");
        const std::filesystem::path lib = (root + "/lib").toStdString();
        const std::filesystem::path main = (root + "/prog/main.asm").toStdString();
        QFile file(root + "/prog/main.asm");
        QVERIFY(file.open(QIODevice::ReadOnly));
        const Program p = assemble(file.readAll().toStdString(), fileOptions(main, {lib}));
        REQUIRE_OK(p);
        QCOMPARE(p.includes.size(), std::size_t{2});
        QCOMPARE(p.includes[1].path, (root + "/lib/far.asm").toStdString());

        const IncludeResolver find = diskIncludes({lib});
        const std::string from = main.string();
        QVERIFY(find("near.asm", from).found);
        QVERIFY(find("sub", from).error.ends_with("prog/sub is a directory"));
        QVERIFY(find("/dev/zero", from).error.ends_with("is not a regular file"));
        QVERIFY(find("missing.asm", from).error.starts_with("no such file (looked in "));
        // Its own file, under another name, is a cycle.
        writeFile(root + "/prog/self.asm", "include \"../prog/self.asm\"\n");
        const std::filesystem::path self = (root + "/prog/self.asm").toStdString();
        const Program s =
            assemble("include \"../prog/self.asm\"\nhalt\n", fileOptions(self, {lib}));
        QVERIFY2(findError(s, "cannot include itself"), allDiagnostics(s).c_str());
    }
    // A symbolic link loop said "no such file": it is a loop.
    void aSymbolicLinkLoopIsSaidToBeOne() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::filesystem::path root = dir.path().toStdString();
        std::filesystem::create_symlink(root / "a.asm", root / "b.asm");
        std::filesystem::create_symlink(root / "b.asm", root / "a.asm");
        std::filesystem::create_symlink(root / "self.asm", root / "self.asm");
        const IncludeResolver find = diskIncludes({});
        const std::string from = (root / "main.asm").string();
        for (const char* name : {"a.asm", "self.asm"}) {
            const IncludeLookup found = find(name, from);
            QVERIFY(!found.found);
            QVERIFY2(found.error == (root / name).string() +
                                        " is a loop of symbolic links (too many levels of links)",
                     found.error.c_str());
        }
        const Program p = assemble("include \"a.asm\"\nhalt\n", fileOptions(root / "main.asm"));
        QVERIFY2(findError(p, "is a loop of symbolic links"), allDiagnostics(p).c_str());
    }
    void theShippedLibraryIsFoundInTheSourceTreeOrWhereTheEnvironmentSays() {
        // A build run where it was built (no share/ofs/programs beside the executable).
        qunsetenv("OFS_PROGRAMS_DIR");
        QCOMPARE(QString::fromStdString(shippedLibraryDir().string()),
                 QStringLiteral(OFS_SOURCE_DIR "/programs/lib"));
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("lib"));
        writeFile(dir.path() + "/lib/shared.asm", "shared: dw 5\n");
        qputenv("OFS_PROGRAMS_DIR", dir.path().toUtf8());
        QCOMPARE(QString::fromStdString(shippedLibraryDir().string()), dir.path() + "/lib");
        // fileOptions() looks there by default, after the program's own folder.
        const std::filesystem::path main = (dir.path() + "/mine/main.asm").toStdString();
        const Program p = assemble("include \"shared.asm\"\nhalt\n", fileOptions(main));
        qunsetenv("OFS_PROGRAMS_DIR");
        REQUIRE_OK(p);
        QCOMPARE(QString::fromStdString(p.includes[0].path), dir.path() + "/lib/shared.asm");
    }
};

QTEST_GUILESS_MAIN(TestInclude)
#include "test_include.moc"
