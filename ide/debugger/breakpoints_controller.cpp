// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/breakpoints_controller.h"

#include "ide/debugger/breakpoints_dock.h"
#include "ide/debugger/breakpoints_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"

#include <QAction>
#include <QMainWindow>

namespace ofs::ide {

BreakpointsController::BreakpointsController(const WindowContext& context)
    : QObject(context.window), context_(context),
      dock_(new BreakpointsDock(context.session->breakpoints(), context.window)),
      toggleBreakpoint_(new QAction(tr("Toggle &Breakpoint"), this)),
      addWatchpoint_(new QAction(tr("Add &Watchpoint…"), this)),
      addFlightWatchpoint_(new QAction(tr("Add &Flight Watchpoint…"), this)) {
    DebugSession* session = context_.session;
    EditorTabs* editors = context_.editors;
    // The dock lists the margins of every open editor, so it follows them all.
    BreakpointsModel* model = session->breakpoints();
    model->setProgramSource([session, editors]() -> const vm::Program* {
        if (session->program()) return session->program();
        CodeEditor* e = editors->currentEditor();
        return e ? &e->program() : nullptr;
    });
    const auto follow = [editors, model] { model->setEditors(editors->editors()); };
    connect(editors, &EditorTabs::currentEditorChanged, this, follow);
    connect(editors, &EditorTabs::editorBreakpointsChanged, this, follow);
    connect(editors, &EditorTabs::editorAssembled, this, follow);
    connect(dock_, &BreakpointsDock::lineActivated, this,
            [this](CodeEditor* e, int line) { context_.showLine(e, line, 1); });

    toggleBreakpoint_->setShortcut(Qt::Key_F9);
    connect(toggleBreakpoint_, &QAction::triggered, this,
            &BreakpointsController::toggleBreakpointAtCursor);
    connect(addWatchpoint_, &QAction::triggered, this, [this] {
        dock_->show();
        dock_->raise();
        dock_->addWatchpoint();
    });
    connect(addFlightWatchpoint_, &QAction::triggered, this, [this] {
        dock_->show();
        dock_->raise();
        dock_->addFlightWatchpoint();
    });
}

QList<QDockWidget*> BreakpointsController::docks() const {
    return {dock_};
}

void BreakpointsController::toggleBreakpointAtCursor() {
    CodeEditor* e = context_.editors->currentEditor();
    if (!e) return;
    int line = 0, index = 0;
    e->getCursorPosition(&line, &index);
    e->toggleBreakpoint(line + 1);
}

} // namespace ofs::ide
