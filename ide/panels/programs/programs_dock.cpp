// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/programs/programs_dock.h"

#include "ide/panels/programs/programs_model.h"

#include <QHeaderView>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

namespace ofs::ide {

ProgramsDock::ProgramsDock(ProgramsModel* model, QWidget* parent)
    : QDockWidget(tr("Programs"), parent), view_(new QTreeView) {
    setObjectName(QStringLiteral("programsDock"));
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* refresh = new QToolButton;
    refresh->setText(tr("Refresh"));
    layout->addWidget(refresh, 0, Qt::AlignLeft);
    view_->setModel(model);
    view_->setRootIsDecorated(true);
    view_->setUniformRowHeights(true);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    view_->expandAll();
    layout->addWidget(view_, 1);
    setWidget(page);
    connect(view_, &QAbstractItemView::activated, this, [this](const QModelIndex& index) {
        const QString path = index.data(ProgramsModel::PathRole).toString();
        if (!path.isEmpty()) emit programActivated(path);
    });
    connect(refresh, &QToolButton::clicked, this, [this, model] {
        model->refresh();
        view_->expandAll();
    });
}

} // namespace ofs::ide
