// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/view3d/label_layout.h"

#include <array>
#include <limits>

namespace ofs::ide::view3d {

namespace {

// The box at one of the six places round `r.anchor`.
QRectF placed(const LabelRequest& r, int place) {
    const double w = r.size.width(), h = r.size.height(), g = r.gap;
    const QPointF a = r.anchor;
    switch (place) {
    case 0: // right, centred on the anchor's height
        return {a.x() + g, a.y() - h / 2, w, h};
    case 1: // below right
        return {a.x() + g, a.y() + g / 2, w, h};
    case 2: // above right
        return {a.x() + g, a.y() - g / 2 - h, w, h};
    case 3: // left
        return {a.x() - g - w, a.y() - h / 2, w, h};
    case 4: // below left
        return {a.x() - g - w, a.y() + g / 2, w, h};
    case 5: // above left
        return {a.x() - g - w, a.y() - g / 2 - h, w, h};
    case 6: // below
        return {a.x() - w / 2, a.y() + g, w, h};
    case 7: // above
        return {a.x() - w / 2, a.y() - g - h, w, h};
    case 8: // a row further below, left
        return {a.x() - g - w, a.y() + g / 2 + h, w, h};
    default: // a row further below, right
        return {a.x() + g, a.y() + g / 2 + h, w, h};
    }
}

double overlapArea(const QRectF& box, const std::vector<QRectF>& taken, const QRectF& bounds) {
    double area = 0;
    for (const QRectF& t : taken) {
        const QRectF i = box.intersected(t);
        area += i.width() * i.height();
    }
    // Outside the view counts as covered: a label cut off by the edge is not read either.
    const QRectF inside = box.intersected(bounds);
    area += box.width() * box.height() - inside.width() * inside.height();
    return area;
}

} // namespace

std::vector<QRectF> layoutLabels(const std::vector<LabelRequest>& requests, const QRectF& bounds,
                                 const std::vector<QRectF>& fixed) {
    constexpr int kPlaces = 10;
    std::vector<QRectF> taken = fixed;
    std::vector<QRectF> out;
    out.reserve(requests.size());
    for (const LabelRequest& r : requests) {
        QRectF best = placed(r, 0);
        double bestArea = std::numeric_limits<double>::infinity();
        for (int place = 0; place < kPlaces; ++place) {
            const QRectF box = placed(r, place);
            const double area = overlapArea(box, taken, bounds);
            if (area < bestArea) {
                best = box;
                bestArea = area;
            }
            if (area == 0) break;
        }
        out.push_back(best);
        taken.push_back(best);
    }
    return out;
}

} // namespace ofs::ide::view3d
