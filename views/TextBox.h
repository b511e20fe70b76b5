#pragma once
// Where a view drew a piece of text, in its widget's coordinates (pixels, y down), so that tests
// and the views' own label placement can tell whether two texts overlap. Pure: no Qt widgets, no
// VTK.

#include <QRectF>
#include <QString>
#include <optional>
#include <utility>
#include <vector>

namespace apsida::views {

struct TextBox {
    QRectF rect;  ///< widget pixels, y down
    QString text;
};

/// The first pair of boxes that overlap by more than `slack` pixels on both axes (touching or
/// grazing boxes do not count); none when no two do.
inline std::optional<std::pair<std::size_t, std::size_t>> firstOverlap(
    const std::vector<TextBox>& boxes, double slack = 1.0) {
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            const QRectF a = boxes[i].rect.adjusted(slack, slack, -slack, -slack);
            const QRectF b = boxes[j].rect.adjusted(slack, slack, -slack, -slack);
            if (a.isValid() && b.isValid() && a.intersects(b))
                return std::make_pair(i, j);
        }
    return std::nullopt;
}

}  // namespace apsida::views
