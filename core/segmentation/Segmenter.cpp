#include "core/segmentation/Segmenter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace apsida::core {

namespace {

struct Range {
    std::size_t begin = 0, end = 0;
};

bool finite(double v) {
    return std::isfinite(v);
}

double median(std::vector<double> values) {
    if (values.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

/// Maximal runs where the depth stays within a band of 2·tolerance (NULL depths do not break a
/// run), each trimmed to the samples within ± tolerance of its median depth.
std::vector<Range> stillRanges(const RawSamples& s, const SegmentationSettings& cfg) {
    std::vector<Range> runs;
    const std::size_t n = s.size();
    std::size_t start = 0;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    auto close = [&](std::size_t end) {
        if (end > start && s.time[end - 1] - s.time[start] >= cfg.minimumPositionDuration)
            runs.push_back({start, end});
    };
    for (std::size_t i = 0; i < n; ++i) {
        const double d = s.depth[i];
        if (!finite(d))
            continue;
        if (std::max(hi, d) - std::min(lo, d) > 2.0 * cfg.depthTolerance) {
            close(i);
            start = i;
            lo = hi = d;
        } else {
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    }
    close(n);

    std::vector<Range> trimmed;
    std::vector<double> depths;
    for (const Range& r : runs) {
        depths.clear();
        for (std::size_t i = r.begin; i < r.end; ++i)
            if (finite(s.depth[i]))
                depths.push_back(s.depth[i]);
        const double mid = median(depths);
        auto inside = [&](std::size_t i) {
            return !finite(s.depth[i]) || std::abs(s.depth[i] - mid) <= cfg.depthTolerance;
        };
        Range t = r;
        while (t.begin < t.end && !inside(t.begin))
            ++t.begin;
        while (t.end > t.begin && !inside(t.end - 1))
            --t.end;
        if (t.end > t.begin && s.time[t.end - 1] - s.time[t.begin] >= cfg.minimumPositionDuration)
            trimmed.push_back(t);
    }
    return trimmed;
}

/// A steady frame inside a still range: its samples and how long it lasted.
struct SteadyRun {
    Range range;
    double duration = 0.0;
};

/// Runs of samples whose frame rate over a centred window stays below the tolerance.
std::vector<SteadyRun> steadyRuns(const RawSamples& s, Range still,
                                  const SegmentationSettings& cfg) {
    std::vector<std::uint8_t> steady(still.end - still.begin, 0);
    std::size_t j0 = still.begin, j1 = still.begin;
    const double half = 0.5 * cfg.frameRateWindow;
    for (std::size_t i = still.begin; i < still.end; ++i) {
        const double t = s.time[i];
        while (s.time[j0] < t - half)
            ++j0;
        if (j1 < i)
            j1 = i;
        while (j1 + 1 < still.end && s.time[j1 + 1] <= t + half)
            ++j1;
        const double f0 = s.frameAngle[j0], f1 = s.frameAngle[j1];
        if (!finite(s.frameAngle[i]) || !finite(f0) || !finite(f1))
            continue;
        const double dt = s.time[j1] - s.time[j0];
        const double change = std::abs(units::wrapPi(f1 - f0));
        steady[i - still.begin] = dt <= 0.0 ? 1 : change <= cfg.frameRateTolerance * dt;
    }
    std::vector<SteadyRun> runs;
    std::size_t i = still.begin;
    while (i < still.end) {
        if (!steady[i - still.begin]) {
            ++i;
            continue;
        }
        std::size_t e = i;
        while (e < still.end && steady[e - still.begin])
            ++e;
        const double duration = s.time[e - 1] - s.time[i];
        if (duration >= cfg.shortPositionDuration)
            runs.push_back({{i, e}, duration});
        i = e;
    }
    return runs;
}

double circularMean(const std::vector<double>& angle, Range r) {
    double sx = 0.0, sy = 0.0;
    for (std::size_t i = r.begin; i < r.end; ++i) {
        if (finite(angle[i])) {
            sx += std::cos(angle[i]);
            sy += std::sin(angle[i]);
        }
    }
    return units::wrapTwoPi(std::atan2(sy, sx));
}

bool usableSample(const RawSamples& s, std::size_t i) {
    return finite(s.gyroRate[i]) && finite(s.accelX[i]) && finite(s.accelY[i]) &&
           finite(s.accelZ[i]) && finite(s.frameAngle[i]);
}

PositionSegment makePosition(const RawSamples& s, const SteadyRun& run, Range still,
                             const SegmentationSettings& cfg) {
    PositionSegment p;
    p.steadyBegin = run.range.begin;
    p.end = run.range.end;
    // The probe leaves this position by moving (the still range ends with it, and not because
    // the log ends): drop the departure.
    if (run.range.end == still.end && still.end < s.size()) {
        const double cutEnd = s.time[run.range.end - 1] - cfg.departureGuard;
        while (p.end > run.range.begin + 1 && s.time[p.end - 1] > cutEnd)
            --p.end;
    }
    p.duration = run.duration;
    std::size_t b = run.range.begin;
    const double cut = s.time[run.range.begin] + cfg.settlingTime;
    while (b < run.range.end && s.time[b] < cut)
        ++b;
    p.begin = std::min(b, p.end);
    p.frameAngle = circularMean(s.frameAngle, {p.begin, p.end});
    for (std::size_t i = p.begin; i < p.end; ++i)
        p.usableSamples += usableSample(s, i) ? 1 : 0;
    return p;
}

double count(std::size_t n) {
    return static_cast<double>(n);
}

/// The first rule the station breaks, or an empty message.
Message checkStation(const RawSamples& s, const StationSegment& st,
                     const SegmentationSettings& cfg) {
    const double deg = units::kDegree;
    for (std::size_t k = 0; k < st.positions.size(); ++k) {
        const PositionSegment& p = st.positions[k];
        if (p.duration < cfg.minimumPositionDuration)
            return {MessageKind::PositionTooShort,
                    {count(k + 1), p.duration, cfg.minimumPositionDuration}};
    }
    if (static_cast<int>(st.positions.size()) < cfg.minimumPositions)
        return {MessageKind::TooFewPositions,
                {count(st.positions.size()), static_cast<double>(cfg.minimumPositions)}};
    for (std::size_t k = 1; k < st.positions.size(); ++k) {
        const double apart =
            std::abs(units::wrapPi(st.positions[k].frameAngle - st.positions[k - 1].frameAngle));
        if (apart < cfg.minimumSeparation)
            return {MessageKind::PositionsTooClose,
                    {count(k), count(k + 1), apart / deg, cfg.minimumSeparation / deg}};
    }
    for (std::size_t k = 0; k < st.positions.size(); ++k) {
        const PositionSegment& p = st.positions[k];
        const auto total = static_cast<double>(p.end - p.begin);
        if (p.end <= p.begin ||
            static_cast<double>(p.usableSamples) < cfg.minimumUsableShare * total)
            return {MessageKind::TooFewUsableSamples,
                    {count(k + 1), count(p.usableSamples), count(p.end - p.begin)}};
    }
    // The transverse gravity in housing axes stays put unless the housing turns (§1: ψ_h = ψ − F).
    std::vector<std::array<double, 2>> housing;
    double mx = 0.0, my = 0.0;
    for (const PositionSegment& p : st.positions) {
        double nx = 0.0, ny = 0.0;
        std::size_t count = 0;
        for (std::size_t i = p.begin; i < p.end; ++i) {
            if (usableSample(s, i)) {
                nx += s.accelX[i];
                ny += s.accelY[i];
                ++count;
            }
        }
        if (count == 0)
            return {MessageKind::NoUsableAccelerometer};
        nx /= static_cast<double>(count);
        ny /= static_cast<double>(count);
        const double c = std::cos(p.frameAngle), sn = std::sin(p.frameAngle);
        housing.push_back({nx * c - ny * sn, ny * c + nx * sn});
        mx += housing.back()[0];
        my += housing.back()[1];
    }
    mx /= static_cast<double>(housing.size());
    my /= static_cast<double>(housing.size());
    double spread = 0.0;
    for (const auto& h : housing)
        spread = std::max(spread, std::hypot(h[0] - mx, h[1] - my));
    const double magnitude = std::hypot(mx, my);
    const double limit = std::max(cfg.housingTurnForce, cfg.housingTurnAngle * magnitude);
    if (spread > limit) {
        double turn = 0.0;
        for (const auto& h : housing)
            turn =
                std::max(turn, std::abs(units::wrapPi(std::atan2(h[0], h[1]) -
                                                      std::atan2(housing[0][0], housing[0][1]))));
        return {MessageKind::HousingTurned, {spread, limit, turn / deg}};
    }
    return {};
}

SampleSpan spanOf(const RawSamples& s, Range r) {
    SampleSpan span;
    span.begin = r.begin;
    span.end = r.end;
    span.startTime = s.time[r.begin];
    span.endTime = s.time[r.end - 1];
    span.startDepth = s.depth[r.begin];
    span.endDepth = s.depth[r.end - 1];
    return span;
}

StationSegment makeStation(const RawSamples& s, const std::vector<PositionSegment>& positions,
                           double depth, const SegmentationSettings& cfg) {
    StationSegment st;
    st.positions = positions;
    st.begin = positions.front().steadyBegin;
    st.end = positions.back().end;
    st.depth = depth;
    st.startTime = s.time[st.begin];
    st.endTime = s.time[st.end - 1];
    st.reason = checkStation(s, st, cfg);
    st.rejected = !st.reason.empty();
    return st;
}

}  // namespace

Result<Segmentation> segmentRawLog(const RawSamples& s, const SegmentationSettings& cfg) {
    if (!(cfg.depthTolerance > 0.0) || !(cfg.frameRateTolerance > 0.0) ||
        !(cfg.frameRateWindow > 0.0) || !(cfg.minimumPositionDuration > 0.0) ||
        !(cfg.settlingTime >= 0.0) || !(cfg.departureGuard >= 0.0) || cfg.minimumPositions < 2 ||
        !(cfg.settlingTime + cfg.departureGuard < cfg.minimumPositionDuration) ||
        !(cfg.shortPositionDuration > 0.0) || !(cfg.settlingTime < cfg.minimumPositionDuration))
        return Error{"segmentation settings out of range"};
    const std::size_t n = s.size();
    for (const auto* v : {&s.depth, &s.gyroRate, &s.accelX, &s.accelY, &s.accelZ, &s.frameAngle})
        if (v->size() != n)
            return Error{"raw samples of unequal length"};

    Segmentation out;
    std::size_t movingFrom = 0;
    auto addMoving = [&](std::size_t end) {
        if (end > movingFrom)
            out.moving.push_back(spanOf(s, {movingFrom, end}));
    };
    std::vector<double> depths;
    for (const Range& still : stillRanges(s, cfg)) {
        addMoving(still.begin);
        movingFrom = still.end;
        depths.clear();
        for (std::size_t i = still.begin; i < still.end; ++i)
            if (finite(s.depth[i]))
                depths.push_back(s.depth[i]);
        const double depth = median(depths);

        const std::vector<SteadyRun> runs = steadyRuns(s, still, cfg);
        std::vector<PositionSegment> current;
        std::size_t stationsHere = 0;
        for (const SteadyRun& run : runs) {
            current.push_back(makePosition(s, run, still, cfg));
            if (current.size() >= 2 &&
                std::abs(units::wrapPi(current.back().frameAngle - current.front().frameAngle)) <=
                    cfg.returnTolerance) {
                out.stations.push_back(makeStation(s, current, depth, cfg));
                ++stationsHere;
                current.clear();
            }
        }
        if (current.size() >= 2) {
            out.stations.push_back(makeStation(s, current, depth, cfg));
            ++stationsHere;
        } else if (stationsHere == 0) {
            out.stops.push_back(spanOf(s, still));
        }
    }
    addMoving(n);
    return out;
}

}  // namespace apsida::core
