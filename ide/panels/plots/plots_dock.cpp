// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/plots/plots_dock.h"

#include "ide/editor/file_io.h"
#include "ide/sim/sim_backend.h"

#include <qcustomplot.h>

#include <algorithm>

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QPointer>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

namespace ofs::ide {

PlotsDock::PlotsDock(PlotSeries* history, QWidget* parent)
    : QDockWidget(tr("Plots"), parent), history_(history), plot_(new QCustomPlot),
      seriesBox_(new QComboBox), secondBox_(new QComboBox) {
    setObjectName(QStringLiteral("plotsDock"));
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    auto* bar = new QHBoxLayout;
    for (int s = 0; s < PlotSeries::SeriesCount; ++s) {
        const auto series = static_cast<PlotSeries::Series>(s);
        seriesBox_->addItem(QStringLiteral("%1 (%2)").arg(PlotSeries::seriesName(series),
                                                          PlotSeries::seriesUnit(series)),
                            s);
    }
    bar->addWidget(seriesBox_);
    secondBox_->addItem(tr("(no second plot)"), static_cast<int>(kNoSeries));
    for (int s = 0; s < PlotSeries::SeriesCount; ++s) {
        const auto series = static_cast<PlotSeries::Series>(s);
        secondBox_->addItem(tr("and %1").arg(PlotSeries::seriesName(series)), s);
    }
    secondBox_->setToolTip(tr("A second series below, on the same time axis"));
    // Sized for "Altitude (km)", not the longest entry, so the dock leaves room to the editor.
    for (QComboBox* box : {seriesBox_, secondBox_}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(7);
    }
    bar->addWidget(secondBox_);
    const auto button = [&](const QString& text, const QString& tip) {
        auto* b = new QToolButton;
        b->setText(text);
        b->setToolTip(tip);
        bar->addWidget(b);
        return b;
    };
    QToolButton* fit =
        button(tr("Fit"), tr("Show all the data (zoom with the wheel, pan by dragging)"));
    // One Export button with a menu keeps the bar narrow enough for the dock to share a small
    // screen with the editor and the machine's docks.
    QToolButton* exportButton = button(tr("Export"), tr("Save the plot as a PNG image or every "
                                                        "series as CSV"));
    exportButton->setObjectName(QStringLiteral("plotsExportButton"));
    exportButton->setPopupMode(QToolButton::InstantPopup);
    auto* exportMenu = new QMenu(exportButton);
    QAction* png = exportMenu->addAction(tr("Plot as &PNG…"));
    QAction* csv = exportMenu->addAction(tr("Series as &CSV…"));
    exportButton->setMenu(exportMenu);
    compareButton_ = makeCompareButton();
    bar->addWidget(compareButton_);
    compareNote_ = new QLabel;
    compareNote_->hide();
    bar->addWidget(compareNote_);
    bar->addStretch();
    layout->addLayout(bar);
    layout->addWidget(plot_, 1);
    setWidget(page);

    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->setAutoAddPlottableToLegend(false);
    plot_->addGraph()->setName(tr("this flight"));
    ghostGraph_ = plot_->addGraph();
    ghostGraph_->setName(tr("ghost run"));
    compareGraph_ = plot_->addGraph();
    // The other flight under this one's line: where they agree, this flight's colour shows.
    plot_->addLayer(QStringLiteral("compare"), plot_->layer(QStringLiteral("main")),
                    QCustomPlot::limBelow);
    compareGraph_->setLayer(QStringLiteral("compare"));
    plot_->legend->setVisible(false);
    plot_->axisRect(0)->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    plot_->xAxis->setLabel(tr("time (s)"));
    plot_->yAxis->ticker()->setTickCount(4); // readable in a short dock
    plot_->setMinimumHeight(120);
    setTheme(Theme::Light);

    refreshTimer_.setSingleShot(true);
    connect(&refreshTimer_, &QTimer::timeout, this, &PlotsDock::refresh);
    connect(history_, &PlotSeries::appended, this, &PlotsDock::scheduleRefresh);
    connect(history_, &PlotSeries::cleared, this, [this] {
        followLatest_ = true;
        refresh();
    });
    connect(seriesBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
        setSeries(static_cast<PlotSeries::Series>(seriesBox_->itemData(i).toInt()));
    });
    connect(secondBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
        setSecondSeries(static_cast<PlotSeries::Series>(secondBox_->itemData(i).toInt()));
    });
    connect(fit, &QToolButton::clicked, this, [this] {
        followLatest_ = true;
        refresh();
    });
    // A user's zoom or pan holds the view still; Fit hands it back to the data. The graphs
    // then get the points of the new range.
    connect(plot_, &QCustomPlot::mouseWheel, this, [this] { followLatest_ = false; });
    connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] {
        if (!refreshing_) scheduleRefresh();
    });
    connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
        pressPos_ = e->pos();
        followBeforePress_ = followLatest_;
        followLatest_ = false;
    });
    // Clicking a time jumps there: a press and release in (nearly) one place, not a pan.
    connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
        if (e->button() != Qt::LeftButton || (e->pos() - pressPos_).manhattanLength() > 3) return;
        followLatest_ = followBeforePress_;
        QCPAxis* axis = plot_->xAxis;
        if (secondRect_ && secondRect_->rect().contains(e->pos()))
            axis = secondRect_->axis(QCPAxis::atBottom);
        emit timeClicked(std::max(0.0, axis->pixelToCoord(e->pos().x())));
    });
    presentLine_ = new QCPItemStraightLine(plot_);
    presentLine_->setPen(QPen(QColor(220, 60, 60), 1, Qt::DashLine));
    presentLine_->setVisible(false);
    connect(history_, &PlotSeries::presentChanged, this, &PlotsDock::scheduleRefresh);
    connect(png, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export plot"), QStringLiteral("plot.png"), tr("PNG images (*.png)"));
        if (!path.isEmpty()) exportPng(path);
    });
    connect(csv, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export data"), QStringLiteral("flight.csv"), tr("CSV files (*.csv)"));
        if (!path.isEmpty()) exportCsv(path);
    });
    refresh();
}

