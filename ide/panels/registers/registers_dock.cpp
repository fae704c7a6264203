#include "ide/panels/registers/registers_dock.h"

#include "ide/panels/registers/registers_model.h"
#include "ide/theme.h"

#include <QHeaderView>
#include <QTableView>

namespace ofs::ide {

RegistersDock::RegistersDock(RegistersModel* model, QWidget* parent)
    : QDockWidget(tr("Registers"), parent), view_(new QTableView(this)) {
    setObjectName(QStringLiteral("registersDock"));
    view_->setModel(model);
    setUpCompactTable(*view_);
    auto* header = view_->horizontalHeader();
    header->setSectionResizeMode(RegistersModel::NameColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(RegistersModel::ValueColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(RegistersModel::HexColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(RegistersModel::SignedColumn, QHeaderView::ResizeToContents);
    setWidget(view_);
}

} // namespace ofs::ide
