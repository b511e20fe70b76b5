// The rate estimators of conventions §3 on noiseless readings of the rate model: least squares and
// the corrected closed form are exact; the paper's printed form is off in ω2 by exactly one trend
// step; the least-squares weights and variances are those quoted in §3 (0.2857…, 0.357, 0.625).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/base/Units.h"
#include "core/station/RateSolver.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

struct Truth {
    double w1, w2, b, bdot;
};

std::vector<RateObservation> observe(const Truth& t, const std::vector<double>& angles,
                                     const std::vector<double>& times) {
    std::vector<RateObservation> obs;
    for (std::size_t k = 0; k < angles.size(); ++k) {
        RateObservation o;
        o.angleIncrement = angles[k];
        o.time = times[k];
        o.rate = std::cos(angles[k]) * t.w1 + std::sin(angles[k]) * t.w2 + t.b +
                 t.bdot * (times[k] - times[0]);
        obs.push_back(o);
    }
    return obs;
}

const std::vector<double> kIdeal{0.0, units::kPi / 2, units::kPi, 1.5 * units::kPi, 2 * units::kPi};
const std::vector<double> kTimes{0.0, 50.0, 100.0, 150.0, 200.0};

Truth randomTruth(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double omega = 7.292115e-5;
    return {omega * u(rng), omega * u(rng), 1e-5 * u(rng), 1e-8 * u(rng)};
}

TEST(RateSolver, LeastSquaresAndCorrectedAreExactOnIdealPositions) {
    std::mt19937_64 rng(11);
    for (int i = 0; i < 500; ++i) {
        const Truth t = randomTruth(rng);
        const auto obs = observe(t, kIdeal, kTimes);
        for (RateEstimator e : {RateEstimator::LeastSquares, RateEstimator::Corrected}) {
            const auto s = solveRates(obs, e);
            ASSERT_TRUE(s.ok()) << s.error();
            EXPECT_NEAR(s->omega1, t.w1, 1e-17);
            EXPECT_NEAR(s->omega2, t.w2, 1e-17);
            EXPECT_NEAR(s->bias, t.b, 1e-17);
            EXPECT_NEAR(s->biasTrend, t.bdot, 1e-19);
        }
    }
}

TEST(RateSolver, PaperFormIsOffInOmega2ByExactlyOneTrendStep) {
    std::mt19937_64 rng(12);
    for (int i = 0; i < 500; ++i) {
        const Truth t = randomTruth(rng);
        const auto s = solveRates(observe(t, kIdeal, kTimes), RateEstimator::Paper);
        ASSERT_TRUE(s.ok());
        const double step = t.bdot * (kTimes[1] - kTimes[0]);
        EXPECT_NEAR(s->omega1, t.w1, 1e-17);
        EXPECT_NEAR(s->omega2 - t.w2, step, 1e-18);
    }
    // With no trend it is exact.
    const Truth flat{2e-5, -3e-5, 4e-6, 0.0};
    const auto s = solveRates(observe(flat, kIdeal, kTimes), RateEstimator::Paper);
    EXPECT_NEAR(s->omega2, flat.w2, 1e-18);
}

TEST(RateSolver, LeastSquaresIsExactAtMeasuredAnglesAndTimes) {
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    for (std::size_t k : {4u, 5u, 6u, 9u}) {
        for (int i = 0; i < 100; ++i) {
            const Truth t = randomTruth(rng);
            std::vector<double> angles, times;
            for (std::size_t j = 0; j < k; ++j) {
                angles.push_back(2.0 * units::kPi * static_cast<double>(j) /
                                     static_cast<double>(k - 1) * 0.9 +
                                 jitter(rng));
                times.push_back(45.0 * static_cast<double>(j) + 10.0 * jitter(rng));
            }
            const auto s = solveRates(observe(t, angles, times), RateEstimator::LeastSquares);
            ASSERT_TRUE(s.ok()) << s.error();
            EXPECT_NEAR(s->omega1, t.w1, 1e-16);
            EXPECT_NEAR(s->omega2, t.w2, 1e-16);
            EXPECT_EQ(s->degreesOfFreedom, static_cast<int>(k) - 4);
        }
    }
}

