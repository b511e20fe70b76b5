#include "core/processing/RunComparison.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/processing/RunUncertainty.h"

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
        rows.back().timeIn = in->time;
        rows.back().timeOut = out.time;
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
            rows.back().timeIn = 0.5 * (st[i].segment.startTime + st[i].segment.endTime);
            rows.back().timeOut = 0.5 * (st[j].segment.startTime + st[j].segment.endTime);
            break;
        }
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return a.measuredDepth < b.measuredDepth;
    });
    return rows;
}

namespace {

/// The share of a sample's white-noise variance left after a centred moving mean of n samples
/// applied twice (the continuous survey's zero-phase smoothing): the triangle's Σ w² =
/// (2n² + 1) / (3n³).
double twiceSmoothedShare(double n) {
    n = std::max(1.0, n);
    return (2.0 * n * n + 1.0) / (3.0 * n * n * n);
}

}  // namespace

double accelerometerNoiseOf(const RawSamples& samples) {
    // At most ~100 000 differences per curve, evenly strided: the median of that many is within
    // a fraction of a per cent of the whole log's, and a 6-hour log needs no copy of its curves.
    constexpr std::size_t kMaxPerCurve = 100000;
    const std::size_t stride = std::max<std::size_t>(1, samples.size() / kMaxPerCurve);
    std::vector<double> d;
    d.reserve(2 * (samples.size() / stride + 1));
    for (const std::vector<double>* v : {&samples.accelX, &samples.accelY})
        for (std::size_t k = 1; k < v->size(); k += stride) {
            const double x = (*v)[k] - (*v)[k - 1];
            if (std::isfinite(x))
                d.push_back(std::abs(x));
        }
    if (d.size() < 10)
        return 0.0;
    const auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
    std::nth_element(d.begin(), mid, d.end());
    return *mid / (0.6744897501960817 * std::sqrt(2.0));
}

void expectComparison(std::vector<ComparisonRow>& rows, const RunSurvey& run, const ToolModel& tool,
                      double accelerometerNoise, double filterWindow) {
    if (rows.empty())
        return;
    // Two budget points per row, the in-run's then the out-run's.
    std::vector<SurveyPoint> points;
    std::vector<double> noise;  // a continuous point's own inclination noise [rad]
    const auto continuousNoise = [&](double time) {
        for (const ContinuousSpanReport& c : run.continuous) {
            if (!c.solved || !(c.span.endTime > c.span.startTime) || c.span.end <= c.span.begin ||
                time < c.span.startTime || time > c.span.endTime)
                continue;
            const double rate = static_cast<double>(c.span.end - c.span.begin - 1) /
                                (c.span.endTime - c.span.startTime);
            return accelerometerNoise *
                   std::sqrt(twiceSmoothedShare(std::round(filterWindow * rate)));
        }
        return 0.0;
    };
    for (const ComparisonRow& r : rows) {
        for (int pass = 0; pass < 2; ++pass) {
            SurveyPoint p;
            p.station = {r.measuredDepth, pass == 0 ? r.inclinationIn : r.inclinationOut,
                         pass == 0 ? r.azimuthIn : r.azimuthOut};
            p.time = pass == 0 ? r.timeIn : r.timeOut;
            if (r.kind == ComparisonRow::Kind::Continuous) {
                p.source = SurveySource::Continuous;
                noise.push_back(continuousNoise(p.time));
            } else {
                // The station's own depth (the row's is the in-run's).
                for (const StationReport& st : run.point.stations)
                    if (st.ok &&
                        std::abs(0.5 * (st.segment.startTime + st.segment.endTime) - p.time) < 1e-6)
                        p.station.measuredDepth = st.segment.depth;
                noise.push_back(0.0);
            }
            points.push_back(p);
        }
    }
    const Result<OneAxisBudget> budget = oneAxisBudgetAtPoints(run, tool, points);
    if (!budget)
        return;
    const OneAxisBudget& b = *budget;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const std::size_t in = 2 * k, out = 2 * k + 1;
        double va =
            b.randomAzimuth[in] * b.randomAzimuth[in] + b.randomAzimuth[out] * b.randomAzimuth[out];
        double vi = b.randomInclination[in] * b.randomInclination[in] +
                    b.randomInclination[out] * b.randomInclination[out] + noise[in] * noise[in] +
                    noise[out] * noise[out];
        // Every shared source once, by the difference of its effects on the two points (the
        // sources of one pass only are zero on the other and so add).
        for (const OneAxisErrorSource& s : b.shared) {
            const double da = s.azimuth[out] - s.azimuth[in];
            const double di = s.inclination[out] - s.inclination[in];
            va += da * da;
            vi += di * di;
        }
        ComparisonRow& r = rows[k];
        r.azimuthDifferenceSigma = std::sqrt(va);
        r.inclinationDifferenceSigma = std::sqrt(vi);
        r.expectedStated = true;
        r.withinExpected =
            std::abs(r.azimuthDifference) <= kExpectedBand * r.azimuthDifferenceSigma &&
            std::abs(r.inclinationDifference) <= kExpectedBand * r.inclinationDifferenceSigma;
    }
}

}  // namespace apsida::core
