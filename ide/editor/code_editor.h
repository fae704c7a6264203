// SPDX-License-Identifier: GPL-3.0-or-later
// One assembly source file in a QScintilla editor: highlighting, live assembly with squiggles and
// margin markers, hover help, completion, breakpoints and the debugger's current-line marks.
//
// The editor owns the latest assembly of its own text (program()); the debugger reads line <->
// address mappings from it. It does not run anything itself.
#pragma once

#include "ide/theme.h"
#include "vm/program.h"

#include <Qsci/qsciscintilla.h>

#include <QHash>
#include <QMap>
#include <QTimer>

#include <memory>

namespace ofs::pl0 {
struct Pl0Program;
}

namespace ofs::ide {

class AsmLexer;
class Pl0Lexer;

class CodeEditor : public QsciScintilla {
    Q_OBJECT
public:
    enum MarginIndex { NumbersMargin = 0, MarkersMargin = 1, ProblemsMargin = 2 };
    enum MarkerId {
        BreakpointMarker = 0,
        ExecutionArrowMarker = 1,
        ExecutionLineMarker = 2, // line tint
        ErrorMarker = 3,
        WarningMarker = 4,
        FaultLineMarker = 5, // line tint
        ConditionalBreakpointMarker = 6,
        DisabledBreakpointMarker = 7, // hollow: kept, with its condition, but not stopping
        RuntimeWarningMarker = 10,    // the flight warned here (a clamped command)
    };
    enum IndicatorId { ErrorIndicator = 8, WarningIndicator = 9, StringIndicator = 10 };
    static constexpr int kAssembleDelayMs = 300; // long enough not to flicker while typing

    explicit CodeEditor(QWidget* parent = nullptr);

    QString filePath() const { return filePath_; }
    // Where the text is saved; the language stays what it is (setPl0), whatever the name.
    void setFilePath(const QString& path);
    // The file's name, or the untitled name given by whoever created the editor.
    QString displayName() const;
    void setUntitledName(const QString& name) { untitledName_ = name; }
    // Flight PL/0 rather than assembly: set when the tab is made (a .pl0 file opened, a new
    // PL/0 program) and kept through Save As under any name.
    bool isPl0() const { return pl0Language_; }
    void setPl0(bool pl0);
    // The extension a file of this tab's language has: ".pl0" or ".asm".
    QString languageSuffix() const;

    void setTheme(Theme theme);
    AsmLexer* asmLexer() const { return lexer_; }

    // The latest assembly of the text. After an edit it is up to kAssembleDelayMs old;
    // assembleNow() brings it up to date at once.
    const vm::Program& program() const { return program_; }
    // A Flight PL/0 tab's compiled program (its generated assembly and debug info), the same
    // build as program(); nullptr for assembly.
    std::shared_ptr<const pl0::Pl0Program> pl0Program() const { return pl0_; }
    void assembleNow();
    bool assemblyPending() const { return assembleTimer_.isActive(); }

    // Breakpoints and debugger marks use 1-based line numbers, as the assembler does.
    void toggleBreakpoint(int line);
    void setBreakpoint(int line, bool enabled);
    bool hasBreakpoint(int line) const;
    QList<int> breakpointLines() const;
    void clearBreakpoints();
    // A condition ("altitude > 100"; see breakpoint_condition.h) on the breakpoint at `line`,
    // which is set if it was not. An empty condition makes it unconditional.
    void setBreakpointCondition(int line, const QString& condition);
    QString breakpointCondition(int line) const;
    // A disabled breakpoint keeps its line and condition but does not stop (a hollow marker);
    // breakpointLines() lists only the enabled ones, which are what the debugger uses.
    void setBreakpointEnabled(int line, bool enabled);
    bool hasDisabledBreakpoint(int line) const;
    QList<int> disabledBreakpointLines() const;

    void setExecutionLine(int line); // 0 removes the arrow and the tint
    int executionLine() const { return executionLine_; }
    void setFaultLine(int line, const QString& message); // 0 removes the mark
    int faultLine() const { return faultLine_; }
    // A warning the flight gave about `line` (a thrust command it clamped): a warning marker
    // and an annotation under the line, and the hover's first words, until cleared. A line
    // keeps its first message.
    void addRuntimeWarning(int line, const QString& message);
    void clearRuntimeWarnings();
    QString runtimeWarning(int line) const { return runtimeWarnings_.value(line); }
    QList<int> runtimeWarningLines() const { return runtimeWarnings_.keys(); }

