// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/auto_indent.h"

#include <QRegularExpression>

#include <algorithm>

namespace ofs::ide::indent {

namespace {

bool isWordChar(QChar c) {
    return c.isLetterOrNumber() || c == QLatin1Char('_');
}

// A PL/0 line without its strings and comments (a `{` left open drops the rest; a `}` with no
// `{` before it ends a comment begun above), lowercase: PL/0 ignores case.
QString pl0Code(const QString& line) {
    QString out;
    bool inString = false, inComment = false;
    const bool closesComment = line.contains(QLatin1Char('}')) &&
                               (line.indexOf(QLatin1Char('{')) < 0 ||
                                line.indexOf(QLatin1Char('}')) < line.indexOf(QLatin1Char('{')));
    int i = 0;
    if (closesComment) i = static_cast<int>(line.indexOf(QLatin1Char('}'))) + 1;
    for (; i < line.size(); ++i) {
        const QChar c = line[i];
        if (inComment) {
            if (c == QLatin1Char('}')) inComment = false;
            continue;
        }
        if (inString) {
            if (c == QLatin1Char('\\'))
                ++i;
            else if (c == QLatin1Char('"'))
                inString = false;
            continue;
        }
        if (c == QLatin1Char('"')) {
            inString = true;
            out += QLatin1Char(' ');
        } else if (c == QLatin1Char('{')) {
            inComment = true;
            out += QLatin1Char(' ');
        } else if (c == QLatin1Char('/') && i + 1 < line.size() &&
                   line[i + 1] == QLatin1Char('/')) {
            break;
        } else {
            out += c.toLower();
        }
    }
    return out;
}

QString lastWord(const QString& code) {
    const QString t = code.trimmed();
    int from = static_cast<int>(t.size());
    while (from > 0 && isWordChar(t[from - 1]))
        --from;
    return t.mid(from);
}

QString firstWord(const QString& code) {
    const QString t = code.trimmed();
    int to = 0;
    while (to < t.size() && isWordChar(t[to]))
        ++to;
    return t.left(to);
}

QStringList words(const QString& code) {
    QStringList out;
    QString word;
    for (const QChar c : code + QLatin1Char(' ')) {
        if (isWordChar(c)) {
            word += c;
        } else if (!word.isEmpty()) {
            out << word;
            word.clear();
        }
    }
    return out;
}

bool opensStatement(const QString& word) {
    return word == QLatin1String("do") || word == QLatin1String("then") ||
           word == QLatin1String("else");
}

// The index of the last line before `before` with code on it (not blank, not only a comment
// for PL/0), -1 if none.
int previousCodeLine(const QStringList& lines, int before, bool pl0) {
    for (int i = before - 1; i >= 0; --i)
        if (!(pl0 ? pl0Code(lines[i]) : lines[i]).trimmed().isEmpty()) return i;
    return -1;
}

int pl0NewLineIndent(const QStringList& above) {
    const int p = previousCodeLine(above, static_cast<int>(above.size()), true);
    if (p < 0) return above.isEmpty() ? 0 : indentOf(above.last());
    const QString code = pl0Code(above[p]);
    const QString last = lastWord(code);
    const int base = indentOf(above[p]);
    if (last == QLatin1String("begin") || opensStatement(last)) return base + kPl0Unit;
    // A lone statement under `do`/`then`/`else` ends with its line: back to its owner's level.
    const int q = previousCodeLine(above, p, true);
    if (q >= 0 && opensStatement(lastWord(pl0Code(above[q]))) && base > indentOf(above[q]) &&
        firstWord(code) != QLatin1String("begin"))
        return indentOf(above[q]);
    return base;
}

// An assembly line's code: up to its `;` comment (outside a string).
QString asmCode(const QString& line) {
    bool inString = false;
    for (int i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (c == QLatin1Char('"'))
            inString = !inString;
        else if (inString && c == QLatin1Char('\\'))
            ++i;
        else if (!inString && c == QLatin1Char(';'))
            return line.left(i);
    }
    return line;
}

const QRegularExpression& labelStart() {
    static const QRegularExpression re(QStringLiteral("^[A-Za-z_.][A-Za-z0-9_.]*:"));
    return re;
}

int asmNewLineIndent(const QStringList& above) {
    const int p = previousCodeLine(above, static_cast<int>(above.size()), false);
    if (p < 0) return 0;
    // A label at column 0 is followed by its instructions.
    if (labelStart().match(asmCode(above[p])).hasMatch()) return kAsmInstructionIndent;
    return indentOf(above[p]);
}

// The indent of the `begin` that an `end` typed after `above` closes.
std::optional<int> matchingBegin(const QStringList& above) {
    int depth = 0;
    for (int i = static_cast<int>(above.size()) - 1; i >= 0; --i) {
        const QStringList ws = words(pl0Code(above[i]));
        for (int w = static_cast<int>(ws.size()) - 1; w >= 0; --w) {
            if (ws[w] == QLatin1String("end")) {
                ++depth;
            } else if (ws[w] == QLatin1String("begin")) {
                if (depth == 0) return indentOf(above[i]);
                --depth;
            }
        }
    }
    return std::nullopt;
}

} // namespace

int indentOf(const QString& line) {
    int columns = 0;
    for (const QChar c : line) {
        if (c == QLatin1Char(' '))
            ++columns;
        else if (c == QLatin1Char('\t'))
            columns = (columns / kTabWidth + 1) * kTabWidth;
        else
            break;
    }
    return columns;
}

int newLineIndent(const QStringList& above, bool pl0) {
    return pl0 ? pl0NewLineIndent(above) : asmNewLineIndent(above);
}

std::optional<int> electricIndent(const QStringList& above, const QString& typed, bool pl0) {
    const QString word = typed.trimmed();
    if (!pl0) {
        // A label typed on an indented line: labels stand at column 0.
        if (indentOf(typed) > 0 && labelStart().match(word).capturedLength() == word.size() &&
            word.endsWith(QLatin1Char(':')))
            return 0;
        return std::nullopt;
    }
    if (word.isEmpty() || !std::all_of(word.begin(), word.end(), isWordChar)) return std::nullopt;
    const QString lower = word.toLower();
    if (lower == QLatin1String("end")) return matchingBegin(above);
    if (lower == QLatin1String("begin")) {
        // `begin` on the line under a `do`/`then`/`else` stands at that statement's level, as
        // in the shipped programs (its body is then one level in).
        const int p = previousCodeLine(above, static_cast<int>(above.size()), true);
        if (p >= 0 && opensStatement(lastWord(pl0Code(above[p])))) return indentOf(above[p]);
    }
    return std::nullopt;
}

} // namespace ofs::ide::indent
