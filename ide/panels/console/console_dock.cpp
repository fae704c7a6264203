// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/console/console_dock.h"

#include "ide/panels/console/console_model.h"
#include "ide/theme.h"

#include <QFontMetrics>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableView>

namespace ofs::ide {

ConsoleDock::ConsoleDock(QWidget* parent)
    : QDockWidget(tr("Console"), parent), model_(new ConsoleModel(this)), view_(new QTableView) {
    setObjectName(QStringLiteral("consoleDock"));
    view_->setModel(model_);
    setUpCompactTable(*view_);
    view_->setAlternatingRowColors(true);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setWordWrap(false);
    // Wide enough for a day's times (T+86400.000); the text takes the rest.
    view_->horizontalHeader()->setSectionResizeMode(ConsoleModel::Time, QHeaderView::Interactive);
    view_->setColumnWidth(
        ConsoleModel::Time,
        QFontMetrics(monospaceFont(9)).horizontalAdvance(QStringLiteral("T+000000.000")) + 16);
    view_->horizontalHeader()->setStretchLastSection(true);
    setWidget(view_);
    const auto retitle = [this] {
        setWindowTitle(model_->rowCount() ? tr("Console (%1)").arg(model_->rowCount())
                                          : tr("Console"));
    };
    // New lines at the bottom: follow them when the view was showing the end.
    connect(model_, &QAbstractItemModel::rowsInserted, this, [this, retitle] {
        retitle();
        view_->scrollToBottom();
    });
    connect(model_, &QAbstractItemModel::modelReset, this, [this, retitle] {
        retitle();
        view_->scrollToBottom();
    });
}

void ConsoleDock::setSnapshot(const SimSnapshot& snapshot) {
    model_->setSnapshot(snapshot);
}

} // namespace ofs::ide
