#include "core/simulation/SimulationScenarios.h"

#include <array>
#include <cmath>
#include <random>

namespace apsida::core {

namespace {

using units::degToRad;

constexpr std::array<std::string_view, 4> kNames = {"stations", "whipstock", "bystrinskoye",
                                                    "inout"};

struct PointDeg {
    double md, inclination, azimuth;
};

std::vector<ProfilePoint> toPoints(std::span<const PointDeg> deg, double azimuthOffset = 0.0) {
    std::vector<ProfilePoint> out;
    for (const PointDeg& p : deg)
        out.push_back({p.md, degToRad(p.inclination), degToRad(p.azimuth) + azimuthOffset});
    return out;
}

// A deviated well building to 89°, after the truth of ref-stations-1 (sample-logs).
constexpr std::array<PointDeg, 16> kStationsProfile = {{{0, 1.0, 8.0},
                                                        {50, 1.15, 8.6},
                                                        {200, 8.5, 14.6},
                                                        {400, 21.7, 20.8},
                                                        {600, 35.0, 26.1},
                                                        {800, 45.0, 30.1},
                                                        {1000, 54.0, 33.8},
                                                        {1200, 62.0, 37.1},
                                                        {1400, 67.3, 39.8},
                                                        {1600, 72.7, 42.1},
                                                        {1800, 78.0, 44.1},
                                                        {2000, 82.0, 45.4},
                                                        {2200, 85.3, 46.4},
                                                        {2400, 88.0, 47.1},
                                                        {2600, 89.0, 47.4},
                                                        {2700, 89.0, 47.5}}};

// Near vertical, turning slowly through south.
constexpr std::array<PointDeg, 6> kWhipstockProfile = {{{0, 0.5, 175.0},
                                                        {300, 1.14, 179.1},
                                                        {500, 1.5, 181.1},
                                                        {700, 1.9, 183.1},
                                                        {900, 2.3, 185.1},
                                                        {1000, 2.4, 186.0}}};

// shared/reference/bystrinskoye-profile.csv, verbatim: the well of the paper's simulated
// continuous survey, "typical of the Bystrinskoye field" (the paper gives its start, 5°, and its
// length, 690 m); the csv asks to smooth it with a spline or a 40 m window.
constexpr std::array<PointDeg, 8> kBystrinskoyeProfile = {{{0, 5, 135},
                                                           {60, 6, 137},
                                                           {150, 9, 142},
                                                           {250, 14, 148},
                                                           {350, 19, 153},
                                                           {450, 23, 156},
                                                           {550, 26, 158},
                                                           {690, 27, 159}}};

PointStation stationAt(double md, const ScenarioSettings& s) {
    PointStation st;
    st.measuredDepth = md;
    st.positions = s.positions;
    st.dwell = s.dwell;
    st.turnTimePer90 = s.turnTimePer90;
    st.wiggleAmplitude = s.sensorErrors ? s.wiggle : 0.0;
    return st;
}

SimulationSetup baseSetup(const ScenarioSettings& s, std::mt19937_64& rng) {
    SimulationSetup setup;
    setup.site.latitude = s.latitude;
    setup.site.longitude = s.longitude;
    setup.site.groundElevation = s.groundElevation;
    setup.sampleRate = s.sampleRate;
    setup.errors = s.sensorErrors ? SensorErrors::draw(s.magnitudes, rng) : SensorErrors::none();
    return setup;
}

Result<bool> checkDepths(const ScenarioSettings& s, const WellProfile& profile, std::size_t min) {
    if (s.stationDepths.size() < min)
        return Error{"the scenario needs at least " + std::to_string(min) + " station depths"};
    for (std::size_t i = 0; i < s.stationDepths.size(); ++i) {
        const double md = s.stationDepths[i];
        if (!(md >= 0.0 && md <= profile.lastDepth()))
            return Error{"station depth " + std::to_string(md) + " m is outside the profile"};
        if (i > 0 && !(md > s.stationDepths[i - 1]))
            return Error{"station depths must increase"};
    }
    if (!(s.sampleRate > 0.0) || !(s.dwell > 0.0) || s.positions < 1)
        return Error{"the sampling rate, the dwell and the positions must be > 0"};
    return true;
}

Result<Scenario> pointSurvey(std::string_view name, std::string description,
                             std::span<const PointDeg> profilePoints, const ScenarioSettings& s,
                             bool turnHousingFourWays) {
    const auto points = toPoints(profilePoints, s.azimuthOffset);
    Result<WellProfile> profile = WellProfile::fromPoints(points);
    if (!profile)
        return Error{profile.error()};
    if (auto ok = checkDepths(s, *profile, 1); !ok)
        return Error{ok.error()};
    std::mt19937_64 rng(s.seed);
    SimulationSetup setup = baseSetup(s, rng);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    setup.startDepth = s.stationDepths.front();
    // Trade toolface of the housing mark at each station for the four-way whipstock case:
    // 20°, 110°, 200°, 290° (cyclic), each ±10°; ψ_h = −TF.
    auto fourWay = [&](std::size_t i) {
        return -degToRad(20.0 + 90.0 * static_cast<double>(i % 4) + 20.0 * (uniform(rng) - 0.5));
    };
    setup.twist.initial = turnHousingFourWays ? fourWay(0) : 2.0 * units::kPi * uniform(rng);
    for (std::size_t i = 0; i < s.stationDepths.size(); ++i) {
        if (i > 0) {
            Travel tr;
            tr.toDepth = s.stationDepths[i];
            tr.speed = s.travelSpeed;
            if (turnHousingFourWays)
                tr.arriveHousingToolface = fourWay(i);
            setup.programme.emplace_back(tr);
        }
        PointStation st = stationAt(s.stationDepths[i], s);
        st.startFrameAngle = 2.0 * units::kPi * uniform(rng);
        setup.programme.emplace_back(st);
    }
    setup.seed = rng();
    return Scenario{std::string(name), std::move(description), s, std::move(profile).value(),
                    std::move(setup)};
}

/// The paper's run; with `back`, surveyed out again: continuous from the last station up to the
/// first one's depth, a station there (the in-run / out-run pair).
Result<Scenario> continuousSurvey(const ScenarioSettings& s, bool back) {
    const auto points = toPoints(kBystrinskoyeProfile, s.azimuthOffset);
    ProfileOptions options;
    options.smoothingWindow = 40.0;
    Result<WellProfile> profile = WellProfile::fromPoints(points, options);
    if (!profile)
        return Error{profile.error()};
    if (auto ok = checkDepths(s, *profile, 2); !ok)
        return Error{ok.error()};
    std::mt19937_64 rng(s.seed);
    SimulationSetup setup = baseSetup(s, rng);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    setup.startDepth = s.stationDepths.front();
    setup.twist.initial = 2.0 * units::kPi * uniform(rng);
    setup.startFrameAngle = 2.0 * units::kPi * uniform(rng);
    for (std::size_t i = 0; i < s.stationDepths.size(); ++i) {
        if (i > 0) {
            ContinuousSpan span;
            span.toDepth = s.stationDepths[i];
            span.speed = s.runSpeed;
            span.turnTimePer90 = s.turnTimePer90;
            setup.programme.emplace_back(span);
        }
        setup.programme.emplace_back(stationAt(s.stationDepths[i], s));
    }
    if (back) {
        ContinuousSpan span;
        span.toDepth = s.stationDepths.front();
        span.speed = s.runSpeed;
        span.turnTimePer90 = s.turnTimePer90;
        setup.programme.emplace_back(span);
        setup.programme.emplace_back(stationAt(s.stationDepths.front(), s));
        setup.seed = rng();
        return Scenario{"inout",
                        "the paper's 690 m Bystrinskoye well surveyed in and out: initial "
                        "station, continuous run down, station at the bottom, continuous run back "
                        "up, station at the top",
                        s, std::move(profile).value(), std::move(setup)};
    }
    setup.seed = rng();
    return Scenario{"bystrinskoye",
                    "the paper's 690 m Bystrinskoye well: initial station, continuous run with "
                    "the frame held near the apsidal plane, closing station",
                    s, std::move(profile).value(), std::move(setup)};
}

}  // namespace

Result<Simulation> Scenario::simulate() const {
    return ProbeSimulator(profile, setup).run();
}

std::span<const std::string_view> scenarioNames() {
    return kNames;
}

Result<ScenarioSettings> scenarioSettings(std::string_view name) {
    ScenarioSettings s;
    if (name == "stations") {
        s.latitude = degToRad(60.0);
        s.longitude = degToRad(72.6);
        s.stationDepths = {50};
        for (double md = 200; md <= 2600; md += 200)
            s.stationDepths.push_back(md);
    } else if (name == "whipstock") {
        s.latitude = degToRad(62.6);
        s.longitude = degToRad(60.6);
        s.stationDepths = {300, 500, 700, 900};
    } else if (name == "bystrinskoye") {
        // bystrinskoye-profile.csv: 61.1 N, 72.4 E; 10 m → 680 m at 1 m/s; the paper's sensor
        // errors: gyro constant σ 0.033 °/h, accelerometer constant 4.4e-4 g (3σ), noise 2.9e-3 g
        // per sample at 100 Hz. The other magnitudes stay those of the sample-logs README.
        s.latitude = degToRad(61.1);
        s.longitude = degToRad(72.4);
        s.stationDepths = {10, 680};
        s.sampleRate = 100.0;
        s.runSpeed = 1.0;
        s.magnitudes.gyroBiasSigma = units::degphToRadps(0.033);
        s.magnitudes.accelBiasSigma = 4.4e-4 / 3.0;
        s.magnitudes.accelNoise = 2.9e-3;
    } else if (name == "inout") {
        // bystrinskoye's well and sensors, in and out, at 10 Hz (the bundled in-run / out-run
        // sample): the accelerometers' noise density kept (2.9e-3 g per sample at 100 Hz).
        s = scenarioSettings("bystrinskoye").value();
        s.sampleRate = 10.0;
        s.magnitudes.accelNoise = 2.9e-3 * std::sqrt(s.sampleRate / 100.0);
    } else {
        std::string known;
        for (std::string_view n : kNames)
            known += (known.empty() ? "" : ", ") + std::string(n);
        return Error{"unknown scenario '" + std::string(name) + "' (known: " + known + ")"};
    }
    return s;
}

Result<Scenario> scenarioByName(std::string_view name) {
    const Result<ScenarioSettings> s = scenarioSettings(name);
    if (!s)
        return Error{s.error()};
    return makeScenario(name, *s);
}

Result<Scenario> makeScenario(std::string_view name, const ScenarioSettings& settings) {
    if (name == "stations") {
        return pointSurvey(name,
                           "a deviated well to 89°: point stations from 50 m to 2600 m, the "
                           "housing twisting between them",
                           kStationsProfile, settings, false);
    }
    if (name == "whipstock") {
        return pointSurvey(name,
                           "near-vertical stations (1–2.3°) with the housing turned four ways",
                           kWhipstockProfile, settings, true);
    }
    if (name == "bystrinskoye")
        return continuousSurvey(settings, false);
    if (name == "inout")
        return continuousSurvey(settings, true);
    const Result<ScenarioSettings> known = scenarioSettings(name);
    return Error{known.error()};
}

Result<Scenario> randomWell(const RandomWellSettings& r) {
    if (r.stations < 1 || !(r.spacing > 0.0))
        return Error{"a random well needs ≥ 1 station and a spacing > 0"};
    ScenarioSettings s = r.base;
    std::mt19937_64 rng(s.seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    s.latitude = r.minLatitude + (r.maxLatitude - r.minLatitude) * uniform(rng);
    s.stationDepths.clear();
    std::vector<ProfilePoint> points;
    std::vector<double> housing;
    double lastInc = 0.0, lastAz = 0.0;
    for (int i = 0; i < r.stations; ++i) {
        const double md = r.spacing * (i + 1);
        s.stationDepths.push_back(md);
        const double inc = r.minInclination + (r.maxInclination - r.minInclination) * uniform(rng);
        const double az = 2.0 * units::kPi * uniform(rng);
        if (i == 0)
            points.push_back({0.0, inc, az});
        points.push_back({md, inc, az});
        lastInc = inc;
        lastAz = az;
        housing.push_back(2.0 * units::kPi * uniform(rng));
    }
    points.push_back({r.spacing * (r.stations + 0.5), lastInc, lastAz});
    ProfileOptions options;
    options.interpolation = ProfileInterpolation::Monotone;
    Result<WellProfile> profile = WellProfile::fromPoints(points, options);
    if (!profile)
        return Error{profile.error()};
    if (auto ok = checkDepths(s, *profile, 1); !ok)
        return Error{ok.error()};
    SimulationSetup setup = baseSetup(s, rng);
    setup.startDepth = s.stationDepths.front();
    setup.twist.initial = housing.front();
    for (std::size_t i = 0; i < s.stationDepths.size(); ++i) {
        if (i > 0) {
            Travel tr;
            tr.toDepth = s.stationDepths[i];
            tr.speed = s.travelSpeed;
            tr.arriveHousingToolface = housing[i];
            setup.programme.emplace_back(tr);
        }
        PointStation st = stationAt(s.stationDepths[i], s);
        st.startFrameAngle = 2.0 * units::kPi * uniform(rng);
        setup.programme.emplace_back(st);
    }
    setup.seed = rng();
    return Scenario{"random", "a random point-survey well for Monte Carlo tests", s,
                    std::move(profile).value(), std::move(setup)};
}

}  // namespace apsida::core
