// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/breakpoints_dock.h"

#include "ide/debugger/breakpoints_model.h"
#include "ide/theme.h"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

namespace ofs::ide {

BreakpointsDock::BreakpointsDock(BreakpointsModel* model, QWidget* parent)
    : QDockWidget(tr("Breakpoints"), parent), model_(model), view_(new QTableView),
      message_(new QLabel), removeButton_(new QToolButton) {
    setObjectName(QStringLiteral("breakpointsDock"));
    view_->setModel(model_);
    // Conditions are edited in their cells: rows a little taller, for the line edit.
    setUpCompactTable(*view_, 4);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    view_->setWordWrap(false);
    configureColumns();

    auto* addWatch = new QToolButton;
    addWatch->setText(tr("+ Watchpoint…"));
    addWatch->setToolTip(tr("Stop when the program writes to an address (optionally: when it "
                            "takes a value)"));
    auto* addFlight = new QToolButton;
    addFlight->setText(tr("+ Flight Watchpoint…"));
    addFlight->setToolTip(tr("Stop the flight when a condition becomes true, at an event, or "
                             "when a command is carried out"));
    removeButton_->setText(tr("Remove"));
    removeButton_->setToolTip(tr("Remove the selected breakpoint or watchpoint (Delete)"));
    connect(addWatch, &QToolButton::clicked, this, &BreakpointsDock::addWatchpoint);
    connect(addFlight, &QToolButton::clicked, this, &BreakpointsDock::addFlightWatchpoint);
    connect(removeButton_, &QToolButton::clicked, this, &BreakpointsDock::removeSelected);
    auto* remove = new QAction(this);
    remove->setShortcut(QKeySequence::Delete);
    remove->setShortcutContext(Qt::WidgetShortcut);
    connect(remove, &QAction::triggered, this, &BreakpointsDock::removeSelected);
    view_->addAction(remove);

    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setText(tr("F9 sets a line breakpoint; double-click a Condition to edit it."));

    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(4, 2, 4, 2);
    buttons->addWidget(addWatch);
    buttons->addWidget(addFlight);
    buttons->addWidget(removeButton_);
    buttons->addStretch();
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addLayout(buttons);
    layout->addWidget(view_, 1);
    layout->addWidget(message_);
    message_->setContentsMargins(6, 2, 6, 2);
    setWidget(body);

    connect(view_, &QAbstractItemView::activated, this, [this](const QModelIndex& index) {
        if (const auto line = model_->lineAt(index.row()))
            emit lineActivated(line->first, line->second);
    });
    connect(model_, &BreakpointsModel::editRefused, this, &BreakpointsDock::showMessage);
    connect(model_, &QAbstractItemModel::modelReset, this, &BreakpointsDock::configureColumns);
}

void BreakpointsDock::configureColumns() {
    QHeaderView* header = view_->horizontalHeader();
    header->setSectionResizeMode(BreakpointsModel::KindColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(BreakpointsModel::LocationColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(BreakpointsModel::AddressColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(BreakpointsModel::ConditionColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(BreakpointsModel::HitsColumn, QHeaderView::ResizeToContents);
}

void BreakpointsDock::showMessage(const QString& text) {
    message_->setText(text);
}

std::optional<QString> BreakpointsDock::ask(const QString& title, const QString& label) {
    if (prompt_) return prompt_(title, label);
    bool ok = false;
    const QString text = QInputDialog::getText(this, title, label, QLineEdit::Normal, {}, &ok);
    return ok ? std::optional<QString>(text) : std::nullopt;
}

void BreakpointsDock::addWatchpoint() {
    const auto text =
        ask(tr("Add watchpoint"),
            tr("ADDRESS[, SIZE][ == VALUE], e.g. 0x100, 0x100, 4 == 42 or counter == 10\n"
               "(size 4 unless given; a value is a byte for size 1, an int32 "
               "for 4, a double for 8)"));
    if (!text || text->trimmed().isEmpty()) return;
    QString error;
    if (model_->addMemoryWatch(*text, &error))
        showMessage(tr("Watching %1").arg(text->trimmed()));
    else
        showMessage(tr("Not a watchpoint: %1").arg(error));
}

void BreakpointsDock::addFlightWatchpoint() {
    const auto text =
        ask(tr("Add flight watchpoint"),
            tr("Stop the flight when…\n  a condition becomes true: altitude < 50, TM_VSPEED < 0\n"
               "  an event happens: event apogee (lift-off, engine-cut-off, perigee, impact, …)\n"
               "  a command is carried out: cmd 1 or cmd CMD_THRUST"));
    if (!text || text->trimmed().isEmpty()) return;
    QString error;
    if (model_->addFlightWatch(*text, &error))
        showMessage(tr("Flight watchpoint: %1").arg(text->trimmed()));
    else
        showMessage(tr("Not a flight watchpoint: %1").arg(error));
}

int BreakpointsDock::selectedRow() const {
    const QModelIndexList rows = view_->selectionModel()->selectedRows();
    return rows.isEmpty() ? view_->currentIndex().row() : rows.first().row();
}

void BreakpointsDock::removeSelected() {
    model_->removeEntry(selectedRow());
}

} // namespace ofs::ide
