// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/find_bar.h"

#include "ide/editor/code_editor.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QToolButton>

namespace ofs::ide {

FindBar::FindBar(QWidget* parent)
    : QWidget(parent), find_(new QLineEdit), replace_(new QLineEdit), replaceRow_(new QWidget),
      caseSensitive_(new QCheckBox(tr("&Case"))), wholeWords_(new QCheckBox(tr("&Words"))),
      status_(new QLabel) {
    setObjectName(QStringLiteral("findBar"));
    find_->setObjectName(QStringLiteral("findField"));
    replace_->setObjectName(QStringLiteral("replaceField"));
    find_->setPlaceholderText(tr("Find"));
    replace_->setPlaceholderText(tr("Replace with"));
    find_->setClearButtonEnabled(true);
    caseSensitive_->setToolTip(tr("Match upper and lower case exactly"));
    wholeWords_->setToolTip(tr("Match whole words only"));

    auto* previous = new QPushButton(tr("Previous"));
    auto* next = new QPushButton(tr("Next"));
    previous->setToolTip(tr("Find the previous match (Shift+F3)"));
    next->setToolTip(tr("Find the next match (F3)"));
    auto* replace = new QPushButton(tr("Replace"));
    auto* replaceAll = new QPushButton(tr("Replace All"));
    auto* closeButton = new QToolButton;
    closeButton->setText(QStringLiteral("×"));
    closeButton->setToolTip(tr("Close (Escape)"));
    closeButton->setAutoRaise(true);
    for (QWidget* w : std::initializer_list<QWidget*>{previous, next, replace, replaceAll,
                                                      caseSensitive_, wholeWords_, closeButton})
        w->setFocusPolicy(Qt::TabFocus); // a click leaves the keys in the field

    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(4, 2, 4, 2);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(2);
    grid->addWidget(find_, 0, 0);
    grid->addWidget(previous, 0, 1);
    grid->addWidget(next, 0, 2);
    grid->addWidget(caseSensitive_, 0, 3);
    grid->addWidget(wholeWords_, 0, 4);
    grid->addWidget(closeButton, 0, 5);
    auto* row = new QHBoxLayout(replaceRow_);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(4);
    row->addWidget(replace_, 1);
    row->addWidget(replace);
    row->addWidget(replaceAll);
    grid->addWidget(replaceRow_, 1, 0, 1, 3);
    grid->addWidget(status_, 1, 3, 1, 3);
    grid->setColumnStretch(0, 1);

    connect(find_, &QLineEdit::textEdited, this, [this] { find(true, true); });
    connect(find_, &QLineEdit::returnPressed, this, &FindBar::findNext);
    connect(replace_, &QLineEdit::returnPressed, this, &FindBar::replaceOne);
    connect(next, &QPushButton::clicked, this, &FindBar::findNext);
    connect(previous, &QPushButton::clicked, this, &FindBar::findPrevious);
    connect(replace, &QPushButton::clicked, this, &FindBar::replaceOne);
    connect(replaceAll, &QPushButton::clicked, this, &FindBar::replaceAll);
    connect(closeButton, &QToolButton::clicked, this, &FindBar::close);
    hide();
}

void FindBar::setEditor(CodeEditor* editor) {
    editor_ = editor;
    status_->clear();
}

void FindBar::showFind() {
    if (editor_ && editor_->hasSelectedText() && !editor_->selectedText().contains('\n'))
        find_->setText(editor_->selectedText());
    replaceRow_->hide();
    show();
    find_->setFocus(Qt::ShortcutFocusReason);
    find_->selectAll();
}

void FindBar::showReplace() {
    showFind();
    replaceRow_->show();
}

bool FindBar::findNext() {
    return find(true);
}

bool FindBar::findPrevious() {
    return find(false);
}

bool FindBar::find(bool forward, bool incremental) {
    if (!editor_ || find_->text().isEmpty()) {
        status_->clear();
        return false;
    }
    int line = 0, index = 0, toLine = 0, toIndex = 0;
    if (editor_->hasSelectedText()) {
        editor_->getSelection(&line, &index, &toLine, &toIndex);
        if (forward && !incremental) line = toLine, index = toIndex;
    } else {
        editor_->getCursorPosition(&line, &index);
    }
    const bool found =
        editor_->findFirst(find_->text(), false, caseSensitive_->isChecked(),
                           wholeWords_->isChecked(), true, forward, line, index, true);
    showResult(found);
    return found;
}

void FindBar::showResult(bool found) {
    status_->setText(found ? QString() : tr("No match"));
    QPalette p = find_->palette();
    p.setColor(QPalette::Base, found ? palette().color(QPalette::Base) : QColor(0xff, 0xd0, 0xd0));
    p.setColor(QPalette::Text, found ? palette().color(QPalette::Text) : QColor(Qt::black));
    find_->setPalette(p);
}

bool FindBar::replaceOne() {
    if (!editor_ || editor_->isReadOnly() || find_->text().isEmpty()) return false;
    // The selection is a match (the last find): replace it, then on to the next one.
    const Qt::CaseSensitivity cs =
        caseSensitive_->isChecked() ? Qt::CaseSensitive : Qt::CaseInsensitive;
    if (editor_->hasSelectedText() && editor_->selectedText().compare(find_->text(), cs) == 0)
        editor_->replaceSelectedText(replace_->text());
    return findNext();
}

int FindBar::replaceAll() {
    if (!editor_ || editor_->isReadOnly() || find_->text().isEmpty()) return 0;
    int count = 0;
    editor_->beginUndoAction();
    bool found = editor_->findFirst(find_->text(), false, caseSensitive_->isChecked(),
                                    wholeWords_->isChecked(), false, true, 0, 0, false);
    while (found) {
        editor_->replace(replace_->text());
        ++count;
        found = editor_->findNext();
    }
    editor_->endUndoAction();
    status_->setText(tr("%n replaced", nullptr, count));
    return count;
}

void FindBar::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape) {
        close();
        return;
    }
    QWidget::keyPressEvent(event);
}

void FindBar::close() {
    hide();
    if (editor_) editor_->setFocus(Qt::OtherFocusReason);
}

} // namespace ofs::ide
