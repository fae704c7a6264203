// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/variables/variables_dock.h"

#include "ide/panels/variables/variables_model.h"
#include "ide/theme.h"

#include <QFontMetrics>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace ofs::ide {

VariablesDock::VariablesDock(VariablesModel* model, QWidget* parent)
    : QDockWidget(tr("Variables"), parent), model_(model), note_(new QLabel(this)),
      view_(new QTableView(this)), calls_(new QListWidget(this)) {
    setObjectName(QStringLiteral("variablesDock"));
    view_->setObjectName(QStringLiteral("variablesView"));
    view_->setModel(model);
    setUpCompactTable(*view_);
    auto* header = view_->horizontalHeader();
    header->setSectionResizeMode(VariablesModel::NameColumn, QHeaderView::Interactive);
    header->setSectionResizeMode(VariablesModel::TypeColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(VariablesModel::ValueColumn, QHeaderView::Stretch);
    calls_->setObjectName(QStringLiteral("pl0CallStackList"));
    calls_->setFont(monospaceFont(9));
    note_->setObjectName(QStringLiteral("variablesNote"));
    note_->setWordWrap(true);
    connect(model, &VariablesModel::framesChanged, this, &VariablesDock::refreshCalls);
    connect(model, &QAbstractItemModel::modelReset, this, &VariablesDock::layOutRows);
    connect(calls_, &QListWidget::currentRowChanged, model, &VariablesModel::selectFrame);

    auto* upper = new QWidget(this);
    auto* upperLayout = new QVBoxLayout(upper);
    upperLayout->setContentsMargins(0, 0, 0, 0);
    upperLayout->setSpacing(2);
    upperLayout->addWidget(note_);
    upperLayout->addWidget(view_);
    auto* lower = new QWidget(this);
    auto* layout = new QVBoxLayout(lower);
    layout->setContentsMargins(0, 2, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(new QLabel(tr("Call stack (click a call to see its variables):"), this));
    layout->addWidget(calls_);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(upper);
    split->addWidget(lower);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    setWidget(split);
    refreshCalls();
    layOutRows();
}

// A header row ("fact(n: integer): integer, line 6", "Globals") spans the table; the names'
// column is as wide as the longest name, so the values keep the room.
void VariablesDock::layOutRows() {
    view_->clearSpans();
    QFont bold = monospaceFont(9);
    bold.setBold(true);
    const QFontMetrics metrics(bold);
    int widest = metrics.horizontalAdvance(tr("Name"));
    for (int row = 0; row < model_->rowCount(); ++row) {
        if (model_->isHeader(row)) {
            view_->setSpan(row, 0, 1, VariablesModel::ColumnCount);
            continue;
        }
        const QString name =
            model_->data(model_->index(row, VariablesModel::NameColumn), Qt::DisplayRole)
                .toString();
        widest = std::max(widest, metrics.horizontalAdvance(name));
    }
    view_->setColumnWidth(VariablesModel::NameColumn, widest + 16);
}

void VariablesDock::setContext(const VariablesContext& context) {
    if (context.debugged == context_.debugged && context.current == context_.current &&
        context.currentPl0 == context_.currentPl0)
        return;
    context_ = context;
    refreshCalls();
}

QString VariablesDock::noteText() const {
    const VariablesContext& c = context_;
    const bool currentDebugged = !c.current.isEmpty() && c.current == c.debugged;
    if (model_->hasProgram()) {
        if (c.current.isEmpty() || currentDebugged) return {};
        const QString whose = c.debugged.isEmpty()
                                  ? tr("the program being debugged")
                                  : tr("%1, the program being debugged").arg(c.debugged);
        return tr("Variables of %1 (the current tab is %2).").arg(whose, c.current);
    }
    if (c.current.isEmpty())
        return tr("Debug a Flight PL/0 program (.pl0) to see its variables here.");
    if (!c.currentPl0) {
        const QString text = tr("%1 is assembly: it has no Flight PL/0 variables. Its values are "
                                "in the Registers and Memory docks.")
                                 .arg(c.current);
        return c.debugged.isEmpty() || currentDebugged
                   ? text
                   : text + QLatin1Char(' ') +
                         tr("(%1 is the program being debugged.)").arg(c.debugged);
    }
    return tr("Start %1 (F5) or step into it to see its variables here.").arg(c.current);
}

void VariablesDock::refreshCalls() {
    const QString note = noteText();
    note_->setText(note);
    note_->setVisible(!note.isEmpty());
    const QSignalBlocker quiet(calls_);
    const int count = static_cast<int>(model_->frames().size());
    while (calls_->count() > count)
        delete calls_->takeItem(calls_->count() - 1);
    for (int i = 0; i < count; ++i) {
        if (i >= calls_->count()) calls_->addItem(QString());
        calls_->item(i)->setText(model_->frameText(i));
    }
    calls_->setCurrentRow(count > 0 ? model_->selectedFrame() : -1);
}

} // namespace ofs::ide
