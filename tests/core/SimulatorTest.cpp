// The probe simulator against the contract of shared/spec/conventions.md: at rest it reads the
// static equations of §2 exactly, in motion the kinematics of §6 (checked also against central
// differences of the attitude matrix of §1), its station solved by solveStation gives back the
// truth it wrote, its profile integrates to exact lines and arcs, and its output is deterministic.
// Scenario values come from shared/reference/bystrinskoye-profile.csv and sample-logs/README.md.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "SyntheticStation.h"
#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"
#include "core/base/Units.h"
#include "core/simulation/ProbeSimulator.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/simulation/WellProfile.h"
#include "core/station/StationSolver.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

WellProfile profileOf(std::vector<ProfilePoint> pts, ProfileOptions options = {}) {
    auto p = WellProfile::fromPoints(pts, options);
    EXPECT_TRUE(p.ok()) << p.error();
    return std::move(p).value();
}

/// The paper's eq. 1 for ω_x (conventions §2), written out independently of Conventions.h.
double omegaX(double a, double theta, double psi, double lat) {
    const double w = EarthModel::earthRate();
    return w * std::sin(lat) * std::sin(theta) * std::sin(psi) -
           w * std::cos(lat) *
               (std::sin(a) * std::cos(psi) - std::cos(a) * std::cos(theta) * std::sin(psi));
}

/// A curved profile (builds and turns) from 0 to 1000 m.
WellProfile curvedProfile() {
    return profileOf({{0, degToRad(2), degToRad(30)},
                      {300, degToRad(20), degToRad(50)},
                      {600, degToRad(45), degToRad(80)},
                      {1000, degToRad(60), degToRad(95)}});
}

SimulationSetup perfectSetup(double latitude) {
    SimulationSetup s;
    s.site.latitude = latitude;
    s.site.groundElevation = 100.0;
    s.sampleRate = 20.0;
    s.errors = SensorErrors::none();
    return s;
}

PointStation quietStation(double md, double dwell = 20.0) {
    PointStation st;
    st.measuredDepth = md;
    st.dwell = dwell;
    return st;
}

TEST(Simulator, AtRestReadsTheStaticEquationsExactly) {
    const double lat = degToRad(57.0);
    SimulationSetup s = perfectSetup(lat);
    s.startDepth = 450.0;
    s.startFrameAngle = degToRad(33.0);
    s.twist.initial = degToRad(-71.0);
    s.programme = {quietStation(450.0)};  // turns included: the probe stands still throughout
    const WellProfile profile = curvedProfile();
    const auto sim = ProbeSimulator(profile, s).run();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const RawSamples& r = sim->log.samples;
    const ProfileAttitude a = profile.attitude(450.0);
    ASSERT_GT(std::abs(a.inclinationRate), 1e-4);  // a curved spot: θ' ≠ 0 must not leak in
    const double g = EarthModel(lat, 100.0).gravityRatio();
    ASSERT_GT(r.size(), 2000u);
    for (std::size_t k = 0; k < r.size(); ++k) {
        const double psi = s.twist.initial + r.frameAngle[k];
        EXPECT_NEAR(r.gyroRate[k], omegaX(a.azimuth, a.inclination, psi, lat), 1e-12);
        EXPECT_NEAR(r.accelX[k], g * std::sin(a.inclination) * std::sin(psi), 1e-14);
        EXPECT_NEAR(r.accelY[k], g * std::sin(a.inclination) * std::cos(psi), 1e-14);
        EXPECT_NEAR(r.accelZ[k], g * std::cos(a.inclination), 1e-14);
        EXPECT_EQ(r.depth[k], 450.0);
    }
}

