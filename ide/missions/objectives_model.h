// SPDX-License-Identifier: GPL-3.0-or-later
// The objectives of the flight's mission as rows: met or not, with the moment it was met, a
// hold's progress so far, a deadline. Fed from every snapshot, so a jump back in time un-ticks
// what was met after it (the progress is flight state, engine/conditions/mission_state.h).
#pragma once

#include "engine/conditions/mission.h"

#include <QAbstractTableModel>

#include <cstdint>
#include <memory>

namespace ofs::ide {

class ObjectivesModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { MarkColumn, ObjectiveColumn, MetColumn, kColumnCount };
    // A hold objective not yet met: how far its hold has come, 0 to 1 (else no value).
    static constexpr int kHoldFractionRole = Qt::UserRole + 1;

    explicit ObjectivesModel(QObject* parent = nullptr);

    void setMission(std::shared_ptr<const Mission> mission);
    // The progress at tick `ticks` (the snapshot's).
    void setProgress(const MissionProgress& progress, std::uint64_t ticks);
    [[nodiscard]] const Mission* mission() const { return mission_.get(); }
    [[nodiscard]] bool isMet(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    [[nodiscard]] QString metText(int row) const;
    [[nodiscard]] double holdFraction(int row) const; // < 0: no hold in progress
    [[nodiscard]] bool failedHere(int row) const;     // this objective's deadline failed it

    std::shared_ptr<const Mission> mission_;
    MissionProgress progress_;
    std::uint64_t ticks_ = 0;
};

} // namespace ofs::ide
