// SPDX-License-Identifier: GPL-3.0-or-later
// The generated assembly beside a Flight PL/0 program: a read-only view (the assembly
// highlighter) of what the compiler made of the current PL/0 tab, each statement under its PL/0
// line as a comment. While that program is debugged the instruction about to run is marked and
// kept in view; the instructions of the PL/0 line the cursor is on are tinted.
#pragma once

#include "ide/theme.h"

#include <Qsci/qsciscintilla.h>

#include <QDockWidget>
#include <QPointer>

#include <cstdint>
#include <memory>
#include <optional>

namespace ofs::pl0 {
struct Pl0Program;
}

namespace ofs::ide {

class AsmLexer;
class CodeEditor;

class GeneratedAssemblyView : public QsciScintilla {
    Q_OBJECT
public:
    enum MarkerId { ExecutionArrowMarker = 1, ExecutionLineMarker = 2, SourceLineMarker = 3 };

    explicit GeneratedAssemblyView(QWidget* parent = nullptr);
    void setTheme(Theme theme);

    // What it shows; null: nothing (an assembly tab, or none).
    void setProgram(std::shared_ptr<const pl0::Pl0Program> program);
    const pl0::Pl0Program* program() const { return program_.get(); }
    // The instruction at `address` marked (nullopt, or an address outside the program's own
    // code: no mark). 1-based assembly line, 0 for none.
    void setExecutionAddress(std::optional<std::uint32_t> address);
    int executionLine() const { return executionLine_; }
    // The assembly lines of PL/0 line `line` tinted (0: none).
    void setSourceLine(int line);
    QList<int> sourceLineHighlights() const;

private:
    void keepInView(int line); // 0-based
    static QString textFor(const pl0::Pl0Program* program);
    AsmLexer* lexer_;
    std::shared_ptr<const pl0::Pl0Program> program_;
    int executionLine_ = 0;
    int sourceLine_ = 0;
    Theme theme_ = Theme::Light;
};

// The view in a dock (View ▸ Generated Assembly) that follows the current editor tab.
class GeneratedAssemblyDock : public QDockWidget {
    Q_OBJECT
public:
    explicit GeneratedAssemblyDock(QWidget* parent = nullptr);
    GeneratedAssemblyView* view() const { return view_; }
    void setTheme(Theme theme) { view_->setTheme(theme); }

    // The tab shown: its program, or while it is the one being debugged, the one loaded.
    void setEditor(CodeEditor* editor);
    // The debugger's state: `debugged` (its editor and the program it runs) at `pc`; a null
    // editor when nothing runs, `pc` nullopt while running.
    void setExecution(CodeEditor* debugged, std::shared_ptr<const pl0::Pl0Program> program,
                      std::optional<std::uint32_t> pc);

private:
    void refresh();

    GeneratedAssemblyView* view_;
    QPointer<CodeEditor> editor_;
    QPointer<CodeEditor> debugged_;
    std::shared_ptr<const pl0::Pl0Program> debuggedProgram_;
    std::optional<std::uint32_t> pc_;
    QMetaObject::Connection assembled_, cursor_;
};

} // namespace ofs::ide
