// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/missions/objectives_model.h"

#include "engine/io/mission_file.h"
#include "engine/physics/units.h"

#include <QBrush>
#include <QColor>

#include <algorithm>
#include <utility>

namespace ofs::ide {

ObjectivesModel::ObjectivesModel(QObject* parent) : QAbstractTableModel(parent) {}

void ObjectivesModel::setMission(std::shared_ptr<const Mission> mission) {
    if (mission == mission_) return;
    beginResetModel();
    mission_ = std::move(mission);
    progress_ = {};
    ticks_ = 0;
    endResetModel();
}

void ObjectivesModel::setProgress(const MissionProgress& progress, std::uint64_t ticks) {
    progress_ = progress;
    ticks_ = ticks;
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
}

bool ObjectivesModel::isMet(int row) const {
    return row >= 0 && row < rowCount() && progress_.objectives[static_cast<std::size_t>(row)].met;
}

int ObjectivesModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !mission_) return 0;
    return static_cast<int>(std::min(mission_->objectives.size(), kMaxMissionObjectives));
}

int ObjectivesModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

bool ObjectivesModel::failedHere(int row) const {
    return progress_.status == MissionStatus::Failed &&
           progress_.failure == MissionFailureKind::Deadline &&
           progress_.failureIndex == static_cast<std::uint32_t>(row);
}

double ObjectivesModel::holdFraction(int row) const {
    const MissionObjective& o = mission_->objectives[static_cast<std::size_t>(row)];
    const ObjectiveProgress& p = progress_.objectives[static_cast<std::size_t>(row)];
    if (o.holdTicks == 0 || p.met) return -1.0;
    if (!p.holding || ticks_ < p.holdSince) return 0.0;
    return std::min(1.0,
                    static_cast<double>(ticks_ - p.holdSince) / static_cast<double>(o.holdTicks));
}

QString ObjectivesModel::metText(int row) const {
    const MissionObjective& o = mission_->objectives[static_cast<std::size_t>(row)];
    const ObjectiveProgress& p = progress_.objectives[static_cast<std::size_t>(row)];
    if (p.met)
        return tr("met at T+%1 s").arg(static_cast<double>(p.metTick) * kTickSeconds, 0, 'f', 3);
    if (failedHere(row)) return tr("not met by T+%1 s").arg(o.by_s.value_or(0.0), 0, 'f', 0);
    if (o.holdTicks > 0) {
        const double held_s = p.holding && ticks_ >= p.holdSince
                                  ? static_cast<double>(ticks_ - p.holdSince) * kTickSeconds
                                  : 0.0;
        return tr("held %L1 of %L2 s").arg(held_s, 0, 'f', 0).arg(o.hold_s, 0, 'f', 0);
    }
    if (o.by_s) return tr("by T+%1 s").arg(*o.by_s, 0, 'f', 0);
    return tr("not yet");
}

QVariant ObjectivesModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !mission_ || index.row() >= rowCount()) return {};
    const int row = index.row();
    const MissionObjective& o = mission_->objectives[static_cast<std::size_t>(row)];
    const bool met = isMet(row);
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case MarkColumn:
            return met ? QStringLiteral("✓") : failedHere(row) ? QStringLiteral("✗") : QString();
        case ObjectiveColumn:
            return QString::fromStdString(o.text);
        case MetColumn:
            return metText(row);
        default:
            return {};
        }
    case Qt::ToolTipRole:
        return tr("Condition: %1").arg(QString::fromStdString(o.when.text()));
    case Qt::ForegroundRole:
        if (index.column() == MarkColumn && met) return QBrush(QColor(0x2e, 0x9d, 0x4f));
        if (index.column() == MarkColumn && failedHere(row))
            return QBrush(QColor(0xd0, 0x30, 0x30));
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() == MarkColumn) return int(Qt::AlignCenter);
        return {};
    case kHoldFractionRole:
        if (index.column() != MetColumn) return {};
        if (const double f = holdFraction(row); f >= 0.0) return f;
        return {};
    default:
        return {};
    }
}

QVariant ObjectivesModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case MarkColumn:
        return QString();
    case ObjectiveColumn:
        return tr("Objective");
    case MetColumn:
        return tr("Met");
    default:
        return {};
    }
}

} // namespace ofs::ide
