// SPDX-License-Identifier: GPL-3.0-or-later
// The recorder's samples as the plots need them: one time axis and one column per series,
// kept on the UI thread and appended to from each snapshot. Also writes them as CSV.
#pragma once

#include "ide/panels/plots/plot_decimation.h"
#include "ide/sim/sim_snapshot.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <memory>
#include <optional>

namespace ofs::ide {

// One flight's samples as columns, each series with its min/max pyramid: what a plot draws,
// of this flight or of another one it is compared with.
class SeriesTable {
public:
    static constexpr int kSeriesCount = 6; // PlotSeries::SeriesCount

    void append(const std::vector<FlightSample>& samples);
    void clear();
    const QVector<double>& time() const { return time_; }
    const QVector<double>& values(int series) const { return values_[series]; }
    int size() const { return static_cast<int>(time_.size()); }
    // The points of `series` a plot of [t0, t1] that is `pixels` wide draws (see
    // plot_decimation.h): the samples in the range, or their extremes per pixel column.
    DecimatedSeries decimated(int series, double t0, double t1, int pixels) const;

private:
    QVector<double> time_;
    QVector<double> values_[kSeriesCount];
    MinMaxPyramid pyramids_[kSeriesCount];
};

class PlotSeries : public QObject {
    Q_OBJECT
public:
    enum Series { Altitude, Speed, Mass, Thrust, Qbar, Accel, SeriesCount };

    explicit PlotSeries(QObject* parent = nullptr);

    void append(const std::vector<FlightSample>& samples);
    // The flight starts over; what it had becomes the previous run (unless it had nothing).
    void clear();
    // The moment the simulation shows: after a jump back, the history runs on past it.
    void setPresent(double t_s);
    double present() const { return present_s_; }

    const SeriesTable& table() const { return table_; }
    const QVector<double>& time() const { return table_.time(); }
    const QVector<double>& values(Series series) const { return table_.values(series); }
    DecimatedSeries decimated(Series series, double t0, double t1, int pixels) const {
        return table_.decimated(series, t0, t1, pixels);
    }
    int size() const { return table_.size(); }
    // The samples before the last clear() that had any (a run before this one); null if none.
    std::shared_ptr<const SeriesTable> previousRun() const { return previous_; }

    static QString seriesName(Series series);
    // The short lower-case name a command line uses ("altitude", "qbar"), and back (any case,
    // spaces around it ignored); nullopt for a name that is not a series.
    static QString seriesKey(Series series);
    static QStringList seriesKeys();
    static std::optional<Series> seriesFromKey(const QString& key);
    // One series' value of a sample (the ghost run's samples are plotted the same way).
    static double sampleValue(const FlightSample& sample, Series series);
    static QString seriesUnit(Series series);

    QString toCsv() const;

signals:
    void appended(int count);
    void cleared();
    void presentChanged(double t_s);

private:
    SeriesTable table_;
    std::shared_ptr<const SeriesTable> previous_;
    double present_s_ = 0;
};

} // namespace ofs::ide