void PlotsDock::setSeries(PlotSeries::Series series) {
    series_ = series;
    const int i = seriesBox_->findData(static_cast<int>(series));
    if (i != seriesBox_->currentIndex()) seriesBox_->setCurrentIndex(i);
    followLatest_ = true;
    refresh();
}

void PlotsDock::setSecondSeries(PlotSeries::Series series) {
    second_ = series;
    const int i = secondBox_->findData(static_cast<int>(series));
    if (i != secondBox_->currentIndex()) secondBox_->setCurrentIndex(i);
    if (series == kNoSeries) {
        if (secondRect_) {
            plot_->removeGraph(compareSecondGraph_);
            compareSecondGraph_ = nullptr;
            plot_->removeGraph(secondGraph_);
            plot_->plotLayout()->remove(secondRect_); // deletes it
            plot_->plotLayout()->simplify();
            secondRect_ = nullptr;
            secondGraph_ = nullptr;
            plot_->xAxis->setLabel(tr("time (s)"));
            plot_->yAxis->ticker()->setTickCount(4);
        }
    } else if (!secondRect_) {
        secondRect_ = new QCPAxisRect(plot_);
        plot_->plotLayout()->addElement(1, 0, secondRect_);
        // Left edges aligned, one time range for both.
        auto* group = new QCPMarginGroup(plot_);
        plot_->axisRect(0)->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        secondRect_->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        QCPAxis* x2 = secondRect_->axis(QCPAxis::atBottom);
        connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), x2,
                qOverload<const QCPRange&>(&QCPAxis::setRange));
        connect(x2, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), plot_->xAxis,
                qOverload<const QCPRange&>(&QCPAxis::setRange));
        x2->setLabel(tr("time (s)"));
        plot_->xAxis->setLabel({}); // one time label, under the lower plot
        // Two plots share the dock's height: fewer ticks, so the labels do not crowd.
        plot_->yAxis->ticker()->setTickCount(3);
        secondRect_->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);
        secondGraph_ = plot_->addGraph(x2, secondRect_->axis(QCPAxis::atLeft));
        compareSecondGraph_ = plot_->addGraph(x2, secondRect_->axis(QCPAxis::atLeft));
        compareSecondGraph_->setLayer(QStringLiteral("compare"));
        setTheme(theme_);
    }
    followLatest_ = true;
    refresh();
}

