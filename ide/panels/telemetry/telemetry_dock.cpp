#include "ide/panels/telemetry/telemetry_dock.h"

#include "ide/panels/telemetry/telemetry_model.h"
#include "ide/theme.h"

#include <QHeaderView>
#include <QTableView>

namespace ofs::ide {

TelemetryDock::TelemetryDock(TelemetryModel* model, QWidget* parent)
    : QDockWidget(tr("Telemetry"), parent), view_(new QTableView(this)) {
    setObjectName(QStringLiteral("telemetryDock"));
    view_->setModel(model);
    setUpCompactTable(*view_);
    view_->horizontalHeader()->setSectionResizeMode(TelemetryModel::QuantityColumn,
                                                    QHeaderView::ResizeToContents);
    view_->horizontalHeader()->setSectionResizeMode(TelemetryModel::ValueColumn,
                                                    QHeaderView::Stretch);
    view_->horizontalHeader()->setSectionResizeMode(TelemetryModel::UnitColumn,
                                                    QHeaderView::ResizeToContents);
    setWidget(view_);
}

int TelemetryDock::missingHeight() const {
    const int rows = view_->model()->rowCount();
    const int needed = view_->horizontalHeader()->sizeHint().height() +
                       rows * view_->verticalHeader()->defaultSectionSize() +
                       2 * view_->frameWidth();
    return needed - view_->height();
}

} // namespace ofs::ide
