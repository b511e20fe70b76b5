#include "core/simulation/WellProfile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/base/Units.h"

namespace apsida::core {

namespace {

/// Knot slopes of the natural cubic spline through (x, y): the C2 conditions as a tridiagonal
/// system in the slopes, natural ends (second derivative zero), solved by the Thomas algorithm.
std::vector<double> splineSlopes(const std::vector<double>& x, const std::vector<double>& y) {
    const auto n = static_cast<Eigen::Index>(x.size());
    if (n < 2)
        return std::vector<double>(x.size(), 0.0);
    Eigen::VectorXd lower = Eigen::VectorXd::Zero(n), diag = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd upper = Eigen::VectorXd::Zero(n), rhs = Eigen::VectorXd::Zero(n);
    auto h = [&](Eigen::Index i) { return x[i + 1] - x[i]; };
    auto delta = [&](Eigen::Index i) { return (y[i + 1] - y[i]) / h(i); };
    diag(0) = 2.0;
    upper(0) = 1.0;
    rhs(0) = 3.0 * delta(0);
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
        lower(i) = 1.0 / h(i - 1);
        diag(i) = 2.0 * (1.0 / h(i - 1) + 1.0 / h(i));
        upper(i) = 1.0 / h(i);
        rhs(i) = 3.0 * (delta(i - 1) / h(i - 1) + delta(i) / h(i));
    }
    lower(n - 1) = 1.0;
    diag(n - 1) = 2.0;
    rhs(n - 1) = 3.0 * delta(n - 2);
    for (Eigen::Index i = 1; i < n; ++i) {
        const double m = lower(i) / diag(i - 1);
        diag(i) -= m * upper(i - 1);
        rhs(i) -= m * rhs(i - 1);
    }
    Eigen::VectorXd d(n);
    d(n - 1) = rhs(n - 1) / diag(n - 1);
    for (Eigen::Index i = n - 1; i-- > 0;)
        d(i) = (rhs(i) - upper(i) * d(i + 1)) / diag(i);
    return {d.data(), d.data() + n};
}

/// Knot slopes of the monotone PCHIP (Fritsch–Carlson weighted harmonic mean; the shape-preserving
/// three-point end slopes, as MATLAB's pchip).
std::vector<double> monotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    if (n < 2)
        return std::vector<double>(n, 0.0);
    std::vector<double> h(n - 1), del(n - 1), d(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        h[i] = x[i + 1] - x[i];
        del[i] = (y[i + 1] - y[i]) / h[i];
    }
    if (n == 2) {
        d[0] = d[1] = del[0];
        return d;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (del[i - 1] * del[i] > 0.0) {
            const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
            d[i] = (w1 + w2) / (w1 / del[i - 1] + w2 / del[i]);
        }
    }
    auto endSlope = [](double h0, double h1, double del0, double del1) {
        double s = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
        if (s * del0 <= 0.0)
            s = 0.0;
        else if (del0 * del1 <= 0.0 && std::abs(s) > std::abs(3.0 * del0))
            s = 3.0 * del0;
        return s;
    };
    d[0] = endSlope(h[0], h[1], del[0], del[1]);
    d[n - 1] = endSlope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
    return d;
}

struct Hermite {
    double value, first, second;
};

