// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/memory/memory_dock.h"

#include "ide/panels/memory/memory_model.h"
#include "ide/panels/memory/telemetry_block_model.h"
#include "ide/theme.h"
#include "vm/memory_map.h"

#include <QCheckBox>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QStyle>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace ofs::ide {

namespace {

void paintSwatch(QLabel* label, const QColor& background, const QColor& text) {
    label->setStyleSheet(
        QStringLiteral(
            "QLabel { background: %1; color: %2; padding: 1px 4px; border-radius: 2px; }")
            .arg(background.name(), text.name()));
}

} // namespace

MemoryDock::MemoryDock(MemoryModel* memory, TelemetryBlockModel* telemetry, QWidget* parent)
    : QDockWidget(tr("Memory"), parent), memory_(memory), tabs_(new QTabWidget),
      hexView_(new QTableView), telemetryView_(new QTableView), addressBox_(new QLineEdit),
      followPc_(new QCheckBox(tr("Follow PC"))) {
    setObjectName(QStringLiteral("memoryDock"));

    auto* hexPage = new QWidget;
    auto* layout = new QVBoxLayout(hexPage);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    auto* bar = new QHBoxLayout;
    addressBox_->setPlaceholderText(tr("Address, label or TM_ name"));
    addressBox_->setClearButtonEnabled(true);
    bar->addWidget(addressBox_, 1);
    bar->addWidget(followPc_);
    layout->addLayout(bar);
    auto* legend = new QHBoxLayout;
    const QString names[5] = {tr("code"), tr("data"), tr("free"), tr("telemetry"), tr("PC")};
    for (int i = 0; i < 5; ++i) {
        legend_[i] = new QLabel(names[i]);
        legend->addWidget(legend_[i]);
    }
    legend->addStretch();
    layout->addLayout(legend);

    hexView_->setModel(memory);
    hexView_->setShowGrid(false);
    hexView_->setTextElideMode(Qt::ElideNone);
    hexView_->setSelectionMode(QAbstractItemView::SingleSelection);
    hexView_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    hexView_->verticalHeader()->setDefaultSectionSize(18);
    hexView_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    // Columns measured in the model's monospace font: two hex digits each, then 16 characters.
    const QFontMetrics mono(monospaceFont(8));
    const int hexColumn = mono.horizontalAdvance(QStringLiteral("00")) + 7;
    hexView_->horizontalHeader()->setMinimumSectionSize(hexColumn);
    hexView_->horizontalHeader()->setDefaultSectionSize(hexColumn);
    hexView_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    hexView_->horizontalHeader()->resizeSection(
        MemoryModel::kAsciiColumn,
        mono.horizontalAdvance(QString(MemoryModel::kBytesPerRow, QLatin1Char('W'))) + 8);
    hexView_->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(hexView_, 1);
    tabs_->addTab(hexPage, tr("Hex"));

    telemetryView_->setModel(telemetry);
    setUpCompactTable(*telemetryView_);
    // Every column as wide as its contents, so that no value is elided; the unit takes the rest.
    telemetryView_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    telemetryView_->horizontalHeader()->setStretchLastSection(true);
    telemetryView_->setTextElideMode(Qt::ElideNone);
    tabs_->addTab(telemetryView_, tr("Telemetry block"));
    setWidget(tabs_);

    connect(addressBox_, &QLineEdit::returnPressed, this, &MemoryDock::goToTypedAddress);
    hexView_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(hexView_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        const QModelIndex index = hexView_->indexAt(at);
        if (!index.isValid() || index.column() >= MemoryModel::kBytesPerRow) return;
        const auto address =
            static_cast<std::uint32_t>(index.row() * MemoryModel::kBytesPerRow + index.column());
        QMenu menu(this);
        menu.addAction(tr("Break on write to 0x%1 (1 byte)").arg(address, 4, 16, QLatin1Char('0')),
                       this, [this, address] { emit watchRequested(address, 1); });
        menu.addAction(
            tr("Break on write to 0x%1 (4 bytes, a word)").arg(address, 4, 16, QLatin1Char('0')),
            this, [this, address] { emit watchRequested(address, 4); });
        menu.addAction(
            tr("Break on write to 0x%1 (8 bytes, a double)").arg(address, 4, 16, QLatin1Char('0')),
            this, [this, address] { emit watchRequested(address, 8); });
        menu.addSeparator();
        menu.addAction(tr("Clear all watchpoints"), this, [this] { emit clearWatchesRequested(); });
        menu.exec(hexView_->viewport()->mapToGlobal(at));
    });
    setTheme(Theme::Light);
}

