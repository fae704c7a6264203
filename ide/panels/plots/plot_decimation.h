// Plots of long flights, drawn at the cost of the screen rather than of the flight: a series
// keeps, besides its samples, a pyramid of min/max buckets (2, 4, 8 … samples each, built as
// the samples come), and a plot asks for the points of a time range at its width in pixels.
// It gets, per bucket no wider than a pixel column, the bucket's lowest and highest sample at
// their own times and in their order, so the line drawn covers exactly the pixels the full
// series would: the shape, the peaks and the end points stay exact (docs/design.md,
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

private:
    std::vector<std::vector<Bucket>> levels_; // levels_[k - 1] is level k
};

struct DecimatedSeries {
    QVector<double> keys, values;
};

// The points to draw of samples [first, last) (times `time`, values `values`, pyramid of
// `values`) on `pixels` columns: all of them when there are few, else each bucket's min and max
// in time order, with the range's first and last samples exact. At most about 4·pixels + 4
// points, whatever the number of samples.
DecimatedSeries decimateByPixel(const QVector<double>& time, const QVector<double>& values,
                                const MinMaxPyramid& pyramid, qsizetype first, qsizetype last,
                                int pixels);

// The samples [first, last) of a sorted time axis that a plot of [t0, t1] needs: those inside
// and one either side, so that the line reaches the edges.
void visibleRange(const QVector<double>& time, double t0, double t1, qsizetype& first,
                  qsizetype& last);

} // namespace ofs::ide
