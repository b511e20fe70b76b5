// The variance of a dwell's mean (conventions §3): σ²/N for white noise, larger by (1+ρ)/(1−ρ)
// for AR(1)-correlated noise; checked by simulation against the spread of the means.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/station/PositionStatistics.h"

namespace apsida::test {
namespace {

using core::meanWithVariance;

double spreadOfMeans(double rho, int n, int trials, double& predicted) {
    std::mt19937_64 rng(61);
    std::normal_distribution<double> g(0.0, 1.0);
    double sumSq = 0.0, sumPred = 0.0;
    for (int k = 0; k < trials; ++k) {
        std::vector<double> x(static_cast<std::size_t>(n));
        double prev = g(rng) / std::sqrt(1 - rho * rho);
        for (double& v : x) {
            prev = rho * prev + g(rng);
            v = 5.0 + prev;
        }
        const auto m = meanWithVariance(x);
        sumSq += (m.mean - 5.0) * (m.mean - 5.0);
        sumPred += m.varianceOfMean;
    }
    predicted = sumPred / trials;
    return sumSq / trials;
}

TEST(PositionStatistics, WhiteNoise) {
    double predicted = 0.0;
    const double observed = spreadOfMeans(0.0, 400, 2000, predicted);
    EXPECT_NEAR(predicted / observed, 1.0, 0.1);
}

TEST(PositionStatistics, CorrelatedNoise) {
    double predicted = 0.0;
    const double observed = spreadOfMeans(0.8, 400, 2000, predicted);
    EXPECT_NEAR(predicted / observed, 1.0, 0.15);
    // N_eff = N (1 − ρ)/(1 + ρ): about 44 of 400 samples are independent.
    std::mt19937_64 rng(62);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> x(40000);
    double prev = 0.0;
    for (double& v : x)
        v = prev = 0.8 * prev + g(rng);
    EXPECT_NEAR(meanWithVariance(x).effectiveSamples, 40000 * 0.2 / 1.8, 40000 * 0.2 / 1.8 * 0.1);
}

TEST(PositionStatistics, TooFewSamples) {
    const std::vector<double> two{1.0, 2.0};
    EXPECT_TRUE(std::isinf(meanWithVariance(two).varianceOfMean));
    EXPECT_DOUBLE_EQ(meanWithVariance(two).mean, 1.5);
    EXPECT_TRUE(std::isinf(meanWithVariance({}).varianceOfMean));
}

}  // namespace
}  // namespace apsida::test
