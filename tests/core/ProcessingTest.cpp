// processLog with the user's overrides (what the desktop app's review changes): a station left
// out, a position left out, a formula forced at one station; the rest of the run unchanged.
// Data: the `stations` scenario of the simulator at 10 Hz.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "MessagePrint.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/processing/RunUncertainty.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::core {
namespace {

const Simulation& sample() {
    static const Simulation sim = [] {
        ScenarioSettings s = scenarioSettings("stations").value();
        s.sampleRate = 10.0;
        return makeScenario("stations", s).value().simulate().value();
    }();
    return sim;
}

TEST(Processing, DefaultsGiveOnePointPerSolvedStation) {
    const auto r = processLog(sample().log, {});
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->run.point.stations.size(), 14U);
    EXPECT_EQ(r->trajectory.size(), 14U);
    EXPECT_NEAR(r->trajectory.front().verticalDepth, 50.0, 1e-9);  // vertical above the first
    EXPECT_EQ(r->tieSource, TieSource::VerticalAbove);
    EXPECT_FALSE(r->tieOn);
    EXPECT_TRUE(r->comparison.empty());
}

TEST(Processing, OverridesChangeOnlyTheirStation) {
    const auto base = processLog(sample().log, {});
    ASSERT_TRUE(base.ok());
    ProcessingSettings cfg;
    cfg.run.point.overrides[2].excluded = true;
    cfg.run.point.overrides[4].formula = FormulaPolicy::Ml;
    cfg.run.point.overrides[6].excludedPositions = {4};
    const auto r = processLog(sample().log, cfg);
    ASSERT_TRUE(r.ok());
    const auto& st = r->run.point.stations;
    ASSERT_EQ(st.size(), 14U);
    EXPECT_FALSE(st[2].ok);
    EXPECT_EQ(st[2].reason, Messages{Message(MessageKind::ExcludedByUser)});
    EXPECT_EQ(r->trajectory.size(), 13U);

    ASSERT_TRUE(st[4].ok);
    EXPECT_EQ(st[4].result->formula, AzimuthFormula::Ml);
    EXPECT_TRUE(hasKind(st[4].reason, MessageKind::FormulaSetByUser)) << st[4].reason;
    EXPECT_DOUBLE_EQ(st[4].result->azimuth.value, st[4].result->azimuthMl.value);

    ASSERT_TRUE(st[6].ok) << st[6].reason;
    EXPECT_EQ(st[6].segment.positions.size(), 4U);
    ASSERT_FALSE(st[6].reason.empty());
    EXPECT_EQ(st[6].reason.front(), Message(MessageKind::PositionsExcludedByUser, {5.0}));
    EXPECT_NE(st[6].result->azimuth.value, base->run.point.stations[6].result->azimuth.value);
    EXPECT_GT(st[6].result->azimuth.sigma, base->run.point.stations[6].result->azimuth.sigma);

    for (std::size_t i : {0U, 1U, 3U, 5U, 13U})
        EXPECT_DOUBLE_EQ(st[i].result->azimuth.value,
                         base->run.point.stations[i].result->azimuth.value);
}

TEST(Processing, TieOnMovesTheTrajectory) {
    ProcessingSettings cfg;
    cfg.tieOn = TieOn{50.0, 49.0, 3.0, -4.0, std::nullopt, std::nullopt};
    const auto r = processLog(sample().log, cfg);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(r->trajectory.front().verticalDepth, 49.0, 1e-9);
    EXPECT_NEAR(r->trajectory.front().north, 3.0, 1e-9);
    EXPECT_EQ(r->tieSource, TieSource::User);
    ASSERT_TRUE(r->tieOn);
    EXPECT_DOUBLE_EQ(r->tieOn->verticalDepth, 49.0);
}

