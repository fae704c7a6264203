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
    setUpCompactTable(*view_); // alternating rows, whole rows selected, read-only
    view_->setWordWrap(false);
    // Wide enough for a day's times (T+86400.000); the text takes the rest.
    view_->horizontalHeader()->setSectionResizeMode(ConsoleModel::Time, QHeaderView::Interactive);
    view_->setColumnWidth(
        ConsoleModel::Time,
        QFontMetrics(monospaceFont(9)).horizontalAdvance(QStringLiteral("T+000000.000")) + 16);
    view_->horizontalHeader()->setStretchLastSection(true);
    setWidget(view_);
    // New lines at the bottom: the view follows them. (The title stays "Console": the View
    // menu's entry is the dock's title.)
    connect(model_, &QAbstractItemModel::rowsInserted, view_, &QTableView::scrollToBottom);
    connect(model_, &QAbstractItemModel::modelReset, view_, &QTableView::scrollToBottom);
}

void ConsoleDock::setSnapshot(const SimSnapshot& snapshot) {
    model_->setSnapshot(snapshot);
}

} // namespace ofs::ide
