// The recorder's samples as the plots need them: one time axis and one column per series,
// kept on the UI thread and appended to from each snapshot. Also writes them as CSV.
#pragma once

#include "ide/sim_snapshot.h"

#include <QObject>
#include <QString>
#include <QVector>

namespace ofs::ide {

class FlightHistory : public QObject {
    Q_OBJECT
public:
    enum Series { Altitude, Speed, Mass, Thrust, Qbar, Accel, SeriesCount };

    explicit FlightHistory(QObject* parent = nullptr);

    void append(const std::vector<FlightSample>& samples);
    void clear();

    const QVector<double>& time() const { return time_; }
    const QVector<double>& values(Series series) const { return values_[series]; }
    int size() const { return static_cast<int>(time_.size()); }

    static QString seriesName(Series series);
    // One series' value of a sample (the ghost run's samples are plotted the same way).
    static double sampleValue(const FlightSample& sample, Series series);
    static QString seriesUnit(Series series);

    QString toCsv() const;

signals:
    void appended(int count);
    void cleared();

private:
    QVector<double> time_;
    QVector<double> values_[SeriesCount];
};

} // namespace ofs::ide
