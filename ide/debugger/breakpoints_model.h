// SPDX-License-Identifier: GPL-3.0-or-later
// Everything that can stop a run, as one table (like Qt Creator's Breakpoints view): the line
// breakpoints in the open editors' margins, memory watchpoints and flight watchpoints. Each
// row can be enabled or disabled (its checkbox), its condition edited, and removed.
//
// Line breakpoints live in the editors' margins (markers move with the text); this model shows
// them and edits them through the editor. Watchpoints live here; watchpointsChanged() tells
// the debugger to hand the enabled ones to the simulation.
#pragma once

#include "ide/debugger/debug_points.h"
#include "ide/sim/sim_snapshot.h"

#include <QAbstractTableModel>
#include <QHash>
#include <QPointer>

#include <functional>
#include <optional>
#include <vector>

namespace ofs::ide {

class CodeEditor;

class BreakpointsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        KindColumn,
        LocationColumn,
        AddressColumn,
        ConditionColumn,
        HitsColumn,
        ColumnCount
    };
    enum class Kind { Line, Memory, Flight };

    explicit BreakpointsModel(QObject* parent = nullptr);

    // Whose labels and constants watchpoints may name (the running program, or the one being
    // edited); none when it returns nullptr.
    void setProgramSource(std::function<const vm::Program*()> source) {
        programSource_ = std::move(source);
    }
    // The editors whose margins are listed; call again when their breakpoints change.
    void setEditors(const QList<CodeEditor*>& editors);
    void refreshLines();

    // Watchpoints from text (see engine/conditions/watchpoints.h); false and `error` when it is not
    // one.
    bool addMemoryWatch(const QString& text, QString* error = nullptr);
    bool addMemoryWatch(const MemoryWatch& watch, QString* error = nullptr);
    bool addFlightWatch(const QString& text, QString* error = nullptr);
    void removeMemoryWatches();

    Kind kindAt(int row) const;
    bool isEnabled(int row) const;
    bool setEnabled(int row, bool enabled);
    // The condition column's text; for memory watchpoints the value (`42`, or empty for any
    // write). False and `error` when it does not parse: nothing changes then.
    bool setConditionText(int row, const QString& text, QString* error = nullptr);
    QString conditionText(int row) const;
    void removeEntry(int row);
    int hits(int row) const;
    // A line breakpoint's editor and line, for going there.
    std::optional<std::pair<CodeEditor*, int>> lineAt(int row) const;

    QList<MemoryWatchpoint> activeMemoryWatches() const;
    QList<FlightWatchpoint> activeFlightWatches() const;

    // Counts the stop a snapshot reports against the breakpoint or watchpoint that made it,
    // which is then shown in bold; `editor` is the one whose program runs.
    void noteStop(const SimSnapshot& snapshot, const CodeEditor* editor);
    void resetHits();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

signals:
    void watchpointsChanged();
    void editRefused(const QString& message);

private:
    struct LineRow {
        QPointer<CodeEditor> editor;
        int line = 0;
        bool enabled = true;
        QString condition;
        std::optional<quint32> address;
    };
    struct MemoryRow {
        int id = 0;
        bool enabled = true;
        MemoryWatch watch;
        int hits = 0;
    };
    struct FlightRow {
        int id = 0;
        bool enabled = true;
        FlightWatch watch;
        int hits = 0;
    };

    // Rows: line breakpoints, then memory watchpoints, then flight watchpoints.
    int memoryRow(int row) const { return row - static_cast<int>(lines_.size()); }
    int flightRow(int row) const { return memoryRow(row) - static_cast<int>(memory_.size()); }
    QVariant lineData(const LineRow& r, int column, int role) const;
    QVariant memoryData(const MemoryRow& r, int column, int role) const;
    QVariant flightData(const FlightRow& r, int column, int role) const;
    int lineHits(const LineRow& r) const;
    const vm::Program* program() const { return programSource_ ? programSource_() : nullptr; }
    bool firedAt(int row) const; // made the latest stop: shown in bold
    void changed(int row);

    QList<QPointer<CodeEditor>> editors_;
    std::vector<LineRow> lines_;
    std::vector<MemoryRow> memory_;
    std::vector<FlightRow> flight_;
    QHash<QPair<const CodeEditor*, int>, int> lineHits_;
    QPair<const CodeEditor*, int> firedLine_{nullptr, 0};
    int firedWatch_ = -1;
    int nextId_ = 1;
    std::function<const vm::Program*()> programSource_;
};

} // namespace ofs::ide