void PlotsDock::styleAxes(QCPAxisRect* rect) {
    const ThemeColors& c = themeColors(theme_);
    for (QCPAxis* a : {rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft)}) {
        a->setBasePen(QPen(c.text));
        a->setTickPen(QPen(c.text));
        a->setSubTickPen(QPen(c.text));
        a->setTickLabelColor(c.text);
        a->setLabelColor(c.text);
        a->grid()->setPen(
            QPen(theme_ == Theme::Dark ? QColor(0x3a, 0x3a, 0x3a) : QColor(0xdd, 0xdd, 0xdd), 0,
                 Qt::DotLine));
    }
}

void PlotsDock::setTheme(Theme theme) {
    theme_ = theme;
    plot_->setBackground(themeColors(theme).paper);
    styleAxes(plot_->axisRect(0));
    plot_->graph(0)->setPen(
        QPen(theme == Theme::Dark ? QColor(0x4f, 0xc1, 0xff) : QColor(0x17, 0x50, 0xeb), 1.5));
    ghostGraph_->setPen(
        QPen(theme == Theme::Dark ? QColor(0xff, 0xd8, 0x40) : QColor(0xc0, 0x80, 0x00), 1.5,
             Qt::DashLine));
    if (secondRect_) {
        styleAxes(secondRect_);
        secondGraph_->setPen(
            QPen(theme == Theme::Dark ? QColor(0xe5, 0xa0, 0x5a) : QColor(0xb3, 0x50, 0x00), 1.5));
    }
    styleCompare();
    const ThemeColors& c = themeColors(theme);
    plot_->legend->setBrush(c.paper);
    plot_->legend->setTextColor(c.text);
    plot_->legend->setBorderPen(QPen(c.text, 0.5));
    plot_->replot();
}

void PlotsDock::styleCompare() {
    // Another colour than every series': a violet, thinner, under this flight's line.
    const QColor violet =
        theme_ == Theme::Dark ? QColor(0xc5, 0x9b, 0xff) : QColor(0x7b, 0x3f, 0xb0);
    for (QCPGraph* g : {compareGraph_, compareSecondGraph_})
        if (g) g->setPen(QPen(violet, 1.2));
}

void PlotsDock::scheduleRefresh() {
    // At once after a quiet spell (a pause, a jump shows without waiting), else at 10 Hz.
    if (refreshTimer_.isActive()) return;
    const qint64 since = lastRefresh_.isValid() ? lastRefresh_.elapsed() : kRefreshMs;
    refreshTimer_.start(static_cast<int>(std::max<qint64>(0, kRefreshMs - since)));
}

