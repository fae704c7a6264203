#include "ide/panels/telemetry/telemetry_model.h"

#include "ide/theme.h"
#include "vm/memory_map.h"

namespace ofs::ide {

namespace {
using TA = vm::TelemetryAddress;
constexpr std::uint32_t at(TA a) {
    return static_cast<std::uint32_t>(a);
}
QString num(double v, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("—");
}
} // namespace

TelemetryModel::TelemetryModel(QObject* parent)
    : QAbstractTableModel(parent), memory_(static_cast<qsizetype>(vm::kMemorySize), '\0') {}

void TelemetryModel::setSnapshot(const SimSnapshot& snapshot) {
    if (snapshot.memory.size() == static_cast<qsizetype>(vm::kMemorySize))
        memory_ = snapshot.memory;
    // Between ticks the memory's block is a tick old: show this moment's, so that the dock's
    // time is the status bar's.
    constexpr auto kBlock = static_cast<qsizetype>(vm::kMemorySize - vm::kTelemetryBase);
    if (snapshot.presentTelemetry.size() == kBlock && memory_.size() == vm::kMemorySize)
        memory_.replace(vm::kTelemetryBase, kBlock, snapshot.presentTelemetry);
    deltaV_kmps_ = snapshot.deltaVLeft_kmps;
    hasRocket_ = snapshot.hasRocket;
    emit dataChanged(index(0, ValueColumn), index(RowCount - 1, ValueColumn));
}

double TelemetryModel::tm(std::uint32_t address) const {
    return readMemoryDouble(memory_, address);
}

QString TelemetryModel::valueText(int row) const {
    switch (row) {
    case TimeRow:
        return num(tm(at(TA::TM_TIMESTAMP)) / 1000.0, 3);
    case AltitudeRow:
        return num(tm(at(TA::TM_ALTITUDE)), 3);
    case SpeedRow:
        return num(tm(at(TA::TM_SPEED)), 4);
    case VerticalSpeedRow:
        return num(tm(at(TA::TM_VSPEED)), 4);
    case MassRow:
        return num(tm(at(TA::TM_MASS)), 3);
    case PropellantRow:
        return num(tm(at(TA::TM_PROPELLANT)), 3);
    case DeltaVRow:
        return num(deltaV_kmps_, 3);
    case ThrustRow:
        return num(tm(at(TA::TM_THRUST)), 4);
    case AttitudeRow:
        return QStringLiteral("%1, %2, %3")
            .arg(num(tm(at(TA::TM_DIR_X)), 3), num(tm(at(TA::TM_DIR_Y)), 3),
                 num(tm(at(TA::TM_DIR_Z)), 3));
    case RotationRow:
        return QStringLiteral("%1, %2, %3")
            .arg(num(tm(at(TA::TM_ROT_X)), 1), num(tm(at(TA::TM_ROT_Y)), 1),
                 num(tm(at(TA::TM_ROT_Z)), 1));
    case QbarRow:
        return num(tm(at(TA::TM_QBAR)), 3);
    case MachRow:
        return num(tm(at(TA::TM_MACH)), 2);
    case AccelRow:
        return num(tm(at(TA::TM_ACCEL)), 2);
    case ApogeeRow: {
        const double v = tm(at(TA::TM_APOGEE));
        return v >= 1e9 ? tr("unbound") : num(v, 3);
    }
    case PerigeeRow:
        return num(tm(at(TA::TM_PERIGEE)), 3);
    case EccentricityRow:
        return num(tm(at(TA::TM_ECC)), 5);
    case InclinationRow:
        return num(tm(at(TA::TM_INCL)), 3);
    case PeriodRow: {
        const double v = tm(at(TA::TM_PERIOD));
        return v <= 0 ? tr("—") : num(v, 1);
    }
    case LatitudeRow:
        return num(tm(at(TA::TM_LAT)), 3);
    case LongitudeRow:
        return num(tm(at(TA::TM_LON)), 3);
    case DownrangeRow:
        return num(tm(at(TA::TM_DOWNRANGE)), 3);
    case MoonDistanceRow: {
        const double v = tm(at(TA::TM_MOON_DIST));
        return v <= 0 ? tr("—") : num(v, 3);
    }
    case StageRow: {
        const double v = tm(at(TA::TM_STAGE));
        return v <= 0 ? tr("—") : num(v, 0);
    }
    case RateRow:
        return QStringLiteral("%1, %2, %3")
            .arg(num(tm(at(TA::TM_RATE_X)), 2), num(tm(at(TA::TM_RATE_Y)), 2),
                 num(tm(at(TA::TM_RATE_Z)), 2));
    }
    return {};
}

int TelemetryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : RowCount;
}
int TelemetryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TelemetryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= RowCount) return {};
    static const char* const names[RowCount][2] = {{"Time", "s"},
                                                   {"Altitude", "km"},
                                                   {"Speed", "km/s"},
                                                   {"Vertical speed", "km/s"},
                                                   {"Mass", "t"},
                                                   {"Propellant", "t"},
                                                   {"Δv left (vacuum)", "km/s"},
                                                   {"Thrust", "MN"},
                                                   {"Thrust axis", "x, y, z"},
                                                   {"Commanded rotation", "deg"},
                                                   {"Turning rate", "deg/s"},
                                                   {"Dynamic pressure", "kPa"},
                                                   {"Mach", ""},
                                                   {"Acceleration", "m/s²"},
                                                   {"Apogee", "km"},
                                                   {"Perigee", "km"},
                                                   {"Eccentricity", ""},
                                                   {"Inclination", "deg"},
                                                   {"Period", "s"},
                                                   {"Latitude", "deg"},
                                                   {"Longitude", "deg"},
                                                   {"Downrange", "km"},
                                                   {"Moon distance", "km"},
                                                   {"Stage", ""}};
    if (role == Qt::TextAlignmentRole && index.column() == ValueColumn)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::FontRole && index.column() == ValueColumn) return monospaceFont(9);
    if (role != Qt::DisplayRole) return {};
    switch (index.column()) {
    case QuantityColumn:
        return tr(names[index.row()][0]);
    case ValueColumn:
        return valueText(index.row());
    case UnitColumn:
        return QString::fromUtf8(names[index.row()][1]);
    }
    return {};
}

QVariant TelemetryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case QuantityColumn:
        return tr("Quantity");
    case ValueColumn:
        return tr("Value");
    case UnitColumn:
        return tr("Unit");
    }
    return {};
}

} // namespace ofs::ide
