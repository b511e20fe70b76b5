// The frame conventions of shared/spec/conventions.md §1, §2 and §5, checked against the closed
// forms printed there (random attitudes) and against the geometry of the trade's toolface.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "SyntheticStation.h"
#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"
#include "core/base/Units.h"
#include "core/station/StationSolver.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

TEST(Conventions, AttitudeIsARotationWithTheDocumentedColumns) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 2.0 * units::kPi);
    for (int i = 0; i < 200; ++i) {
        const double a = u(rng), t = u(rng) / 4.0, p = u(rng);
        const Eigen::Matrix3d c = conventions::bodyToEnu(a, t, p);
        EXPECT_NEAR((c.transpose() * c - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
        EXPECT_NEAR(c.determinant(), 1.0, 1e-14);
        // z up-hole: (−sin θ sin A, −sin θ cos A, cos θ)
        EXPECT_NEAR(c(0, 2), -std::sin(t) * std::sin(a), 1e-14);
        EXPECT_NEAR(c(1, 2), -std::sin(t) * std::cos(a), 1e-14);
        EXPECT_NEAR(c(2, 2), std::cos(t), 1e-14);
        // x(ψ + 90°) = y(ψ)
        const Eigen::Matrix3d c90 = conventions::bodyToEnu(a, t, p + units::kPi / 2.0);
        EXPECT_NEAR((c90.col(0) - c.col(1)).norm(), 0.0, 1e-14);
    }
}

TEST(Conventions, SensorEquationsOfSection2) {
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.0, 2.0 * units::kPi);
    const double omega = EarthModel::earthRate();
    for (int i = 0; i < 200; ++i) {
        const double a = u(rng), t = u(rng) / 4.0, p = u(rng), phi = u(rng) / 4.0 - 0.7;
        const Eigen::Matrix3d c = conventions::bodyToEnu(a, t, p);
        const Eigen::Vector3d w = conventions::earthRateBody(c, omega, phi);
        const double sF = std::sin(phi), cF = std::cos(phi);
        const double wx =
            omega * sF * std::sin(t) * std::sin(p) -
            omega * cF * (std::sin(a) * std::cos(p) - std::cos(a) * std::cos(t) * std::sin(p));
        const double wy =
            omega * sF * std::sin(t) * std::cos(p) +
            omega * cF * (std::sin(a) * std::sin(p) + std::cos(a) * std::cos(t) * std::cos(p));
        const double wz = omega * sF * std::cos(t) - omega * cF * std::sin(t) * std::cos(a);
        EXPECT_NEAR(w.x(), wx, 1e-18);
        EXPECT_NEAR(w.y(), wy, 1e-18);
        EXPECT_NEAR(w.z(), wz, 1e-18);
        const Eigen::Vector3d n = conventions::specificForceBody(c, 1.0);
        EXPECT_NEAR(n.x(), std::sin(t) * std::sin(p), 1e-14);
        EXPECT_NEAR(n.y(), std::sin(t) * std::cos(p), 1e-14);
        EXPECT_NEAR(n.z(), std::cos(t), 1e-14);
        EXPECT_NEAR(conventions::inclinationFromAccel(n), t, 1e-12);
        EXPECT_NEAR(angleDiff(conventions::frameToolfaceFromAccel(n), p), 0.0, 1e-12);
    }
}

TEST(Conventions, TradeToolfaceIsClockwiseLookingDownHole) {
    EXPECT_DOUBLE_EQ(conventions::tradeToolfaceDeg(0.0), 0.0);
    EXPECT_NEAR(conventions::tradeToolfaceDeg(degToRad(-90.0)), 90.0, 1e-12);
    EXPECT_NEAR(conventions::tradeToolfaceDeg(degToRad(90.0)), 270.0, 1e-12);
    EXPECT_NEAR(conventions::housingHeadingDeg(degToRad(30.0), degToRad(-90.0)), 120.0, 1e-12);
}

// The pin: at θ = 90°, A = 0 a housing mark turned to the east side (right of the high
// side looking down-hole, which is north here) reads TF = 90, and heads east.
TEST(Conventions, HousingMarkToTheEastReadsToolface90) {
    const double frameAngle = degToRad(30.0);
    const double housingToolface = degToRad(-90.0);
    const Eigen::Matrix3d housing = conventions::bodyToEnu(0.0, degToRad(90.0), housingToolface);
    ASSERT_NEAR((housing.col(1) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);   // mark → east
    ASSERT_NEAR((-housing.col(2) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);  // hole → north

    StationTruth truth;
    truth.azimuth = 0.0;
    truth.inclination = degToRad(90.0);
    truth.frameAngle = frameAngle;
    truth.toolface = housingToolface + frameAngle;  // ψ = ψ_h + F
    truth.latitude = degToRad(60.0);
    std::mt19937_64 rng(3);
    const auto positions =
        makeStation(truth, idealIncrements(), equalTimes(5, 40.0), StationNoise{}, rng);
    const auto r = solveStation(positions, EarthModel(truth.latitude), StationSettings{});
    ASSERT_TRUE(r.ok()) << r.error();
    ASSERT_TRUE(r->toolfaceDefined);
    EXPECT_NEAR(units::radToDeg(r->housingToolface.value), 90.0, 1e-9);
    EXPECT_NEAR(units::radToDeg(r->housingHeading.value), 90.0, 1e-7);
}

}  // namespace
}  // namespace apsida::test