TEST(Simulator, ContinuousSpanFollowsTheKinematicsOfSection6) {
    const double lat = degToRad(61.1);
    SimulationSetup s = perfectSetup(lat);
    s.sampleRate = 50.0;
    s.startDepth = 100.0;
    s.recordTrace = true;
    ContinuousSpan span;
    span.toDepth = 400.0;
    span.speed = 1.5;
    s.programme = {span};
    const WellProfile profile = curvedProfile();
    const auto sim = ProbeSimulator(profile, s).run();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const RawSamples& r = sim->log.samples;
    const SimulationTrace& tr = sim->truth.trace;
    const double dt = 1.0 / s.sampleRate;
    const Eigen::Vector3d earthEnu = conventions::earthRateEnu(EarthModel::earthRate(), lat);
    auto attitudeAt = [&](std::size_t k) {
        const ProfileAttitude a = profile.attitude(tr.measuredDepth[k]);
        return conventions::bodyToEnu(a.azimuth, a.inclination, tr.frameToolface[k]);
    };
    double maxRelative = 0.0, maxSinPsiDev = 0.0;
    for (std::size_t k = 1; k + 1 < r.size(); ++k) {
        const ProfileAttitude a = profile.attitude(tr.measuredDepth[k]);
        const double psi = tr.frameToolface[k];
        const Eigen::Matrix3d c = attitudeAt(k);
        const double relative = r.gyroRate[k] - c.col(0).dot(earthEnu);
        // §6: ω_x = θ̇ cos ψ − Ȧ sin θ sin ψ + Ω·x, θ̇ and Ȧ the profile's derivatives × speed.
        const double thetaDot = a.inclinationRate * tr.depthRate[k];
        const double azDot = a.azimuthRate * tr.depthRate[k];
        const double expected =
            thetaDot * std::cos(psi) - azDot * std::sin(a.inclination) * std::sin(psi);
        EXPECT_NEAR(relative, expected, 1e-15);
        // Independently: vee(Cᵀ Ċ) of C(t) by central differences.
        const Eigen::Matrix3d cDot = (attitudeAt(k + 1) - attitudeAt(k - 1)) / (2.0 * dt);
        const Eigen::Matrix3d omega = c.transpose() * cDot;
        // vee: x = Ω(2,1). The difference's own error is O(dt²): at the ends of the speed ramps
        // dt²/6 × jerk (0.3 m/s³) × A' sin θ reaches 1.6e-8 rad/s here (3e-3 °/h).
        EXPECT_NEAR(relative, omega(2, 1), 3e-8);
        maxRelative = std::max(maxRelative, std::abs(relative));
        // The frame is held near ψ = 90° (within the stabilisation error), F follows the twist.
        if (tr.depthRate[k] > 0.0)
            maxSinPsiDev = std::max(maxSinPsiDev, std::abs(units::wrapPi(psi - units::kPi / 2)));
        EXPECT_NEAR(units::wrapPi(tr.housingToolface[k] + tr.frameAngle[k] - psi), 0.0, 1e-12);
    }
    EXPECT_GT(maxRelative, units::degphToRadps(100.0));  // the motion is really sensed
    EXPECT_LT(maxSinPsiDev, degToRad(3.01));
    EXPECT_GT(maxSinPsiDev, degToRad(0.5));
    // Path truth every 10 m along the span, positions from the profile.
    const auto& path = sim->truth.path;
    ASSERT_EQ(path.size(), 31u);
    EXPECT_DOUBLE_EQ(path.front().measuredDepth, 100.0);
    EXPECT_DOUBLE_EQ(path.back().measuredDepth, 400.0);
    EXPECT_NEAR(path.back().verticalDepth, profile.position(400.0).z(), 1e-12);
}

TEST(Simulator, AccelerometersSeeThePathAcceleration) {
    // On a straight line with constant attitude the specific force differs from gravity only by
    // the along-hole acceleration m̈d · t (t the down-hole tangent, = −z): n_z = (g − m̈d cos θ… )
    // checked through the component along z: n_z·g0 = g cos θ − m̈d.
    const double lat = degToRad(45.0);
    SimulationSetup s = perfectSetup(lat);
    s.sampleRate = 50.0;
    s.startDepth = 10.0;
    Travel tr;
    tr.toDepth = 60.0;
    tr.speed = 2.0;
    tr.rampTime = 4.0;
    s.programme = {tr};
    s.twist.perMetre = 0.0;  // the housing keeps its toolface: ψ = F
    s.twist.randomWalk = 0.0;
    const double inc = degToRad(40.0);
    const WellProfile profile = profileOf({{0, inc, 1.0}, {100, inc, 1.0}});
    const auto sim = ProbeSimulator(profile, s).run();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const RawSamples& r = sim->log.samples;
    const double g = EarthModel(lat, 100.0).normalGravity();
    const double dt = 1.0 / s.sampleRate;
    double maxAccel = 0.0;
    for (std::size_t k = 1; k + 1 < r.size(); ++k) {
        const double mdAccel = (r.depth[k + 1] - 2.0 * r.depth[k] + r.depth[k - 1]) / (dt * dt);
        EXPECT_NEAR(r.accelZ[k] * units::kStandardGravity, g * std::cos(inc) - mdAccel, 1e-2);
        EXPECT_NEAR(std::hypot(r.accelX[k], r.accelY[k]) * units::kStandardGravity,
                    g * std::sin(inc), 1e-9);
        EXPECT_NEAR(r.gyroRate[k], omegaX(1.0, inc, r.frameAngle[k], lat), 1e-12);
        maxAccel = std::max(maxAccel, std::abs(mdAccel));
    }
    EXPECT_GT(maxAccel, 0.5);  // 2 m/s in 4 s along half-cosine ramps: peak π/4 m/s²
}

