// SPDX-License-Identifier: GPL-3.0-or-later
// Flight PL/0's strings in their colour. The editor highlights PL/0 with QScintilla's Pascal
// lexer, whose strings are single-quoted; PL/0's are double-quoted, so they are found by the
// compiler's own tokenizer (which knows comments and escapes) and drawn with a text-colour
// indicator over the lexer's styles.
#pragma once

#include <QColor>
#include <Qsci/qsciscintilla.h>

#include <string_view>

namespace ofs::ide {

// Sets `indicator` up to colour text `colour` (Scintilla's INDIC_TEXTFORE).
void definePl0StringIndicator(QsciScintilla& editor, int indicator, const QColor& colour);

// Clears `indicator` and puts it over every string literal of `source` (the editor's text).
// Returns how many strings it marked.
int markPl0Strings(QsciScintilla& editor, int indicator, std::string_view source);

// Clears `indicator` over the whole text (an assembly tab has none).
void clearPl0Strings(QsciScintilla& editor, int indicator);

} // namespace ofs::ide
