// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/memory/memory_model.h"

#include "vm/isa.h"
#include "vm/memory_map.h"

#include <QFont>

#include <algorithm>

namespace ofs::ide {

MemoryModel::MemoryModel(QObject* parent)
    : QAbstractTableModel(parent), memory_(static_cast<qsizetype>(vm::kMemorySize), '\0'),
      regions_(vm::kMemorySize, Region::Free), changed_(vm::kMemorySize, false) {
    std::fill(regions_.begin() + vm::kTelemetryBase, regions_.end(), Region::Telemetry);
}

void MemoryModel::setProgram(const vm::Program& program) {
    std::fill(regions_.begin(), regions_.begin() + vm::kTelemetryBase, Region::Free);
    for (const vm::SourceSpan& span : program.spans) {
        const std::uint32_t end =
            std::min<std::uint32_t>(span.address + span.size, vm::kTelemetryBase);
        for (std::uint32_t a = span.address; a < end; ++a)
            regions_[a] = span.isCode ? Region::Code : Region::Data;
    }
    emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

void MemoryModel::setMemory(const QByteArray& memory, std::uint32_t pc, bool markChanges) {
    if (memory.size() != static_cast<qsizetype>(vm::kMemorySize)) return;
    int firstRow = rowCount(), lastRow = -1;
    const auto touch = [&](std::uint32_t a) {
        firstRow = std::min(firstRow, rowOf(a));
        lastRow = std::max(lastRow, rowOf(a));
    };
    for (std::uint32_t a = 0; a < vm::kMemorySize; ++a) {
        const bool differs = memory_[a] != memory[a];
        const bool changed = markChanges && differs;
        if (differs || changed_[a] != changed) touch(a);
        changed_[a] = changed;
    }
    memory_ = memory;
    const std::uint32_t oldPc = pc_, oldSize = pcSize_;
    pc_ = pc;
    const auto* info = pc < vm::kMemorySize
                           ? vm::instructionByOpcode(static_cast<std::uint8_t>(memory_[pc]))
                           : nullptr;
    pcSize_ = info ? static_cast<std::uint32_t>(info->size()) : 1;
    for (std::uint32_t a : {oldPc, oldPc + oldSize - 1, pc_, pc_ + pcSize_ - 1})
        if (a < vm::kMemorySize) touch(a);
    if (lastRow >= 0) emit dataChanged(index(firstRow, 0), index(lastRow, columnCount() - 1));
}

void MemoryModel::setTheme(Theme theme) {
    theme_ = theme;
    emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

MemoryModel::Region MemoryModel::regionAt(std::uint32_t address) const {
    return address < vm::kMemorySize ? regions_[address] : Region::Free;
}
bool MemoryModel::isChanged(std::uint32_t address) const {
    return address < vm::kMemorySize && changed_[address];
}
std::uint8_t MemoryModel::byteAt(std::uint32_t address) const {
    return address < vm::kMemorySize ? static_cast<std::uint8_t>(memory_[address]) : 0;
}

int MemoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(vm::kMemorySize / kBytesPerRow);
}
int MemoryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kBytesPerRow + 1;
}

QVariant MemoryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const std::uint32_t rowStart = static_cast<std::uint32_t>(index.row()) * kBytesPerRow;
    if (index.column() == kAsciiColumn) {
        if (role == Qt::DisplayRole) {
            QString text;
            for (int i = 0; i < kBytesPerRow; ++i) {
                const char c = memory_[rowStart + i];
                text += (c >= 0x20 && c < 0x7f) ? QChar::fromLatin1(c) : QChar(u'·');
            }
            return text;
        }
        if (role == Qt::FontRole) return monospaceFont(8);
        return {};
    }
    const std::uint32_t address = rowStart + static_cast<std::uint32_t>(index.column());
    const ThemeColors& c = themeColors(theme_);
    switch (role) {
    case Qt::DisplayRole:
        return QStringLiteral("%1").arg(byteAt(address), 2, 16, QLatin1Char('0')).toUpper();
    case Qt::FontRole: {
        QFont font = monospaceFont(8); // 16 columns must fit a side dock
        font.setBold(changed_[address]);
        return font;
    }
    case Qt::TextAlignmentRole:
        return Qt::AlignCenter;
    case Qt::BackgroundRole:
        if (address >= pc_ && address < pc_ + pcSize_) return c.pcByte;
        if (changed_[address]) return c.changed;
        switch (regions_[address]) {
        case Region::Code:
            return c.codeRegion;
        case Region::Data:
            return c.dataRegion;
        case Region::Telemetry:
            return c.telemetryRegion;
        case Region::Free:
            return {};
        }
        return {};
    case Qt::ToolTipRole: {
        QString region;
        switch (regions_[address]) {
        case Region::Code:
            region = tr("byte-code");
            break;
        case Region::Data:
            region = tr("data");
            break;
        case Region::Telemetry: {
            const vm::PredefinedName* tm = vm::telemetryAt(address);
            region =
                tm ? tr("telemetry: %1").arg(QString::fromUtf8(tm->name.data(), tm->name.size()))
                   : tr("telemetry block (reserved)");
            break;
        }
        case Region::Free:
            region = tr("free");
            break;
        }
        return tr("address %1 (0x%2) = %3, %4")
            .arg(address)
            .arg(address, 4, 16, QLatin1Char('0'))
            .arg(byteAt(address))
            .arg(region);
    }
    }
    return {};
}

QVariant MemoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role == Qt::FontRole) return monospaceFont(8);
    if (role != Qt::DisplayRole) return {};
    if (orientation == Qt::Vertical)
        return QStringLiteral("%1")
            .arg(static_cast<uint>(section) * kBytesPerRow, 4, 16, QLatin1Char('0'))
            .toUpper();
    if (section == kAsciiColumn) return tr("ASCII");
    return QStringLiteral("%1").arg(section, 1, 16).toUpper();
}

} // namespace ofs::ide