/// The cubic Hermite curve on [x0, x0 + h] at x, with its derivatives.
Hermite hermite(double x0, double h, double y0, double d0, double y1, double d1, double x) {
    const double t = (x - x0) / h, t2 = t * t, t3 = t2 * t;
    Hermite r{};
    r.value = (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * y1 +
              (t3 - t2) * h * d1;
    r.first = ((6 * t2 - 6 * t) * y0 + (3 * t2 - 4 * t + 1) * h * d0 + (-6 * t2 + 6 * t) * y1 +
               (3 * t2 - 2 * t) * h * d1) /
              h;
    r.second =
        ((12 * t - 6) * y0 + (6 * t - 4) * h * d0 + (-12 * t + 6) * y1 + (6 * t - 2) * h * d1) /
        (h * h);
    return r;
}

/// Centred moving average of the piecewise-linear (md, θ, A) every metre, kept every 10 m and at
/// the last point; the window shrinks symmetrically at the ends so that the end points stay.
std::vector<ProfilePoint> smoothed(const std::vector<ProfilePoint>& pts, double window) {
    const double md0 = pts.front().measuredDepth, md1 = pts.back().measuredDepth;
    const auto count = static_cast<std::size_t>(std::floor(md1 - md0)) + 1;
    std::vector<double> inc(count), az(count);
    std::size_t j = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const double md = md0 + static_cast<double>(i);
        while (j + 2 < pts.size() && md > pts[j + 1].measuredDepth)
            ++j;
        const double f =
            (md - pts[j].measuredDepth) / (pts[j + 1].measuredDepth - pts[j].measuredDepth);
        inc[i] = pts[j].inclination + f * (pts[j + 1].inclination - pts[j].inclination);
        az[i] = pts[j].azimuth + f * (pts[j + 1].azimuth - pts[j].azimuth);
    }
    const auto half = static_cast<std::size_t>(std::floor(window / 2.0));
    std::vector<ProfilePoint> out;
    auto average = [&](std::size_t i) {
        const std::size_t w = std::min({half, i, count - 1 - i});
        double si = 0.0, sa = 0.0;
        for (std::size_t k = i - w; k <= i + w; ++k) {
            si += inc[k];
            sa += az[k];
        }
        const auto n = static_cast<double>(2 * w + 1);
        return ProfilePoint{md0 + static_cast<double>(i), si / n, sa / n};
    };
    for (std::size_t i = 0; i < count; i += 10)
        out.push_back(average(i));
    if (out.back().measuredDepth < md1 - 1e-9) {
        // The last point itself (it lies past the metre grid when md1 − md0 is not whole).
        out.push_back(pts.back());
    }
    return out;
}

// 3-point Gauss–Legendre on [−1, 1].
constexpr std::array<double, 3> kGaussNodes = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> kGaussWeights = {0.5555555555555556, 0.8888888888888888,
                                                 0.5555555555555556};

}  // namespace

Result<WellProfile> WellProfile::fromPoints(std::span<const ProfilePoint> points,
                                            const ProfileOptions& options) {
    if (points.size() < 2)
        return Error{"a well profile needs at least two points",
                     {MessageKind::ProfileTooFewPoints}};
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ProfilePoint& p = points[i];
        if (!std::isfinite(p.measuredDepth) || !std::isfinite(p.inclination) ||
            !std::isfinite(p.azimuth))
            return Error{"profile point " + std::to_string(i + 1) + " is not finite",
                         {MessageKind::ProfilePointNotFinite, {static_cast<double>(i + 1)}}};
        if (p.measuredDepth < 0.0)
            return Error{"profile point " + std::to_string(i + 1) + " has a negative MD",
                         {MessageKind::ProfileNegativeMd, {static_cast<double>(i + 1)}}};
        if (i > 0 && !(p.measuredDepth > points[i - 1].measuredDepth))
            return Error{"profile MDs must increase (point " + std::to_string(i + 1) + ")",
                         {MessageKind::ProfileMdNotIncreasing, {static_cast<double>(i + 1)}}};
        if (p.inclination < 0.0 || p.inclination > units::kPi)
            return Error{"profile point " + std::to_string(i + 1) + " has θ outside 0…180°",
                         {MessageKind::ProfileInclinationOutOfRange, {static_cast<double>(i + 1)}}};
    }
    if (options.smoothingWindow < 0.0)
        return Error{"the smoothing window must not be negative"};

    WellProfile w;
    w.points_.assign(points.begin(), points.end());
    std::vector<ProfilePoint> pts = w.points_;
    for (std::size_t i = 1; i < pts.size(); ++i) {
        pts[i].azimuth = pts[i - 1].azimuth + units::wrapPi(pts[i].azimuth - pts[i - 1].azimuth);
    }
    if (options.smoothingWindow >= 2.0)
        pts = smoothed(pts, options.smoothingWindow);
    for (const ProfilePoint& p : pts) {
        w.knots_.push_back(p.measuredDepth);
        w.inclination_.push_back(p.inclination);
        w.azimuth_.push_back(p.azimuth);
    }
    const bool monotone = options.interpolation == ProfileInterpolation::Monotone;
    w.inclinationD_ = monotone ? monotoneSlopes(w.knots_, w.inclination_)
                               : splineSlopes(w.knots_, w.inclination_);
    w.azimuthD_ =
        monotone ? monotoneSlopes(w.knots_, w.azimuth_) : splineSlopes(w.knots_, w.azimuth_);

    // Position table from MD 0: the straight part above the first knot, then sub-steps of at
    // most 1 m inside each knot interval.
    w.tableDepth_.push_back(0.0);
    w.tablePosition_.push_back(Eigen::Vector3d::Zero());
    auto append = [&w](double md) {
        const Eigen::Vector3d p =
            w.tablePosition_.back() + w.integrateTangent(w.tableDepth_.back(), md);
        w.tableDepth_.push_back(md);
        w.tablePosition_.push_back(p);
    };
    if (w.knots_.front() > 0.0)
        append(w.knots_.front());
    for (std::size_t i = 0; i + 1 < w.knots_.size(); ++i) {
        const double a = w.knots_[i], b = w.knots_[i + 1];
        const auto steps = static_cast<int>(std::ceil((b - a) / 1.0));
        for (int k = 1; k <= steps; ++k)
            append(k == steps ? b : a + (b - a) * k / steps);
    }
    return w;
}

