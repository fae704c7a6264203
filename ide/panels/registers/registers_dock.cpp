// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/registers/registers_dock.h"

#include "ide/debugger/call_stack_model.h"
#include "ide/panels/registers/registers_model.h"
#include "ide/theme.h"

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

namespace ofs::ide {

RegistersDock::RegistersDock(RegistersModel* model, CallStackModel* callStack, QWidget* parent)
    : QDockWidget(tr("Registers"), parent), view_(new QTableView(this)),
      callStackView_(new QTableView(this)), callStackTitle_(new QLabel(this)) {
    setObjectName(QStringLiteral("registersDock"));
    view_->setModel(model);
    setUpCompactTable(*view_);
    auto* header = view_->horizontalHeader();
    header->setSectionResizeMode(RegistersModel::NameColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(RegistersModel::ValueColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(RegistersModel::HexColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(RegistersModel::SignedColumn, QHeaderView::ResizeToContents);

    callStackView_->setObjectName(QStringLiteral("callStackView"));
    callStackView_->setModel(callStack);
    setUpCompactTable(*callStackView_);
    callStackView_->horizontalHeader()->setSectionResizeMode(CallStackModel::ReturnColumn,
                                                             QHeaderView::Stretch);
    // The title says how deep the calls go, so an empty view is not a mystery.
    const auto retitle = [this, callStack] {
        const int depth = callStack->rowCount();
        callStackTitle_->setText(depth == 0 ? tr("Call stack: not in a subroutine")
                                            : tr("Call stack: %n call(s) deep", nullptr, depth));
    };
    connect(callStack, &QAbstractItemModel::modelReset, this, retitle);
    retitle();

    auto* lower = new QWidget(this);
    auto* layout = new QVBoxLayout(lower);
    layout->setContentsMargins(0, 2, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(callStackTitle_);
    layout->addWidget(callStackView_);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(view_);
    split->addWidget(lower);
    split->setStretchFactor(0, 4);
    split->setStretchFactor(1, 1);
    setWidget(split);
}

} // namespace ofs::ide
