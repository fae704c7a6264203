// SPDX-License-Identifier: GPL-3.0-or-later
// Light and dark looks for the whole window and the editor. One table of colours per theme, so
// the lexer, the margins and the docks agree on what "error" or "current line" looks like.
#pragma once

#include <QColor>
#include <QFont>
#include <QString>

class QTableView;
class QWidget;

namespace ofs::ide {

enum class Theme { Light, Dark };

struct ThemeColors {
    QColor paper;      // editor background
    QColor text;       // default text
    QColor caretLine;  // the line the cursor is on
    QColor margin;     // margins' background
    QColor marginText; // line numbers
    QColor comment;
    QColor mnemonic;
    QColor reg;
    QColor number;
    QColor label;
    QColor directive;
    QColor predefined;
    QColor string;
    QColor error;       // squiggles and markers
    QColor warning;     // squiggles and markers
    QColor breakpoint;  // the red dot
    QColor currentLine; // the line the VM is about to execute
    QColor changed;     // a register or byte changed by the last step
    QColor codeRegion;  // memory view: byte-code
    QColor dataRegion;  // memory view: db/dw/dd data
    QColor telemetryRegion;
    QColor pcByte;
};

const ThemeColors& themeColors(Theme theme);
QString themeName(Theme theme);
Theme themeFromName(const QString& name); // unknown names give Light

// The fixed-pitch font of the editor, the registers and the memory view.
QFont monospaceFont(int pointSize = 10);
// A table row just tall enough for `view`'s font and the 9 pt monospace values: compact, so
// the docks show more rows at 1280x800.
int compactRowHeight(const QWidget& view);
// The docks' tables of named values alike: compact rows (`extraRowHeight` taller for a table
// edited in place), no row numbers, no grid, alternate rows shaded, whole rows selected,
// read-only (a dock that edits sets its own triggers afterwards).
void setUpCompactTable(QTableView& view, int extraRowHeight = 0);

// Fusion style with a palette to match, so docks and tables follow the editor.
void applyApplicationTheme(Theme theme);

} // namespace ofs::ide
