#include "ide/panels/plots/plot_series.h"

namespace ofs::ide {

PlotSeries::PlotSeries(QObject* parent) : QObject(parent) {}

void PlotSeries::append(const std::vector<FlightSample>& samples) {
    if (samples.empty()) return;
    for (const FlightSample& s : samples) {
        time_ << s.t_s;
        values_[Altitude] << s.altitude_km;
        values_[Speed] << s.speed_kmps;
        values_[Mass] << s.mass_t;
        values_[Thrust] << s.thrust_mn;
        values_[Qbar] << s.qbar_kpa;
        values_[Accel] << s.accel_mps2;
    }
    emit appended(static_cast<int>(samples.size()));
}

void PlotSeries::setPresent(double t_s) {
    if (t_s == present_s_) return;
    present_s_ = t_s;
    emit presentChanged(t_s);
}

double PlotSeries::sampleValue(const FlightSample& s, Series series) {
    switch (series) {
    case Altitude:
        return s.altitude_km;
    case Speed:
        return s.speed_kmps;
    case Mass:
        return s.mass_t;
    case Thrust:
        return s.thrust_mn;
    case Qbar:
        return s.qbar_kpa;
    case Accel:
    case SeriesCount:
        break;
    }
    return s.accel_mps2;
}

void PlotSeries::clear() {
    time_.clear();
    for (auto& v : values_)
        v.clear();
    emit cleared();
}

QString PlotSeries::seriesName(Series series) {
    switch (series) {
    case Altitude:
        return tr("Altitude");
    case Speed:
        return tr("Speed");
    case Mass:
        return tr("Mass");
    case Thrust:
        return tr("Thrust");
    case Qbar:
        return tr("Dynamic pressure");
    case Accel:
        return tr("Acceleration");
    default:
        return {};
    }
}

QString PlotSeries::seriesUnit(Series series) {
    switch (series) {
    case Altitude:
        return QStringLiteral("km");
    case Speed:
        return QStringLiteral("km/s");
    case Mass:
        return QStringLiteral("t");
    case Thrust:
        return QStringLiteral("MN");
    case Qbar:
        return QStringLiteral("kPa");
    case Accel:
        return QStringLiteral("m/s²");
    default:
        return {};
    }
}

QString PlotSeries::toCsv() const {
    // Column names as ofs-cli's CSV (SPEC §7), so the two exports read the same way.
    QString csv =
        QStringLiteral("t_s,altitude_km,speed_kmps,mass_t,thrust_mn,qbar_kpa,accel_mps2\n");
    for (qsizetype i = 0; i < time_.size(); ++i) {
        csv += QString::number(time_[i], 'g', 17);
        for (const auto& v : values_)
            csv += QLatin1Char(',') + QString::number(v[i], 'g', 17);
        csv += QLatin1Char('\n');
    }
    return csv;
}

} // namespace ofs::ide