TEST(WellProfile, StraightInclinedLineIsExact) {
    const double inc = degToRad(37.0), az = degToRad(222.0);
    for (auto interp : {ProfileInterpolation::NaturalSpline, ProfileInterpolation::Monotone}) {
        const WellProfile p =
            profileOf({{0, inc, az}, {1200, inc, az}, {3000, inc, az}}, {interp, 0.0});
        for (double md : {0.0, 0.37, 10.0, 999.9, 1200.0, 2345.6, 3000.0, 3100.0}) {
            const Eigen::Vector3d r = p.position(md);
            EXPECT_NEAR(r.x(), md * std::sin(inc) * std::cos(az), 1e-9);
            EXPECT_NEAR(r.y(), md * std::sin(inc) * std::sin(az), 1e-9);
            EXPECT_NEAR(r.z(), md * std::cos(inc), 1e-9);
            const ProfileAttitude a = p.attitude(md);
            EXPECT_NEAR(a.inclination, inc, 1e-15);
            EXPECT_NEAR(a.azimuth, az, 1e-13);
            EXPECT_NEAR(a.inclinationRate, 0.0, 1e-15);
        }
    }
}

TEST(WellProfile, ConstantBuildArcIsACircle) {
    // θ linear in MD from 0 to 90° over a quarter circle of radius R, azimuth fixed.
    const double radius = 600.0, az = degToRad(60.0), length = radius * units::kPi / 2.0;
    const WellProfile p =
        profileOf({{0, 0.0, az}, {length / 3, units::kPi / 6, az}, {length, units::kPi / 2, az}});
    for (double md = 0.0; md <= length; md += 37.3) {
        const double theta = md / radius;
        const Eigen::Vector3d r = p.position(md);
        const double horizontal = radius * (1.0 - std::cos(theta));
        EXPECT_NEAR(r.x(), horizontal * std::cos(az), 1e-7) << md;
        EXPECT_NEAR(r.y(), horizontal * std::sin(az), 1e-7) << md;
        EXPECT_NEAR(r.z(), radius * std::sin(theta), 1e-7) << md;
        EXPECT_NEAR(p.attitude(md).inclinationRate, 1.0 / radius, 1e-12);
    }
}

TEST(WellProfile, PositionIsConsistentWithTheTangentOver3Km) {
    ProfileOptions options;
    options.smoothingWindow = 40.0;
    const WellProfile p = profileOf({{0, degToRad(1), degToRad(10)},
                                     {500, degToRad(30), degToRad(80)},
                                     {1500, degToRad(70), degToRad(20)},
                                     {3000, degToRad(89), degToRad(350)}},
                                    options);
    // Independent: the midpoint rule on 5 cm steps (error ~ h² κ L / 24, far below 1 mm).
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const double h = 0.05;
    for (int i = 0; i < 60000; ++i)
        sum += h * p.tangent((i + 0.5) * h);
    EXPECT_LT((sum - p.position(3000.0)).norm(), 1e-3);
    // And locally: the derivative of the position is the tangent.
    for (double md = 5.0; md < 3000.0; md += 123.4) {
        const Eigen::Vector3d d = (p.position(md + 1e-3) - p.position(md - 1e-3)) / 2e-3;
        EXPECT_LT((d - p.tangent(md)).norm(), 1e-7) << md;
    }
}

/// Position means of each dwell of a simulated station after a 2 s settling cut.
std::vector<PositionMean> positionMeans(const RawSamples& r, const StationTruthRow& row,
                                        const PointStation& st) {
    std::vector<PositionMean> out;
    for (int k = 0; k < st.positions; ++k) {
        const double t0 = row.startTime + k * (st.dwell + st.turnTimePer90) + 2.0;
        const double t1 = row.startTime + k * (st.dwell + st.turnTimePer90) + st.dwell;
        PositionMean p;
        double frame = 0.0;
        for (std::size_t i = 0; i < r.size(); ++i) {
            if (r.time[i] < t0 || r.time[i] > t1)
                continue;
            p.rate += r.gyroRate[i];
            p.specificForce += Eigen::Vector3d(r.accelX[i], r.accelY[i], r.accelZ[i]);
            frame = r.frameAngle[i];
            ++p.samples;
        }
        p.rate /= p.samples;
        p.specificForce /= p.samples;
        p.frameAngle = frame;
        p.time = 0.5 * (t0 + t1);
        p.rateVariance = 1e-30;
        p.specificForceVariance.setConstant(1e-30);
        out.push_back(p);
    }
    return out;
}

