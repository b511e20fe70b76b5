#include "core/processing/RunComparison.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace apsida::core {

namespace {

ComparisonRow makeRow(ComparisonRow::Kind kind, double md, double incIn, double azIn, double incOut,
                      double azOut, const ComparisonSettings& cfg) {
    ComparisonRow r;
    r.kind = kind;
    r.measuredDepth = md;
    r.inclinationIn = incIn;
    r.inclinationOut = incOut;
    r.azimuthIn = azIn;
    r.azimuthOut = azOut;
    r.inclinationDifference = incOut - incIn;
    r.azimuthDifference = units::wrapPi(azOut - azIn);
    r.azimuthTolerance = 0.5 * (incIn + incOut) > cfg.lowInclination ? cfg.azimuthTolerance
                                                                     : cfg.azimuthToleranceLow;
    r.accepted = std::abs(r.inclinationDifference) <= cfg.inclinationTolerance &&
                 std::abs(r.azimuthDifference) <= r.azimuthTolerance;
    return r;
}

}  // namespace

std::vector<ComparisonRow> compareInRunOutRun(const RunSurvey& run, const ComparisonSettings& cfg) {
    std::vector<ComparisonRow> rows;
    // Continuous passes: their points sit on the same multiples of the output step.
    std::map<long long, const ContinuousPoint*> down, up;
    auto key = [](double md) { return std::llround(md * 1000.0); };
    for (const ContinuousSpanReport& c : run.continuous) {
        if (!c.solved)
            continue;
        for (const ContinuousPoint& p : c.result->points)
            (c.result->downward ? down : up).emplace(key(p.measuredDepth), &p);
    }
    for (const auto& [k, in] : down) {
        const auto it = up.find(k);
        if (it == up.end())
            continue;
        const ContinuousPoint& out = *it->second;
        rows.push_back(makeRow(ComparisonRow::Kind::Continuous, in->measuredDepth, in->inclination,
                               in->azimuth, out.inclination, out.azimuth, cfg));
    }
    // Point stations surveyed twice: the first in time is the in-run.
    const auto& st = run.point.stations;
    for (std::size_t i = 0; i < st.size(); ++i) {
        if (!st[i].ok || !st[i].result->azimuthDefined)
            continue;
        for (std::size_t j = i + 1; j < st.size(); ++j) {
            if (!st[j].ok || !st[j].result->azimuthDefined ||
                std::abs(st[j].segment.depth - st[i].segment.depth) > cfg.stationDepthTolerance)
                continue;
            rows.push_back(makeRow(ComparisonRow::Kind::Station, st[i].segment.depth,
                                   st[i].result->inclination.value, st[i].result->azimuth.value,
                                   st[j].result->inclination.value, st[j].result->azimuth.value,
                                   cfg));
            break;
        }
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return a.measuredDepth < b.measuredDepth;
    });
    return rows;
}

}  // namespace apsida::core
