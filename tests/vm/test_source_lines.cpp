// SPDX-License-Identifier: GPL-3.0-or-later
// A program's lines, kept as one text and where each line ends: the same lines as splitting into
// strings gave, views that survive moving the store (the assembler's tokens point into it while
// the list of included files grows), and a few bytes a line.
#include "vm/assembler.h"
#include "vm/include_files.h"
#include "vm/source_lines.h"

#include <QTest>

#include <map>
#include <string>
#include <vector>

using namespace ofs::vm;

class TestSourceLines : public QObject {
    Q_OBJECT

private slots:
    void splitsAtNewlinesAndDropsTheCarriageReturns() {
        const SourceLines lines = SourceLines::split("a\r\n\nbc\r\nlast");
        QCOMPARE(lines.size(), std::size_t(4));
        QCOMPARE(std::string(lines[0]), std::string("a"));
        QCOMPARE(std::string(lines[1]), std::string());
        QCOMPARE(std::string(lines[2]), std::string("bc"));
        QCOMPARE(std::string(lines.back()), std::string("last"));
    }

    void aLastNewlineStartsNoEmptyLine() {
        QCOMPARE(SourceLines::split("x\n").size(), std::size_t(1));
        QVERIFY(SourceLines::split("").empty());
        QCOMPARE(SourceLines::split("\n").size(), std::size_t(1));
    }

    void joinedGivesTheLinesBackEachWithANewline() {
        QCOMPARE(SourceLines::split("a\r\nb").joined(), std::string("a\nb\n"));
    }

    void iteratesInOrder() {
        std::vector<std::string> seen;
        for (std::string_view line : SourceLines::split("one\ntwo\nthree"))
            seen.emplace_back(line);
        QCOMPARE(seen, (std::vector<std::string>{"one", "two", "three"}));
    }

    void viewsStayValidWhenTheStoreIsMoved() {
        // Short text: a std::string would keep it inside itself and a move would leave the view
        // pointing at the moved-from object.
        std::vector<SourceLines> files;
        files.push_back(SourceLines::split("ab"));
        const std::string_view view = files[0][0];
        for (int i = 0; i < 100; ++i)
            files.push_back(SourceLines::split("x"));
        QCOMPARE(static_cast<const void*>(view.data()),
                 static_cast<const void*>(files[0][0].data()));
        QCOMPARE(std::string(view), std::string("ab"));
    }

    void manyShortIncludesAssembleWithTheirOwnText() {
        // Each include is short enough that a string would hold it inline: the tokens of every
        // file must still read their own text after the include list has grown many times.
        std::map<std::string, std::string> files;
        std::string main;
        for (int i = 0; i < 40; ++i) {
            const std::string name = "i" + std::to_string(i) + ".asm";
            files["prog/" + name] = "l" + std::to_string(i) + ": halt\n";
            main += "include \"" + name + "\"\n";
        }
        main += "jmp l39\n";
        files["prog/main.asm"] = main;
        AssembleOptions options;
        options.fileName = "prog/main.asm";
        options.resolver = memoryIncludes(files);
        const Program program = assemble(main, options);
        std::string errors;
        for (const Diagnostic& d : program.diagnostics)
            if (d.severity == Diagnostic::Severity::Error) errors += d.message + "; ";
        QVERIFY2(program.ok(), errors.c_str());
        for (int i = 0; i < 40; ++i)
            QVERIFY(program.symbols.count("l" + std::to_string(i)));
    }

    void everyEmptyLineIsALine() {
        // The memory figure is bench/memory_per_source_byte.sh's; here only what is kept.
        const SourceLines lines = SourceLines::split(std::string(100000, '\n') + "halt");
        QCOMPARE(lines.size(), std::size_t(100001));
        QCOMPARE(lines[99999].size(), std::size_t(0));
        QCOMPARE(std::string(lines[100000]), std::string("halt"));
    }
};

QTEST_GUILESS_MAIN(TestSourceLines)
#include "test_source_lines.moc"
