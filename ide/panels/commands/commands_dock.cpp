// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/commands/commands_dock.h"

#include "ide/panels/commands/log_model.h"

#include <QListView>
#include <QTabWidget>

namespace ofs::ide {

namespace {
QListView* makeList(LogModel* model) {
    auto* view = new QListView;
    view->setModel(model);
    view->setUniformItemSizes(true);
    view->setAlternatingRowColors(true);
    view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    return view;
}
} // namespace

CommandsDock::CommandsDock(LogModel* commands, LogModel* events, QWidget* parent)
    : QDockWidget(tr("Commands"), parent), tabs_(new QTabWidget), commandsView_(makeList(commands)),
      eventsView_(makeList(events)) {
    setObjectName(QStringLiteral("commandsDock"));
    tabs_->setDocumentMode(true);
    tabs_->addTab(commandsView_, tr("Commands"));
    tabs_->addTab(eventsView_, tr("Events"));
    setWidget(tabs_);
    const auto retitle = [this, commands, events] {
        tabs_->setTabText(0, tr("Commands (%1)").arg(commands->rowCount()));
        tabs_->setTabText(1, tr("Events (%1)").arg(events->rowCount()));
    };
    for (LogModel* m : {commands, events}) {
        connect(m, &QAbstractItemModel::rowsInserted, this, retitle);
        connect(m, &QAbstractItemModel::rowsRemoved, this, retitle);
        connect(m, &QAbstractItemModel::modelReset, this, retitle);
    }
    retitle();
}

} // namespace ofs::ide
