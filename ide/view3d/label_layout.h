// SPDX-License-Identifier: GPL-3.0-or-later
// Where the 3D view's labels go: each names a point on the screen (the rocket, Ap, Pe, a
// marker, the Earth, the Moon), and when two would overlap the later one tries another side of
// its point, so that none covers another. Pure geometry, tested without a GL context.
#pragma once

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <vector>

namespace ofs::ide::view3d {

struct LabelRequest {
    QPointF anchor; // the point the label names, in widget pixels
    QSizeF size;    // the text's box
    double gap = 9; // from the anchor to the box's nearest edge (room for the mark itself)
};

// The boxes, in the requests' order (earlier requests win): for each, the first of right,
// below right, above right, left, below left, above left, below, above and a row further
// below (left, then right) that overlaps no placed box nor leaves `bounds`; when none is
// free, the one that overlaps least.
// `fixed`: boxes already on the screen that labels keep off (the legend, the camera's line).
std::vector<QRectF> layoutLabels(const std::vector<LabelRequest>& requests, const QRectF& bounds,
                                 const std::vector<QRectF>& fixed = {});

} // namespace ofs::ide::view3d
