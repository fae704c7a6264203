#include "ide/placeholder_view.h"

#include <QLabel>
#include <QVBoxLayout>

namespace ofs::ide {

QString PlaceholderView::message() {
    return tr("3D view — coming in the 3D view issue");
}

PlaceholderView::PlaceholderView(QWidget* parent) : QFrame(parent) {
    setObjectName(QStringLiteral("placeholderView"));
    setFrameShape(QFrame::StyledPanel);
    setMinimumSize(200, 150);
    auto* layout = new QVBoxLayout(this);
    auto* label = new QLabel(message(), this);
    label->setAlignment(Qt::AlignCenter);
    label->setWordWrap(true);
    QFont font = label->font();
    font.setPointSize(font.pointSize() + 3);
    label->setFont(font);
    auto* detail =
        new QLabel(tr("The flight is simulated in full: follow it in the Telemetry, Plots and "
                      "Commands docks."),
                   this);
    detail->setAlignment(Qt::AlignCenter);
    detail->setWordWrap(true);
    detail->setEnabled(false);
    note_ = detail;
    layout->addStretch();
    layout->addWidget(label);
    layout->addWidget(detail);
    layout->addStretch();
    defaultNote_ = detail->text();
}

void PlaceholderView::setNote(const QString& note) {
    note_->setText(note.isEmpty() ? defaultNote_ : note);
    note_->setEnabled(!note.isEmpty()); // the key map must be readable, not greyed
}

QString PlaceholderView::note() const {
    return note_->text();
}

} // namespace ofs::ide
