// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/plots/plot_series.h"

#include <iterator>

namespace ofs::ide {

namespace {

// The one list of the series, in Series order: the command line's name, the CSV column (as
// ofs-cli's CSV), the title, the unit and the sample's field.
struct SeriesInfo {
    const char* key;
    const char* csvColumn;
    const char* title; // translated in PlotSeries' context
    const char* unit;  // UTF-8
    double FlightSample::*field;
};

constexpr SeriesInfo kSeries[] = {
    {"altitude", "altitude_km", QT_TRANSLATE_NOOP("ofs::ide::PlotSeries", "Altitude"), "km",
     &FlightSample::altitude_km},
    {"speed", "speed_kmps", QT_TRANSLATE_NOOP("ofs::ide::PlotSeries", "Speed"), "km/s",
     &FlightSample::speed_kmps},
    {"mass", "mass_t", QT_TRANSLATE_NOOP("ofs::ide::PlotSeries", "Mass"), "t",
     &FlightSample::mass_t},
    {"thrust", "thrust_MN", QT_TRANSLATE_NOOP("ofs::ide::PlotSeries", "Thrust"), "MN",
     &FlightSample::thrust_mn},
    {"qbar", "qbar_kPa", QT_TRANSLATE_NOOP("ofs::ide::PlotSeries", "Dynamic pressure"), "kPa",
     &FlightSample::qbar_kpa},
    {"accel", "accel_mps2", QT_TRANSLATE_NOOP("ofs::ide::PlotSeries", "Acceleration"), "m/s²",
     &FlightSample::accel_mps2},
};
static_assert(std::size(kSeries) == PlotSeries::SeriesCount);
static_assert(SeriesTable::kSeriesCount == PlotSeries::SeriesCount);

// nullptr for SeriesCount (a dock's "no series").
const SeriesInfo* infoOf(PlotSeries::Series series) {
    const int k = static_cast<int>(series);
    return k >= 0 && k < PlotSeries::SeriesCount ? &kSeries[k] : nullptr;
}

} // namespace

void SeriesTable::append(const std::vector<FlightSample>& samples) {
    for (const FlightSample& s : samples) {
        time_ << s.t_s;
        for (int k = 0; k < kSeriesCount; ++k) {
            values_[k] << s.*kSeries[k].field;
            pyramids_[k].append(values_[k]);
        }
    }
}

void SeriesTable::clear() {
    time_.clear();
    for (auto& v : values_)
        v.clear();
    for (auto& p : pyramids_)
        p.clear();
}

DecimatedSeries SeriesTable::decimated(int series, double t0, double t1, int pixels) const {
    return decimateByPixel(time_, values_[series], pyramids_[series], t0, t1, pixels);
}

PlotSeries::PlotSeries(QObject* parent) : QObject(parent) {}

void PlotSeries::append(const std::vector<FlightSample>& samples) {
    if (samples.empty()) return;
    table_.append(samples);
    emit appended(static_cast<int>(samples.size()));
}

void PlotSeries::setPresent(double t_s) {
    if (t_s == present_s_) return;
    present_s_ = t_s;
    emit presentChanged(t_s);
}

double PlotSeries::sampleValue(const FlightSample& s, Series series) {
    const SeriesInfo* info = infoOf(series);
    return info ? s.*info->field : 0.0;
}

void PlotSeries::clear() {
    if (table_.size() > 0) {
        previous_ = std::make_shared<const SeriesTable>(std::move(table_));
        table_ = SeriesTable();
    }
    emit cleared();
}

QString PlotSeries::seriesName(Series series) {
    const SeriesInfo* info = infoOf(series);
    return info ? tr(info->title) : QString();
}

QString PlotSeries::seriesUnit(Series series) {
    const SeriesInfo* info = infoOf(series);
    return info ? QString::fromUtf8(info->unit) : QString();
}

QString PlotSeries::seriesKey(Series series) {
    const SeriesInfo* info = infoOf(series);
    return info ? QString::fromLatin1(info->key) : QString();
}

QStringList PlotSeries::seriesKeys() {
    QStringList keys;
    for (const SeriesInfo& info : kSeries)
        keys << QString::fromLatin1(info.key);
    return keys;
}

std::optional<PlotSeries::Series> PlotSeries::seriesFromKey(const QString& key) {
    const QString wanted = key.trimmed();
    for (int k = 0; k < SeriesCount; ++k)
        if (wanted.compare(QLatin1String(kSeries[k].key), Qt::CaseInsensitive) == 0)
            return static_cast<Series>(k);
    return std::nullopt;
}

QString PlotSeries::toCsv() const {
    // Column names as ofs-cli's CSV, so the two exports read the same way.
    QString csv = QStringLiteral("t_s");
    for (const SeriesInfo& info : kSeries)
        csv += QLatin1Char(',') + QLatin1String(info.csvColumn);
    csv += QLatin1Char('\n');
    for (qsizetype i = 0; i < table_.time().size(); ++i) {
        csv += QString::number(table_.time()[i], 'g', 17);
        for (int k = 0; k < SeriesCount; ++k)
            csv += QLatin1Char(',') + QString::number(table_.values(k)[i], 'g', 17);
        csv += QLatin1Char('\n');
    }
    return csv;
}

} // namespace ofs::ide
