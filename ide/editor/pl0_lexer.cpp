// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/pl0_lexer.h"

#include "pl0/builtins.h"

#include <string>

namespace ofs::ide {

namespace {

// The keywords and the built-in names, space-separated, as Scintilla wants them.
const std::string& keywordList() {
    static const std::string words = [] {
        std::string w = "const var procedure function begin end if then else while do call odd "
                        "and or not mod return wait until halt integer real";
        for (const pl0::Builtin& b : pl0::builtins())
            w += " " + std::string(b.name);
        return w;
    }();
    return words;
}

} // namespace

Pl0Lexer::Pl0Lexer(QObject* parent) : QsciLexerPascal(parent) {
    setFoldComments(true);
    setTheme(Theme::Light);
}

const char* Pl0Lexer::keywords(int set) const {
    return set == 1 ? keywordList().c_str() : nullptr;
}

QStringList Pl0Lexer::words() {
    return QString::fromStdString(keywordList()).split(QLatin1Char(' '), Qt::SkipEmptyParts);
}

void Pl0Lexer::setTheme(Theme theme) {
    const ThemeColors& c = themeColors(theme);
    const QFont font = monospaceFont();
    for (int style = 0; style <= 127; ++style) {
        setColor(c.text, style);
        setPaper(c.paper, style);
        setFont(font, style);
    }
    for (int style : {Comment, CommentParenthesis, CommentLine})
        setColor(c.comment, style);
    setColor(c.mnemonic, Keyword);
    QFont bold = font;
    bold.setBold(true);
    setFont(bold, Keyword);
    setColor(c.number, Number);
    setColor(c.number, HexNumber);
    setColor(c.string, SingleQuotedString);
    setColor(c.directive, Operator);
    setDefaultColor(c.text);
    setDefaultPaper(c.paper);
    setDefaultFont(font);
}

} // namespace ofs::ide
