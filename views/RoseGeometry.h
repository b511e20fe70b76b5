#pragma once
// Where things go on the whipstock rose: angles clockwise from the rose's up (north, or the high
// side), as the trade reads a toolface looking down-hole (conventions §5). Pure, no VTK, so the
// drawing and the tests share one mapping.

#include <algorithm>
#include <cmath>

namespace apsida::views::rose {

struct Layout {
    double centreX = 0.0, centreY = 0.0;  ///< [px], y up (VTK's 2D scene)
    double radius = 0.0;                  ///< of the outer ring [px]
};

/// The rose centred in a scene of w × h pixels, with room for the labels round it.
inline Layout layoutFor(double width, double height) {
    return {0.5 * width, 0.47 * height, 0.36 * std::min(width, height)};
}

struct Point {
    double x = 0.0, y = 0.0;
};

/// The point at `angle` [rad] clockwise from up and `fraction` of the radius, y up.
inline Point at(const Layout& l, double angle, double fraction) {
    return {l.centreX + fraction * l.radius * std::sin(angle),
            l.centreY + fraction * l.radius * std::cos(angle)};
}

/// The same angle as VTK's 2D drawing counts it: degrees counterclockwise from +x.
inline double vtkDegrees(double angle) {
    return 90.0 - angle * 180.0 / 3.14159265358979323846;
}

/// Station i of n sits on its own ring, the shallowest inside: clear of the others' labels.
inline double ringOf(int i, int n) {
    return n <= 1 ? 0.7 : 0.35 + 0.55 * static_cast<double>(i) / (n - 1);
}

}  // namespace apsida::views::rose
