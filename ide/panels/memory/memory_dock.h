// SPDX-License-Identifier: GPL-3.0-or-later
// The Memory dock: the hex view with an address box and follow-PC, a legend of the regions,
// and the telemetry block as named values.
#pragma once

#include "ide/theme.h"
#include "vm/program.h"

#include <QDockWidget>

#include <optional>

class QCheckBox;
class QLabel;
class QLineEdit;
class QTableView;
class QTabWidget;

namespace ofs::ide {

class MemoryModel;
class TelemetryBlockModel;

class MemoryDock : public QDockWidget {
    Q_OBJECT
public:
    MemoryDock(MemoryModel* memory, TelemetryBlockModel* telemetry, QWidget* parent = nullptr);

    // "1234", "0x4d2", a label or constant of `program`, or a predefined name (TM_ALTITUDE).
    static std::optional<std::uint32_t> parseAddress(const QString& text,
                                                     const vm::Program* program);

    void setProgram(const vm::Program* program) { program_ = program; }
    void showAddress(std::uint32_t address);
    // Called with each snapshot's PC; scrolls there when follow-PC is on.
    void setPc(std::uint32_t pc);
    bool followPc() const;
    void setFollowPc(bool follow);
    void setTheme(Theme theme);

    QTableView* hexView() const { return hexView_; }
    // The dock width that shows the 16 hex columns and the text column without clipping.
    int hexWidthHint() const;
    QTableView* telemetryView() const { return telemetryView_; }
    QTabWidget* tabs() const { return tabs_; }
    QLineEdit* addressBox() const { return addressBox_; }

signals:
    void watchRequested(std::uint32_t address, std::uint32_t size);
    void clearWatchesRequested();

private:
    void goToTypedAddress();

    MemoryModel* memory_;
    const vm::Program* program_ = nullptr;
    QTabWidget* tabs_;
    QTableView* hexView_;
    QTableView* telemetryView_;
    QLineEdit* addressBox_;
    QCheckBox* followPc_;
    QLabel* legend_[5] = {};
};

} // namespace ofs::ide
