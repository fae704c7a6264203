// SPDX-License-Identifier: GPL-3.0-or-later
// The themes as a student sees them: every control stands out from the window behind it.
#include "ide/theme.h"

#include <QApplication>
#include <QImage>
#include <QSlider>
#include <QtTest>

using namespace ofs::ide;

namespace {

double luminance(QColor c) {
    return 0.2126 * c.red() + 0.7152 * c.green() + 0.0722 * c.blue();
}

// The share of the slider's middle row (where its groove runs) that differs clearly from the
// window colour: a groove drawn in nearly the window's own colour scores close to 0.
double grooveContrastShare(QSlider& slider) {
    const QImage image = slider.grab().toImage();
    const QColor window = slider.palette().color(QPalette::Window);
    const int y = image.height() / 2;
    int clear = 0, total = 0;
    for (int x = image.width() / 10; x < image.width() * 9 / 10; ++x, ++total)
        clear += std::abs(luminance(image.pixelColor(x, y)) - luminance(window)) >= 40;
    return total ? double(clear) / total : 0.0;
}

} // namespace

class TestTheme : public QObject {
    Q_OBJECT
private slots:
    void theTimeSliderIsVisibleInBothThemes() {
        for (Theme theme : {Theme::Dark, Theme::Light}) {
            applyApplicationTheme(theme);
            QSlider slider(Qt::Horizontal);
            slider.setRange(0, 1000);
            slider.setValue(400);
            slider.resize(400, 28);
            const double share = grooveContrastShare(slider);
            QVERIFY2(share > 0.8, qPrintable(QStringLiteral("%1 theme: only %2 % of the groove "
                                                            "stands out from the window")
                                                 .arg(themeName(theme))
                                                 .arg(share * 100, 0, 'f', 0)));
        }
    }
};

QTEST_MAIN(TestTheme)
#include "test_theme.moc"
