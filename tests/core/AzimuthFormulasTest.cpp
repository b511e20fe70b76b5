// The azimuth formulas and their predicted σ (conventions §4). With Σ_ω = σ²I and no other error
// source, J Σ Jᵀ must reduce to the one-line expressions printed in §4:
//   sin: σ/(R|cos A|),  tg: σ·√(cos²A + sin²A/cos²θ)/R,  ML: σ/(R·√(cos²A + sin²A cos²θ)).

#include <gtest/gtest.h>

#include <random>

#include "SyntheticStation.h"
#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"
#include "core/base/Units.h"
#include "core/station/AzimuthFormulas.h"
#include "core/station/ErrorPropagation.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

/// The noiseless state of a station, as the solver would hold it.
StateVector stateOf(double a, double t, double p, double phi) {
    const Eigen::Matrix3d c = conventions::bodyToEnu(a, t, p);
    const Eigen::Vector3d w = conventions::earthRateBody(c, EarthModel::earthRate(), phi);
    StateVector x = StateVector::Zero();
    x(kOmega1) = w.x();
    x(kOmega2) = w.y();
    x.segment<3>(kForceX) = conventions::specificForceBody(c, 1.0);
    x(kLatitude) = phi;
    return x;
}

TEST(AzimuthFormulas, ExactOnNoiselessStates) {
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 1000; ++i) {
        const double a = 2 * units::kPi * u(rng), t = units::degToRad(0.5 + 85.0 * u(rng));
        const double p = 2 * units::kPi * u(rng), phi = units::degToRad(-80 + 160 * u(rng));
        const StateVector x = stateOf(a, t, p, phi);
        EXPECT_NEAR(angleDiff(azimuthTg(x), a), 0.0, 1e-9);
        EXPECT_NEAR(angleDiff(azimuthMl(x, Eigen::Matrix2d::Identity()), a), 0.0, 1e-9);
        if (std::abs(std::cos(a)) > 0.01) {
            EXPECT_NEAR(angleDiff(azimuthSin(x), a), 0.0, 1e-9);
        }
        EXPECT_NEAR(earthRateCheck(x, a), 0.0, 1e-17);
    }
}

TEST(AzimuthFormulas, PredictedSigmaReducesToTheOneLineForms) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double sigma = units::degphToRadps(0.03);
    for (int i = 0; i < 300; ++i) {
        const double a = 2 * units::kPi * u(rng), t = units::degToRad(1 + 80.0 * u(rng));
        const double p = 2 * units::kPi * u(rng), phi = units::degToRad(-70 + 140 * u(rng));
        if (std::abs(std::cos(a)) < 0.05)
            continue;
        const StateVector x = stateOf(a, t, p, phi);
        StateCovariance cov = StateCovariance::Zero();
        cov(kOmega1, kOmega1) = cov(kOmega2, kOmega2) = sigma * sigma;
        const double r = EarthModel(phi).horizontalRate();
        const double sA = std::sin(a), cA = std::cos(a), cT = std::cos(t);
        const double sinS = angleSigma([](const StateVector& s) { return azimuthSin(s); }, x, cov);
        const double tgS = angleSigma([](const StateVector& s) { return azimuthTg(s); }, x, cov);
        const double mlS = angleSigma(
            [](const StateVector& s) { return azimuthMl(s, Eigen::Matrix2d::Identity()); }, x, cov);
        EXPECT_NEAR(sinS / (sigma / (r * std::abs(cA))), 1.0, 1e-6);
        EXPECT_NEAR(tgS / (sigma * std::sqrt(cA * cA + sA * sA / (cT * cT)) / r), 1.0, 1e-6);
        EXPECT_NEAR(mlS / (sigma / (r * std::sqrt(cA * cA + sA * sA * cT * cT))), 1.0, 1e-6);
        EXPECT_LE(mlS, std::min(sinS, tgS) * (1 + 1e-6));
        // On gyro noise alone sin wins exactly when tan²θ > 1 + tan²A.
        const double tanT = std::tan(t), tanA = std::tan(a);
        if (std::abs(tanT * tanT - 1 - tanA * tanA) > 1e-3) {
            EXPECT_EQ(sinS<tgS, tanT * tanT> 1 + tanA * tanA);
        }
    }
}

TEST(AzimuthFormulas, ScaleFactorEntersBothFormulas) {
    // dA/dk of §4: sin −tan A, tg +sin A tan φ tan θ (k in the state is the assumed correction).
    const double a = units::degToRad(45), t = units::degToRad(60), phi = units::degToRad(60);
    const StateVector x = stateOf(a, t, 0.3, phi);
    const auto jSin = angleJacobian([](const StateVector& s) { return azimuthSin(s); }, x);
    const auto jTg = angleJacobian([](const StateVector& s) { return azimuthTg(s); }, x);
    EXPECT_NEAR(jSin(kGyroScale), -std::tan(a), 1e-6);
    EXPECT_NEAR(jTg(kGyroScale), std::sin(a) * std::tan(phi) * std::tan(t), 1e-6);
}

TEST(AzimuthFormulas, EarthRateCheckMeasuresTheHorizontalRate) {
    const double a = units::degToRad(120), t = units::degToRad(35), phi = units::degToRad(55);
    StateVector x = stateOf(a, t, 1.1, phi);
    // A horizontal Earth rate 1 % too large in both S and C/cos θ reads as +1 % of Ω cos φ.
    const double r = EarthModel(phi).horizontalRate();
    const double v = EarthModel(phi).verticalRate();
    const Eigen::Matrix3d c = conventions::bodyToEnu(a, t, 1.1);
    const Eigen::Vector3d enu(0.0, 1.01 * r, v);
    const Eigen::Vector3d w = c.transpose() * enu;
    x(kOmega1) = w.x();
    x(kOmega2) = w.y();
    EXPECT_NEAR(earthRateCheck(x, a), 0.01 * r, 1e-15);
}

}  // namespace
}  // namespace apsida::test
