// The Plots dock: a series of the flight against time (QCustomPlot), optionally a second one
// stacked below on the same time axis, with zoom and pan, fit, and export to PNG and CSV.
// Replots are coalesced to 10 Hz however often samples come; QCustomPlot's adaptive sampling
// keeps tens of thousands of points cheap to draw.
#pragma once

#include "ide/panels/plots/plot_series.h"
#include "ide/theme.h"

#include <QDockWidget>
#include <QPoint>
#include <QTimer>

#include <memory>

class QCPAxisRect;
class QCPItemStraightLine;
class QCPGraph;
class QCustomPlot;
class QComboBox;

namespace ofs::ide {

class PlotsDock : public QDockWidget {
    Q_OBJECT
public:
    static constexpr auto kNoSeries = PlotSeries::SeriesCount;

    explicit PlotsDock(PlotSeries* history, QWidget* parent = nullptr);

    void setSeries(PlotSeries::Series series);
    PlotSeries::Series series() const { return series_; }
    // A second series below the first, sharing its time axis; kNoSeries removes it.
    void setSecondSeries(PlotSeries::Series series);
    QCPGraph* secondGraph() const { return secondGraph_; }

    void setTheme(Theme theme);
    bool exportPng(const QString& path);
    bool exportCsv(const QString& path);
    QCustomPlot* plot() const { return plot_; }
    // Rebuild the graphs from the history now (normally at most 10 times a second).
    void refresh();
    // The ghost run's samples, drawn dashed after the flown series; null clears it.
    void setGhost(const std::shared_ptr<const GhostPath>& ghost);
    void setGhostVisible(bool on);
    QCPGraph* ghostGraph() const { return ghostGraph_; }

signals:
    // A click (not a drag) on a plot at this time: time travel jumps there.
    void timeClicked(double t_s);

private:
    void scheduleRefresh();
    void styleAxes(QCPAxisRect* rect);
    static void fitGraph(QCPGraph* graph, bool hasData);

    PlotSeries* history_;
    PlotSeries::Series series_ = PlotSeries::Altitude;
    PlotSeries::Series second_ = kNoSeries;
    QCustomPlot* plot_;
    QComboBox* seriesBox_;
    QComboBox* secondBox_;
    QCPAxisRect* secondRect_ = nullptr;
    QCPGraph* secondGraph_ = nullptr;
    QCPGraph* ghostGraph_ = nullptr;
    std::shared_ptr<const GhostPath> ghost_;
    bool ghostVisible_ = true;
    QTimer refreshTimer_;
    Theme theme_ = Theme::Light;
    bool followLatest_ = true; // autoscale until the user zooms or pans
    // Time travel: the present marked on the known history, and a click told from a drag.
    QCPItemStraightLine* presentLine_ = nullptr;
    QPoint pressPos_;
    bool followBeforePress_ = true;
};

} // namespace ofs::ide