int MemoryDock::hexWidthHint() const {
    const QFontMetrics mono(monospaceFont(8));
    const int address = mono.horizontalAdvance(QStringLiteral("FFF0")) + 12;
    const int bytes =
        MemoryModel::kBytesPerRow * hexView_->horizontalHeader()->defaultSectionSize();
    const int text =
        mono.horizontalAdvance(QString(MemoryModel::kBytesPerRow, QLatin1Char('W'))) + 8;
    const int scrollBar = hexView_->style()->pixelMetric(QStyle::PM_ScrollBarExtent);
    return address + bytes + text + scrollBar + 2 * hexView_->frameWidth() + 24; // + margins
}

void MemoryDock::setTheme(Theme theme) {
    const ThemeColors& c = themeColors(theme);
    const QColor backgrounds[5] = {c.codeRegion, c.dataRegion, c.paper, c.telemetryRegion,
                                   c.pcByte};
    for (int i = 0; i < 5; ++i)
        paintSwatch(legend_[i], backgrounds[i], c.text);
}

std::optional<std::uint32_t> MemoryDock::parseAddress(const QString& text,
                                                      const vm::Program* program) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return std::nullopt;
    bool ok = false;
    const qulonglong n = t.startsWith(QLatin1String("0x"), Qt::CaseInsensitive)
                             ? t.mid(2).toULongLong(&ok, 16)
                             : t.toULongLong(&ok, 10);
    if (ok)
        return n < vm::kMemorySize ? std::optional<std::uint32_t>(static_cast<std::uint32_t>(n))
                                   : std::nullopt;
    if (program) {
        const auto it = program->symbols.find(t.toStdString());
        if (it != program->symbols.end() && it->second.value >= 0 &&
            it->second.value < vm::kMemorySize)
            return static_cast<std::uint32_t>(it->second.value);
    }
    const QByteArray name = t.toUtf8();
    if (const vm::PredefinedName* p =
            vm::findPredefinedName(std::string_view(name.constData(), name.size()));
        p && p->kind == vm::PredefinedName::Kind::Telemetry)
        return p->value;
    return std::nullopt;
}

void MemoryDock::goToTypedAddress() {
    if (const auto address = parseAddress(addressBox_->text(), program_)) {
        setFollowPc(false); // the user chose where to look
        showAddress(*address);
        addressBox_->setStyleSheet({});
    } else {
        addressBox_->setStyleSheet(QStringLiteral("QLineEdit { border: 1px solid #d01010; }"));
    }
}

void MemoryDock::showAddress(std::uint32_t address) {
    const QModelIndex index = memory_->index(MemoryModel::rowOf(address),
                                             static_cast<int>(address % MemoryModel::kBytesPerRow));
    tabs_->setCurrentIndex(0);
    hexView_->scrollTo(index, QAbstractItemView::PositionAtCenter);
    hexView_->setCurrentIndex(index);
}

void MemoryDock::setPc(std::uint32_t pc) {
    if (!followPc()) return;
    const QModelIndex index = memory_->index(MemoryModel::rowOf(pc), 0);
    hexView_->scrollTo(index, QAbstractItemView::EnsureVisible);
}

bool MemoryDock::followPc() const {
    return followPc_->isChecked();
}
void MemoryDock::setFollowPc(bool follow) {
    followPc_->setChecked(follow);
}

} // namespace ofs::ide