TEST(Simulator, NoiselessStationsSolveBackToTheirTruth) {
    ScenarioSettings settings = *scenarioSettings("stations");
    settings.sensorErrors = false;
    settings.sampleRate = 10.0;
    settings.stationDepths = {50.0, 1000.0};  // θ ≈ 1.15° and 54°
    auto scenario = makeScenario("stations", settings);
    ASSERT_TRUE(scenario.ok()) << scenario.error();
    Scenario sc = std::move(scenario).value();
    // A known calibration and g-independent drift, removed / estimated by the solver.
    sc.setup.errors.calibration.gSensitivity =
        units::degphToRadps(1.0) * Eigen::Vector3d(0.05, -0.03, 0.02);
    sc.setup.errors.calibration.scaleFactor = 700e-6;
    sc.setup.errors.gyroBias = units::degphToRadps(0.4);
    sc.setup.errors.gyroTrend = units::degphToRadps(0.2) / 3600.0;
    const auto sim = sc.simulate();
    ASSERT_TRUE(sim.ok()) << sim.error();
    ASSERT_EQ(sim->truth.stations.size(), 2u);
    EXPECT_EQ(sim->log.probe.gyro.scaleFactor, 700e-6);
    StationSettings ss;
    ss.gyro = sim->log.probe.gyro;
    const EarthModel earth(sim->log.site.latitude, *sim->log.site.groundElevation);
    const PointStation& st = std::get<PointStation>(sc.setup.programme.front());
    for (const StationTruthRow& row : sim->truth.stations) {
        const auto means = positionMeans(sim->log.samples, row, st);
        const auto res = solveStation(means, earth, ss);
        ASSERT_TRUE(res.ok()) << res.error();
        EXPECT_NEAR(res->inclination.value, row.inclination, 1e-6) << row.measuredDepth;
        ASSERT_TRUE(res->azimuthDefined);
        EXPECT_NEAR(angleDiff(res->azimuth.value, row.azimuth), 0.0, 1e-6) << row.measuredDepth;
        ASSERT_TRUE(res->toolfaceDefined);
        EXPECT_NEAR(angleDiff(res->housingToolface.value, row.housingToolface), 0.0, 1e-6);
        EXPECT_NEAR(angleDiff(res->housingHeading.value, row.housingHeading), 0.0, 1e-6);
        // The truth's own relations (conventions §5): TF = −ψ_h, H = A + TF.
        EXPECT_NEAR(angleDiff(row.housingToolface, row.frameAngle - row.frameToolface), 0.0, 1e-12);
        EXPECT_NEAR(angleDiff(row.housingHeading, row.azimuth + row.housingToolface), 0.0, 1e-12);
    }
}

TEST(Simulator, DeterministicForASeedAndDifferentForAnother) {
    ScenarioSettings settings = *scenarioSettings("whipstock");
    settings.sampleRate = 5.0;
    settings.dwell = 12.0;
    auto run = [&](std::uint64_t seed) {
        settings.seed = seed;
        auto sc = makeScenario("whipstock", settings);
        EXPECT_TRUE(sc.ok());
        auto sim = sc->simulate();
        EXPECT_TRUE(sim.ok());
        return std::move(sim).value();
    };
    const Simulation a = run(7), b = run(7), c = run(8);
    EXPECT_EQ(a.log.samples.gyroRate, b.log.samples.gyroRate);
    EXPECT_EQ(a.log.samples.accelX, b.log.samples.accelX);
    EXPECT_EQ(a.log.samples.frameAngle, b.log.samples.frameAngle);
    EXPECT_EQ(a.truth.stations.back().housingToolface, b.truth.stations.back().housingToolface);
    EXPECT_NE(a.log.samples.gyroRate, c.log.samples.gyroRate);
    EXPECT_NE(a.truth.errors.gyroBias, c.truth.errors.gyroBias);
}