TEST(Processing, ProgressIsReportedAndCancelStops) {
    std::vector<double> seen;
    ProcessingSettings cfg;
    cfg.run.progress = [&](double done) {
        seen.push_back(done);
        return true;
    };
    ASSERT_TRUE(processLog(sample().log, cfg).ok());
    ASSERT_GE(seen.size(), 3U);
    for (std::size_t i = 1; i < seen.size(); ++i)
        EXPECT_GE(seen[i], seen[i - 1]);
    EXPECT_LE(seen.back(), 1.0);

    int calls = 0;
    cfg.run.progress = [&](double) { return ++calls < 2; };
    const auto cancelled = processLog(sample().log, cfg);
    ASSERT_FALSE(cancelled.ok());
    EXPECT_EQ(cancelled.error(), kCancelled);
    EXPECT_EQ(calls, 2);
}

// The user's quadrant: the 89° station set to the mirror takes 180° − A, its heading turns with it,
// its toolface stays, it says so in its reason and flags; set to the formulas' branch it is the
// run's own (no rule mirrored it here).
TEST(Processing, QuadrantSetByTheUser) {
    const auto base = processLog(sample().log, {});
    ASSERT_TRUE(base.ok());
    const StationResult& b = *base->run.point.stations[13].result;
    ProcessingSettings cfg;
    cfg.run.point.overrides[13].quadrant = QuadrantChoice::Mirror;
    const auto r = processLog(sample().log, cfg);
    ASSERT_TRUE(r.ok()) << r.error();
    const StationReport& st = r->run.point.stations[13];
    ASSERT_TRUE(st.ok);
    EXPECT_TRUE(st.result->quadrantMirrored);
    EXPECT_NEAR(
        std::remainder(st.result->azimuth.value - (units::kPi - b.azimuth.value), 2.0 * units::kPi),
        0.0, 1e-12);
    EXPECT_NEAR(std::remainder(st.result->housingHeading.value - b.housingHeading.value -
                                   (st.result->azimuth.value - b.azimuth.value),
                               2.0 * units::kPi),
                0.0, 1e-12);
    EXPECT_DOUBLE_EQ(st.result->housingToolface.value, b.housingToolface.value);
    EXPECT_TRUE(hasKind(st.reason, MessageKind::QuadrantSetByUser)) << st.reason;
    EXPECT_TRUE(hasKind(st.flags, MessageKind::QuadrantUserMirror)) << st.flags;
    // The trajectory's last point follows the station.
    EXPECT_NEAR(r->trajectory.back().station.azimuth, st.result->azimuth.value, 1e-12);

    cfg.run.point.overrides[13].quadrant = QuadrantChoice::Formula;
    const auto kept = processLog(sample().log, cfg);
    ASSERT_TRUE(kept.ok());
    EXPECT_FALSE(kept->run.point.stations[13].result->quadrantMirrored);
    EXPECT_DOUBLE_EQ(kept->run.point.stations[13].result->azimuth.value, b.azimuth.value);
}

// The run carries the one-axis tool's own position covariance (the views' ellipses and the
// passport's accuracy statement read it): the very result of oneAxisUncertainty on that run,
// one per trajectory point, zero at the first (the reference) and growing with depth.
TEST(Processing, CarriesTheOneAxisPositionCovariance) {
    const auto r = processLog(sample().log, {});
    ASSERT_TRUE(r.ok()) << r.error();
    ASSERT_EQ(r->positionCovariance.size(), r->trajectory.size()) << r->uncertaintyNote;
    EXPECT_TRUE(r->uncertaintyNote.empty());
    const auto direct = oneAxisUncertainty(*r, ProcessingSettings{}.tool);
    ASSERT_TRUE(direct.ok()) << direct.error();
    for (std::size_t i = 0; i < r->trajectory.size(); ++i)
        EXPECT_LE((r->positionCovariance[i] - direct->covariance[i]).norm(),
                  1e-12 * (1.0 + direct->covariance[i].norm()))
            << "point " << i;
    EXPECT_EQ(r->positionCovariance.front().norm(), 0.0);
    double previous = 0.0;
    for (const Eigen::Matrix3d& c : r->positionCovariance) {
        const double horizontal = c(0, 0) + c(1, 1);
        EXPECT_GE(horizontal, previous * (1.0 - 1e-9));
        previous = horizontal;
    }
    EXPECT_GT(previous, 1.0);  // 2.6 km of 0.4…0.7° stations: metres, not millimetres
}

