// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QTransform>

namespace ofs::ide {

namespace {

// An arrow stepping down onto a line: one instruction. Turned round (`back`, the same arrow
// mirrored): up, off the line, one instruction back.
void drawStepArrow(QPainter& p, bool back) {
    QPainterPath path;
    path.moveTo(6.5, 1.5);
    path.lineTo(9.5, 1.5);
    path.lineTo(9.5, 7);
    path.lineTo(12.5, 7);
    path.lineTo(8, 11.5);
    path.lineTo(3.5, 7);
    path.lineTo(6.5, 7);
    path.closeSubpath();
    if (back) path = QTransform(1, 0, 0, -1, 0, 13).map(path); // y -> 13 - y
    p.drawPath(path);
    p.drawRect(QRectF(2.5, 13, 11, 1.8));
}

QPixmap draw(DebugIcon kind, int size, bool enabled) {
    QPixmap pm(size, size);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 16.0, size / 16.0);
    QColor color;
    switch (kind) {
    case DebugIcon::Run:
        color = QColor(0x2e, 0xa0, 0x43);
        break;
    case DebugIcon::Pause:
        color = QColor(0xd4, 0x9b, 0x00);
        break;
    case DebugIcon::Stop:
        color = QColor(0xd7, 0x3a, 0x3a);
        break;
    case DebugIcon::StepInstruction:
    case DebugIcon::StepTick:
        color = QColor(0x3a, 0x85, 0xe0);
        break;
    case DebugIcon::StepBack: // time travel: a colour of its own
    case DebugIcon::ReverseContinue:
        color = QColor(0x9b, 0x59, 0xd0);
        break;
    }
    if (!enabled) color = QColor(0x90, 0x90, 0x90, 0x90);
    p.setPen(Qt::NoPen);
    p.setBrush(color);
    switch (kind) {
    case DebugIcon::Run: {
        const QPointF tri[3] = {{4, 2}, {14, 8}, {4, 14}};
        p.drawPolygon(tri, 3);
        break;
    }
    case DebugIcon::Pause:
        p.drawRect(QRectF(3.5, 2.5, 3.2, 11));
        p.drawRect(QRectF(9.3, 2.5, 3.2, 11));
        break;
    case DebugIcon::Stop:
        p.drawRoundedRect(QRectF(3, 3, 10, 10), 1.5, 1.5);
        break;
    case DebugIcon::StepInstruction:
        drawStepArrow(p, false);
        break;
    case DebugIcon::StepBack:
        drawStepArrow(p, true);
        break;
    case DebugIcon::ReverseContinue: {
        const QPointF tri[3] = {{12, 2}, {2, 8}, {12, 14}};
        p.drawPolygon(tri, 3);
        break;
    }
    case DebugIcon::StepTick: {
        // Two chevrons to a bar: to the end of the tick.
        const QPointF a[3] = {{1.5, 3}, {7, 8}, {1.5, 13}};
        const QPointF b[3] = {{7, 3}, {12.5, 8}, {7, 13}};
        p.drawPolygon(a, 3);
        p.drawPolygon(b, 3);
        p.drawRect(QRectF(12.8, 3, 1.8, 10));
        break;
    }
    }
    return pm;
}

} // namespace

QIcon debugIcon(DebugIcon kind) {
    QIcon icon;
    for (int size : {16, 24, 32}) {
        icon.addPixmap(draw(kind, size, true), QIcon::Normal);
        icon.addPixmap(draw(kind, size, false), QIcon::Disabled);
    }
    return icon;
}

} // namespace ofs::ide
