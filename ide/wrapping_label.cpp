// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/wrapping_label.h"

#include <QResizeEvent>

#include <algorithm>

namespace ofs::ide {

WrappingLabel::WrappingLabel(QWidget* parent) : QLabel(parent) {
    setWordWrap(true);
}

QSize WrappingLabel::minimumSizeHint() const {
    const QSize hint = QLabel::minimumSizeHint();
    return {hint.width(), std::max(hint.height(), heightForWidth(width()))};
}

// A new width may need more or fewer lines: the layout asks again. Only a width change does
// this, so the label's height and the layout cannot chase each other.
void WrappingLabel::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    if (event->size().width() != event->oldSize().width()) updateGeometry();
}

} // namespace ofs::ide
