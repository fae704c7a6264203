// The recorder's samples as the plots need them: one time axis and one column per series,
// kept on the UI thread and appended to from each snapshot. Also writes them as CSV.
#pragma once

#include "ide/sim/sim_snapshot.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <optional>

namespace ofs::ide {

class PlotSeries : public QObject {
    Q_OBJECT
public:
    enum Series { Altitude, Speed, Mass, Thrust, Qbar, Accel, SeriesCount };

    explicit PlotSeries(QObject* parent = nullptr);

    void append(const std::vector<FlightSample>& samples);
    void clear();
    // The moment the simulation shows: after a jump back, the history runs on past it.
    void setPresent(double t_s);
    double present() const { return present_s_; }

    const QVector<double>& time() const { return time_; }
    const QVector<double>& values(Series series) const { return values_[series]; }
    int size() const { return static_cast<int>(time_.size()); }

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
    QVector<double> time_;
    QVector<double> values_[SeriesCount];
    double present_s_ = 0;
};

} // namespace ofs::ide
