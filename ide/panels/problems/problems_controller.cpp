// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/problems/problems_controller.h"

#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/problems/problems_model.h"

#include <QMainWindow>

namespace ofs::ide {

ProblemsController::ProblemsController(const WindowContext& context)
    : QObject(context.window), context_(context), model_(new ProblemsModel(this)),
      dock_(new ProblemsDock(model_, context.window)) {
    EditorTabs* editors = context_.editors;
    connect(editors, &EditorTabs::currentEditorChanged, this, &ProblemsController::showDiagnostics);
    connect(editors, &EditorTabs::editorAssembled, this, [this, editors](CodeEditor* e) {
        if (e == editors->currentEditor()) showDiagnostics(e);
    });
    connect(dock_, &ProblemsDock::problemActivated, this,
            [this, editors](const QString& file, int line, int column) {
                // A problem in an included file is fixed there: open (or show) that file's tab.
                CodeEditor* e = file.isEmpty() ? editors->currentEditor() : editors->openFile(file);
                if (e) context_.showLine(e, line, column);
            });
    connect(context_.session, &DebugSession::assemblyFailed, this, [this] {
        dock_->show();
        dock_->raise();
    });
}

QList<QDockWidget*> ProblemsController::docks() const {
    return {dock_};
}

void ProblemsController::showDiagnostics(CodeEditor* editor) {
    if (!editor) {
        model_->setDiagnostics({}, {});
        return;
    }
    model_->setDiagnostics(editor->displayName(), editor->program().diagnostics);
}

} // namespace ofs::ide