TEST(Simulator, SensorErrorsHaveTheirMagnitudes) {
    // Frame angle quantised to 0.05° and wrapped; gyro noise σ = ARW/√dt (sample-logs README).
    ScenarioSettings settings = *scenarioSettings("whipstock");
    settings.sampleRate = 50.0;
    settings.stationDepths = {300.0};
    auto sc = makeScenario("whipstock", settings);
    ASSERT_TRUE(sc.ok());
    const auto sim = sc->simulate();
    ASSERT_TRUE(sim.ok());
    const RawSamples& r = sim->log.samples;
    const double q = degToRad(0.05);
    for (double f : r.frameAngle) {
        ASSERT_GE(f, 0.0);
        ASSERT_LT(f, 2.0 * units::kPi);
        EXPECT_NEAR(std::remainder(f, q), 0.0, 1e-9);
    }
    // Successive differences inside the first dwell: var = 2σ² (the drift barely moves).
    double sum = 0.0;
    int n = 0;
    const auto first =
        static_cast<std::size_t>((sim->truth.stations.front().startTime + 2.0) * 50.0);
    for (std::size_t k = first; k < first + 2300; ++k, ++n)
        sum += std::pow(r.gyroRate[k + 1] - r.gyroRate[k], 2);
    const double sigma = std::sqrt(sum / n / 2.0);
    const double expected = SensorErrorMagnitudes{}.gyroRandomWalk * std::sqrt(50.0);
    EXPECT_NEAR(sigma / expected, 1.0, 0.06);
    EXPECT_EQ(sim->log.probe.gyro.gSensitivity, SensorErrorMagnitudes{}.calibration.gSensitivity);
}

TEST(SimulationScenarios, TruthHasTheReadmeColumnsAndSensibleValues) {
    // shared/reference/sample-logs/README.md: the truth columns of the point and continuous logs.
    const std::vector<std::string> stationColumns = {"md_m",
                                                     "inclination_deg",
                                                     "azimuth_deg",
                                                     "housing_toolface_deg",
                                                     "housing_heading_deg",
                                                     "t_start_s",
                                                     "t_end_s"};
    const std::vector<std::string> pathColumns = {"md_m",  "inclination_deg", "azimuth_deg",
                                                  "tvd_m", "north_m",         "east_m"};
    EXPECT_EQ(std::vector<std::string>(StationTruthRow::kColumns.begin(),
                                       StationTruthRow::kColumns.end()),
              stationColumns);
    EXPECT_EQ(
        std::vector<std::string>(PathTruthRow::kColumns.begin(), PathTruthRow::kColumns.end()),
        pathColumns);

    ScenarioSettings settings = *scenarioSettings("stations");
    settings.sampleRate = 2.0;
    EXPECT_EQ(settings.stationDepths.size(), 14u);
    const auto sim = makeScenario("stations", settings)->simulate();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const auto& rows = sim->truth.stations;
    ASSERT_EQ(rows.size(), 14u);
    EXPECT_TRUE(sim->truth.path.empty());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto v = rows[i].values();
        EXPECT_DOUBLE_EQ(v[0], settings.stationDepths[i]);
        EXPECT_NEAR(v[5 + 1] - v[5], 5 * 50.0 + 4 * 5.0, 1e-9);  // 5 dwells, 4 turns
        for (int c = 2; c <= 4; ++c) {
            EXPECT_GE(v[c], 0.0);
            EXPECT_LT(v[c], 360.0);
        }
        EXPECT_NEAR(units::wrap360(v[2] + v[3]), v[4], 1e-9);
        if (i > 0) {
            EXPECT_GT(v[1], rows[i - 1].values()[1]);
            EXPECT_GT(v[5], rows[i - 1].endTime);
        }
    }
    EXPECT_NEAR(rows.front().values()[1], 1.15, 0.01);
    EXPECT_NEAR(rows.back().values()[1], 89.0, 0.01);
    const RawSamples& r = sim->log.samples;
    EXPECT_NEAR(r.time.back(), rows.back().endTime, 0.5);
    EXPECT_EQ(r.temperature.size(), r.size());
    EXPECT_GT(r.temperature.back(), r.temperature.front());
}

