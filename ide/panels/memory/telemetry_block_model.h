// SPDX-License-Identifier: GPL-3.0-or-later
// The telemetry block of memory (docs/design.md, "Telemetry map") as named values in their
// units: what the program reads at each TM_* address.
#pragma once

#include <QAbstractTableModel>
#include <QByteArray>

namespace ofs::ide {

class TelemetryBlockModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, AddressColumn, ValueColumn, UnitColumn, ColumnCount };

    explicit TelemetryBlockModel(QObject* parent = nullptr);
    void setMemory(const QByteArray& memory);
    double value(int row) const;
    int rowOf(const QString& name) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    QByteArray memory_;
};

} // namespace ofs::ide
