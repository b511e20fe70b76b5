// The dividing-head bench computation (paper-digest.md, result 1): "azimuth" = atan2(ω1, ω2) of
// the five position means. Here on readings generated from a known plate angle; the paper's own
// table is checked end to end through `apsida-cli bench` in tests/cli.

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/Units.h"
#include "core/station/BenchTest.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

BenchRow benchRow(double plateDeg, double bias, double step) {
    // Input axis horizontal, turned about the vertical: ω(ψ) = R sin(ψ + a) type readings with
    // ω1 = R sin a, ω2 = R cos a at the first position, a the plate angle.
    const double r = units::degphToRadps(7.52), a = units::degToRad(plateDeg);
    BenchRow row;
    const double w1 = r * std::sin(a), w2 = r * std::cos(a);
    row.w0First = w1 + bias;
    row.w90 = w2 + bias + step;
    row.w180 = -w1 + bias + 2 * step;
    row.w270 = -w2 + bias + 3 * step;
    row.w0Second = w1 + bias + 4 * step;
    row.referenceAzimuth = a;
    return row;
}

TEST(BenchTest, ExactWithoutTrendForEveryEstimator) {
    for (double plate = 0.0; plate < 360.0; plate += 17.0) {
        for (RateEstimator e :
             {RateEstimator::Paper, RateEstimator::Corrected, RateEstimator::LeastSquares}) {
            const auto r = evaluateBenchRow(benchRow(plate, 1e-5, 0.0), e);
            ASSERT_TRUE(r.ok());
            EXPECT_NEAR(*r->error, 0.0, 1e-12);
            EXPECT_GE(r->azimuth, 0.0);
            EXPECT_LT(r->azimuth, 2 * units::kPi);
        }
    }
}

TEST(BenchTest, TrendSpoilsOnlyThePaperForm) {
    const double step = units::degphToRadps(0.1);
    const auto paper = evaluateBenchRow(benchRow(30.0, 0.0, step), RateEstimator::Paper);
    const auto corrected = evaluateBenchRow(benchRow(30.0, 0.0, step), RateEstimator::Corrected);
    const auto lsq = evaluateBenchRow(benchRow(30.0, 0.0, step), RateEstimator::LeastSquares);
    EXPECT_NEAR(paper->omega2 - corrected->omega2, step, 1e-15);
    EXPECT_NEAR(*corrected->error, 0.0, 1e-12);
    EXPECT_NEAR(*lsq->error, 0.0, 1e-12);
    EXPECT_GT(std::abs(*paper->error), 1e-3);
}

TEST(BenchTest, NoReferenceNoError) {
    BenchRow row = benchRow(10.0, 0.0, 0.0);
    row.referenceAzimuth.reset();
    const auto r = evaluateBenchRow(row, RateEstimator::LeastSquares);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->error.has_value());
}

}  // namespace
}  // namespace apsida::test
