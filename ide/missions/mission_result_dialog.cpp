// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/missions/mission_result_dialog.h"

#include "ide/missions/mission_catalog.h"

#include "engine/io/mission_file.h"
#include "engine/physics/units.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace ofs::ide {

namespace {

void addRow(QTableWidget* table, const QString& what, const QString& value, const QString& best) {
    const int row = table->rowCount();
    table->insertRow(row);
    table->setItem(row, 0, new QTableWidgetItem(what));
    table->setItem(row, 1, new QTableWidgetItem(value));
    table->setItem(row, 2, new QTableWidgetItem(best));
}

// The personal best column: the old best, and whether this flight beat it.
QString bestColumn(const MissionScore& score, std::optional<double> now,
                   const std::optional<MissionRecord>& before) {
    const std::string name(scoreMeasureName(score.measure));
    const bool had = before && before->best.contains(name);
    if (!now) return had ? scoreText(score.measure, before->best.at(name)) : QString();
    if (!had) return QObject::tr("first: %1 is your best").arg(scoreText(score.measure, *now));
    const double old = before->best.at(name);
    const bool better = score.higherIsBetter ? *now > old : *now < old;
    return better ? QObject::tr("new best (was %1)").arg(scoreText(score.measure, old))
                  : QObject::tr("best %1").arg(scoreText(score.measure, old));
}

constexpr int kWhatColumnMin_px = 220;
constexpr int kWhatColumnMax_px = 420;

// The figures' columns fit their texts; the objectives' column takes the rest and wraps.
void fitColumns(QTableWidget* table) {
    QHeaderView* header = table->horizontalHeader();
    header->setSectionResizeMode(0, QHeaderView::Stretch);
    header->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
}

// Wide enough for both figures' columns whole and the objectives at a readable width.
int dialogWidth(QTableWidget* table) {
    const auto widest = [table](int column) {
        int width = table->horizontalHeader()->sectionSizeHint(column);
        for (int row = 0; row < table->rowCount(); ++row)
            width = std::max(
                width,
                table->fontMetrics().horizontalAdvance(table->item(row, column)->text()) + 16);
        return width;
    };
    return std::clamp(widest(0), kWhatColumnMin_px, kWhatColumnMax_px) + widest(1) + widest(2) + 64;
}

} // namespace

MissionResultDialog::MissionResultDialog(const Mission& mission, const MissionProgress& progress,
                                         const std::vector<std::optional<double>>& scores,
                                         const std::optional<MissionRecord>& before, bool hasNext,
                                         QWidget* parent)
    : QDialog(parent), table_(new QTableWidget(0, 3)), next_(new QPushButton(tr("&Next Mission"))),
      close_(new QPushButton(tr("&Close"))) {
    setObjectName(QStringLiteral("missionResultDialog"));
    setWindowTitle(tr("Mission passed"));
    table_->setObjectName(QStringLiteral("missionResultTable"));
    next_->setObjectName(QStringLiteral("missionNextButton"));
    close_->setObjectName(QStringLiteral("missionCloseButton"));

    const double at_s = static_cast<double>(progress.decidedTick) * kTickSeconds;
    auto* heading = new QLabel(
        tr("<h2>%1: passed</h2><p>All objectives met at T+%2 s.%3</p>")
            .arg(QString::fromStdString(mission.title).toHtmlEscaped())
            .arg(at_s, 0, 'f', 3)
            .arg(before && before->passed ? QString() : tr(" A first pass: it is marked done.")));
    heading->setObjectName(QStringLiteral("missionResultHeading"));
    heading->setWordWrap(true);

    table_->setHorizontalHeaderLabels({tr("What"), tr("This flight"), tr("Personal best")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // The objective's text wraps in its column; the two figures' columns are as wide as their
    // longest text, so "new best (was 0.200 t)" is never cut.
    table_->setWordWrap(true);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    for (std::size_t i = 0; i < mission.objectives.size() && i < kMaxMissionObjectives; ++i)
        addRow(
            table_, QString::fromStdString(mission.objectives[i].text),
            tr("met at T+%1 s")
                .arg(static_cast<double>(progress.objectives[i].metTick) * kTickSeconds, 0, 'f', 3),
            QString());
    for (std::size_t i = 0; i < mission.scores.size(); ++i) {
        const MissionScore& score = mission.scores[i];
        const std::optional<double> now = i < scores.size() ? scores[i] : std::nullopt;
        addRow(table_, scoreTitle(score.measure),
               now ? scoreText(score.measure, *now) : QStringLiteral("—"),
               bestColumn(score, now, before));
    }
    if (mission.scores.empty())
        addRow(table_, tr("Score"), tr("this mission is not scored"), QString());
    fitColumns(table_);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(next_);
    buttons->addWidget(close_);
    next_->setVisible(hasNext);
    close_->setDefault(true);
    auto* column = new QVBoxLayout(this);
    column->addWidget(heading);
    column->addWidget(table_, 1);
    column->addLayout(buttons);
    resize(dialogWidth(table_), 340);

    connect(close_, &QPushButton::clicked, this, &QDialog::accept);
    connect(next_, &QPushButton::clicked, this, [this] {
        emit nextRequested();
        accept();
    });
}

} // namespace ofs::ide
