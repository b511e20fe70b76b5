// core::comparePlanWithRun on a case worked by hand: a plan's predicted covariances and a run's
// achieved ones, diagonal in NEV, so that each 95 % figure is k·σ (k = √(−2 ln 0.05) for the
// ellipse, 1.96 for TVD) of the covariance interpolated linearly in MD; the expected figures below
// were computed apart from the code (the arithmetic in the comments).

#include <gtest/gtest.h>

#include "core/base/Units.h"
#include "core/planning/PlanComparison.h"
#include "core/processing/Processing.h"

namespace apsida::core {
namespace {

Eigen::Matrix3d diag(double n, double e, double v) {
    return Eigen::Vector3d(n, e, v).asDiagonal();
}

SurveyPlan planOf() {
    SurveyPlan p;
    const double sigmas[] = {0.1, 0.2, 0.3};
    const Eigen::Matrix3d c[] = {diag(0, 0, 0), diag(1, 0.25, 0.04), diag(4, 1, 0.16)};
    for (int i = 0; i < 3; ++i) {
        PlannedStop s;
        s.measuredDepth = 100.0 * i;
        s.formula = AzimuthFormula::Sin;
        s.sigmaAzimuth = units::degToRad(sigmas[i]);
        p.programme.stops.push_back(s);
        p.programme.accuracy.push_back({100.0 * i, {}, c[i]});
    }
    return p;
}

ProcessedRun runOf() {
    ProcessedRun r;
    const double md[] = {0.0, 50.0, 150.0}, sigmas[] = {0.05, 0.1, 0.4};
    const Eigen::Matrix3d c[] = {diag(0, 0, 0), diag(0.5, 0.5, 0.01), diag(2.25, 0.09, 0.09)};
    for (int i = 0; i < 3; ++i) {
        TrajectoryPoint t;
        t.station.measuredDepth = md[i];
        r.trajectory.push_back(t);
        r.positionCovariance.push_back(c[i]);
        SurveyPoint s;
        s.station.measuredDepth = md[i];
        s.azimuthSigma = units::degToRad(sigmas[i]);
        r.run.survey.push_back(s);
    }
    return r;
}

TEST(PlanComparison, PredictedAndAchievedByHand) {
    const Result<PlanComparison> c = comparePlanWithRun(planOf(), runOf(), 3.8, std::nullopt);
    ASSERT_TRUE(c) << c.error();
    // At the run's TD, 150 m: the plan halfway from 100 to 200 m, diag(2.5, 0.625, 0.1):
    // 2.44775·√2.5, 2.44775·√0.625, 1.95996·√0.1; the run's own diag(2.25, 0.09, 0.09).
    EXPECT_DOUBLE_EQ(c->td.measuredDepth, 150.0);
    EXPECT_NEAR(c->td.semiMajor.predicted, 3.870228, 1e-6);
    EXPECT_NEAR(c->td.semiMinor.predicted, 1.935114, 1e-6);
    EXPECT_NEAR(c->td.vertical95.predicted, 0.619795, 1e-6);
    EXPECT_NEAR(c->td.semiMajor.achieved, 3.671620, 1e-6);
    EXPECT_NEAR(c->td.semiMinor.achieved, 0.734324, 1e-6);
    EXPECT_NEAR(c->td.vertical95.achieved, 0.587989, 1e-6);
    ASSERT_TRUE(c->td.sigmaAzimuth);
    EXPECT_NEAR(units::radToDeg(c->td.sigmaAzimuth->predicted), 0.25, 1e-9);
    EXPECT_NEAR(units::radToDeg(c->td.sigmaAzimuth->achieved), 0.4, 1e-9);

    // The planned stations the run reached: 0 and 100 m (200 m is below its TD).
    ASSERT_EQ(c->stations.size(), 2u);
    EXPECT_DOUBLE_EQ(c->stations[0].semiMajor.predicted, 0.0);
    EXPECT_DOUBLE_EQ(c->stations[0].semiMajor.achieved, 0.0);
    const PlanComparisonPoint& s = c->stations[1];
    EXPECT_DOUBLE_EQ(s.measuredDepth, 100.0);
    // The plan's own point diag(1, 0.25, 0.04); the run halfway from 50 to 150 m,
    // diag(1.375, 0.295, 0.05).
    EXPECT_NEAR(s.semiMajor.predicted, 2.447747, 1e-6);
    EXPECT_NEAR(s.semiMinor.predicted, 1.223873, 1e-6);
    EXPECT_NEAR(s.vertical95.predicted, 0.391993, 1e-6);
    EXPECT_NEAR(s.semiMajor.achieved, 2.870238, 1e-6);
    EXPECT_NEAR(s.semiMinor.achieved, 1.329467, 1e-6);
    EXPECT_NEAR(s.vertical95.achieved, 0.438261, 1e-6);
    EXPECT_NEAR(units::radToDeg(s.sigmaAzimuth->predicted), 0.2, 1e-9);
    EXPECT_NEAR(units::radToDeg(s.sigmaAzimuth->achieved), 0.25, 1e-9);

    EXPECT_FALSE(c->reachedPlanTd);
    EXPECT_EQ(c->verdict, PlanVerdict::Met);  // 3.67 ≤ 3.8
    EXPECT_EQ(c->binding, Binding::Horizontal);
}

TEST(PlanComparison, VerdictTurnsOnTheNearerTolerance) {
    const auto h = comparePlanWithRun(planOf(), runOf(), 3.5, std::nullopt);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->verdict, PlanVerdict::NotMet);  // 3.67 > 3.5
    EXPECT_EQ(h->binding, Binding::Horizontal);
    const auto v = comparePlanWithRun(planOf(), runOf(), 3.8, 0.5);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->verdict, PlanVerdict::NotMet);  // TVD 0.588 / 0.5 > 3.67 / 3.8
    EXPECT_EQ(v->binding, Binding::Vertical);
    const auto none = comparePlanWithRun(planOf(), runOf(), std::nullopt, std::nullopt);
    ASSERT_TRUE(none);
    EXPECT_EQ(none->verdict, PlanVerdict::NoTolerance);
    EXPECT_EQ(none->binding, Binding::None);
}

TEST(PlanComparison, ARunWithoutAccuracyOrOutsideThePlanIsRefused) {
    ProcessedRun bare = runOf();
    bare.positionCovariance.clear();
    EXPECT_FALSE(comparePlanWithRun(planOf(), bare, 1.0, std::nullopt));
    ProcessedRun deep = runOf();
    for (auto& t : deep.trajectory)
        t.station.measuredDepth += 1000.0;
    EXPECT_FALSE(comparePlanWithRun(planOf(), deep, 1.0, std::nullopt));
    // A run past the plan's TD: the prediction is the plan's TD's, and the plan's TD was reached.
    ProcessedRun longer = runOf();
    longer.trajectory.back().station.measuredDepth = 260.0;
    const auto c = comparePlanWithRun(planOf(), longer, std::nullopt, std::nullopt);
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->reachedPlanTd);
    EXPECT_NEAR(c->td.semiMajor.predicted, 4.895494, 1e-6);  // 2.44775·√4
    EXPECT_EQ(c->stations.size(), 3u);
}

}  // namespace
}  // namespace apsida::core
