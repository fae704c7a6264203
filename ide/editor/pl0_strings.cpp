// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/pl0_strings.h"

#include "pl0/diagnostics.h"
#include "pl0/lexer.h"

namespace ofs::ide {

void definePl0StringIndicator(QsciScintilla& editor, int indicator, const QColor& colour) {
    editor.SendScintilla(QsciScintillaBase::SCI_INDICSETSTYLE, indicator,
                         QsciScintillaBase::INDIC_TEXTFORE);
    editor.SendScintilla(QsciScintillaBase::SCI_INDICSETFORE, indicator, colour);
}

void clearPl0Strings(QsciScintilla& editor, int indicator) {
    editor.SendScintilla(QsciScintillaBase::SCI_SETINDICATORCURRENT, indicator);
    editor.SendScintilla(QsciScintillaBase::SCI_INDICATORCLEARRANGE, 0,
                         editor.SendScintilla(QsciScintillaBase::SCI_GETLENGTH));
}

int markPl0Strings(QsciScintilla& editor, int indicator, std::string_view source) {
    clearPl0Strings(editor, indicator);
    pl0::Diagnostics ignored; // the compiler reports them; this only colours
    int marked = 0;
    for (const pl0::Token& t : pl0::tokenize(source, ignored)) {
        if (t.kind != pl0::Token::Kind::String || t.length <= 0) continue;
        // Token columns count bytes from 1, as Scintilla's positions do.
        const long start =
            editor.SendScintilla(QsciScintillaBase::SCI_POSITIONFROMLINE, t.line - 1);
        if (start < 0) continue;
        editor.SendScintilla(QsciScintillaBase::SCI_INDICATORFILLRANGE, start + t.column - 1,
                             t.length);
        ++marked;
    }
    return marked;
}

} // namespace ofs::ide
