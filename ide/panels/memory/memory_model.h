// SPDX-License-Identifier: GPL-3.0-or-later
// The VM's 64 KiB as a hex table, 16 bytes a row, with the byte-code, data, free space and the
// telemetry block told apart, the instruction at the PC marked and bytes the last step wrote
// in bold.
#pragma once

#include "ide/theme.h"
#include "vm/program.h"

#include <QAbstractTableModel>
#include <QByteArray>

#include <vector>

namespace ofs::ide {

class MemoryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum class Region : std::uint8_t { Free, Code, Data, Telemetry };
    static constexpr int kBytesPerRow = 16;
    static constexpr int kAsciiColumn = kBytesPerRow;

    explicit MemoryModel(QObject* parent = nullptr);

    void setProgram(const vm::Program& program);
    // `markChanges` false (a fresh load): nothing is marked as written.
    void setMemory(const QByteArray& memory, std::uint32_t pc, bool markChanges = true);
    void setTheme(Theme theme);

    Region regionAt(std::uint32_t address) const;
    bool isChanged(std::uint32_t address) const;
    std::uint8_t byteAt(std::uint32_t address) const;
    static int rowOf(std::uint32_t address) { return static_cast<int>(address / kBytesPerRow); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    QByteArray memory_;
    std::vector<Region> regions_;
    std::vector<bool> changed_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> codeSpans_; // address, size
    std::uint32_t pc_ = 0;
    std::uint32_t pcSize_ = 1;
    Theme theme_ = Theme::Light;
};

} // namespace ofs::ide
