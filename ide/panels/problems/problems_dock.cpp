// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/problems/problems_dock.h"

#include "ide/panels/problems/problems_model.h"

#include <QHeaderView>
#include <QTableView>

namespace ofs::ide {

ProblemsDock::ProblemsDock(ProblemsModel* model, QWidget* parent)
    : QDockWidget(tr("Problems"), parent), model_(model), view_(new QTableView(this)) {
    setObjectName(QStringLiteral("problemsDock"));
    view_->setModel(model_);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->verticalHeader()->hide();
    // A long message ("did you mean …") wraps onto a second line rather than being cut off in
    // a narrow dock; rows grow to fit it.
    view_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view_->verticalHeader()->setMinimumSectionSize(22);
    configureColumns();
    view_->setWordWrap(true);
    view_->setTextElideMode(Qt::ElideNone);
    view_->setShowGrid(false);
    setWidget(view_);
    connect(view_, &QAbstractItemView::activated, this, [this](const QModelIndex& index) {
        emit problemActivated(index.data(ProblemsModel::FileRole).toString(),
                              index.data(ProblemsModel::LineRole).toInt(),
                              index.data(ProblemsModel::ColumnRole).toInt());
    });
    connect(model_, &QAbstractItemModel::modelReset, this, &ProblemsDock::updateTitle);
    // A model reset resets the header's per-column settings too.
    connect(model_, &QAbstractItemModel::modelReset, this, &ProblemsDock::configureColumns);
    updateTitle();
}

void ProblemsDock::configureColumns() {
    QHeaderView* header = view_->horizontalHeader();
    header->setSectionResizeMode(ProblemsModel::MessageColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(ProblemsModel::SeverityColumn, QHeaderView::ResizeToContents);
    for (int column : {int(ProblemsModel::LineColumn), int(ProblemsModel::ColumnColumn)}) {
        header->setSectionResizeMode(column, QHeaderView::Fixed);
        header->resizeSection(column, 48);
    }
}

void ProblemsDock::updateTitle() {
    const int errors = model_->errorCount(), warnings = model_->warningCount();
    if (errors == 0 && warnings == 0)
        setWindowTitle(tr("Problems"));
    else
        setWindowTitle(tr("Problems (%1, %2)")
                           .arg(errors == 1 ? tr("1 error") : tr("%1 errors").arg(errors),
                                warnings == 1 ? tr("1 warning") : tr("%1 warnings").arg(warnings)));
}

} // namespace ofs::ide
