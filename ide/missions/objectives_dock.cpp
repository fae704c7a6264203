// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/missions/objectives_dock.h"

#include "ide/missions/objectives_model.h"
#include "ide/theme.h"
#include "ide/wrapping_label.h"

#include "engine/physics/units.h"

#include <QApplication>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QVBoxLayout>

namespace ofs::ide {

namespace {

// A hold's progress as a bar behind its text ("held 1,234 of 6,000 s").
class HoldBarDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void paint(QPainter* painter, const QStyleOptionViewItem& option,
               const QModelIndex& index) const override {
        const QVariant fraction = index.data(ObjectivesModel::kHoldFractionRole);
        if (!fraction.isValid()) {
            QStyledItemDelegate::paint(painter, option, index);
            return;
        }
        QStyleOptionProgressBar bar;
        bar.rect = option.rect.adjusted(2, 2, -2, -2);
        bar.minimum = 0;
        bar.maximum = 1000;
        bar.progress = static_cast<int>(fraction.toDouble() * 1000.0);
        bar.text = index.data(Qt::DisplayRole).toString();
        bar.textVisible = true;
        bar.state = option.state | QStyle::State_Horizontal;
        const QWidget* widget = option.widget;
        QStyle* style = widget ? widget->style() : QApplication::style();
        style->drawControl(QStyle::CE_ProgressBar, &bar, painter, widget);
    }
};

QString failureConditions(const Mission& mission) {
    QStringList parts;
    for (const MissionFailure& f : mission.failures)
        parts << QString::fromStdString(f.text).toHtmlEscaped();
    parts << QObject::tr("the time limit, T+%1 s").arg(mission.tMax_s, 0, 'f', 0);
    return QObject::tr("<b>Fails if</b> %1.").arg(parts.join(QStringLiteral("; ")));
}

} // namespace

