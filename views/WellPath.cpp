#include "WellPath.h"

#include <algorithm>
#include <cmath>

namespace apsida::views {

core::TrajectoryPoint trajectoryAt(const std::vector<core::TrajectoryPoint>& t, double md) {
    if (md <= t.front().station.measuredDepth)
        return t.front();
    if (md >= t.back().station.measuredDepth)
        return t.back();
    const auto after = std::upper_bound(
        t.begin(), t.end(), md,
        [](double m, const core::TrajectoryPoint& p) { return m < p.station.measuredDepth; });
    return core::interpolateOnArc(*(after - 1), *after, md);
}

DensePath densePath(const std::vector<core::TrajectoryPoint>& t, double step) {
    DensePath path;
    if (t.empty())
        return path;
    path.points.push_back(t.front());
    path.segment.push_back(0);
    path.fraction.push_back(1.0);
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double md0 = t[i - 1].station.measuredDepth, md1 = t[i].station.measuredDepth;
        const int n = step > 0.0 ? std::max(1, static_cast<int>(std::ceil((md1 - md0) / step))) : 1;
        for (int k = 1; k <= n; ++k) {
            const double f = static_cast<double>(k) / n;
            path.points.push_back(
                k == n ? t[i] : core::interpolateOnArc(t[i - 1], t[i], md0 + f * (md1 - md0)));
            path.segment.push_back(i);
            path.fraction.push_back(f);
        }
    }
    return path;
}

}  // namespace apsida::views
