// SPDX-License-Identifier: GPL-3.0-or-later
// The Editor dock: the tabs with the Find/Replace bar under them, the Edit menu's actions on
// the current editor (undo … zoom, Go to Line) and the focus rule: a click on the tabs or the
// dock's title puts the keys in the editor.
#pragma once

#include "ide/dock_controller.h"

#include <QObject>

class QAction;
class QDockWidget;

namespace ofs::ide {

class CodeEditor;
class EditorTabs;
class FindBar;
class WayBackBar;

class EditorDock : public QObject, public DockController {
    Q_OBJECT
public:
    explicit EditorDock(const WindowContext& context);

    [[nodiscard]] QList<QDockWidget*> docks() const override { return {dock_}; }
    void setTheme(Theme theme) override;
    [[nodiscard]] QDockWidget* dock() const { return dock_; }
    [[nodiscard]] FindBar* findBar() const { return findBar_; }
    [[nodiscard]] WayBackBar* wayBackBar() const { return wayBack_; }
    // Undo … Reset Zoom, in the Edit menu's order; enabled with a tab to act on.
    [[nodiscard]] const QList<QAction*>& editActions() const { return editActions_; }
    // Where the Edit menu draws a line after an action.
    [[nodiscard]] static bool endsGroup(const QAction* action);
    void setActionsEnabled(bool enabled);

    // `editor`'s tab current, the dock raised, the keys in it.
    void focus(CodeEditor* editor);
    // The cursor on `line` (1-based) and `column` (1-based) of `editor`, then focus().
    void showLine(CodeEditor* editor, int line, int column = 1);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    void goToLine();

    QMainWindow* window_;
    EditorTabs* editors_;
    FindBar* findBar_;
    WayBackBar* wayBack_;
    QDockWidget* dock_;
    QList<QAction*> editActions_;
};

} // namespace ofs::ide