QToolButton* PlotsDock::makeCompareButton() {
    auto* b = new QToolButton;
    b->setObjectName(QStringLiteral("plotsCompareButton"));
    b->setText(tr("Compare"));
    b->setToolTip(tr("Overlay another flight's series on this one's"));
    b->setPopupMode(QToolButton::InstantPopup);
    auto* menu = new QMenu(b);
    QAction* previous = menu->addAction(tr("Compare with &Previous Run"));
    previous->setObjectName(QStringLiteral("comparePreviousRunAction"));
    QAction* recording = menu->addAction(tr("Compare with &Recording…"));
    recording->setObjectName(QStringLiteral("compareRecordingAction"));
    QAction* off = menu->addAction(tr("&Stop Comparing"));
    off->setObjectName(QStringLiteral("compareOffAction"));
    connect(menu, &QMenu::aboutToShow, this, [this, previous, off] {
        previous->setEnabled(history_->previousRun() != nullptr);
        off->setEnabled(compare_ != nullptr);
    });
    connect(previous, &QAction::triggered, this, &PlotsDock::compareWithPreviousRun);
    connect(recording, &QAction::triggered, this, [this] {
        const QString path = recordingPrompt_
                                 ? recordingPrompt_(this)
                                 : QFileDialog::getOpenFileName(this, tr("Compare with Recording"),
                                                                {}, tr("Flights (*.ofsflight)"));
        if (!path.isEmpty()) compareWithRecording(path);
    });
    connect(off, &QAction::triggered, this, [this] { compareWith(nullptr, {}); });
    b->setMenu(menu);
    return b;
}

void PlotsDock::compareWith(std::shared_ptr<const SeriesTable> table, const QString& name) {
    compare_ = std::move(table);
    compareName_ = name;
    compareGraph_->setName(name);
    plot_->legend->clearItems();
    if (compare_) {
        plot_->graph(0)->addToLegend();
        compareGraph_->addToLegend();
    }
    plot_->legend->setVisible(compare_ != nullptr);
    compareNote_->hide();
    refresh();
    emit compareReady();
}

bool PlotsDock::compareWithPreviousRun() {
    const auto previous = history_->previousRun();
    if (!previous) return false;
    compareWith(previous, tr("previous run"));
    return true;
}

void PlotsDock::compareWithRecording(const QString& path) {
    compareNote_->setText(tr("flying %1 to compare…").arg(QFileInfo(path).fileName()));
    compareNote_->show();
    // The recording is flown again in full: on a thread of its own, so the window goes on.
    struct Result {
        std::vector<FlightSample> samples;
        QString error;
    };
    auto result = std::make_shared<Result>();
    QThread* thread = QThread::create(
        [result, path] { result->samples = recordedFlightSamples(path, &result->error); });
    connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    connect(thread, &QThread::finished, this, [this, result, path] {
        if (result->samples.empty()) {
            compareNote_->setText(tr("cannot compare: %1").arg(result->error));
            emit compareReady();
            return;
        }
        auto table = std::make_shared<SeriesTable>();
        table->append(result->samples);
        compareWith(std::move(table), tr("recording %1").arg(QFileInfo(path).completeBaseName()));
    });
    thread->start();
}

void PlotsDock::fitGraph(QCPGraph* graph, bool hasData) {
    QCPAxis* x = graph->keyAxis();
    QCPAxis* y = graph->valueAxis();
    if (!hasData) {
        x->setRange(0, 10);
        y->setRange(0, 1);
        return;
    }
    graph->rescaleAxes();
    // A flat series (the pad) still gets a visible band around its value.
    if (y->range().size() < 1e-9) y->setRange(y->range().lower - 1, y->range().upper + 1);
    if (x->range().size() < 1e-9) x->setRange(x->range().lower, x->range().lower + 1);
}

void PlotsDock::drawnRange(double& t0, double& t1, int& pixels) const {
    pixels = std::max(50, plot_->axisRect(0)->width());
    if (followLatest_ || history_->size() == 0) {
        // The whole flight is about to be fitted into the width (before it has any samples,
        // the one compared with).
        const SeriesTable* fitted =
            history_->size() == 0 && compare_ ? compare_.get() : &history_->table();
        t0 = fitted->size() ? fitted->time().front() : 0.0;
        t1 = fitted->size() ? fitted->time().back() : 0.0;
        if (ghost_ && ghostVisible_ && !ghost_->samples.empty())
            t1 = std::max(t1, ghost_->samples.back().t_s);
        return;
    }
    // A range the user chose: its points and a width either side, so that a pan shows data
    // until the next refresh.
    const QCPRange r = plot_->xAxis->range();
    t0 = r.lower - r.size();
    t1 = r.upper + r.size();
    pixels *= 3;
}

