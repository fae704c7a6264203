// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/way_back_bar.h"

#include "ide/editor/code_editor.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace ofs::ide {

WayBackBar::WayBackBar(QWidget* parent)
    : QWidget(parent), text_(new QLabel), button_(new QPushButton) {
    setObjectName(QStringLiteral("wayBackBar"));
    text_->setObjectName(QStringLiteral("wayBackText"));
    button_->setObjectName(QStringLiteral("wayBackButton"));
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(6, 2, 6, 2);
    row->addWidget(text_, 1);
    row->addWidget(button_);
    connect(button_, &QPushButton::clicked, this, [this] {
        CodeEditor* back = back_;
        hide();
        if (back) emit backRequested(back);
    });
    hide();
}

void WayBackBar::offer(CodeEditor* from, CodeEditor* back, const QString& text) {
    from_ = from;
    back_ = back;
    if (!back || !from) {
        hide();
        return;
    }
    text_->setText(text);
    button_->setText(tr("Back to %1").arg(back->displayName()));
    show();
}

void WayBackBar::currentEditorChanged(CodeEditor* editor) {
    if (editor != from_) hide();
}

QString WayBackBar::text() const {
    return text_->text();
}

} // namespace ofs::ide
