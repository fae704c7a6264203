// What the central area shows until the 3D view lands (its own issue): a plain statement of
// that fact, never a picture that could pass for the real thing.
#pragma once

#include <QFrame>

class QLabel;

namespace ofs::ide {

class PlaceholderView : public QFrame {
    Q_OBJECT
public:
    static QString message();
    explicit PlaceholderView(QWidget* parent = nullptr);
    // A second line under the message (the manual flight's key map, for instance).
    void setNote(const QString& note);
    QString note() const;

private:
    QLabel* note_ = nullptr;
    QString defaultNote_;
};

} // namespace ofs::ide
