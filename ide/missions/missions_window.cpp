// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/missions/missions_window.h"

#include "engine/io/mission_file.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QSplitter>
#include <QTextBrowser>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace ofs::ide {

namespace {

QString hintsKey(const QString& id) {
    return QStringLiteral("missions/hintsShown/") + id;
}

// "propellant 1.234 t, 96 bytes": each best the progress file keeps, in the mission's units.
QString bestText(const MissionRecord& record) {
    QStringList parts;
    for (const auto& [name, value] : record.best) {
        const auto measure = scoreMeasureFromName(name);
        parts << (measure ? scoreText(*measure, value) : QString::number(value));
    }
    return parts.join(QStringLiteral(", "));
}

} // namespace

MissionsWindow::MissionsWindow(const MissionCatalog* catalog, QWidget* parent)
    : QWidget(parent, Qt::Window), catalog_(catalog), ladder_(new QTreeWidget),
      briefing_(new QTextBrowser), hints_(new QTextBrowser),
      hintButton_(new QPushButton(tr("Show a &Hint"))), startButton_(new QPushButton(tr("&Start"))),
      progressNote_(new QLabel) {
    setObjectName(QStringLiteral("missionsWindow"));
    setWindowTitle(tr("Missions — OFS"));
    ladder_->setObjectName(QStringLiteral("missionLadder"));
    briefing_->setObjectName(QStringLiteral("missionBriefing"));
    hints_->setObjectName(QStringLiteral("missionHints"));
    hintButton_->setObjectName(QStringLiteral("missionHintButton"));
    startButton_->setObjectName(QStringLiteral("missionStartButton"));

    ladder_->setColumnCount(kColumnCount);
    ladder_->setHeaderLabels({tr("#"), tr("Mission"), tr("Done"), tr("Best")});
    ladder_->setRootIsDecorated(false);
    ladder_->setAllColumnsShowFocus(true);
    ladder_->header()->setStretchLastSection(true);
    int number = 0;
    for (const MissionEntry& e : catalog_->entries()) {
        auto* item = new QTreeWidgetItem(ladder_);
        item->setText(NumberColumn, QString::number(++number));
        item->setText(TitleColumn, e.mission ? QString::fromStdString(e.mission->title) : e.id);
        item->setData(TitleColumn, Qt::UserRole, e.id);
        item->setTextAlignment(DoneColumn, Qt::AlignCenter);
        if (!e.mission) item->setToolTip(TitleColumn, e.error);
    }
    for (int c = NumberColumn; c < BestColumn; ++c)
        ladder_->resizeColumnToContents(c);
    ladder_->setColumnWidth(TitleColumn, ladder_->columnWidth(TitleColumn) + 24);

    hints_->setMaximumHeight(fontMetrics().height() * 7);
    hints_->setPlaceholderText(tr("Stuck? Show a hint: they come one at a time."));
    startButton_->setDefault(true);
    startButton_->setToolTip(tr("Load the mission's scenario and its starter program into a new "
                                "tab; F5 then flies it against the mission"));
    progressNote_->setWordWrap(true);
    progressNote_->setText(tr("Done marks: %1 (the same file as ofs-cli missions)")
                               .arg(QString(MissionCatalog::progressFilePath()).toHtmlEscaped()));
    progressNote_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* right = new QWidget;
    auto* column = new QVBoxLayout(right);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(briefing_, 1);
    column->addWidget(new QLabel(tr("Hints")));
    column->addWidget(hints_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(hintButton_);
    buttons->addStretch(1);
    buttons->addWidget(startButton_);
    column->addLayout(buttons);

    auto* splitter = new QSplitter;
    splitter->addWidget(ladder_);
    splitter->addWidget(right);
    splitter->setStretchFactor(1, 1);
    auto* outer = new QVBoxLayout(this);
    outer->addWidget(splitter, 1);
    outer->addWidget(progressNote_);
    resize(980, 640);
    splitter->setSizes({340, 640});

    connect(ladder_, &QTreeWidget::currentItemChanged, this, &MissionsWindow::showSelected);
    connect(ladder_, &QTreeWidget::itemActivated, this, [this] { startButton_->click(); });
    connect(hintButton_, &QPushButton::clicked, this, &MissionsWindow::showNextHint);
    connect(startButton_, &QPushButton::clicked, this, [this] {
        if (const QString id = selectedId(); !id.isEmpty()) emit startRequested(id);
    });
    auto* close = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    connect(close, &QShortcut::activated, this, &QWidget::close);

    refreshProgress();
    // The first mission not yet done is where a student goes on.
    const auto progress = MissionCatalog::progress();
    QString first;
    for (const MissionEntry& e : catalog_->entries()) {
        const auto it = progress.find(e.id.toStdString());
        if (it == progress.end() || !it->second.passed) {
            first = e.id;
            break;
        }
    }
    if (first.isEmpty() && !catalog_->entries().isEmpty()) first = catalog_->entries().front().id;
    select(first);
}

void MissionsWindow::refreshProgress() {
    const auto progress = MissionCatalog::progress();
    for (int i = 0; i < ladder_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = ladder_->topLevelItem(i);
        const std::string id = item->data(TitleColumn, Qt::UserRole).toString().toStdString();
        const auto it = progress.find(id);
        const bool done = it != progress.end() && it->second.passed;
        item->setText(DoneColumn, done ? QStringLiteral("✓") : QString());
        item->setText(BestColumn, done ? bestText(it->second) : QString());
        item->setToolTip(DoneColumn, done ? tr("passed") : tr("not passed yet"));
    }
}

void MissionsWindow::select(const QString& id) {
    for (int i = 0; i < ladder_->topLevelItemCount(); ++i)
        if (ladder_->topLevelItem(i)->data(TitleColumn, Qt::UserRole).toString() == id) {
            ladder_->setCurrentItem(ladder_->topLevelItem(i));
            return;
        }
}

QString MissionsWindow::selectedId() const {
    const QTreeWidgetItem* item = ladder_->currentItem();
    return item ? item->data(TitleColumn, Qt::UserRole).toString() : QString();
}

void MissionsWindow::showSelected() {
    const QString id = selectedId();
    const auto mission = catalog_->find(id);
    startButton_->setEnabled(mission != nullptr);
    if (!mission) {
        const QTreeWidgetItem* item = ladder_->currentItem();
        briefing_->setPlainText(item ? item->toolTip(TitleColumn) : QString());
        hints_->clear();
        hintButton_->setEnabled(false);
        return;
    }
    briefing_->setMarkdown(QString::fromStdString(mission->briefing));
    showHints(*mission);
}

int MissionsWindow::hintsShown(const QString& id) const {
    return QSettings().value(hintsKey(id), 0).toInt();
}

void MissionsWindow::showHints(const Mission& mission) {
    const QString id = QString::fromStdString(mission.id);
    const int total = static_cast<int>(mission.hints.size());
    const int shown = std::clamp(hintsShown(id), 0, total);
    QString markdown;
    for (int i = 0; i < shown; ++i)
        markdown += QStringLiteral("%1. %2\n")
                        .arg(i + 1)
                        .arg(QString::fromStdString(mission.hints[static_cast<std::size_t>(i)]));
    hints_->setMarkdown(markdown);
    hintButton_->setEnabled(shown < total);
    hintButton_->setText(total == 0      ? tr("No hints")
                         : shown < total ? tr("Show a &Hint (%1 of %2)").arg(shown + 1).arg(total)
                                         : tr("All hints shown"));
}

void MissionsWindow::showNextHint() {
    const auto mission = catalog_->find(selectedId());
    if (!mission) return;
    const QString id = QString::fromStdString(mission->id);
    QSettings().setValue(hintsKey(id), hintsShown(id) + 1);
    showHints(*mission);
}

} // namespace ofs::ide
