// SPDX-License-Identifier: GPL-3.0-or-later
// The Help menu: Help on the Word at the Cursor (F1: the instruction reference's entry for a
// mnemonic, a TM_ or CMD_ name or a directive, else the user guide), the User Guide, the two
// references and About. The Help window is made when first asked for.
#pragma once

#include <QObject>

class QMainWindow;
class QMenu;

namespace ofs::ide {

class EditorTabs;
class HelpWindow;

class HelpMenu : public QObject {
    Q_OBJECT
public:
    // Adds the menu to `window`'s menu bar.
    HelpMenu(QMainWindow* window, EditorTabs* editors);

    [[nodiscard]] QMenu* menu() const { return menu_; }
    // Null until Help is first opened.
    [[nodiscard]] HelpWindow* helpWindow() const { return helpWindow_; }

private:
    HelpWindow* ensureHelpWindow();
    void contextHelp();

    QMainWindow* window_;
    EditorTabs* editors_;
    QMenu* menu_;
    HelpWindow* helpWindow_ = nullptr;
};

} // namespace ofs::ide
