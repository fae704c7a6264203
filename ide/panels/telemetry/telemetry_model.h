// The Telemetry dock's table: the flight's quantities in readable units, read from the
// telemetry block the program sees (so the dock and the program never disagree), as it reads
// at the moment shown: between ticks, the block the next slice will read (the memory's own is a
// tick old then), so the dock's time is the status bar's.
#pragma once

#include "ide/sim/sim_snapshot.h"

#include <QAbstractTableModel>

namespace ofs::ide {

class TelemetryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { QuantityColumn, ValueColumn, UnitColumn, ColumnCount };
    enum Row {
        TimeRow,
        AltitudeRow,
        SpeedRow,
        VerticalSpeedRow,
        MassRow,
        PropellantRow, // the attached stage's tank
        DeltaVRow,
        ThrustRow,
        AttitudeRow,
        RotationRow,
        RateRow, // the turning rates about the body axes (0 unless the attitude is dynamic)
        QbarRow,
        MachRow,
        AccelRow,
        ApogeeRow,
        PerigeeRow,
        EccentricityRow,
        InclinationRow,
        PeriodRow,
        LatitudeRow,
        LongitudeRow,
        DownrangeRow,
        MoonDistanceRow, // "—" in a scenario without the Moon
        StageRow,        // "—" for a rocket of one stage
        RowCount
    };

    explicit TelemetryModel(QObject* parent = nullptr);
    void setSnapshot(const SimSnapshot& snapshot);
    QString valueText(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    double tm(std::uint32_t address) const;

    QByteArray memory_;
    double deltaV_kmps_ = std::nan("");
    bool hasRocket_ = false;
};

} // namespace ofs::ide
