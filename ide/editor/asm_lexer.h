// SPDX-License-Identifier: GPL-3.0-or-later
// Syntax highlighting for the flight computer's assembly language (docs/isa.md).
//
// Which words are mnemonics and predefined names comes from vm/'s tables, never from a list
// here, so a new instruction is highlighted the day it is added. Tokenising is a pure function
// of one line (the language has no multi-line constructs), which keeps styleText() simple and
// lets tests check styles without an editor.
#pragma once

#include "ide/theme.h"

#include <Qsci/qscilexercustom.h>

#include <QByteArray>
#include <vector>

namespace ofs::ide {

class AsmLexer : public QsciLexerCustom {
    Q_OBJECT
public:
    enum Style {
        Default = 0,
        Comment,
        Mnemonic,
        Register,
        Number,
        Label,      // a label definition (`loop:`)
        Identifier, // a name used as an operand (a label or equ constant)
        Directive,  // db dw dd equ org
        Predefined, // TM_* and CMD_*
        String,     // db text
        StyleCount
    };

    struct Token {
        int start = 0; // byte offset in the line
        int length = 0;
        Style style = Default;
    };

    explicit AsmLexer(QObject* parent = nullptr);

    const char* language() const override { return "OFS assembly"; }
    QString description(int style) const override;
    void styleText(int start, int end) override;

    QColor defaultColor(int style) const override;
    QColor defaultPaper(int style) const override;
    QFont defaultFont(int style) const override;

    void setTheme(Theme theme);
    Theme theme() const { return theme_; }

    // Every byte of `line` (no line terminator) covered by exactly one token, in order.
    static std::vector<Token> tokenizeLine(const QByteArray& line);
    // Style of a word on its own (case-insensitive for mnemonics and registers).
    static Style classifyWord(const QByteArray& word);

private:
    Theme theme_ = Theme::Light;
};

} // namespace ofs::ide
