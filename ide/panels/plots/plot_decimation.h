// SPDX-License-Identifier: GPL-3.0-or-later
// Plots of long flights, drawn at the cost of the screen rather than of the flight: a series
// keeps, besides its samples, a pyramid of min/max buckets (2, 4, 8 … samples each, built as
// the samples come), and a plot asks for the points of a time range at its width in pixels.
// It gets, per pixel column, the column's lowest and highest sample at their own times and in
// their order (a few buckets answer each column), so the line drawn covers the pixels the
// full series would: the shape, the peaks and the end points stay exact (docs/design.md,
// "Plots of long flights").
#pragma once

#include <QVector>

#include <cstdint>
#include <vector>

namespace ofs::ide {

class MinMaxPyramid {
public:
    // A level k bucket covers 2^k samples: its extremes and where they are.
    struct Bucket {
        double min = 0, max = 0;
        std::uint32_t minAt = 0, maxAt = 0; // sample indices
    };

    // `values` is the series the pyramid is of; append() is called after each sample is added.
    void append(const QVector<double>& values);
    void clear() { levels_.clear(); }
    // Level k ≥ 1 (buckets of 2^k samples); empty when the series is too short for it.
    [[nodiscard]] const std::vector<Bucket>& level(int k) const;
    [[nodiscard]] int levels() const { return static_cast<int>(levels_.size()); }
    // The extremes of samples [begin, end) of `values` (begin < end): a few buckets of the
    // pyramid (O(log n)), the samples themselves only at the ragged edges.
    [[nodiscard]] Bucket extremes(const QVector<double>& values, qsizetype begin,
                                  qsizetype end) const;

private:
    std::vector<std::vector<Bucket>> levels_; // levels_[k - 1] is level k
};

struct DecimatedSeries {
    QVector<double> keys, values;
};

// The points to draw of [t0, t1] (times `time`, sorted; values `values`, `pyramid` of them)
// on `pixels` columns: all the samples when there are few, else each column's lowest and
// highest sample in time order, and the samples just outside the range. At most 2·pixels + 2
// points, at O(pixels · log n), whatever the number of samples.
DecimatedSeries decimateByPixel(const QVector<double>& time, const QVector<double>& values,
                                const MinMaxPyramid& pyramid, double t0, double t1, int pixels);

// The samples [first, last) of a sorted time axis that a plot of [t0, t1] needs: those inside
// and one either side, so that the line reaches the edges.
void visibleRange(const QVector<double>& time, double t0, double t1, qsizetype& first,
                  qsizetype& last);

} // namespace ofs::ide
