// SPDX-License-Identifier: GPL-3.0-or-later
// The Plots dock: a series of the flight against time (QCustomPlot), optionally a second one
// stacked below on the same time axis, with zoom and pan, fit, and export to PNG and CSV.
// Replots are coalesced to 10 Hz however often samples come (the first after a quiet spell at
// once), and each graph is given only the points its pixels need (plot_decimation.h), so a
// replot costs the same after a minute or a day of flight. Another flight (the previous run,
// or a recording flown again) can be overlaid in another colour, with a legend.
#pragma once

#include "ide/panels/plots/plot_series.h"
#include "ide/theme.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QPoint>
#include <QTimer>

#include <functional>
#include <memory>

class QCPAxisRect;
class QCPItemStraightLine;
class QCPGraph;
class QCustomPlot;
class QComboBox;
class QLabel;
class QToolButton;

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

    // Comparing: `table`'s series drawn over this flight's (null stops), named in the legend.
    void compareWith(std::shared_ptr<const SeriesTable> table, const QString& name);
    // The run before this one (the history as it was before it last started over).
    bool compareWithPreviousRun();
    // A recording (.ofsflight) flown again on a thread of its own; compareReady() when done.
    void compareWithRecording(const QString& path);
    QString compareName() const { return compare_ ? compareName_ : QString(); }
    QCPGraph* compareGraph() const { return compareGraph_; }
    QToolButton* compareButton() const { return compareButton_; }
    // Where "Compare with Recording…" asks for the file (tests answer without a dialog).
    using RecordingPrompt = std::function<QString(QWidget* parent)>;
    void setRecordingPrompt(RecordingPrompt prompt) { recordingPrompt_ = std::move(prompt); }
    static constexpr int kRefreshMs = 100;

signals:
    // A click (not a drag) on a plot at this time: time travel jumps there.
    void timeClicked(double t_s);
    // A comparison started or stopped (or a recording could not be flown: compareName() empty).
    void compareReady();

private:
    void scheduleRefresh();
    void styleAxes(QCPAxisRect* rect);
    static void fitGraph(QCPGraph* graph, bool hasData);
    QToolButton* makeCompareButton();
    // The time range whose points the graphs get, and for how many pixels.
    void drawnRange(double& t0, double& t1, int& pixels) const;
    void setDecimated(QCPGraph* graph, const SeriesTable* table, PlotSeries::Series series,
                      double t0, double t1, int pixels);
    void styleCompare();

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
    QElapsedTimer lastRefresh_;
    bool refreshing_ = false; // refresh() sets the ranges itself: not a user's zoom
    std::shared_ptr<const SeriesTable> compare_;
    QString compareName_;
    QCPGraph* compareGraph_ = nullptr;
    QCPGraph* compareSecondGraph_ = nullptr;
    QToolButton* compareButton_ = nullptr;
    QLabel* compareNote_ = nullptr;
    RecordingPrompt recordingPrompt_;
    Theme theme_ = Theme::Light;
    bool followLatest_ = true; // autoscale until the user zooms or pans
    // Time travel: the present marked on the known history, and a click told from a drag.
    QCPItemStraightLine* presentLine_ = nullptr;
    QPoint pressPos_;
    bool followBeforePress_ = true;
};

} // namespace ofs::ide