TEST(SimulationScenarios, BystrinskoyeFollowsTheSharedProfile) {
    const auto names = scenarioNames();
    ASSERT_EQ(names.size(), 4u);  // stations, whipstock, bystrinskoye, inout
    EXPECT_FALSE(scenarioByName("nonesuch").ok());
    ScenarioSettings settings = *scenarioSettings("bystrinskoye");
    EXPECT_EQ(settings.sampleRate, 100.0);
    EXPECT_NEAR(units::radToDeg(settings.latitude), 61.1, 1e-12);
    EXPECT_NEAR(units::radToDeg(settings.longitude), 72.4, 1e-12);
    EXPECT_NEAR(settings.magnitudes.accelNoise, 2.9e-3, 1e-15);
    EXPECT_NEAR(settings.magnitudes.accelBiasSigma, 4.4e-4 / 3, 1e-15);
    settings.sampleRate = 5.0;
    auto sc = makeScenario("bystrinskoye", settings);
    ASSERT_TRUE(sc.ok()) << sc.error();
    // The points of shared/reference/bystrinskoye-profile.csv (md_m, inclination_deg,
    // azimuth_deg), embedded verbatim in core.
    const double csv[8][3] = {{0, 5, 135},    {60, 6, 137},   {150, 9, 142},  {250, 14, 148},
                              {350, 19, 153}, {450, 23, 156}, {550, 26, 158}, {690, 27, 159}};
    const auto& pts = sc->profile.points();
    ASSERT_EQ(pts.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(pts[i].measuredDepth, csv[i][0]);
        EXPECT_NEAR(units::radToDeg(pts[i].inclination), csv[i][1], 1e-12);
        EXPECT_NEAR(units::radToDeg(pts[i].azimuth), csv[i][2], 1e-12);
        // Smoothed over 40 m, the profile stays close to its points.
        const ProfileAttitude a = sc->profile.attitude(csv[i][0]);
        EXPECT_NEAR(units::radToDeg(a.inclination), csv[i][1], 0.3);
        EXPECT_NEAR(units::radToDeg(a.azimuth), csv[i][2], 0.6);
    }
    const auto sim = sc->simulate();
    ASSERT_TRUE(sim.ok()) << sim.error();
    ASSERT_EQ(sim->truth.stations.size(), 2u);
    EXPECT_EQ(sim->truth.stations.front().measuredDepth, 10.0);
    EXPECT_EQ(sim->truth.stations.back().measuredDepth, 680.0);
    const auto& path = sim->truth.path;
    ASSERT_EQ(path.size(), 68u);  // 10, 20, …, 680 m
    for (std::size_t i = 0; i < path.size(); ++i) {
        const auto v = path[i].values();
        EXPECT_NEAR(v[0], 10.0 + 10.0 * static_cast<double>(i), 1e-9);
        EXPECT_LT(v[3], v[0]);
        if (i > 0) {
            EXPECT_GT(v[3], path[i - 1].verticalDepth);
            EXPECT_LT(v[4], path[i - 1].north);  // heading south-east
            EXPECT_GT(v[5], path[i - 1].east);
        }
    }
    // The continuous run keeps the gyro axis on the high side: n_x ≈ (g/g0) sin θ sin ψ > 0.
    const RawSamples& r = sim->log.samples;
    const double runStart = sim->truth.stations.front().endTime + 20.0;
    const double runEnd = sim->truth.stations.back().startTime - 30.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
        if (r.time[k] > runStart && r.time[k] < runEnd) {
            EXPECT_GT(r.accelX[k], 0.9 * std::hypot(r.accelX[k], r.accelY[k]));
        }
    }
}

TEST(SimulationScenarios, RandomWellsStandAtTheirDrawnAttitudes) {
    RandomWellSettings rw;
    rw.base.sampleRate = 4.0;
    rw.base.dwell = 15.0;
    rw.base.sensorErrors = false;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        rw.base.seed = seed;
        auto sc = randomWell(rw);
        ASSERT_TRUE(sc.ok()) << sc.error();
        const double lat = units::radToDeg(sc->setup.site.latitude);
        EXPECT_GE(lat, 40.0);
        EXPECT_LE(lat, 70.0);
        const auto sim = sc->simulate();
        ASSERT_TRUE(sim.ok()) << sim.error();
        ASSERT_EQ(sim->truth.stations.size(), 6u);
        for (std::size_t i = 0; i < 6; ++i) {
            const auto& row = sim->truth.stations[i];
            EXPECT_NEAR(row.inclination, sc->profile.points()[i + 1].inclination, 1e-12);
            EXPECT_GE(row.inclination, rw.minInclination);
            EXPECT_LE(row.inclination, rw.maxInclination);
        }
    }
}

}  // namespace
}  // namespace apsida::test
