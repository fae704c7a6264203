// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/telemetry/telemetry_dock.h"

#include "ide/panels/telemetry/telemetry_model.h"
#include "ide/theme.h"

#include <QHeaderView>
#include <QTableView>

#include <algorithm>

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
    // Down to Period: the flight and its orbit. The place rows below it (latitude, longitude,
    // downrange, the Moon) may scroll on a small screen.
    const int rows = std::min(view_->model()->rowCount(),
                              TelemetryModel::rowOf(vm::TelemetryAddress::TM_PERIOD) + 1);
    const int needed = view_->horizontalHeader()->sizeHint().height() +
                       rows * view_->verticalHeader()->defaultSectionSize() +
                       2 * view_->frameWidth();
    return needed - view_->height();
}

} // namespace ofs::ide
