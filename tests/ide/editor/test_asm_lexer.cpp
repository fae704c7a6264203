// SPDX-License-Identifier: GPL-3.0-or-later
// The highlighter: which style each kind of token gets, in a real editor.
#include "ide/editor/asm_lexer.h"
#include "ide/editor/code_editor.h"
#include "vm/isa.h"

#include <QtTest>

using ofs::ide::AsmLexer;
using ofs::ide::CodeEditor;

class TestAsmLexer : public QObject {
    Q_OBJECT

    static int styleAt(CodeEditor& editor, int line, int column) {
        return static_cast<int>(
            editor.SendScintilla(QsciScintillaBase::SCI_GETSTYLEAT,
                                 static_cast<unsigned long>(editor.positionAt(line, column))));
    }

private slots:
    void stylesEachKindOfTokenAtItsPosition() {
        CodeEditor editor;
        editor.setText(QStringLiteral("loop:   fld f0, r1      ; read\n"
                                      "        set r3, TM_ALTITUDE\n"
                                      "        fset f2, -1.5e-3\n"
                                      "msg:    db Hello world ; text\n"
                                      "        equ LIMIT, 0x10\n"
                                      "        jmp loop\n"));
        editor.recolor();
        QCOMPARE(styleAt(editor, 1, 1), int(AsmLexer::Label));       // loop:
        QCOMPARE(styleAt(editor, 1, 5), int(AsmLexer::Label));       // the colon
        QCOMPARE(styleAt(editor, 1, 9), int(AsmLexer::Mnemonic));    // fld
        QCOMPARE(styleAt(editor, 1, 13), int(AsmLexer::Register));   // f0
        QCOMPARE(styleAt(editor, 1, 17), int(AsmLexer::Register));   // r1
        QCOMPARE(styleAt(editor, 1, 25), int(AsmLexer::Comment));    // ; read
        QCOMPARE(styleAt(editor, 2, 17), int(AsmLexer::Predefined)); // TM_ALTITUDE
        QCOMPARE(styleAt(editor, 3, 18), int(AsmLexer::Number));     // -1.5e-3
        QCOMPARE(styleAt(editor, 3, 23), int(AsmLexer::Number));     // the exponent's digits
        QCOMPARE(styleAt(editor, 4, 9), int(AsmLexer::Directive));   // db
        QCOMPARE(styleAt(editor, 4, 12), int(AsmLexer::String));     // Hello world
        QCOMPARE(styleAt(editor, 4, 24), int(AsmLexer::Comment));
        QCOMPARE(styleAt(editor, 5, 9), int(AsmLexer::Directive));   // equ
        QCOMPARE(styleAt(editor, 5, 13), int(AsmLexer::Identifier)); // LIMIT
        QCOMPARE(styleAt(editor, 5, 20), int(AsmLexer::Number));     // 0x10
        QCOMPARE(styleAt(editor, 6, 13), int(AsmLexer::Identifier)); // loop, a use
    }

    void mnemonicsComeFromTheInstructionTable() {
        for (const auto& info : ofs::vm::instructions()) {
            const QByteArray name(info.mnemonic.data(),
                                  static_cast<qsizetype>(info.mnemonic.size()));
            QCOMPARE(AsmLexer::classifyWord(name), AsmLexer::Mnemonic);
            QCOMPARE(AsmLexer::classifyWord(name.toUpper()),
                     AsmLexer::Mnemonic); // case-insensitive
        }
        QCOMPARE(AsmLexer::classifyWord("vxnz"), AsmLexer::Identifier);
    }

    void registersAreOnlyR0ToR15AndF0ToF15() {
        QCOMPARE(AsmLexer::classifyWord("r15"), AsmLexer::Register);
        QCOMPARE(AsmLexer::classifyWord("F7"), AsmLexer::Register);
        QCOMPARE(AsmLexer::classifyWord("r16"), AsmLexer::Identifier);
        QCOMPARE(AsmLexer::classifyWord("r01"), AsmLexer::Identifier);
    }

    void quotedTextKeepsSemicolonsAsText() {
        const auto tokens = AsmLexer::tokenizeLine("  db \"a; b\" ; note");
        QVERIFY(tokens.size() >= 4);
        const auto at = [&](int offset) {
            for (const auto& t : tokens)
                if (offset >= t.start && offset < t.start + t.length) return t.style;
            return AsmLexer::Default;
        };
        QCOMPARE(at(7), AsmLexer::String); // the ';' inside the quotes
        QCOMPARE(at(12), AsmLexer::Comment);
    }

    void tokensCoverTheWholeLine() {
        const QByteArray line = "  .end:  halt   ; stop, 1.5";
        int covered = 0;
        for (const auto& t : AsmLexer::tokenizeLine(line)) {
            QCOMPARE(t.start, covered);
            covered += t.length;
        }
        QCOMPARE(covered, int(line.size()));
    }

    void darkThemeChangesColoursButNotStyles() {
        AsmLexer lexer;
        lexer.setTheme(ofs::ide::Theme::Light);
        const QColor light = lexer.color(AsmLexer::Mnemonic);
        lexer.setTheme(ofs::ide::Theme::Dark);
        QVERIFY(lexer.color(AsmLexer::Mnemonic) != light);
        QVERIFY(lexer.paper(AsmLexer::Default).lightness() < 80);
    }
};

QTEST_MAIN(TestAsmLexer)
#include "test_asm_lexer.moc"
