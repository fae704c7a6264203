// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/code_editor.h"

#include "engine/flight/thrust_check.h"
#include "vm/include_files.h"

#include "ide/debugger/breakpoint_condition.h"
#include "ide/editor/asm_lexer.h"
#include "ide/editor/auto_indent.h"
#include "ide/editor/completion.h"
#include "ide/editor/hover_text.h"
#include "ide/editor/pl0_lexer.h"
#include "ide/editor/pl0_strings.h"
#include "pl0/compiler.h"

#include <Qsci/qscistyle.h>

#include <QClipboard>
#include <QContextMenuEvent>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QInputDialog>
#include <QKeyEvent>
#include <QMessageBox>
#include <QPainter>
#include <QShortcut>
#include <QToolTip>
#include <Qsci/qscicommand.h>
#include <Qsci/qscicommandset.h>

#include <algorithm>
#include <cctype>

namespace ofs::ide {

namespace {

constexpr int kFaultAnnotationStyle = 40; // a style number the lexer does not use
constexpr int kWarningAnnotationStyle = 41;

QImage markerImage(const QColor& fill, QChar glyph, bool triangle) {
    QImage image(14, 14, QImage::Format_ARGB32);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(fill);
    if (triangle) {
        const QPointF points[3] = {{7, 1}, {13, 13}, {1, 13}};
        p.drawPolygon(points, 3);
    } else {
        p.drawEllipse(QRectF(1, 1, 12, 12));
    }
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(10);
    font.setBold(true);
    p.setFont(font);
    p.setPen(triangle ? Qt::black : Qt::white);
    p.drawText(QRectF(0, triangle ? 2 : 0, 14, 14), Qt::AlignCenter, QString(glyph));
    return image;
}

} // namespace

CodeEditor::CodeEditor(QWidget* parent) : QsciScintilla(parent) {
    lexer_ = new AsmLexer(this);
    pl0Lexer_ = new Pl0Lexer(this);
    setLexer(lexer_);
    setUtf8(true);
    setEolMode(EolUnix);
    setIndentationsUseTabs(false);
    setTabWidth(8);
    setAutoIndent(false); // our own, Qt Creator's way: see newLine()
    setBackspaceUnindents(true);
    setCaretLineVisible(true);
    setBraceMatching(NoBraceMatch);
    setAutoCompletionSource(AcsNone); // our own list, see onCharAdded()
    SendScintilla(SCI_AUTOCSETIGNORECASE, 1);
    SendScintilla(SCI_AUTOCSETMAXHEIGHT, 10);
    SendScintilla(SCI_SETMOUSEDWELLTIME, 400);
    // The horizontal scroll bar follows the longest line instead of a fixed 2000 pixels.
    SendScintilla(SCI_SETSCROLLWIDTH, 1);
    SendScintilla(SCI_SETSCROLLWIDTHTRACKING, 1);

    setMarginType(NumbersMargin, NumberMargin);
    setMarginWidth(NumbersMargin, QStringLiteral("00000"));
    setMarginType(MarkersMargin, SymbolMargin);
    setMarginWidth(MarkersMargin, 16);
    setMarginSensitivity(MarkersMargin, true);
    setMarginMarkerMask(MarkersMargin,
                        (1 << BreakpointMarker) | (1 << ConditionalBreakpointMarker) |
                            (1 << DisabledBreakpointMarker) | (1 << ExecutionArrowMarker));
    setMarginType(ProblemsMargin, SymbolMargin);
    setMarginWidth(ProblemsMargin, 16);
    setMarginSensitivity(ProblemsMargin, true);
    setMarginMarkerMask(ProblemsMargin,
                        (1 << ErrorMarker) | (1 << WarningMarker) | (1 << RuntimeWarningMarker));
    setMarginSensitivity(NumbersMargin, true);
    setMarginMarkerMask(NumbersMargin, 0);

    markerDefine(Circle, BreakpointMarker);
    markerDefine(Circle, ConditionalBreakpointMarker);
    markerDefine(Circle, DisabledBreakpointMarker);
    markerDefine(RightArrow, ExecutionArrowMarker);
    markerDefine(Background, ExecutionLineMarker);
    markerDefine(Background, FaultLineMarker);
    indicatorDefine(SquiggleIndicator, ErrorIndicator);
    indicatorDefine(SquiggleIndicator, WarningIndicator);
    setAnnotationDisplay(AnnotationBoxed);

    assembleTimer_.setSingleShot(true);
    assembleTimer_.setInterval(kAssembleDelayMs);
    connect(&assembleTimer_, &QTimer::timeout, this, &CodeEditor::runAssembler);
    connect(this, &QsciScintilla::textChanged, this, [this] { assembleTimer_.start(); });
    connect(this, &QsciScintilla::marginClicked, this, &CodeEditor::onMarginClicked);
    // A right click in the margins edits the breakpoint's condition: handled as the context
    // menu event it becomes (contextMenuEvent), so the text's own menu does not follow it.
    connect(this, &QsciScintillaBase::SCN_CHARADDED, this, &CodeEditor::onCharAdded);
    connect(this, &QsciScintillaBase::SCN_DWELLSTART, this, &CodeEditor::onDwellStart);
    connect(this, &QsciScintillaBase::SCN_DWELLEND, this, [] { QToolTip::hideText(); });
    auto* complete = new QShortcut(QKeySequence(QStringLiteral("Ctrl+Space")), this);
    complete->setContext(Qt::WidgetShortcut);
    connect(complete, &QShortcut::activated, this, &CodeEditor::showCompletions);

    dropDestructiveKeys();
    freeMenuKeys();
    setTheme(Theme::Light);
    runAssembler();
}

// Scintilla binds keys that change the text in ways no menu shows (Ctrl+L cuts the line, Ctrl+T
// swaps two lines, Ctrl+U lowercases the selection): a newcomer looking for "go to line" or
// "new tab" would lose code without knowing why. Those keys do nothing here.
void CodeEditor::dropDestructiveKeys() {
    const QsciCommand::Command destructive[] = {
        QsciCommand::LineCut,
        QsciCommand::LineDelete,
        QsciCommand::LineTranspose,
        QsciCommand::SelectionLowerCase,
        QsciCommand::SelectionUpperCase,
        QsciCommand::DeleteLineLeft,
        QsciCommand::DeleteLineRight,
    };
    for (const QsciCommand::Command command : destructive)
        if (QsciCommand* c = standardCommands()->find(command)) {
            c->setKey(0);
            c->setAlternateKey(0);
        }
}

void CodeEditor::freeMenuKeys() {
    const int keys[] = {QKeyCombination(Qt::CTRL, Qt::Key_Slash).toCombined(),
                        QKeyCombination(Qt::CTRL | Qt::SHIFT, Qt::Key_Slash).toCombined()};
    for (QsciCommand* c : standardCommands()->commands()) {
        for (int key : keys) {
            if (c->key() == key) c->setKey(0);
            if (c->alternateKey() == key) c->setAlternateKey(0);
        }
    }
}

void CodeEditor::keyPressEvent(QKeyEvent* event) {
    // Enter on a word that is already whole ends the line; it never swaps the word for a
    // longer one from the list (f1 for f10).
    const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
    if (enter && isListActive() && isCompleteWord(wordBeforeCursor())) cancelList();
    const Qt::KeyboardModifiers mods = event->modifiers() & ~Qt::KeypadModifier;
    if (enter && !isListActive() && (mods == Qt::NoModifier || mods == Qt::ShiftModifier))
        return newLine(event);
    if (event->matches(QKeySequence::Paste)) {
        event->accept();
        return paste();
    }
    const bool blank = event->key() == Qt::Key_Space || event->key() == Qt::Key_Tab;
    if (blank && mods == Qt::NoModifier && !isListActive() && onAutoIndentOnly()) {
        // Leading whitespace typed on a new line is the line's indent, not more of it.
        beginUndoAction();
        dropAutoIndent();
        QsciScintilla::keyPressEvent(event);
        endUndoAction();
        return;
    }
    QsciScintilla::keyPressEvent(event);
}

// At most the last kIndentContextLines of them: enough for any block a student writes, and
// a keystroke in a long file does not read all of it.
QStringList CodeEditor::linesBefore(int line) const {
    QStringList out;
    for (int l = std::max(0, line - kIndentContextLines); l < line; ++l) {
        QString t = text(l);
        while (t.endsWith(QLatin1Char('\n')) || t.endsWith(QLatin1Char('\r')))
            t.chop(1);
        out << t;
    }
    return out;
}

void CodeEditor::newLine(QKeyEvent* event) {
    beginUndoAction();
    if (hasSelectedText()) removeSelectedText();
    int line = 0, index = 0;
    getCursorPosition(&line, &index);
    // A line left with only its indent keeps no trailing blanks.
    if (text(line).trimmed().isEmpty()) setIndentation(line, 0);
    QsciScintilla::keyPressEvent(event);
    const int next = line + 1;
    const int indent = indent::newLineIndent(linesBefore(next), isPl0());
    setIndentation(next, indent);
    const int at = static_cast<int>(SendScintilla(SCI_GETLINEINDENTPOSITION, next));
    SendScintilla(SCI_GOTOPOS, at);
    endUndoAction();
    autoIndentLine_ = text(next).trimmed().isEmpty() && indent > 0 ? next : -1;
    autoIndentText_ = autoIndentLine_ >= 0 ? linesBefore(next + 1).last() : QString();
    electricLine_ = -1;
}

// The cursor at the end of a line that holds exactly the indent Return gave it.
bool CodeEditor::onAutoIndentOnly() const {
    if (autoIndentLine_ < 0 || hasSelectedText()) return false;
    int line = 0, index = 0;
    getCursorPosition(&line, &index);
    if (line != autoIndentLine_ || line >= lines()) return false;
    const QString now = linesBefore(line + 1).last();
    return now == autoIndentText_ && index == now.size();
}

void CodeEditor::dropAutoIndent() {
    setIndentation(autoIndentLine_, 0);
    SendScintilla(SCI_GOTOPOS, SendScintilla(SCI_POSITIONFROMLINE, autoIndentLine_));
    autoIndentLine_ = -1;
}

void CodeEditor::paste() {
    const QString clip = QGuiApplication::clipboard()->text();
    const bool indented = clip.startsWith(QLatin1Char(' ')) || clip.startsWith(QLatin1Char('\t'));
    if (!indented || !onAutoIndentOnly()) return QsciScintilla::paste();
    beginUndoAction();
    dropAutoIndent();
    QsciScintilla::paste();
    endUndoAction();
}

// `end` typed at a line's start moves to its `begin`'s level (and back, should the word go on
// to be `ending`); a label typed on an indented assembly line moves to column 0.
void CodeEditor::reindentTypedLine() {
    int line = 0, index = 0;
    getCursorPosition(&line, &index);
    const QString typed = text(line).left(index);
    const QString word = typed.trimmed();
    const QString lower = word.toLower();
    const bool oneWord = !word.isEmpty() && std::all_of(word.begin(), word.end(), [](QChar c) {
        return c.isLetterOrNumber() || c == QLatin1Char('_');
    });
    const bool wentOn = (lower.startsWith(QLatin1String("end")) && lower.size() > 3) ||
                        (lower.startsWith(QLatin1String("begin")) && lower.size() > 5);
    if (electricLine_ == line && oneWord && wentOn) {
        // The word went on past the closing one: the line goes back where it was.
        setIndentation(line, electricFrom_);
        electricLine_ = -1;
        return;
    }
    const bool candidate = isPl0()
                               ? lower == QLatin1String("end") || lower == QLatin1String("begin")
                               : word.endsWith(QLatin1Char(':'));
    if (!candidate) return;
    const std::optional<int> to = indent::electricIndent(linesBefore(line), typed, isPl0());
    if (!to || *to == indent::indentOf(typed)) return;
    electricLine_ = line;
    electricFrom_ = indent::indentOf(typed);
    setIndentation(line, *to);
}

void CodeEditor::contextMenuEvent(QContextMenuEvent* event) {
    int margins = 0;
    for (int m = NumbersMargin; m <= ProblemsMargin; ++m)
        margins += marginWidth(m);
    if (event->reason() != QContextMenuEvent::Mouse || event->pos().x() >= margins) {
        QsciScintilla::contextMenuEvent(event);
        return;
    }
    event->accept();
    // The viewport's coordinates, as Scintilla's own handler reads them.
    const long position = SendScintilla(SCI_POSITIONFROMPOINT, static_cast<unsigned long>(margins),
                                        static_cast<long>(event->pos().y()));
    const int line = static_cast<int>(SendScintilla(SCI_LINEFROMPOSITION, position));
    editConditionAt(line + 1);
}

void CodeEditor::setFilePath(const QString& path) {
    filePath_ = path;
}

void CodeEditor::setPl0(bool pl0) {
    pl0Language_ = pl0;
    useLexerForLanguage();
}

QString CodeEditor::languageSuffix() const {
    return isPl0() ? QStringLiteral(".pl0") : QStringLiteral(".asm");
}

// Swapping lexers drops Scintilla's styles, so the theme is applied again.
void CodeEditor::useLexerForLanguage() {
    QsciLexer* wanted = isPl0() ? static_cast<QsciLexer*>(pl0Lexer_) : lexer_;
    if (lexer() == wanted) return;
    // Tab and Backspace move by the language's indent unit (0: the tab width, 8).
    setIndentationWidth(isPl0() ? indent::kPl0Unit : 0);
    setLexer(wanted);
    setTheme(theme_);
    assembleTimer_.start();
}

QString CodeEditor::displayName() const {
    return filePath_.isEmpty() ? untitledName_ : QFileInfo(filePath_).fileName();
}

void CodeEditor::setTheme(Theme theme) {
    theme_ = theme;
    const ThemeColors& c = themeColors(theme);
    lexer_->setTheme(theme);
    pl0Lexer_->setTheme(theme);
    setPaper(c.paper);
    setColor(c.text);
    setCaretForegroundColor(c.text);
    setCaretLineBackgroundColor(c.caretLine);
    setMarginsBackgroundColor(c.margin);
    setMarginsForegroundColor(c.marginText);
    setMarginsFont(monospaceFont(9));
    setSelectionBackgroundColor(theme == Theme::Dark ? QColor(0x26, 0x4f, 0x78)
                                                     : QColor(0xad, 0xd6, 0xff));
    setSelectionForegroundColor(c.text);
    setMarkerBackgroundColor(c.breakpoint, BreakpointMarker);
    setMarkerForegroundColor(c.breakpoint.darker(130), BreakpointMarker);
    setMarkerBackgroundColor(QColor(0xf0, 0x8c, 0x00), ConditionalBreakpointMarker);
    setMarkerForegroundColor(QColor(0xa0, 0x50, 0x00), ConditionalBreakpointMarker);
    setMarkerBackgroundColor(c.margin, DisabledBreakpointMarker); // hollow: the margin shows
    setMarkerForegroundColor(c.marginText, DisabledBreakpointMarker);
    setMarkerBackgroundColor(QColor(0xf0, 0xc0, 0x20), ExecutionArrowMarker);
    setMarkerForegroundColor(QColor(0x80, 0x60, 0x00), ExecutionArrowMarker);
    setMarkerBackgroundColor(c.currentLine, ExecutionLineMarker);
    setMarkerBackgroundColor(theme == Theme::Dark ? QColor(0x5a, 0x1e, 0x1e)
                                                  : QColor(0xff, 0xd6, 0xd6),
                             FaultLineMarker);
    markerDefine(markerImage(c.error, QLatin1Char('x'), false), ErrorMarker);
    markerDefine(markerImage(c.warning, QLatin1Char('!'), true), WarningMarker);
    markerDefine(markerImage(c.warning, QLatin1Char('!'), true), RuntimeWarningMarker);
    setIndicatorForegroundColor(c.error, ErrorIndicator);
    setIndicatorForegroundColor(c.warning, WarningIndicator);
    definePl0StringIndicator(*this, StringIndicator, c.string);
    SendScintilla(SCI_STYLESETFORE, kFaultAnnotationStyle, c.error);
    SendScintilla(SCI_STYLESETBACK, kFaultAnnotationStyle,
                  theme == Theme::Dark ? QColor(0x3a, 0x1a, 0x1a) : QColor(0xff, 0xee, 0xee));
    SendScintilla(SCI_STYLESETFORE, kWarningAnnotationStyle, c.warning);
    SendScintilla(SCI_STYLESETBACK, kWarningAnnotationStyle,
                  theme == Theme::Dark ? QColor(0x3a, 0x32, 0x14) : QColor(0xff, 0xf6, 0xd6));
    recolor();
}

void CodeEditor::assembleNow() {
    assembleTimer_.stop();
    runAssembler();
}

void CodeEditor::runAssembler() {
    // Includes are found beside the file (a new buffer has no folder: only the library's).
    vm::AssembleOptions options =
        filePath_.isEmpty() ? vm::AssembleOptions{} : vm::fileOptions(filePath_.toStdString());
    if (filePath_.isEmpty()) options.resolver = vm::diskIncludes({vm::shippedLibraryDir()});
    // The tab's language chooses the compiler, not the file's name.
    if (filePath_.isEmpty() && isPl0()) options.fileName = "untitled.pl0";
    if (isPl0()) {
        const std::string source = text().toStdString();
        pl0_ = std::make_shared<const pl0::Pl0Program>(pl0::build(source, options));
        program_ = pl0_->program;
        markPl0Strings(*this, StringIndicator, source);
    } else {
        pl0_.reset();
        clearPl0Strings(*this, StringIndicator);
        program_ = pl0::assembleProgram(text().toStdString(), options);
        // The scenario's rocket is the IDE's to know: its thrust check joins the assembler's.
        for (vm::Diagnostic& d : thrustLimitWarnings(program_, thrustLimit_N_))
            program_.diagnostics.push_back(std::move(d));
    }
    applyDiagnostics();
    emit assembled();
}

int CodeEditor::positionAt(int line, int column) const {
    const int lineIndex = std::max(0, line - 1);
    const long start = SendScintilla(SCI_POSITIONFROMLINE, lineIndex);
    if (start < 0) return static_cast<int>(SendScintilla(SCI_GETLENGTH));
    const long end = SendScintilla(SCI_GETLINEENDPOSITION, lineIndex);
    return static_cast<int>(std::clamp<long>(start + std::max(0, column - 1), start, end));
}

void CodeEditor::applyDiagnostics() {
    const long length = SendScintilla(SCI_GETLENGTH);
    for (int indicator : {ErrorIndicator, WarningIndicator}) {
        SendScintilla(SCI_SETINDICATORCURRENT, indicator);
        SendScintilla(SCI_INDICATORCLEARRANGE, 0, length);
    }
    markerDeleteAll(ErrorMarker);
    markerDeleteAll(WarningMarker);
    for (const vm::Diagnostic& d : program_.diagnostics) {
        const bool error = d.severity == vm::Diagnostic::Severity::Error;
        // A problem in an included file is marked on the include that brought it in.
        const int own = d.file.empty() ? d.line : includeLineOf(d.file);
        const int line = std::clamp(own, 1, std::max(1, lines()));
        int from = positionAt(line, d.file.empty() ? d.column : 1);
        int to = d.file.empty() && d.endColumn > d.column ? positionAt(line, d.endColumn) : from;
        if (to <= from) {
            // No range given (or at the line's end): underline the whole statement instead.
            from = positionAt(line, 1);
            to = static_cast<int>(SendScintilla(SCI_GETLINEENDPOSITION, line - 1));
            if (to <= from) to = std::min<int>(from + 1, static_cast<int>(length));
        }
        SendScintilla(SCI_SETINDICATORCURRENT, error ? ErrorIndicator : WarningIndicator);
        SendScintilla(SCI_INDICATORFILLRANGE, from, to - from);
        const unsigned onLine = markersAtLine(line - 1);
        if (error) {
            markerDelete(line - 1, WarningMarker);
            if (!(onLine & (1u << ErrorMarker))) markerAdd(line - 1, ErrorMarker);
        } else if (!(onLine & ((1u << ErrorMarker) | (1u << WarningMarker)))) {
            markerAdd(line - 1, WarningMarker);
        }
    }
}

int CodeEditor::includeLineOf(const std::string& path) const {
    std::optional<int> file = program_.fileIndexOf(path);
    // Up the chain of includes (at most kMaxIncludeDepth) to the one in this file.
    for (int hops = 0; file && *file != 0 && hops <= vm::kMaxIncludeDepth; ++hops) {
        const auto it = std::find_if(program_.inclusions.begin(), program_.inclusions.end(),
                                     [&](const vm::Inclusion& i) { return i.included == *file; });
        if (it == program_.inclusions.end()) return 1;
        if (it->file == 0) return it->line;
        file = it->file;
    }
    return 1;
}

void CodeEditor::toggleBreakpoint(int line) {
    setBreakpoint(line, !hasBreakpoint(line) && !hasDisabledBreakpoint(line));
}

void CodeEditor::setBreakpoint(int line, bool enabled) {
    if (line < 1 || line > lines()) return;
    if (enabled && hasDisabledBreakpoint(line)) return setBreakpointEnabled(line, true);
    if (hasBreakpoint(line) == enabled && !hasDisabledBreakpoint(line)) return;
    if (enabled) {
        markerAdd(line - 1, BreakpointMarker);
    } else {
        markerDelete(line - 1, BreakpointMarker);
        markerDelete(line - 1, ConditionalBreakpointMarker);
        markerDelete(line - 1, DisabledBreakpointMarker);
        for (auto it = conditions_.begin(); it != conditions_.end();)
            it = markerLine(it.key()) < 0 ? conditions_.erase(it) : std::next(it);
    }
    emit breakpointsChanged();
}

bool CodeEditor::hasBreakpoint(int line) const {
    return line >= 1 && (markersAtLine(line - 1) & kBreakpointMask);
}

QList<int> CodeEditor::breakpointLines() const {
    // Markers move with the text as lines are inserted and deleted, so they are the truth.
    QList<int> result;
    for (int l = markerFindNext(0, kBreakpointMask); l >= 0;
         l = markerFindNext(l + 1, kBreakpointMask))
        result << l + 1;
    return result;
}

void CodeEditor::clearBreakpoints() {
    if (breakpointLines().isEmpty() && disabledBreakpointLines().isEmpty()) return;
    markerDeleteAll(BreakpointMarker);
    markerDeleteAll(ConditionalBreakpointMarker);
    markerDeleteAll(DisabledBreakpointMarker);
    conditions_.clear();
    emit breakpointsChanged();
}

void CodeEditor::placeBreakpoint(int line, bool enabled, const QString& condition) {
    for (int marker : {BreakpointMarker, ConditionalBreakpointMarker, DisabledBreakpointMarker})
        markerDelete(line - 1, marker);
    for (auto it = conditions_.begin(); it != conditions_.end();)
        it = markerLine(it.key()) < 0 ? conditions_.erase(it) : std::next(it);
    const QString text = condition.trimmed();
    if (!enabled)
        conditions_.insert(markerAdd(line - 1, DisabledBreakpointMarker), text);
    else if (text.isEmpty())
        markerAdd(line - 1, BreakpointMarker);
    else
        conditions_.insert(markerAdd(line - 1, ConditionalBreakpointMarker), text);
    emit breakpointsChanged();
}

void CodeEditor::setBreakpointCondition(int line, const QString& condition) {
    if (line < 1 || line > lines()) return;
    placeBreakpoint(line, !hasDisabledBreakpoint(line), condition);
}

void CodeEditor::setBreakpointEnabled(int line, bool enabled) {
    if (line < 1 || line > lines()) return;
    if (!hasBreakpoint(line) && !hasDisabledBreakpoint(line)) return;
    if (enabled == hasBreakpoint(line)) return;
    placeBreakpoint(line, enabled, breakpointCondition(line));
}

bool CodeEditor::hasDisabledBreakpoint(int line) const {
    return line >= 1 && (markersAtLine(line - 1) & (1u << DisabledBreakpointMarker));
}

QList<int> CodeEditor::disabledBreakpointLines() const {
    QList<int> result;
    const unsigned mask = 1u << DisabledBreakpointMarker;
    for (int l = markerFindNext(0, mask); l >= 0; l = markerFindNext(l + 1, mask))
        result << l + 1;
    return result;
}

QString CodeEditor::breakpointCondition(int line) const {
    for (auto it = conditions_.constBegin(); it != conditions_.constEnd(); ++it)
        if (markerLine(it.key()) == line - 1) return it.value();
    return {};
}

void CodeEditor::editConditionAt(int line) {
    // A condition that does not parse comes back in the dialog with the error above it, so
    // the user fixes it instead of typing it again.
    QString text = breakpointCondition(line);
    QString error;
    for (;;) {
        QInputDialog dialog(this);
        dialog.setObjectName(QStringLiteral("breakpointConditionDialog"));
        dialog.setWindowTitle(tr("Breakpoint condition"));
        const QString ask =
            tr("Stop at line %1 only when (e.g. altitude > 100 && f3 == 0, r3 == 0; empty: "
               "always):")
                .arg(line);
        dialog.setLabelText(error.isEmpty() ? ask : tr("Error: %1\n\n%2").arg(error, ask));
        dialog.setTextValue(text);
        if (dialog.exec() != QDialog::Accepted) return;
        text = dialog.textValue();
        if (text.trimmed().isEmpty() || parseBreakpointCondition(text, &error, &program_)) break;
    }
    setBreakpointCondition(line, text);
}

void CodeEditor::setExecutionLine(int line) {
    if (line == executionLine_) return;
    markerDeleteAll(ExecutionArrowMarker);
    markerDeleteAll(ExecutionLineMarker);
    executionLine_ = line >= 1 && line <= lines() ? line : 0;
    if (executionLine_) {
        markerAdd(executionLine_ - 1, ExecutionArrowMarker);
        markerAdd(executionLine_ - 1, ExecutionLineMarker);
        ensureLineVisible(executionLine_ - 1);
    }
}

void CodeEditor::setFaultLine(int line, const QString& message) {
    markerDeleteAll(FaultLineMarker);
    faultLine_ = line >= 1 && line <= lines() ? line : 0;
    faultMessage_ = faultLine_ ? message : QString();
    annotateLines();
    if (!faultLine_) return;
    markerAdd(faultLine_ - 1, FaultLineMarker);
    ensureLineVisible(faultLine_ - 1);
}

void CodeEditor::addRuntimeWarning(int line, const QString& message) {
    if (line < 1 || line > lines() || runtimeWarnings_.contains(line)) return;
    runtimeWarnings_.insert(line, message);
    markerAdd(line - 1, RuntimeWarningMarker);
    annotateLines();
}

void CodeEditor::clearRuntimeWarnings() {
    if (runtimeWarnings_.isEmpty()) return;
    runtimeWarnings_.clear();
    markerDeleteAll(RuntimeWarningMarker);
    annotateLines();
}

void CodeEditor::annotateLines() {
    clearAnnotations();
    for (auto it = runtimeWarnings_.begin(); it != runtimeWarnings_.end(); ++it)
        if (it.key() != faultLine_) annotate(it.key() - 1, it.value(), kWarningAnnotationStyle);
    if (faultLine_) annotate(faultLine_ - 1, faultMessage_, kFaultAnnotationStyle);
}

void CodeEditor::setThrustLimit_N(double limit) {
    if (limit == thrustLimit_N_) return;
    thrustLimit_N_ = limit;
    assembleNow();
}

void CodeEditor::onMarginClicked(int, int line, Qt::KeyboardModifiers) {
    toggleBreakpoint(line + 1);
}

QString CodeEditor::hoverTextAt(int position) const {
    if (position < 0) return {};
    const int line0 = static_cast<int>(SendScintilla(SCI_LINEFROMPOSITION, position));
    const int lineStart = static_cast<int>(SendScintilla(SCI_POSITIONFROMLINE, line0));
    const int lineEnd = static_cast<int>(SendScintilla(SCI_GETLINEENDPOSITION, line0));
    const QByteArray lineText = bytes(lineStart, lineEnd).chopped(1); // bytes() adds a NUL
    const QString help =
        hoverText(program_, lineText, line0 + 1, position - lineStart + 1, isPl0());
    const QString warned = runtimeWarning(line0 + 1);
    if (warned.isEmpty()) return help;
    return help.isEmpty() ? warned : warned + QStringLiteral("\n\n") + help;
}

void CodeEditor::onDwellStart(int position, int x, int y) {
    const QString text = hoverTextAt(position);
    if (text.isEmpty()) return;
    QToolTip::showText(viewport()->mapToGlobal(QPoint(x, y)), text, viewport());
}

QStringList CodeEditor::allNames() const {
    return isPl0() ? pl0Names(text().toStdString()) : assemblyNames(program_);
}

bool CodeEditor::isCompleteWord(const QString& word) const {
    return ofs::ide::isCompleteWord(allNames(), word);
}

QStringList CodeEditor::completionsFor(const QString& prefix) const {
    return completions(allNames(), prefix);
}

QString CodeEditor::wordAtCursor() const {
    int line = 0, index = 0;
    getCursorPosition(&line, &index);
    const QString text = this->text(line);
    const auto isWordChar = [](QChar c) {
        return c.isLetterOrNumber() || c == QLatin1Char('_') || c == QLatin1Char('.');
    };
    int from = std::min<int>(index, static_cast<int>(text.size()));
    int to = from;
    while (from > 0 && isWordChar(text[from - 1]))
        --from;
    while (to < text.size() && isWordChar(text[to]))
        ++to;
    return text.mid(from, to - from);
}

void CodeEditor::toggleComment() {
    int fromLine = 0, fromIndex = 0, toLine = 0, toIndex = 0;
    if (hasSelectedText()) {
        getSelection(&fromLine, &fromIndex, &toLine, &toIndex);
        if (toIndex == 0 && toLine > fromLine) --toLine; // a selection up to the next line's start
    } else {
        getCursorPosition(&fromLine, &fromIndex);
        toLine = fromLine;
    }
    const auto commented = [this](int l) { return text(l).trimmed().startsWith(QLatin1Char(';')); };
    const auto blank = [this](int l) { return text(l).trimmed().isEmpty(); };
    bool all = true;
    for (int l = fromLine; l <= toLine; ++l)
        all &= blank(l) || commented(l);
    beginUndoAction();
    for (int l = fromLine; l <= toLine; ++l) {
        if (blank(l)) continue;
        if (!all) {
            insertAt(QStringLiteral("; "), l, 0);
            continue;
        }
        const QString t = text(l);
        const int at = static_cast<int>(t.indexOf(QLatin1Char(';')));
        const int length = at + 1 < t.size() && t[at + 1] == QLatin1Char(' ') ? 2 : 1;
        setSelection(l, at, l, at + length);
        removeSelectedText();
    }
    endUndoAction();
    if (fromLine != toLine) setSelection(fromLine, 0, toLine + 1, 0);
}

QString CodeEditor::wordBeforeCursor() const {
    const long pos = SendScintilla(SCI_GETCURRENTPOS);
    const long lineStart =
        SendScintilla(SCI_POSITIONFROMLINE, SendScintilla(SCI_LINEFROMPOSITION, pos));
    return completionPrefix(bytes(static_cast<int>(lineStart), static_cast<int>(pos)).chopped(1),
                            isPl0());
}

void CodeEditor::showCompletions() {
    const QString prefix = wordBeforeCursor();
    const QStringList list = completionsFor(prefix);
    if (list.isEmpty()) return;
    // Scintilla places the list on the screen under the caret and reads that screen without
    // asking whether there is one: with the caret beyond every screen (a window partly off
    // them) there is none, and no list.
    const long pos = SendScintilla(SCI_GETCURRENTPOS);
    const QPoint caret(static_cast<int>(SendScintilla(SCI_POINTXFROMPOSITION, 0, pos)),
                       static_cast<int>(SendScintilla(SCI_POINTYFROMPOSITION, 0, pos)));
    if (!QGuiApplication::screenAt(viewport()->mapToGlobal(caret))) return;
    const QByteArray joined = list.join(QLatin1Char(' ')).toLatin1();
    SendScintilla(SCI_AUTOCSHOW, static_cast<unsigned long>(prefix.size()), joined.constData());
}

void CodeEditor::onCharAdded(int ch) {
    if (ch != '\n' && ch != '\r') reindentTypedLine();
    const bool wordChar = std::isalnum(ch) || ch == '_' || (ch == '.' && !isPl0());
    if (!wordChar) return;
    const QString word = wordBeforeCursor();
    // A whole word (f1, fcmp) gets no list, even where longer ones start with it (f10…f15):
    // the next Enter must end the line.
    if (isCompleteWord(word)) {
        if (isListActive()) cancelList();
        return;
    }
    if (isListActive()) {
        if (completionsFor(word).isEmpty()) cancelList();
        return;
    }
    // Two characters before offering anything, so typing is not interrupted on every key.
    if (word.size() >= 2) showCompletions();
}

} // namespace ofs::ide
