// The ISCWSA weighting functions (core/uncertainty/WeightingFunctions) and Williamson's propagation
// (core/uncertainty/PositionUncertainty) on cases with closed forms: the singularity substitutes of
// XYM3/XYM4 are the limits of the regular weights at the vertical; the gyrocompass weights at their
// defining points; the continuous recurrences of SPE 90408 Tables 6–8; a systematic azimuth error
// along a straight horizontal well (N error = σ·MD); a random depth error on a vertical well
// (VV = 2σ²).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/base/EarthModel.h"
#include "core/base/Units.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/PositionUncertainty.h"
#include "core/uncertainty/WeightingFunctions.h"

namespace apsida::core {
namespace {

using units::degToRad;

WeightContext at(double md, double incDeg, double azDeg, double latDeg = 60.0) {
    WeightContext c;
    c.station = {md, degToRad(incDeg), degToRad(azDeg), md};
    c.latitude = degToRad(latDeg);
    return c;
}

/// (∂r/∂I·dI + ∂r/∂A·dA) per half course, the quantity the singular substitute replaces.
Eigen::Vector3d positionPart(const Weight& w, double inc, double az) {
    const Eigen::Vector3d dI(std::cos(inc) * std::cos(az), std::cos(inc) * std::sin(az),
                             -std::sin(inc));
    const Eigen::Vector3d dA(-std::sin(inc) * std::sin(az), std::sin(inc) * std::cos(az), 0.0);
    return dI * w.dia.y() + dA * w.dia.z();
}

TEST(WeightingFunctions, MisalignmentSubstitutesAreTheLimitsAtTheVertical) {
    for (const double az : {0.0, 40.0, 135.0, 290.0}) {
        for (const auto f : {WeightingFunction::Xym3, WeightingFunction::Xym4}) {
            const auto singular = evaluateWeight(f, at(100.0, 0.0, az));
            ASSERT_TRUE(singular.ok());
            ASSERT_TRUE(singular->singularNev.has_value());
            const auto near = evaluateWeight(f, at(100.0, 1e-4, az));
            ASSERT_TRUE(near.ok());
            ASSERT_FALSE(near->singularNev.has_value());
            const Eigen::Vector3d limit = positionPart(*near, degToRad(1e-4), degToRad(az));
            EXPECT_NEAR((limit - *singular->singularNev).norm(), 0.0, 1e-5) << az;  // O(I)
        }
    }
}

TEST(WeightingFunctions, GyrocompassWeights) {
    const double horizontalRate = EarthModel::earthRate() * std::cos(degToRad(60.0));
    const auto b2 = evaluateWeight(WeightingFunction::GxyB2, at(0.0, 0.0, 0.0));
    ASSERT_TRUE(b2.ok());
    EXPECT_NEAR(b2->dia.z(), 1.0 / horizontalRate, 1e-6);
    // 0.1 °/h of bias at 60° N gives 0.1 / (15.041 · 0.5) rad of azimuth error.
    EXPECT_NEAR(b2->dia.z() * units::degphToRadps(0.1), 0.1 / (15.041 * 0.5), 1e-4);
    const auto b1 = evaluateWeight(WeightingFunction::GxyB1, at(0.0, 60.0, 90.0));
    EXPECT_NEAR(b1->dia.z(), 2.0 / horizontalRate, 1e-6);
    const auto xyzRn = evaluateWeight(WeightingFunction::GxyzXyRandomNoise, at(0.0, 90.0, 90.0));
    EXPECT_NEAR(xyzRn->dia.z(), 0.0, 1e-9);
}

TEST(WeightingFunctions, SingularTermsStopWithAMessage) {
    for (const auto f : {WeightingFunction::GxyB1, WeightingFunction::GxyG4,
                         WeightingFunction::GxyRandomNoise, WeightingFunction::AxyBias}) {
        const auto w = evaluateWeight(f, at(1234.0, 90.0, 30.0));
        ASSERT_FALSE(w.ok()) << weightingFunctionName(f);
        EXPECT_NE(w.error().find("1234"), std::string::npos) << w.error();
    }
    EXPECT_FALSE(evaluateWeight(WeightingFunction::GxyDrift, at(0.0, 30.0, 0.0)).ok());
}

TEST(WeightingFunctions, ContinuousRecurrences) {
    WeightContext c = at(130.0, 30.0, 0.0);
    c.previous = WeightStation{100.0, degToRad(30.0), 0.0, 100.0};
    EXPECT_FALSE(recurrenceStep(WeightingFunction::GxyDrift, 0.0, c).ok());  // no running speed
    c.tool.runningSpeed = 0.6;                                               // 2160 m/h
    const double dt = 30.0 / 0.6;
    EXPECT_NEAR(*recurrenceStep(WeightingFunction::GxyDrift, 7.0, c), 7.0 + dt / 0.5, 1e-9);
    EXPECT_NEAR(*recurrenceStep(WeightingFunction::GxyRandomWalk, 3.0, c),
                std::sqrt(9.0 + dt / 0.25), 1e-9);
    EXPECT_NEAR(*recurrenceStep(WeightingFunction::GzDrift, 0.0, c), dt / std::cos(degToRad(30.0)),
                1e-9);
    EXPECT_NEAR(*recurrenceStep(WeightingFunction::GxyzRandomWalk, 0.0, c), std::sqrt(dt), 1e-9);
    WeightContext vertical = at(130.0, 0.0, 0.0);
    vertical.previous = WeightStation{100.0, 0.0, 0.0, 100.0};
    vertical.tool.runningSpeed = 0.6;
    EXPECT_FALSE(recurrenceStep(WeightingFunction::GxyDrift, 0.0, vertical).ok());
}

std::vector<TrajectoryPoint> straight(double incDeg, double azDeg, int stations, double step) {
    std::vector<SurveyStation> s;
    for (int k = 0; k < stations; ++k)
        s.push_back({k * step, degToRad(incDeg), degToRad(azDeg)});
    return minimumCurvature(s).value();
}

TEST(PositionUncertainty, SystematicAzimuthErrorOnAHorizontalWell) {
    ErrorModel m;
    m.terms.push_back({"EXT",
                       WeightingFunction::ExternalReference,
                       PropagationMode::Systematic,
                       degToRad(1.0),
                       "deg",
                       {}});
    const auto path = straight(90.0, 90.0, 11, 100.0);
    const auto u = propagateErrorModel(m, path, degToRad(50.0));
    ASSERT_TRUE(u.ok()) << u.error();
    const double sigmaN = degToRad(1.0) * 1000.0;
    EXPECT_NEAR(u->covariance.back()(0, 0), sigmaN * sigmaN, 1e-6);
    EXPECT_NEAR(u->covariance.back()(1, 1), 0.0, 1e-9);
    EXPECT_NEAR(u->covariance.back()(2, 2), 0.0, 1e-9);
}

TEST(PositionUncertainty, RandomDepthErrorOnAVerticalWell) {
    ErrorModel m;
    m.terms.push_back(
        {"DRFR", WeightingFunction::DepthReference, PropagationMode::Random, 0.5, "m", {}});
    const auto path = straight(0.0, 0.0, 6, 30.0);
    const auto u = propagateErrorModel(m, path, degToRad(50.0));
    ASSERT_TRUE(u.ok());
    EXPECT_NEAR(u->covariance[0](2, 2), 0.0, 1e-12);
    for (std::size_t k = 1; k < path.size(); ++k)
        EXPECT_NEAR(u->covariance[k](2, 2), 2.0 * 0.25, 1e-12);
}

TEST(PositionUncertainty, StopsWhereATermCannotBeEvaluated) {
    ErrorModel m;
    m.name = "test";
    m.terms.push_back({"GB1",
                       WeightingFunction::GxyB1,
                       PropagationMode::Systematic,
                       units::degphToRadps(0.1),
                       "deg/hr",
                       {}});
    const auto u = propagateErrorModel(m, straight(90.0, 10.0, 3, 30.0), degToRad(50.0));
    ASSERT_FALSE(u.ok());
    EXPECT_NE(u.error().find("GB1"), std::string::npos) << u.error();
    m.parameters.maximumInclination = degToRad(89.0);
    EXPECT_NE(propagateErrorModel(m, straight(90.0, 10.0, 3, 30.0), 0.5).error().find("range"),
              std::string::npos);
}

}  // namespace
}  // namespace apsida::core
