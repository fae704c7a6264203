// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/editor_dock.h"

#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/find_bar.h"
#include "ide/editor/way_back_bar.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QEvent>
#include <QInputDialog>
#include <QMainWindow>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace ofs::ide {

namespace {

// The desktop's keys for a standard action, or `fallback` where it has none (a plain X11
// desktop defines no Redo or Find Next of its own).
QList<QKeySequence> keysFor(QKeySequence::StandardKey key, const QKeySequence& fallback) {
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (keys.isEmpty()) keys << fallback;
    return keys;
}

} // namespace

EditorDock::EditorDock(const WindowContext& context)
    : QObject(context.window), window_(context.window), editors_(context.editors),
      findBar_(new FindBar), wayBack_(new WayBackBar),
      dock_(new QDockWidget(tr("Editor"), context.window)) {
    auto* editorArea = new QWidget;
    editorArea->setObjectName(QStringLiteral("editorArea"));
    auto* column = new QVBoxLayout(editorArea);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    column->addWidget(wayBack_);
    column->addWidget(editors_, 1);
    column->addWidget(findBar_);
    connect(editors_, &EditorTabs::currentEditorChanged, findBar_, &FindBar::setEditor);
    connect(editors_, &EditorTabs::currentEditorChanged, wayBack_,
            &WayBackBar::currentEditorChanged);
    connect(wayBack_, &WayBackBar::backRequested, this, [this](CodeEditor* e) { focus(e); });
    dock_->setObjectName(QStringLiteral("editorDock"));
    dock_->setWidget(editorArea);
    // A click on the tabs or the dock's title means the editor: the keys go there next, not
    // to the 3D view that had them (tab bars take no focus of their own).
    editors_->tabBar()->installEventFilter(this);
    dock_->installEventFilter(this);
    createActions();
}

void EditorDock::setTheme(Theme theme) {
    editors_->setTheme(theme);
}

bool EditorDock::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress &&
        (watched == editors_->tabBar() || watched == dock_)) {
        QWidget* focus = QApplication::focusWidget();
        if (CodeEditor* e = editors_->currentEditor(); e && !dock_->isAncestorOf(focus))
            QTimer::singleShot(0, e, [e] { e->setFocus(Qt::MouseFocusReason); });
    }
    return QObject::eventFilter(watched, event);
}

void EditorDock::focus(CodeEditor* editor) {
    if (!editor) return;
    if (editors_->currentWidget() != editor) editors_->setCurrentWidget(editor);
    dock_->raise();
    editor->setFocus();
}

void EditorDock::showLine(CodeEditor* editor, int line, int column) {
    if (!editor) return;
    if (editors_->currentWidget() != editor) editors_->setCurrentWidget(editor);
    editor->setCursorPosition(std::max(0, line - 1), std::max(0, column - 1));
    editor->ensureLineVisible(std::max(0, line - 1));
    focus(editor);
}

void EditorDock::setActionsEnabled(bool enabled) {
    for (QAction* a : editActions_)
        a->setEnabled(enabled);
}

bool EditorDock::endsGroup(const QAction* action) {
    const QString name = action->objectName();
    return name == QLatin1String("redoAction") || name == QLatin1String("pasteAction") ||
           name == QLatin1String("findPreviousAction") ||
           name == QLatin1String("toggleCommentAction");
}

void EditorDock::createActions() {
    // Each action works on the current editor. Keys are set explicitly where a plain X11
    // desktop defines none (keysFor); the editing keys act only while the focus is in the
    // editor's dock, so Ctrl+C in a table still copies the table.
    const auto add = [this](const char* name, const QString& text, QList<QKeySequence> keys,
                            std::function<void(CodeEditor*)> act, bool editorOnly) {
        auto* a = new QAction(text, window_);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcuts(keys);
        if (editorOnly) {
            a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
            dock_->addAction(a);
        }
        connect(a, &QAction::triggered, this, [this, act] {
            if (CodeEditor* e = editors_->currentEditor()) act(e);
        });
        editActions_ << a;
        return a;
    };
    const auto key = [](const char* text) { return QKeySequence(QString::fromLatin1(text)); };
    add(
        "undoAction", tr("&Undo"), keysFor(QKeySequence::Undo, key("Ctrl+Z")),
        [](CodeEditor* e) { e->undo(); }, true);
    add(
        "redoAction", tr("&Redo"), keysFor(QKeySequence::Redo, key("Ctrl+Shift+Z")),
        [](CodeEditor* e) { e->redo(); }, true);
    add(
        "cutAction", tr("Cu&t"), keysFor(QKeySequence::Cut, key("Ctrl+X")),
        [](CodeEditor* e) { e->cut(); }, true);
    add(
        "copyAction", tr("&Copy"), keysFor(QKeySequence::Copy, key("Ctrl+C")),
        [](CodeEditor* e) { e->copy(); }, true);
    add(
        "pasteAction", tr("&Paste"), keysFor(QKeySequence::Paste, key("Ctrl+V")),
        [](CodeEditor* e) { e->paste(); }, true);
    add(
        "findAction", tr("&Find…"), keysFor(QKeySequence::Find, key("Ctrl+F")),
        [this](CodeEditor*) {
            dock_->show();
            dock_->raise();
            findBar_->showFind();
        },
        false);
    // F3 only: some desktops also give Find Next Ctrl+G, which is Go to Line here.
    add(
        "findNextAction", tr("Find &Next"), {key("F3")},
        [this](CodeEditor*) {
            if (!findBar_->isVisible() || !findBar_->findNext()) findBar_->showFind();
        },
        false);
    add(
        "findPreviousAction", tr("Find Pre&vious"), {key("Shift+F3")},
        [this](CodeEditor*) {
            if (!findBar_->isVisible() || !findBar_->findPrevious()) findBar_->showFind();
        },
        false);
    add(
        "replaceAction", tr("R&eplace…"), {key("Ctrl+H")},
        [this](CodeEditor*) {
            dock_->show();
            dock_->raise();
            findBar_->showReplace();
        },
        false);
    add(
        "goToLineAction", tr("&Go to Line…"), {key("Ctrl+G")}, [this](CodeEditor*) { goToLine(); },
        false);
    add(
        "toggleCommentAction", tr("Toggle &Comment"), {key("Ctrl+/")},
        [](CodeEditor* e) { e->toggleComment(); }, true);
    add(
        "zoomInAction", tr("Zoom &In"), {key("Ctrl++"), key("Ctrl+=")},
        [this](CodeEditor*) { editors_->setZoom(editors_->zoom() + 1); }, false);
    add(
        "zoomOutAction", tr("Zoom &Out"), {key("Ctrl+-")},
        [this](CodeEditor*) { editors_->setZoom(editors_->zoom() - 1); }, false);
    add(
        "zoomResetAction", tr("&Reset Zoom"), {key("Ctrl+0")},
        [this](CodeEditor*) { editors_->setZoom(0); }, false);
}

void EditorDock::goToLine() {
    CodeEditor* e = editors_->currentEditor();
    if (!e) return;
    int line = 0, index = 0;
    e->getCursorPosition(&line, &index);
    bool ok = false;
    const int target =
        QInputDialog::getInt(window_, tr("Go to Line"), tr("Line (1 to %1):").arg(e->lines()),
                             line + 1, 1, std::max(1, e->lines()), 1, &ok);
    if (!ok) return;
    e->setCursorPosition(target - 1, 0);
    e->ensureLineVisible(target - 1);
    e->setFocus();
}

} // namespace ofs::ide