ObjectivesDock::ObjectivesDock(QWidget* parent)
    : QDockWidget(tr("Mission"), parent), model_(new ObjectivesModel(this)), title_(new QLabel),
      status_(new QLabel), banner_(new QFrame), bannerText_(new WrappingLabel),
      stepBack_(new QPushButton(tr("Step Back"))), refly_(new QPushButton(tr("Re-fly from Here"))),
      briefing_(new QPushButton(tr("Briefing…"))), leave_(new QPushButton(tr("Leave"))),
      table_(new QTableView), failures_(new WrappingLabel), empty_(new WrappingLabel),
      body_(new QWidget) {
    setObjectName(QStringLiteral("missionDock"));
    title_->setObjectName(QStringLiteral("missionTitle"));
    status_->setObjectName(QStringLiteral("missionStatus"));
    banner_->setObjectName(QStringLiteral("missionFailureBanner"));
    bannerText_->setObjectName(QStringLiteral("missionFailureReason"));
    stepBack_->setObjectName(QStringLiteral("missionStepBackButton"));
    refly_->setObjectName(QStringLiteral("missionReflyButton"));
    briefing_->setObjectName(QStringLiteral("missionBriefingButton"));
    leave_->setObjectName(QStringLiteral("missionLeaveButton"));
    table_->setObjectName(QStringLiteral("missionObjectives"));

    QFont big = title_->font();
    big.setPointSizeF(big.pointSizeF() * 1.25);
    big.setBold(true);
    title_->setFont(big);
    auto* head = new QHBoxLayout;
    head->addWidget(title_, 1);
    head->addWidget(briefing_);
    briefing_->setToolTip(tr("The briefing and the hints (Missions window)"));
    head->addWidget(leave_);
    leave_->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
    leave_->setToolTip(tr("Leave the mission: fly on in its world, nothing judged "
                          "(Missions ▸ Leave Mission)"));

    // The failure banner: the reason, and the way back to just before it.
    banner_->setFrameShape(QFrame::StyledPanel);
    banner_->setAutoFillBackground(true);
    banner_->setStyleSheet(QStringLiteral("#missionFailureBanner { background: #b3261e; "
                                          "border-radius: 4px; } #missionFailureBanner QLabel "
                                          "{ color: white; }"));
    bannerText_->setWordWrap(true);
    stepBack_->setToolTip(tr("Go back in time to just before the failure (time travel)"));
    refly_->setToolTip(tr("Go back to just before the failure and fly on from there with the "
                          "program as the editor has it now"));
    auto* bannerLayout = new QVBoxLayout(banner_);
    bannerLayout->addWidget(bannerText_);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(stepBack_);
    buttons->addWidget(refly_);
    bannerLayout->addLayout(buttons);
    banner_->hide();

    table_->setModel(model_);
    table_->setItemDelegateForColumn(ObjectivesModel::MetColumn, new HoldBarDelegate(table_));
    setUpCompactTable(*table_);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setFocusPolicy(Qt::NoFocus); // nothing to select: the keys stay with the flight
    table_->horizontalHeader()->setSectionResizeMode(ObjectivesModel::MarkColumn,
                                                     QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(ObjectivesModel::ObjectiveColumn,
                                                     QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(ObjectivesModel::MetColumn,
                                                     QHeaderView::Fixed);
    table_->horizontalHeader()->resizeSection(
        ObjectivesModel::MetColumn,
        fontMetrics().horizontalAdvance(QStringLiteral("held 9,999 of 9,999 s")) + 24);
    // An objective's text wraps, its row as high as it needs, rather than being cut short.
    table_->setWordWrap(true);
    table_->setTextElideMode(Qt::ElideNone);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    failures_->setWordWrap(true);
    failures_->setTextFormat(Qt::RichText);

    auto* column = new QVBoxLayout(body_);
    column->addLayout(head);
    column->addWidget(status_);
    column->addWidget(banner_);
    column->addWidget(table_, 1);
    column->addWidget(failures_);

    empty_->setObjectName(QStringLiteral("missionNone"));
    empty_->setWordWrap(true);
    empty_->setAlignment(Qt::AlignCenter);
    empty_->setText(tr("No mission in this flight. Missions ▸ Missions… (Ctrl+Shift+M) picks one "
                       "and Start flies it."));
    auto* outer = new QWidget;
    auto* stack = new QVBoxLayout(outer);
    stack->addWidget(empty_);
    stack->addWidget(body_);
    body_->hide();
    setWidget(outer);

    connect(stepBack_, &QPushButton::clicked, this, &ObjectivesDock::stepBackRequested);
    connect(refly_, &QPushButton::clicked, this, &ObjectivesDock::reflyRequested);
    connect(briefing_, &QPushButton::clicked, this, &ObjectivesDock::briefingRequested);
    connect(leave_, &QPushButton::clicked, this, &ObjectivesDock::leaveRequested);
}

void ObjectivesDock::showMission(const Mission* mission) {
    empty_->setVisible(mission == nullptr);
    body_->setVisible(mission != nullptr);
    if (!mission) return;
    title_->setText(QString::fromStdString(mission->title));
    failures_->setText(failureConditions(*mission));
}

void ObjectivesDock::setSnapshot(const SimSnapshot& s) {
    if (s.mission.get() != model_->mission()) {
        model_->setMission(s.mission);
        showMission(s.mission.get());
    }
    if (!s.mission) return;
    model_->setProgress(s.missionProgress, s.ticks);
    showStatus(s);
}

void ObjectivesDock::showStatus(const SimSnapshot& s) {
    const MissionProgress& p = s.missionProgress;
    const double decided_s = static_cast<double>(p.decidedTick) * kTickSeconds;
    int met = 0;
    for (int row = 0; row < model_->rowCount(); ++row)
        met += model_->isMet(row) ? 1 : 0;
    switch (p.status) {
    case MissionStatus::Flying:
        status_->setText(tr("%1 of %2 objectives met · T+%3 s")
                             .arg(met)
                             .arg(model_->rowCount())
                             .arg(s.t_s, 0, 'f', 3));
        break;
    case MissionStatus::Passed:
        status_->setText(tr("<b>Passed</b> at T+%1 s").arg(decided_s, 0, 'f', 3));
        break;
    case MissionStatus::Failed:
        status_->setText(tr("<b>Failed</b> at T+%1 s").arg(decided_s, 0, 'f', 3));
        break;
    }
    const bool failed = p.status == MissionStatus::Failed;
    if (failed)
        bannerText_->setText(
            tr("<b>Mission failed:</b> %1")
                .arg(QString::fromStdString(missionReason(*s.mission, p)).toHtmlEscaped()));
    banner_->setVisible(failed);
    // Back from the launch pad's first moment there is nothing to go back to.
    stepBack_->setEnabled(failed && s.canTravel && p.decidedTick > 0);
    refly_->setEnabled(failed && s.canTravel && p.decidedTick > 0);
}

} // namespace ofs::ide
