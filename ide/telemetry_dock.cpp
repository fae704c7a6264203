#include "ide/telemetry_dock.h"

#include "ide/telemetry_model.h"

#include <QHeaderView>
#include <QTableView>

namespace ofs::ide {

TelemetryDock::TelemetryDock(TelemetryModel* model, QWidget* parent)
    : QDockWidget(tr("Telemetry"), parent), view_(new QTableView(this)) {
    setObjectName(QStringLiteral("telemetryDock"));
    view_->setModel(model);
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(20);
    view_->setShowGrid(false);
    view_->setAlternatingRowColors(true);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->horizontalHeader()->setSectionResizeMode(TelemetryModel::QuantityColumn,
                                                    QHeaderView::ResizeToContents);
    view_->horizontalHeader()->setSectionResizeMode(TelemetryModel::ValueColumn,
                                                    QHeaderView::Stretch);
    view_->horizontalHeader()->setSectionResizeMode(TelemetryModel::UnitColumn,
                                                    QHeaderView::ResizeToContents);
    setWidget(view_);
}

} // namespace ofs::ide
