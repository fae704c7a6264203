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

// The extremes of samples [begin, end), read from the samples themselves (a range's ragged
// ends, shorter than a bucket).
MinMaxPyramid::Bucket scan(const QVector<double>& values, qsizetype begin, qsizetype end) {
    MinMaxPyramid::Bucket b = single(values, begin);
    for (qsizetype i = begin + 1; i < end; ++i)
        b = combine(b, single(values, i));
    return b;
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

DecimatedSeries decimateByPixel(const QVector<double>& time, const QVector<double>& values,
                                const MinMaxPyramid& pyramid, qsizetype first, qsizetype last,
                                int pixels) {
    DecimatedSeries out;
    first = std::max<qsizetype>(0, first);
    last = std::min(last, std::min(time.size(), values.size()));
    const qsizetype count = last - first;
    if (count <= 0) return out;
    if (pixels <= 0 || count <= 4 * static_cast<qsizetype>(pixels)) {
        out.keys = time.mid(first, count);
        out.values = values.mid(first, count);
        return out;
    }
    // The widest buckets that still fit in a pixel column: 2^k ≤ samples per pixel.
    const auto perPixel = static_cast<std::uint64_t>(count / pixels);
    const int k = std::min(pyramid.levels(), static_cast<int>(std::bit_width(perPixel)) - 1);
    if (k < 1) {
        out.keys = time.mid(first, count);
        out.values = values.mid(first, count);
        return out;
    }
    const qsizetype size = qsizetype{1} << k;
    const std::vector<MinMaxPyramid::Bucket>& buckets = pyramid.level(k);
    out.keys.reserve(4 * pixels + 8);
    out.values.reserve(4 * pixels + 8);
    emitBucket(out, time, single(values, first));
    // Samples first+1 … last-2 between the exact ends: a ragged head, whole buckets, a tail.
    const qsizetype inner = first + 1, innerEnd = last - 1;
    const qsizetype alignedBegin = std::min(innerEnd, (inner + size - 1) / size * size);
    const qsizetype bucketsEnd =
        std::min<qsizetype>(innerEnd / size, static_cast<qsizetype>(buckets.size()));
    const qsizetype alignedEnd = std::max(alignedBegin, bucketsEnd * size);
    if (alignedBegin > inner) emitBucket(out, time, scan(values, inner, alignedBegin));
    for (qsizetype j = alignedBegin / size; j < bucketsEnd; ++j)
        emitBucket(out, time, buckets[static_cast<std::size_t>(j)]);
    if (innerEnd > alignedEnd) emitBucket(out, time, scan(values, alignedEnd, innerEnd));
    if (last - 1 > first) emitBucket(out, time, single(values, last - 1));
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
