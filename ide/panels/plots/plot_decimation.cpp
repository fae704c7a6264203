// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/plots/plot_decimation.h"

#include <algorithm>
#include <bit>

namespace ofs::ide {

namespace {

MinMaxPyramid::Bucket combine(const MinMaxPyramid::Bucket& a, const MinMaxPyramid::Bucket& b) {
    MinMaxPyramid::Bucket c = a;
    if (b.min < c.min) c.min = b.min, c.minAt = b.minAt;
    if (b.max > c.max) c.max = b.max, c.maxAt = b.maxAt;
    return c;
}

MinMaxPyramid::Bucket single(const QVector<double>& values, qsizetype i) {
    const auto at = static_cast<std::uint32_t>(i);
    return {values[i], values[i], at, at};
}

// A bucket's extremes at their own times, in the order they happened.
void emitBucket(DecimatedSeries& out, const QVector<double>& time, const MinMaxPyramid::Bucket& b) {
    const auto point = [&](std::uint32_t at, double value) {
        out.keys.push_back(time[at]);
        out.values.push_back(value);
    };
    if (b.minAt == b.maxAt) {
        point(b.minAt, b.min);
    } else if (b.minAt < b.maxAt) {
        point(b.minAt, b.min);
        point(b.maxAt, b.max);
    } else {
        point(b.maxAt, b.max);
        point(b.minAt, b.min);
    }
}

} // namespace

void MinMaxPyramid::append(const QVector<double>& values) {
    const auto n = static_cast<std::uint64_t>(values.size());
    // Sample n - 1 closes the level-k bucket that ends at it for every 2^k dividing n.
    for (int k = 1; n > 0 && n % (std::uint64_t{1} << k) == 0; ++k) {
        if (levels_.size() < static_cast<std::size_t>(k)) levels_.emplace_back();
        Bucket merged;
        if (k == 1) {
            const auto i = static_cast<qsizetype>(n);
            merged = combine(single(values, i - 2), single(values, i - 1));
        } else {
            const std::vector<Bucket>& below = levels_[k - 2];
            merged = combine(below[below.size() - 2], below.back());
        }
        levels_[k - 1].push_back(merged);
    }
}

const std::vector<MinMaxPyramid::Bucket>& MinMaxPyramid::level(int k) const {
    static const std::vector<Bucket> none;
    return k >= 1 && k <= levels() ? levels_[k - 1] : none;
}

MinMaxPyramid::Bucket MinMaxPyramid::extremes(const QVector<double>& values, qsizetype begin,
                                              qsizetype end) const {
    // From the left, the widest whole bucket that starts here and fits: O(log n) of them.
    Bucket b = single(values, begin);
    auto at = static_cast<std::uint64_t>(begin);
    const auto stop = static_cast<std::uint64_t>(end);
    while (at < stop) {
        int k = 0;
        while (k < levels() && at % (std::uint64_t{2} << k) == 0 &&
               at + (std::uint64_t{2} << k) <= stop &&
               (at >> (k + 1)) < levels_[static_cast<std::size_t>(k)].size())
            ++k;
        b = combine(b, k == 0 ? single(values, static_cast<qsizetype>(at))
                              : levels_[static_cast<std::size_t>(k - 1)][at >> k]);
        at += std::uint64_t{1} << k;
    }
    return b;
}

DecimatedSeries decimateByPixel(const QVector<double>& time, const QVector<double>& values,
                                const MinMaxPyramid& pyramid, double t0, double t1, int pixels) {
    DecimatedSeries out;
    qsizetype first = 0, last = 0;
    visibleRange(time, t0, t1, first, last);
    last = std::min(last, values.size());
    const qsizetype count = last - first;
    if (count <= 0) return out;
    if (pixels <= 0 || t1 <= t0 || count <= 4 * static_cast<qsizetype>(pixels)) {
        out.keys = time.mid(first, count);
        out.values = values.mid(first, count);
        return out;
    }
    out.keys.reserve(2 * pixels + 4);
    out.values.reserve(2 * pixels + 4);
    // The range's ends exactly (one sample either side, so the line reaches the edges), and in
    // between, per pixel column, its lowest and highest sample.
    emitBucket(out, time, single(values, first));
    qsizetype begin = first + 1;
    for (int c = 1; c <= pixels && begin < last - 1; ++c) {
        const double edge = c == pixels ? t1 : t0 + (t1 - t0) * c / pixels;
        const qsizetype end =
            c == pixels ? last - 1
                        : std::lower_bound(time.begin() + begin, time.begin() + (last - 1), edge) -
                              time.begin();
        if (end > begin) emitBucket(out, time, pyramid.extremes(values, begin, end));
        begin = end;
    }
    emitBucket(out, time, single(values, last - 1));
    return out;
}

void visibleRange(const QVector<double>& time, double t0, double t1, qsizetype& first,
                  qsizetype& last) {
    const auto begin = std::lower_bound(time.begin(), time.end(), t0);
    const auto end = std::upper_bound(begin, time.end(), t1);
    first = std::max<qsizetype>(0, (begin - time.begin()) - 1);
    last = std::min<qsizetype>(time.size(), (end - time.begin()) + 1);
}

} // namespace ofs::ide