void PlotsDock::setDecimated(QCPGraph* graph, const SeriesTable* table, PlotSeries::Series series,
                             double t0, double t1, int pixels) {
    if (!graph) return;
    if (!table) {
        graph->data()->clear();
        return;
    }
    const DecimatedSeries d = table->decimated(series, t0, t1, pixels);
    graph->setData(d.keys, d.values, true);
}

void PlotsDock::refresh() {
    refreshing_ = true;
    lastRefresh_.start();
    const auto label = [](PlotSeries::Series s) {
        return QStringLiteral("%1 (%2)").arg(PlotSeries::seriesName(s), PlotSeries::seriesUnit(s));
    };
    double t0 = 0, t1 = 0;
    int pixels = 0;
    drawnRange(t0, t1, pixels);
    setDecimated(plot_->graph(0), &history_->table(), series_, t0, t1, pixels);
    plot_->yAxis->setLabel(label(series_));
    if (secondGraph_) {
        setDecimated(secondGraph_, &history_->table(), second_, t0, t1, pixels);
        secondGraph_->valueAxis()->setLabel(label(second_));
    }
    // The other flight over the same time span (a longer one is cut at this one's end).
    const double compareEnd = followLatest_ && history_->size() ? t1 : 1e300;
    setDecimated(compareGraph_, compare_.get(), series_, t0, compareEnd, pixels);
    setDecimated(compareSecondGraph_, compare_.get(), second_, t0, compareEnd, pixels);
    // The present, where the known history runs on past it (after a jump back).
    const double now = history_->present();
    const bool rewound = history_->size() > 0 && now < history_->time().back();
    presentLine_->setVisible(rewound);
    presentLine_->point1->setCoords(now, 0);
    presentLine_->point2->setCoords(now, 1);
    QVector<double> ghostTime, ghostValue;
    if (ghost_ && ghostVisible_)
        for (const FlightSample& g : ghost_->samples) {
            ghostTime.push_back(g.t_s);
            ghostValue.push_back(PlotSeries::sampleValue(g, series_));
        }
    ghostGraph_->setData(ghostTime, ghostValue, true);
    if (followLatest_) {
        const bool any = history_->size() > 0;
        fitGraph(any || !compare_ ? plot_->graph(0) : compareGraph_, any || compare_);
        if (!ghostTime.isEmpty()) ghostGraph_->rescaleAxes(true); // the future in view too
        if (any && compare_) compareGraph_->rescaleValueAxis(true, true);
        if (secondGraph_) {
            fitGraph(any || !compare_ ? secondGraph_ : compareSecondGraph_, any || compare_);
            if (any && compare_) compareSecondGraph_->rescaleValueAxis(true, true);
            secondGraph_->keyAxis()->setRange(plot_->xAxis->range());
        }
    }
    plot_->replot(QCustomPlot::rpQueuedReplot);
    refreshing_ = false;
}

void PlotsDock::setGhost(const std::shared_ptr<const GhostPath>& ghost) {
    if (ghost == ghost_) return;
    ghost_ = ghost;
    scheduleRefresh();
}

void PlotsDock::setGhostVisible(bool on) {
    ghostVisible_ = on;
    scheduleRefresh();
}

bool PlotsDock::exportPng(const QString& path) {
    refresh();
    return plot_->savePng(path, qMax(plot_->width(), 640), qMax(plot_->height(), 400));
}

bool PlotsDock::exportCsv(const QString& path) {
    return saveFileAtomically(path, history_->toCsv().toUtf8());
}

} // namespace ofs::ide
