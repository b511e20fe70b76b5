#include "StaticStretch.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace apsida::app {

namespace {

double angleBetween(double a, double b) {
    const double d = std::remainder(a - b, 2.0 * std::numbers::pi);
    return std::abs(d);
}

}  // namespace

StaticCheck checkStatic(const core::RawSamples& s, double depthBand, double frameBand) {
    StaticCheck c;
    const std::size_t n = s.time.size();
    if (n == 0)
        return c;
    double lo = s.depth[0], hi = s.depth[0];
    // One pass: a stretch runs while depth and frame stay within their bands of its first sample
    // (NaN samples neither break nor anchor it); a frame leaving its band is a turn.
    std::size_t start = 0;
    double depth0 = s.depth[0], frame0 = s.frameAngle[0];
    for (std::size_t i = 0; i < n; ++i) {
        const double d = s.depth[i], f = s.frameAngle[i];
        if (std::isfinite(d)) {
            lo = std::isfinite(lo) ? std::min(lo, d) : d;
            hi = std::isfinite(hi) ? std::max(hi, d) : d;
        }
        if (!std::isfinite(depth0))
            depth0 = d;
        if (!std::isfinite(frame0))
            frame0 = f;
        const bool depthOut =
            std::isfinite(d) && std::isfinite(depth0) && std::abs(d - depth0) > depthBand;
        const bool frameOut =
            std::isfinite(f) && std::isfinite(frame0) && angleBetween(f, frame0) > frameBand;
        if (depthOut || frameOut) {
            if (frameOut)
                ++c.frameTurns;
            if (i - start > c.end - c.begin) {
                c.begin = start;
                c.end = i;
            }
            start = i;
            depth0 = d;
            frame0 = f;
        }
    }
    if (n - start > c.end - c.begin) {
        c.begin = start;
        c.end = n;
    }
    c.depthMove = std::isfinite(hi - lo) ? hi - lo : 0.0;
    c.isStatic = c.frameTurns == 0 && c.depthMove <= 2.0 * depthBand;
    return c;
}

}  // namespace apsida::app