TEST(RateSolver, LeastSquaresWeightsAndVariancesOfSection3) {
    // Unit variances: the covariance is in units of one position mean's variance.
    const Truth zero{0, 0, 0, 0};
    auto obs = observe(zero, kIdeal, kTimes);
    const auto s = solveRates(obs, RateEstimator::LeastSquares);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s->covariance(0, 0), 5.0 / 14.0, 1e-12);  // 0.357
    EXPECT_NEAR(s->covariance(1, 1), 0.625, 1e-12);
    EXPECT_NEAR(s->covariance(0, 1), 0.0, 1e-12);
    // ω1's weights (0.2857, −0.0714, −0.4286, −0.0714, 0.2857): unit impulses.
    const double expected[5] = {4.0 / 14, -1.0 / 14, -6.0 / 14, -1.0 / 14, 4.0 / 14};
    for (std::size_t k = 0; k < 5; ++k) {
        auto o = obs;
        o[k].rate = 1.0;
        EXPECT_NEAR(solveRates(o, RateEstimator::LeastSquares)->omega1, expected[k], 1e-12);
    }
    // The corrected closed form has the same ω2 variance; the paper's is 1 (its /2 trend term).
    EXPECT_NEAR(solveRates(obs, RateEstimator::Corrected)->covariance(1, 1), 0.625, 1e-15);
    EXPECT_NEAR(solveRates(obs, RateEstimator::Paper)->covariance(1, 1), 1.0, 1e-15);
    EXPECT_NEAR(solveRates(obs, RateEstimator::Paper)->covariance(0, 0), 0.375, 1e-15);
}

TEST(RateSolver, CovarianceScalesWithThePositionVariances) {
    const Truth zero{0, 0, 0, 0};
    auto obs = observe(zero, kIdeal, kTimes);
    for (auto& o : obs)
        o.variance = 4e-12;
    const auto s = solveRates(obs, RateEstimator::LeastSquares);
    EXPECT_NEAR(s->covariance(1, 1), 0.625 * 4e-12, 1e-24);
}

TEST(RateSolver, DriftVarianceMatchesMonteCarlo) {
    // The drift b + ḃ (t − t1) that the continuous survey carries from a station: its predicted
    // variance against the scatter over 20000 noisy stations, for every estimator, at the first
    // position, the middle and the end.
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 1.0);
    const Truth t{0.3, -0.2, 0.05, 1e-4};
    for (RateEstimator e : {RateEstimator::LeastSquares, RateEstimator::Corrected}) {
        for (double at : {0.0, 100.0, 200.0}) {
            const int draws = 20000;
            double sum = 0.0, sumSq = 0.0, predicted = 0.0;
            for (int i = 0; i < draws; ++i) {
                auto obs = observe(t, kIdeal, kTimes);
                for (auto& o : obs) {
                    o.rate += 0.01 * noise(rng);
                    o.variance = 1e-4;
                }
                const auto s = solveRates(obs, e);
                ASSERT_TRUE(s.ok());
                const double err = s->driftAt(at) - (t.b + t.bdot * at);
                sum += err;
                sumSq += err * err;
                predicted = s->driftVarianceAt(at);
            }
            const double observed = sumSq / draws - (sum / draws) * (sum / draws);
            EXPECT_NEAR(observed / predicted, 1.0, 0.05) << toString(e) << " at " << at;
        }
    }
}

TEST(RateSolver, RefusesWhatItCannotSolve) {
    const Truth t{1e-5, 2e-5, 0, 0};
    const auto four = observe(t, {0, 1.5, 3.0, 4.5}, {0, 1, 2, 3});
    EXPECT_FALSE(solveRates(four, RateEstimator::Paper).ok());
    EXPECT_TRUE(solveRates(four, RateEstimator::LeastSquares).ok());
    const auto three = observe(t, {0, 1.5, 3.0}, {0, 1, 2});
    const auto r = solveRates(three, RateEstimator::LeastSquares);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("four positions"), std::string::npos);
    const auto same = observe(t, {0, 0, 0, 0, 0}, {0, 1, 2, 3, 4});
    EXPECT_FALSE(solveRates(same, RateEstimator::LeastSquares).ok());
    auto skewed = observe(t, {0, 1.2, units::kPi, 1.5 * units::kPi, 2 * units::kPi}, kTimes);
    EXPECT_FALSE(solveRates(skewed, RateEstimator::Corrected).ok());
    auto bad = observe(t, kIdeal, kTimes);
    bad[2].variance = 0.0;
    EXPECT_FALSE(solveRates(bad, RateEstimator::LeastSquares).ok());
}

TEST(RateSolver, EstimatorNames) {
    EXPECT_EQ(rateEstimatorFromString("lsq").value(), RateEstimator::LeastSquares);
    EXPECT_EQ(rateEstimatorFromString("paper").value(), RateEstimator::Paper);
    EXPECT_EQ(rateEstimatorFromString("corrected").value(), RateEstimator::Corrected);
    EXPECT_FALSE(rateEstimatorFromString("LSQ").ok());
    EXPECT_EQ(toString(RateEstimator::Corrected), "corrected");
}

}  // namespace
}  // namespace apsida::test
