// SPDX-License-Identifier: GPL-3.0-or-later
// Highlighting for Flight PL/0: QScintilla's Pascal lexer (PL/0 is Pascal's ancestor) with
// PL/0's keywords and the built-in telemetry, command and function names, in the theme's colours.
#pragma once

#include "ide/theme.h"

#include <Qsci/qscilexerpascal.h>

namespace ofs::ide {

class Pl0Lexer : public QsciLexerPascal {
    Q_OBJECT
public:
    explicit Pl0Lexer(QObject* parent = nullptr);
    const char* keywords(int set) const override;
    // The keywords and the built-in names, for completion.
    static QStringList words();
    void setTheme(Theme theme);
};

} // namespace ofs::ide
