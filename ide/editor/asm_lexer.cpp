// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/asm_lexer.h"

#include "vm/isa.h"
#include "vm/memory_map.h"

#include <Qsci/qsciscintilla.h>

#include <string_view>

namespace ofs::ide {

namespace {

bool isWordStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.';
}
bool isWordChar(char c) {
    return isWordStart(c) || (c >= '0' && c <= '9');
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

bool isDirective(const QByteArray& lower) {
    return lower == "db" || lower == "dw" || lower == "dd" || lower == "equ" || lower == "org";
}

bool isRegister(const QByteArray& lower) {
    if (lower.size() < 2 || lower.size() > 3 || (lower[0] != 'r' && lower[0] != 'f')) return false;
    bool ok = false;
    const int n = lower.mid(1).toInt(&ok);
    // "r01" is not a register name in the assembler's eyes either.
    return ok && n >= 0 && n <= 15 && !(lower.size() == 3 && lower[1] == '0');
}

// A number token runs over letters and digits (hex, exponents, suffixes) and a sign after an
// exponent marker, so `1e-3` and `0x1p+3` are one token.
int numberLength(const QByteArray& line, int from) {
    int i = from;
    if (i < line.size() && (line[i] == '-' || line[i] == '+')) ++i;
    const bool hex =
        i + 1 < line.size() && line[i] == '0' && (line[i + 1] == 'x' || line[i + 1] == 'X');
    while (i < line.size()) {
        const char c = line[i];
        if (isWordChar(c)) {
            ++i;
            continue;
        }
        const char prev = line[i - 1];
        const bool exponent = hex ? (prev == 'p' || prev == 'P') : (prev == 'e' || prev == 'E');
        if ((c == '-' || c == '+') && exponent) {
            ++i;
            continue;
        }
        break;
    }
    return i - from;
}

bool startsNumber(const QByteArray& line, int i) {
    const char c = line[i];
    if (isDigit(c)) return true;
    const auto next = [&](int k) { return i + k < line.size() ? line[i + k] : '\0'; };
    if (c == '.' && isDigit(next(1))) return true;
    if (c == '-' || c == '+') return isDigit(next(1)) || (next(1) == '.' && isDigit(next(2)));
    return false;
}

} // namespace

AsmLexer::AsmLexer(QObject* parent) : QsciLexerCustom(parent) {}

QString AsmLexer::description(int style) const {
    switch (style) {
    case Default:
        return tr("Default");
    case Comment:
        return tr("Comment");
    case Mnemonic:
        return tr("Instruction");
    case Register:
        return tr("Register");
    case Number:
        return tr("Number");
    case Label:
        return tr("Label definition");
    case Identifier:
        return tr("Name");
    case Directive:
        return tr("Directive");
    case Predefined:
        return tr("Predefined name");
    case String:
        return tr("Text");
    default:
        return {};
    }
}

AsmLexer::Style AsmLexer::classifyWord(const QByteArray& word) {
    const QByteArray lower = word.toLower();
    if (vm::instructionByMnemonic(std::string_view(lower.constData(), lower.size())))
        return Mnemonic;
    if (isDirective(lower)) return Directive;
    if (isRegister(lower)) return Register;
    // Predefined names are case-sensitive, like labels.
    if (vm::findPredefinedName(std::string_view(word.constData(), word.size()))) return Predefined;
    return Identifier;
}

std::vector<AsmLexer::Token> AsmLexer::tokenizeLine(const QByteArray& line) {
    std::vector<Token> tokens;
    const auto push = [&](int start, int length, Style style) {
        if (length <= 0) return;
        if (!tokens.empty() && tokens.back().style == style &&
            tokens.back().start + tokens.back().length == start) {
            tokens.back().length += length;
            return;
        }
        tokens.push_back({start, length, style});
    };

    const int n = static_cast<int>(line.size());
    bool statementSeen = false; // a mnemonic or directive has been read on this line
    bool dbText = false;        // after `db`, unquoted text runs to the comment
    int i = 0;
    while (i < n) {
        const char c = line[i];
        if (c == ';') {
            push(i, n - i, Comment);
            break;
        }
        if (dbText && !isBlank(c) && c != '"') {
            int j = i;
            while (j < n && line[j] != ';')
                ++j;
            // Trailing blanks before a comment are not part of the text.
            int end = j;
            while (end > i && isBlank(line[end - 1]))
                --end;
            push(i, end - i, String);
            push(end, j - end, Default);
            i = j;
            continue;
        }
        if (c == '"') {
            int j = i + 1;
            while (j < n && line[j] != '"') {
                if (line[j] == '\\' && j + 1 < n) ++j;
                ++j;
            }
            if (j < n) ++j; // the closing quote
            push(i, j - i, String);
            dbText = false;
            i = j;
            continue;
        }
        if (startsNumber(line, i)) {
            const int len = numberLength(line, i);
            push(i, len, Number);
            i += len;
            continue;
        }
        if (isWordStart(c)) {
            int j = i;
            while (j < n && isWordChar(line[j]))
                ++j;
            const QByteArray word = line.mid(i, j - i);
            if (!statementSeen && j < n && line[j] == ':') {
                push(i, j - i + 1, Label); // the colon belongs to the definition
                i = j + 1;
                continue;
            }
            Style style = classifyWord(word);
            if (!statementSeen) {
                if (style == Mnemonic || style == Directive) {
                    statementSeen = true;
                    dbText = style == Directive && word.toLower() == "db";
                }
            } else if (style == Mnemonic) {
                // A mnemonic in operand position is a name (`jmp add` jumps to a label `add`).
                style = Identifier;
            }
            push(i, j - i, style);
            i = j;
            continue;
        }
        push(i, 1, Default);
        ++i;
    }
    return tokens;
}

void AsmLexer::styleText(int start, int end) {
    QsciScintilla* ed = editor();
    if (!ed) return;
    // Restyle whole lines: a token's style depends on what came before it on its line.
    int line = 0, index = 0;
    ed->lineIndexFromPosition(start, &line, &index);
    const int lineStart = ed->positionFromLineIndex(line, 0);
    const QByteArray text = ed->bytes(lineStart, end);
    // bytes() includes a trailing NUL.
    const int length = end - lineStart;
    startStyling(lineStart);
    int pos = 0;
    while (pos < length) {
        int eol = pos;
        while (eol < length && text[eol] != '\n' && text[eol] != '\r')
            ++eol;
        const QByteArray lineText = text.mid(pos, eol - pos);
        int covered = 0;
        for (const Token& t : tokenizeLine(lineText)) {
            setStyling(t.length, t.style);
            covered += t.length;
        }
        setStyling(static_cast<int>(lineText.size()) - covered, Default);
        int next = eol;
        while (next < length && (text[next] == '\n' || text[next] == '\r'))
            ++next;
        setStyling(next - eol, Default);
        pos = next;
    }
}

QColor AsmLexer::defaultColor(int style) const {
    const ThemeColors& c = themeColors(theme_);
    switch (style) {
    case Comment:
        return c.comment;
    case Mnemonic:
        return c.mnemonic;
    case Register:
        return c.reg;
    case Number:
        return c.number;
    case Label:
        return c.label;
    case Identifier:
        return c.label;
    case Directive:
        return c.directive;
    case Predefined:
        return c.predefined;
    case String:
        return c.string;
    default:
        return c.text;
    }
}

QColor AsmLexer::defaultPaper(int) const {
    return themeColors(theme_).paper;
}

QFont AsmLexer::defaultFont(int style) const {
    QFont font = monospaceFont();
    if (style == Mnemonic || style == Label || style == Directive) font.setBold(true);
    if (style == Comment) font.setItalic(true);
    return font;
}

void AsmLexer::setTheme(Theme theme) {
    theme_ = theme;
    for (int s = 0; s < StyleCount; ++s) {
        setColor(defaultColor(s), s);
        setPaper(defaultPaper(s), s);
        setFont(defaultFont(s), s);
    }
    setDefaultColor(defaultColor(Default));
    setDefaultPaper(defaultPaper(Default));
    setDefaultFont(defaultFont(Default));
}

} // namespace ofs::ide
