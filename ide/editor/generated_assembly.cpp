// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/generated_assembly.h"

#include "ide/editor/asm_lexer.h"
#include "ide/editor/code_editor.h"
#include "pl0/compiler.h"

#include <QFontMetrics>

#include <algorithm>

namespace ofs::ide {

GeneratedAssemblyView::GeneratedAssemblyView(QWidget* parent)
    : QsciScintilla(parent), lexer_(new AsmLexer(this)) {
    setObjectName(QStringLiteral("generatedAssemblyView"));
    setLexer(lexer_);
    setUtf8(true);
    setReadOnly(true);
    setCaretLineVisible(false);
    setMarginType(0, NumberMargin);
    setMarginWidth(0, QStringLiteral("0000"));
    setMarginType(1, SymbolMargin);
    setMarginWidth(1, 14);
    setMarginMarkerMask(1, 1 << ExecutionArrowMarker);
    setMarginMarkerMask(0, 0);
    markerDefine(RightArrow, ExecutionArrowMarker);
    markerDefine(Background, ExecutionLineMarker);
    markerDefine(Background, SourceLineMarker);
    SendScintilla(SCI_SETSCROLLWIDTH, 1);
    SendScintilla(SCI_SETSCROLLWIDTHTRACKING, 1);
    // Wide enough for an instruction and its operands (the window gives it more where the 3D
    // view can spare it: ide/window_docks.cpp).
    setMinimumWidth(QFontMetrics(monospaceFont()).horizontalAdvance(QString(24, u'0')));
    setTheme(Theme::Light);
    setText(textFor(nullptr));
}

QString GeneratedAssemblyView::textFor(const pl0::Pl0Program* program) {
    if (!program)
        return tr("; The assembly a Flight PL/0 tab (.pl0) compiles to shows here.\n"
                  "; File > New Flight PL/0 Program (Ctrl+Shift+N) makes one.\n");
    if (program->compiled.assembly.empty())
        return tr("; The program has errors (see Problems): its assembly shows once they are "
                  "fixed.\n");
    return QString::fromStdString(program->compiled.assembly);
}

void GeneratedAssemblyView::setTheme(Theme theme) {
    theme_ = theme;
    const ThemeColors& c = themeColors(theme);
    lexer_->setTheme(theme);
    setPaper(c.paper);
    setColor(c.text);
    setMarginsBackgroundColor(c.margin);
    setMarginsForegroundColor(c.marginText);
    setMarginsFont(monospaceFont(9));
    setMarkerBackgroundColor(QColor(0xf0, 0xc0, 0x20), ExecutionArrowMarker);
    setMarkerForegroundColor(QColor(0x80, 0x60, 0x00), ExecutionArrowMarker);
    setMarkerBackgroundColor(c.currentLine, ExecutionLineMarker);
    setMarkerBackgroundColor(c.caretLine, SourceLineMarker);
    recolor();
}

void GeneratedAssemblyView::setProgram(std::shared_ptr<const pl0::Pl0Program> program) {
    if (program == program_) return;
    const QString before = text();
    program_ = std::move(program);
    const QString now = textFor(program_.get());
    if (now != before) {
        // Where the reader was stays in view when the program is rebuilt after an edit.
        const int first = firstVisibleLine();
        setReadOnly(false);
        setText(now);
        setReadOnly(true);
        setFirstVisibleLine(first);
    }
    executionLine_ = 0;
    markerDeleteAll(ExecutionArrowMarker);
    markerDeleteAll(ExecutionLineMarker);
    const int line = sourceLine_;
    sourceLine_ = -1;
    setSourceLine(line);
}

void GeneratedAssemblyView::setExecutionAddress(std::optional<std::uint32_t> address) {
    int line = 0;
    if (program_ && address)
        for (const vm::SourceSpan& s : program_->assemblySpans)
            if (s.file == 0 && s.isCode && *address >= s.address && *address < s.address + s.size) {
                line = s.line;
                break;
            }
    if (line == executionLine_) return;
    markerDeleteAll(ExecutionArrowMarker);
    markerDeleteAll(ExecutionLineMarker);
    executionLine_ = line;
    if (!line) return;
    markerAdd(line - 1, ExecutionArrowMarker);
    markerAdd(line - 1, ExecutionLineMarker);
    keepInView(line - 1);
}

void GeneratedAssemblyView::keepInView(int line) {
    // A third of the way down when it must scroll, so what led to it shows above.
    const int first = firstVisibleLine();
    const int shown = std::max(1, static_cast<int>(SendScintilla(SCI_LINESONSCREEN)));
    if (line >= first && line < first + shown) return;
    setFirstVisibleLine(std::max(0, line - shown / 3));
}

void GeneratedAssemblyView::setSourceLine(int line) {
    if (line == sourceLine_) return;
    sourceLine_ = line;
    markerDeleteAll(SourceLineMarker);
    if (!program_ || line <= 0) return;
    const std::vector<int>& map = program_->compiled.sourceLineOfAsmLine;
    int first = -1;
    for (std::size_t i = 0; i < map.size(); ++i)
        if (map[i] == line) {
            markerAdd(static_cast<int>(i), SourceLineMarker);
            if (first < 0) first = static_cast<int>(i);
        }
    if (first >= 0 && !executionLine_) keepInView(first);
}

QList<int> GeneratedAssemblyView::sourceLineHighlights() const {
    QList<int> lines;
    const unsigned mask = 1u << SourceLineMarker;
    for (int l = markerFindNext(0, mask); l >= 0; l = markerFindNext(l + 1, mask))
        lines << l + 1;
    return lines;
}

GeneratedAssemblyDock::GeneratedAssemblyDock(QWidget* parent)
    : QDockWidget(tr("Generated Assembly"), parent), view_(new GeneratedAssemblyView(this)) {
    setObjectName(QStringLiteral("generatedAssemblyDock"));
    setWidget(view_);
}

void GeneratedAssemblyDock::setEditor(CodeEditor* editor) {
    if (editor == editor_) return;
    disconnect(assembled_);
    disconnect(cursor_);
    editor_ = editor;
    if (editor) {
        assembled_ = connect(editor, &CodeEditor::assembled, this, [this] { refresh(); });
        cursor_ = connect(editor, &QsciScintilla::cursorPositionChanged, this,
                          [this](int line, int) { view_->setSourceLine(line + 1); });
        int line = 0, index = 0;
        editor->getCursorPosition(&line, &index);
        view_->setSourceLine(line + 1);
    }
    refresh();
}

void GeneratedAssemblyDock::setExecution(CodeEditor* debugged,
                                         std::shared_ptr<const pl0::Pl0Program> program,
                                         std::optional<std::uint32_t> pc) {
    debugged_ = debugged;
    debuggedProgram_ = std::move(program);
    pc_ = pc;
    refresh();
}

void GeneratedAssemblyDock::refresh() {
    const bool debugging = editor_ && editor_ == debugged_ && debuggedProgram_;
    view_->setProgram(debugging ? debuggedProgram_ : (editor_ ? editor_->pl0Program() : nullptr));
    view_->setExecutionAddress(debugging ? pc_ : std::nullopt);
}

} // namespace ofs::ide
