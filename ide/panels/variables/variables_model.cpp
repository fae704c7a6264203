// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/variables/variables_model.h"

#include "pl0/compiler.h"

#include <algorithm>

namespace ofs::ide {

namespace {

std::span<const std::uint8_t> bytes(const QByteArray& memory) {
    return {reinterpret_cast<const std::uint8_t*>(memory.constData()),
            static_cast<std::size_t>(memory.size())};
}

QString text(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

VariablesModel::VariablesModel(QObject* parent) : QAbstractTableModel(parent) {}

void VariablesModel::setState(std::shared_ptr<const pl0::Pl0Program> program,
                              const QByteArray& memory, const vm::Registers& registers,
                              bool markChanges) {
    const bool sameProgram = program == program_;
    program_ = std::move(program);
    memory_ = memory;
    const std::size_t depthBefore = frames_.size();
    frames_ = program_ ? pl0::frames(program_->compiled.debug, program_->program, bytes(memory_),
                                     registers)
                       : std::vector<pl0::FrameInfo>{};
    // A pick in the call stack stays while the calls below it do; else the innermost.
    if (!sameProgram || frames_.size() != depthBefore ||
        selected_ >= static_cast<int>(frames_.size()))
        selected_ = 0;
    if (!sameProgram) previous_.clear();
    rebuild(markChanges && sameProgram);
    emit framesChanged();
}

void VariablesModel::clear() {
    program_.reset();
    frames_.clear();
    previous_.clear();
    selected_ = 0;
    rebuild(false);
    emit framesChanged();
}

void VariablesModel::setTheme(Theme theme) {
    theme_ = theme;
    if (!rows_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

void VariablesModel::selectFrame(int index) {
    if (index < 0 || index >= static_cast<int>(frames_.size()) || index == selected_) return;
    selected_ = index;
    rebuild(false);
}

QString VariablesModel::frameText(int index) const {
    if (!program_ || index < 0 || index >= static_cast<int>(frames_.size())) return {};
    const pl0::FrameInfo& f = frames_[static_cast<std::size_t>(index)];
    const int line = program_->sourceLineAt(f.pc);
    const QString where = f.routine ? text(f.routine->signature) : tr("main program");
    return line > 0 ? tr("%1, line %2").arg(where).arg(line) : where;
}

void VariablesModel::addVariables(const std::vector<pl0::VariableInfo>& vars,
                                  const pl0::FrameInfo& frame, const QString& scope,
                                  const QString& what) {
    for (const pl0::VariableInfo& v : vars) {
        Row row;
        row.name = text(v.name);
        row.type = QString::fromLatin1(pl0::typeName(v.type));
        row.value = text(pl0::formatValue(v, frame, bytes(memory_)));
        row.key = scope + QLatin1Char('.') + row.name;
        const auto at = pl0::addressOf(v, frame);
        row.tip =
            tr("%1 '%2' (%3), declared on line %4%5")
                .arg(what, row.name, row.type)
                .arg(v.line)
                .arg(at ? tr(", at 0x%1").arg(*at, 4, 16, QLatin1Char('0')).toUpper() : QString());
        rows_.push_back(std::move(row));
    }
}

void VariablesModel::rebuild(bool markChanges) {
    std::vector<Row> before = std::move(rows_);
    rows_.clear();
    if (program_) {
        const pl0::DebugInfo& info = program_->compiled.debug;
        if (!frames_.empty()) {
            const pl0::FrameInfo& f = frames_[static_cast<std::size_t>(selected_)];
            if (f.routine) {
                rows_.push_back(Row{frameText(selected_), {}, {}, {}, {}, true});
                // A frame is one call: the same routine at the same frame pointer.
                const QString scope =
                    text(f.routine->label) + QLatin1Char('@') + QString::number(f.fp);
                addVariables(f.routine->parameters, f, scope, tr("parameter"));
                addVariables(f.routine->locals, f, scope, tr("local variable"));
            }
        }
        if (!info.globals.empty()) {
            rows_.push_back(Row{tr("Globals"), {}, {}, {}, {}, true});
            addVariables(info.globals, pl0::FrameInfo{}, QStringLiteral("global"),
                         tr("global variable"));
        }
    }
    QHash<QString, QString> now;
    for (Row& row : rows_) {
        if (row.header) continue;
        const auto before = previous_.constFind(row.key);
        row.changed = markChanges && before != previous_.constEnd() && *before != row.value;
        now.insert(row.key, row.value);
    }
    // A step compares with the values before it; a frame picked in the call stack adds its
    // own for the next step.
    if (markChanges) previous_.clear();
    for (auto it = now.constBegin(); it != now.constEnd(); ++it)
        previous_.insert(it.key(), it.value());
    // The same rows with new values (a step, a running flight) keep the view's scroll and
    // selection; other rows (a call, a return) are a new table.
    const bool sameRows = std::equal(
        before.begin(), before.end(), rows_.begin(), rows_.end(), [](const Row& a, const Row& b) {
            return a.header == b.header && a.key == b.key && a.name == b.name;
        });
    if (sameRows) {
        if (!rows_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    std::vector<Row> fresh = std::move(rows_);
    rows_ = std::move(before); // what the views still show until the reset begins
    beginResetModel();
    rows_ = std::move(fresh);
    endResetModel();
}

bool VariablesModel::isChanged(int row) const {
    return row >= 0 && row < rowCount() && rows_[static_cast<std::size_t>(row)].changed;
}

bool VariablesModel::isHeader(int row) const {
    return row >= 0 && row < rowCount() && rows_[static_cast<std::size_t>(row)].header;
}

int VariablesModel::rowOf(const QString& name) const {
    for (int r = 0; r < rowCount(); ++r)
        if (!isHeader(r) &&
            rows_[static_cast<std::size_t>(r)].name.compare(name, Qt::CaseInsensitive) == 0)
            return r;
    return -1;
}

int VariablesModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int VariablesModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant VariablesModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const Row& row = rows_[static_cast<std::size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        if (row.header) return index.column() == NameColumn ? row.name : QString();
        return index.column() == NameColumn   ? row.name
               : index.column() == TypeColumn ? row.type
                                              : row.value;
    case Qt::TextAlignmentRole:
        return index.column() == ValueColumn && !row.header
                   ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                   : QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    case Qt::BackgroundRole:
        if (row.changed) return themeColors(theme_).changed;
        if (row.header) return themeColors(theme_).margin;
        return {};
    case Qt::FontRole: {
        QFont font = monospaceFont(9);
        font.setBold(row.header || row.changed);
        font.setItalic(row.header);
        return font;
    }
    case Qt::ToolTipRole:
        return row.header ? QVariant() : QVariant(row.tip);
    }
    return {};
}

QVariant VariablesModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case NameColumn:
        return tr("Name");
    case TypeColumn:
        return tr("Type");
    case ValueColumn:
        return tr("Value");
    }
    return {};
}

} // namespace ofs::ide