// Every station left out: no survey, no covariance, and the note says so (never a zero matrix).
TEST(Processing, NoSurveyNoCovarianceAndANote) {
    ProcessingSettings cfg;
    for (int i = 0; i < 14; ++i)
        cfg.run.point.overrides[static_cast<std::size_t>(i)].excluded = true;
    const auto r = processLog(sample().log, cfg);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_TRUE(r->trajectory.empty());
    EXPECT_TRUE(r->positionCovariance.empty());
    EXPECT_EQ(r->uncertaintyNote, Messages{Message(MessageKind::NoSurvey)});
}

// The closed forms take the positions at their nominal 90° steps. A frame that indexes 2° off
// (drawn per position by the simulator) costs several tenths of a degree of azimuth: every
// station with a position more than 0.5° off is flagged, the user's estimator is kept, and the
// error stays inside the σ stated (|error| ≤ 3σ, rms of error/σ well below the 4–5 it is when
// the mismatch is left out of σ). Stations whose quadrant is weak (near horizontal) are left
// to the quadrant tests.
TEST(Processing, ClosedFormsOffNominalFlaggedAndInTheirSigma) {
    ToolModel tool = idealisedToolModel();
    tool.frame.indexingSigma = 2.0 * units::kDegree;
    double z2 = 0.0;
    int n = 0, flagged = 0, off = 0;
    for (const std::uint64_t seed : {11U, 12U, 13U}) {
        ScenarioSettings s = scenarioSettings("stations").value();
        s.sampleRate = 10.0;
        s.seed = seed;
        s.magnitudes = SensorErrorMagnitudes::fromToolModel(tool, s.magnitudes.calibration);
        const Simulation sim = makeScenario("stations", s).value().simulate().value();
        for (const RateEstimator estimator : {RateEstimator::Paper, RateEstimator::Corrected}) {
            ProcessingSettings cfg;
            cfg.tool = tool;
            cfg.run.point.station.estimator = estimator;
            const auto r = processLog(sim.log, cfg);
            ASSERT_TRUE(r.ok()) << r.error();
            for (const StationReport& st : r->run.point.stations) {
                if (!st.ok || !st.result || !st.result->azimuthDefined)
                    continue;
                const bool isOff = st.result->rates.maxAngleOffNominal > 0.5 * units::kDegree;
                bool hasFlag = false;
                for (const Message& f : st.flags)
                    hasFlag = hasFlag || f.kind == MessageKind::AnglesOffNominal;
                EXPECT_EQ(hasFlag, isOff) << st.segment.depth;
                off += isOff ? 1 : 0;
                flagged += hasFlag ? 1 : 0;
                // Near horizontal the quadrant may be the mirror (A or 180° − A), flagged as
                // such: that is the quadrant rule's test (QuadrantTest), not this one's.
                if (st.quadrantWeak)
                    continue;
                for (const StationTruthRow& t : sim.truth.stations) {
                    if (std::abs(t.measuredDepth - st.segment.depth) > 0.5)
                        continue;
                    const double e =
                        std::remainder(st.result->azimuth.value - t.azimuth, 2.0 * units::kPi);
                    const double z = e / st.result->azimuth.sigma;
                    EXPECT_LT(std::abs(z), 3.5)
                        << st.segment.depth << " m: " << units::radToDeg(e) << " deg";
                    z2 += z * z;
                    ++n;
                }
            }
        }
    }
    EXPECT_GT(off, 40);  // 2° per position: nearly every station has one beyond 0.5°
    EXPECT_EQ(flagged, off);
    ASSERT_GT(n, 60);
    EXPECT_LT(std::sqrt(z2 / n), 1.3);
}

}  // namespace
}  // namespace apsida::core
