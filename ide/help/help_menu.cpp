// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/help/help_menu.h"

#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/help/help_window.h"
#include "vm/isa.h"
#include "vm/memory_map.h"

#include <QAction>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>

#include <algorithm>

namespace ofs::ide {

HelpMenu::HelpMenu(QMainWindow* window, EditorTabs* editors)
    : QObject(window), window_(window), editors_(editors),
      menu_(window->menuBar()->addMenu(tr("&Help"))) {
    QAction* context =
        menu_->addAction(tr("Help on the &Word at the Cursor"), this, &HelpMenu::contextHelp);
    context->setObjectName(QStringLiteral("contextHelpAction"));
    QList<QKeySequence> keys = QKeySequence::keyBindings(QKeySequence::HelpContents);
    if (keys.isEmpty()) keys << QKeySequence(Qt::Key_F1);
    context->setShortcuts(keys);
    context->setToolTip(tr("The instruction reference's entry for the word at the cursor (a "
                           "mnemonic, a TM_ or CMD_ name), else the user guide (F1)"));
    menu_
        ->addAction(tr("User &Guide"), this,
                    [this] { ensureHelpWindow()->showPage(HelpWindow::Page::Guide); })
        ->setObjectName(QStringLiteral("userGuideAction"));
    menu_
        ->addAction(tr("&Instruction Reference"), this,
                    [this] { ensureHelpWindow()->showPage(HelpWindow::Page::Reference); })
        ->setObjectName(QStringLiteral("referenceAction"));
    menu_
        ->addAction(tr("Flight &PL/0 Reference"), this,
                    [this] { ensureHelpWindow()->showPage(HelpWindow::Page::Language); })
        ->setObjectName(QStringLiteral("pl0ReferenceAction"));
    menu_->addSeparator();
    QAction* about = menu_->addAction(tr("&About OFS"), this, [this] {
        QMessageBox::about(window_, tr("About OFS"), aboutText());
    });
    about->setMenuRole(QAction::AboutRole);
}

HelpWindow* HelpMenu::ensureHelpWindow() {
    if (!helpWindow_) {
        helpWindow_ = new HelpWindow(window_);
        const QRect frame = window_->geometry();
        helpWindow_->resize(std::min(900, frame.width() * 2 / 3), frame.height() * 9 / 10);
    }
    return helpWindow_;
}

void HelpMenu::contextHelp() {
    CodeEditor* e = editors_->currentEditor();
    const QString word = e ? e->wordAtCursor() : QString();
    const std::string name = word.toStdString();
    const std::string lower = word.toLower().toStdString();
    const bool known = vm::instructionByMnemonic(lower) || vm::findPredefinedName(name) ||
                       QStringList{"db", "dw", "dd", "byte", "equ", "org"}.contains(word.toLower());
    HelpWindow* help = ensureHelpWindow();
    if (!known || !help->showEntry(word)) help->showPage(HelpWindow::Page::Guide);
}

} // namespace ofs::ide
