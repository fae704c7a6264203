// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/pl0_debug_controls.h"

#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/generated_assembly.h"
#include "ide/panels/variables/variables_dock.h"
#include "ide/panels/variables/variables_model.h"

#include <QAction>
#include <QMainWindow>

namespace ofs::ide {

Pl0DebugControls::Pl0DebugControls(DebugSession* session, EditorTabs* editors, QMainWindow* window)
    : QObject(window), session_(session), editors_(editors),
      variablesDock_(new VariablesDock(session->variables(), window)),
      assemblyDock_(new GeneratedAssemblyDock(window)),
      stepIntoLine_(new QAction(tr("Step &Into Line"), this)),
      stepOutLine_(new QAction(tr("Step Out to Caller's Li&ne"), this)),
      stepBackLine_(new QAction(tr("Step Back &Line"), this)) {
    stepIntoLine_->setObjectName(QStringLiteral("stepIntoLineAction"));
    stepIntoLine_->setShortcut(QKeySequence(Qt::Key_F7));
    stepIntoLine_->setToolTip(
        tr("Run to the next source line, into a call: a Flight PL/0 function's first line (F7)"));
    connect(stepIntoLine_, &QAction::triggered, this,
            [this] { session_->stepIntoLine(editors_->currentEditor()); });
    stepOutLine_->setObjectName(QStringLiteral("stepOutLineAction"));
    stepOutLine_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F8));
    stepOutLine_->setToolTip(tr("Run to the return of this procedure or function and on to the "
                                "caller's next line (Ctrl+Shift+F8)"));
    connect(stepOutLine_, &QAction::triggered, this,
            [this] { session_->stepOutLine(editors_->currentEditor()); });
    stepBackLine_->setObjectName(QStringLiteral("stepBackLineAction"));
    stepBackLine_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F8));
    stepBackLine_->setToolTip(tr("Back to where the previous line began, with the values it had "
                                 "(Shift+F8; time travel)"));
    connect(stepBackLine_, &QAction::triggered, session_, &DebugSession::stepBackLine);

    QAction* toggle = assemblyDock_->toggleViewAction();
    toggle->setObjectName(QStringLiteral("viewGeneratedAssemblyAction"));
    toggle->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    toggle->setToolTip(tr("The assembly the current Flight PL/0 tab compiles to (Ctrl+Shift+A)"));
    connect(editors_, &EditorTabs::currentEditorChanged, assemblyDock_,
            &GeneratedAssemblyDock::setEditor);
    connect(editors_, &EditorTabs::currentEditorChanged, this, &Pl0DebugControls::updateContext);
    assemblyDock_->setEditor(editors_->currentEditor());
    setStepsEnabled(false);
}

QList<QDockWidget*> Pl0DebugControls::docks() const {
    return {variablesDock_, assemblyDock_};
}

void Pl0DebugControls::setSnapshot(const SimSnapshot& s) {
    const bool stopped = s.runState != RunState::Running && s.vmState == vm::MachineState::Ready;
    assemblyDock_->setExecution(session_->editor(), session_->pl0Program(),
                                stopped ? std::optional<std::uint32_t>(s.registers.pc)
                                        : std::nullopt);
    stepBackLine_->setEnabled(s.canTravel && s.runState != RunState::Running);
    updateContext();
    // A PL/0 program's variables are what its student wants to see once it is debugged.
    const bool pl0 = session_->pl0Program() != nullptr;
    // (Unless the user closed the dock.)
    if (pl0 && !wasPl0_ && variablesDock_->toggleViewAction()->isChecked()) variablesDock_->raise();
    wasPl0_ = pl0;
}

void Pl0DebugControls::updateContext() {
    const CodeEditor* current = editors_->currentEditor();
    const CodeEditor* debugged = session_->editor();
    variablesDock_->setContext({debugged ? debugged->displayName() : QString(),
                                current ? current->displayName() : QString(),
                                current && current->isPl0()});
}

void Pl0DebugControls::setStepsEnabled(bool enabled) {
    stepIntoLine_->setEnabled(enabled);
    stepOutLine_->setEnabled(enabled);
}

void Pl0DebugControls::setTheme(Theme theme) {
    session_->variables()->setTheme(theme);
    assemblyDock_->setTheme(theme);
}

} // namespace ofs::ide
