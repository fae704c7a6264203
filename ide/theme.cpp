// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/theme.h"

#include <algorithm>

#include <QApplication>
#include <QFontMetrics>
#include <QHeaderView>
#include <QPalette>
#include <QStyle>
#include <QStyleFactory>
#include <QTableView>
#include <QWidget>

namespace ofs::ide {

namespace {

// Colours chosen for contrast on both backgrounds (WCAG AA for text against `paper`).
const ThemeColors kLight{
    .paper = QColor(0xff, 0xff, 0xff),
    .text = QColor(0x1f, 0x23, 0x28),
    .caretLine = QColor(0xf3, 0xf6, 0xfa),
    .margin = QColor(0xf0, 0xf0, 0xf0),
    .marginText = QColor(0x80, 0x80, 0x80),
    .comment = QColor(0x6a, 0x73, 0x7d),
    .mnemonic = QColor(0x00, 0x33, 0xb3),
    .reg = QColor(0x87, 0x10, 0x94),
    .number = QColor(0x17, 0x50, 0xeb),
    .label = QColor(0x00, 0x73, 0x3b),
    .directive = QColor(0xb3, 0x50, 0x00),
    .predefined = QColor(0x00, 0x6f, 0x80),
    .string = QColor(0x06, 0x7d, 0x17),
    .error = QColor(0xd0, 0x10, 0x10),
    .warning = QColor(0xc0, 0x80, 0x00),
    .breakpoint = QColor(0xd0, 0x20, 0x20),
    .currentLine = QColor(0xff, 0xf3, 0xb0),
    .changed = QColor(0xff, 0xd8, 0x80),
    .codeRegion = QColor(0xe6, 0xf0, 0xff),
    .dataRegion = QColor(0xe8, 0xf8, 0xe8),
    .telemetryRegion = QColor(0xfd, 0xec, 0xe0),
    .pcByte = QColor(0xff, 0xd0, 0x40),
};

const ThemeColors kDark{
    .paper = QColor(0x1e, 0x1f, 0x22),
    .text = QColor(0xd4, 0xd4, 0xd4),
    .caretLine = QColor(0x2a, 0x2c, 0x30),
    .margin = QColor(0x26, 0x27, 0x2b),
    .marginText = QColor(0x85, 0x85, 0x85),
    .comment = QColor(0x7f, 0x8c, 0x8d),
    .mnemonic = QColor(0x56, 0x9c, 0xd6),
    .reg = QColor(0xc5, 0x86, 0xc0),
    .number = QColor(0xb5, 0xce, 0xa8),
    .label = QColor(0x4e, 0xc9, 0xb0),
    .directive = QColor(0xe5, 0xa0, 0x5a),
    .predefined = QColor(0x4f, 0xc1, 0xff),
    .string = QColor(0xce, 0x91, 0x78),
    .error = QColor(0xf4, 0x47, 0x47),
    .warning = QColor(0xe0, 0xb0, 0x40),
    .breakpoint = QColor(0xe5, 0x3e, 0x3e),
    .currentLine = QColor(0x4a, 0x45, 0x20),
    .changed = QColor(0x70, 0x55, 0x10),
    .codeRegion = QColor(0x1f, 0x3a, 0x5f),
    .dataRegion = QColor(0x1f, 0x4a, 0x2a),
    .telemetryRegion = QColor(0x5a, 0x35, 0x20),
    .pcByte = QColor(0x80, 0x66, 0x10),
};

} // namespace

const ThemeColors& themeColors(Theme theme) {
    return theme == Theme::Dark ? kDark : kLight;
}

QString themeName(Theme theme) {
    return theme == Theme::Dark ? QStringLiteral("dark") : QStringLiteral("light");
}

Theme themeFromName(const QString& name) {
    return name.compare(QLatin1String("dark"), Qt::CaseInsensitive) == 0 ? Theme::Dark
                                                                         : Theme::Light;
}

QFont monospaceFont(int pointSize) {
    QFont font(QStringLiteral("DejaVu Sans Mono"), pointSize);
    font.setStyleHint(QFont::TypeWriter);
    font.setFixedPitch(true);
    return font;
}

int compactRowHeight(const QWidget& view) {
    const int text = std::max(view.fontMetrics().height(), QFontMetrics(monospaceFont(9)).height());
    return text + 3;
}

void setUpCompactTable(QTableView& view, int extraRowHeight) {
    view.verticalHeader()->hide();
    view.verticalHeader()->setDefaultSectionSize(compactRowHeight(view) + extraRowHeight);
    view.setShowGrid(false);
    view.setAlternatingRowColors(true);
    view.setSelectionBehavior(QAbstractItemView::SelectRows);
    view.setEditTriggers(QAbstractItemView::NoEditTriggers);
}

namespace {

// Fusion draws a slider's empty groove and its handle in shades of the button colour, which in
// a dark palette is the window's own colour: the Time slider vanished. Explicit colours keep the
// groove and the handle clear of the window in both themes.
QString sliderStyleSheet(Theme theme) {
    const bool dark = theme == Theme::Dark;
    return QStringLiteral(
               "QSlider::groove:horizontal { height: 6px; border-radius: 3px; background: %1; }"
               "QSlider::sub-page:horizontal { border-radius: 3px; background: palette(highlight); "
               "}"
               "QSlider::handle:horizontal { width: 14px; margin: -5px 0; border-radius: 8px;"
               " background: %2; border: 1px solid %3; }")
        .arg(dark ? QStringLiteral("#5c6066") : QStringLiteral("#b4b4b4"),
             dark ? QStringLiteral("#d0d0d0") : QStringLiteral("#ffffff"),
             dark ? QStringLiteral("#1e1f22") : QStringLiteral("#707070"));
}

} // namespace

void applyApplicationTheme(Theme theme) {
    // Fusion draws the same everywhere (and under offscreen/xvfb), so screenshots match a desktop.
    QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    qApp->setStyleSheet(sliderStyleSheet(theme));
    if (theme == Theme::Light) {
        QApplication::setPalette(QApplication::style()->standardPalette());
        return;
    }
    QPalette p;
    const QColor window(0x2b, 0x2d, 0x30), base(0x1e, 0x1f, 0x22), text(0xdc, 0xdc, 0xdc);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0x25, 0x27, 0x2a));
    p.setColor(QPalette::ToolTipBase, QColor(0x3c, 0x3f, 0x41));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, window);
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, Qt::red);
    p.setColor(QPalette::Highlight, QColor(0x2f, 0x65, 0xca));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::PlaceholderText, QColor(0x90, 0x90, 0x90));
    p.setColor(QPalette::Disabled, QPalette::Text, QColor(0x80, 0x80, 0x80));
    p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0x80, 0x80, 0x80));
    p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x80, 0x80, 0x80));
    QApplication::setPalette(p);
}

} // namespace ofs::ide
