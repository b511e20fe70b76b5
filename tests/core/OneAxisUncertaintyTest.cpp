#include "core/OneAxisUncertainty.h"

#include <gtest/gtest.h>

#include "core/Units.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

OneAxisBudget straightHorizontal(int points, double spacing) {
    OneAxisBudget b;
    for (int i = 0; i < points; ++i)
        b.survey.push_back({spacing * i, units::degToRad(90.0), 0.0});  // due north
    b.randomAzimuth.assign(b.survey.size(), 0.0);
    b.randomInclination.assign(b.survey.size(), 0.0);
    return b;
}

TEST(OneAxisUncertainty, CommonAzimuthErrorSwingsTheEnd) {
    OneAxisBudget b = straightHorizontal(11, 10.0);
    b.shared.push_back({"common", std::vector<double>(11, 0.01), std::vector<double>(11, 0.0)});
    auto u = propagateOneAxis(b);
    ASSERT_TRUE(u.ok()) << u.error();
    EXPECT_NEAR(u->covariance.front().norm(), 0.0, 1e-15);
    EXPECT_NEAR(u->covariance.back()(1, 1), 1.0, 1e-6);  // (100 m · 0.01)² east
    EXPECT_NEAR(u->covariance.back()(0, 0), 0.0, 1e-9);
    EXPECT_NEAR(u->covariance[5](1, 1), 0.25, 1e-6);
}

TEST(OneAxisUncertainty, IndependentErrorsAverage) {
    OneAxisBudget b = straightHorizontal(2, 100.0);
    b.randomAzimuth = {0.01, 0.01};
    b.randomInclination = {0.02, 0.0};
    auto u = propagateOneAxis(b);
    ASSERT_TRUE(u.ok()) << u.error();
    // Each end turns half the course: (50 · 0.01)² twice east; the first end's θ error 50 · 0.02
    // vertical.
    EXPECT_NEAR(u->covariance.back()(1, 1), 0.5, 1e-6);
    EXPECT_NEAR(u->covariance.back()(2, 2), 1.0, 1e-6);
    // Many independent stations: var grows like L·Δ σ², far below the common error's L² σ².
    OneAxisBudget m = straightHorizontal(101, 10.0);
    m.randomAzimuth.assign(101, 0.01);
    auto v = propagateOneAxis(m);
    ASSERT_TRUE(v.ok());
    EXPECT_NEAR(v->covariance.back()(1, 1), 100 * 100.0 * 1e-4 - 2 * 25.0 * 1e-4, 1e-6);
}

TEST(OneAxisUncertainty, RejectsMismatchedSizes) {
    OneAxisBudget b = straightHorizontal(3, 10.0);
    b.randomAzimuth.pop_back();
    EXPECT_FALSE(propagateOneAxis(b).ok());
    EXPECT_FALSE(propagateOneAxis(OneAxisBudget{}).ok());
}

}  // namespace
}  // namespace apsida::test
