// SPDX-License-Identifier: GPL-3.0-or-later
// A word-wrapped label that is never shorter than its text at its width. A dock widget lays out
// its contents without height-for-width, so a plain wrapped QLabel in a narrow dock keeps the
// height of fewer lines than it wraps to and its last line is cut.
#pragma once

#include <QLabel>

namespace ofs::ide {

class WrappingLabel : public QLabel {
    Q_OBJECT
public:
    explicit WrappingLabel(QWidget* parent = nullptr);
    // As high as the text needs at the present width (setText asks the layout again).
    [[nodiscard]] QSize minimumSizeHint() const override;

protected:
    void resizeEvent(QResizeEvent* event) override;
};

} // namespace ofs::ide