std::size_t WellProfile::interval(double md) const {
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), md);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - knots_.begin() - 1, 0));
    return std::min(i, knots_.size() - 2);
}

ProfileAttitude WellProfile::attitude(double md) const {
    ProfileAttitude a;
    if (md < knots_.front() || md > knots_.back()) {  // the end points' attitude, held
        const std::size_t k = md < knots_.front() ? 0 : knots_.size() - 1;
        a.inclination = inclination_[k];
        a.azimuth = units::wrapTwoPi(azimuth_[k]);
        return a;
    }
    const std::size_t i = interval(md);
    const double h = knots_[i + 1] - knots_[i];
    const Hermite inc = hermite(knots_[i], h, inclination_[i], inclinationD_[i],
                                inclination_[i + 1], inclinationD_[i + 1], md);
    const Hermite az =
        hermite(knots_[i], h, azimuth_[i], azimuthD_[i], azimuth_[i + 1], azimuthD_[i + 1], md);
    a.inclination = inc.value;
    a.inclinationRate = inc.first;
    a.inclinationCurvature = inc.second;
    a.azimuth = units::wrapTwoPi(az.value);
    a.azimuthRate = az.first;
    a.azimuthCurvature = az.second;
    return a;
}

Eigen::Vector3d WellProfile::tangent(double md) const {
    const ProfileAttitude a = attitude(md);
    const double sT = std::sin(a.inclination);
    return {sT * std::cos(a.azimuth), sT * std::sin(a.azimuth), std::cos(a.inclination)};
}

Eigen::Vector3d WellProfile::integrateTangent(double from, double to) const {
    const double mid = 0.5 * (from + to), half = 0.5 * (to - from);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < kGaussNodes.size(); ++k)
        sum += kGaussWeights[k] * tangent(mid + half * kGaussNodes[k]);
    return half * sum;
}

Eigen::Vector3d WellProfile::position(double md) const {
    if (md <= 0.0)
        return tangent(0.0) * md;
    const auto it = std::upper_bound(tableDepth_.begin(), tableDepth_.end(), md);
    const auto i = static_cast<std::size_t>(it - tableDepth_.begin() - 1);
    if (i + 1 >= tableDepth_.size()) {  // below the last knot: a straight line
        return tablePosition_.back() + tangent(knots_.back()) * (md - tableDepth_.back());
    }
    return tablePosition_[i] + integrateTangent(tableDepth_[i], md);
}

}  // namespace apsida::core