    // The scenario's rocket's greatest thrust, N: a constant thrust above it that reaches a
    // `cmd` earns a warning (engine/flight/thrust_check.h) among the assembly's. 0: no check.
    void setThrustLimit_N(double limit);
    double thrustLimit_N() const { return thrustLimit_N_; }

    // What a hover at `position` (a byte offset) shows; empty when there is nothing to say.
    QString hoverTextAt(int position) const;
    // Mnemonics, registers, directives, predefined names and the program's own symbols that
    // start with `prefix` (case-insensitive), sorted.
    QStringList completionsFor(const QString& prefix) const;
    // Show the completion list for the word before the cursor (Ctrl+Space).
    void showCompletions();
    // A whole name as it stands (a mnemonic, a register, a directive, a predefined name or one
    // of the program's symbols, any case): completion never replaces it.
    bool isCompleteWord(const QString& word) const;
    // The word under the cursor (a mnemonic, a TM_/CMD_ name, a label), for context help.
    QString wordAtCursor() const;

    // Edit ▸ Toggle Comment: a `;` at the start of each line of the selection (or the cursor's
    // line) when any lacks one, else each line's first `;` (and one space after it) removed.
    void toggleComment();

    // Byte position of a 1-based line and column, clamped to the line.
    int positionAt(int line, int column) const;

    // Pasted text that starts with its own indentation replaces a new line's automatic one.
    void paste() override;

signals:
    void assembled(); // program() has changed
    void breakpointsChanged();

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    // The line of the include in this file that (maybe through others) reads `path`.
    int includeLineOf(const std::string& path) const;
    void dropDestructiveKeys();
    // Scintilla's bindings for keys the window's menus use (Ctrl+/ moves by word part).
    void freeMenuKeys();
    QStringList allNames() const;
    void runAssembler();
    void applyDiagnostics();
    void onMarginClicked(int margin, int line, Qt::KeyboardModifiers modifiers);
    void editConditionAt(int line);
    // Replaces whatever breakpoint marker `line` has with the one for `enabled` and `condition`.
    void placeBreakpoint(int line, bool enabled, const QString& condition);
    static constexpr unsigned kBreakpointMask =
        (1u << BreakpointMarker) | (1u << ConditionalBreakpointMarker);
    void onCharAdded(int ch);
    // Indentation as it is typed (auto_indent.h): Return keeps or opens the indent, leading
    // whitespace typed or pasted on a line that holds only its automatic indent replaces it,
    // a block's closing word moves to its level.
    void newLine(QKeyEvent* event);
    bool onAutoIndentOnly() const;
    void dropAutoIndent();
    void reindentTypedLine();
    QStringList linesBefore(int line) const;
    static constexpr int kIndentContextLines = 1000;
    void onDwellStart(int position, int x, int y);
    QString wordBeforeCursor() const;

    void useLexerForLanguage();
    AsmLexer* lexer_ = nullptr;
    Pl0Lexer* pl0Lexer_ = nullptr;
    bool pl0Language_ = false;
    Theme theme_ = Theme::Light;
    QString filePath_;
    QString untitledName_;
    QTimer assembleTimer_;
    vm::Program program_;
    std::shared_ptr<const pl0::Pl0Program> pl0_;
    int executionLine_ = 0;
    int faultLine_ = 0;
    int autoIndentLine_ = -1; // 0-based: the line Return indented, while it holds only that
    QString autoIndentText_;
    int electricLine_ = -1; // the line a closing word moved, and the indent it had before
    int electricFrom_ = 0;
    QString faultMessage_;
    QMap<int, QString> runtimeWarnings_; // by line
    double thrustLimit_N_ = 0;
    void annotateLines();            // the fault's and the runtime warnings' annotations
    QHash<int, QString> conditions_; // by conditional-breakpoint marker handle
};

} // namespace ofs::ide
