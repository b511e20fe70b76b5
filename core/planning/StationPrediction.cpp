#include "core/planning/StationPrediction.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"
#include "core/base/Units.h"

namespace apsida::core {

double stationRigTime(const StationProgramme& programme, const OperationalLimits& limits) {
    const double k = static_cast<double>(programme.positions);
    return k * (limits.settleTime + programme.dwell) + (k - 1.0) * limits.turnTime;
}

double StationProgramme::positionStep() const {
    return 2.0 * units::kPi / static_cast<double>(std::max(positions - 1, 1));
}

int maximumPositions(const SegmentationSettings& segmentation) {
    // K − 1 turns of 2π / (K − 1) each, at least the separation plus the return tolerance apart:
    // a frame that misses its angle by up to the tolerance still keeps the segmenter's separation.
    const double least = segmentation.minimumSeparation + segmentation.returnTolerance;
    return static_cast<int>(std::floor(2.0 * units::kPi / least + 1e-9)) + 1;
}

namespace {

Result<StationPrediction> predictAt(const SurveyStation& at, const StationProgramme& programme,
                                    double latitude, const ToolModel& tool,
                                    const PredictionSettings& settings, double housingToolface,
                                    double startTime) {
    if (programme.positions < 4)
        return Error{"a station needs at least 4 positions"};
    const OperationalLimits& lim = tool.limits;
    const SegmentationSettings& seg = settings.segmentation;
    if (programme.positions > maximumPositions(seg))
        return Error{
            "a station of " + std::to_string(programme.positions) +
            " positions turns the frame by less than the segmenter's separation and return "
            "tolerance"};
    const EarthModel earth(latitude);
    const double fs = lim.sampleRate;
    if (!(fs > 0.0))
        return Error{"the sample rate must be > 0"};

    StationPrediction out;
    out.at = at;
    out.programme = programme;
    out.startTime = startTime;
    out.housingToolface = housingToolface;
    // Position k stands still for settle + dwell from s_k; the segmenter keeps it from s_k + its
    // settling cut, and cuts the departure guard off the last one (the probe leaves by moving).
    const double stand = lim.settleTime + programme.dwell;
    const double step = stand + lim.turnTime;
    const double arw2 = tool.gyro.angleRandomWalk * tool.gyro.angleRandomWalk;
    const double accel2 = tool.accelerometers.noise * tool.accelerometers.noise;
    for (int k = 0; k < programme.positions; ++k) {
        const double begin = startTime + step * k + seg.settlingTime;
        const double end = startTime + step * k + stand -
                           (k + 1 == programme.positions ? seg.departureGuard : 0.0);
        const double used = end - begin;
        if (!(used >= seg.minimumPositionDuration))
            return Error{"a dwell of " + std::to_string(programme.dwell) +
                         " s leaves less than the segmenter's shortest position"};
        const double frameAngle = settings.firstFrameAngle + programme.positionStep() * k;
        const double psi = housingToolface + frameAngle;
        const Eigen::Matrix3d c = conventions::bodyToEnu(at.azimuth, at.inclination, psi);
        PositionMean m;
        m.frameAngle = units::wrapTwoPi(frameAngle);
        m.time = 0.5 * (begin + end);
        m.duration = used;
        m.samples = static_cast<int>(std::floor(used * fs)) + 1;
        m.rate = conventions::earthRateBody(c, EarthModel::earthRate(), latitude).x();
        // White rate noise of ARW N [rad/√s]: the mean over T has variance N²/T.
        m.rateVariance = arw2 / used;
        m.specificForce = conventions::specificForceBody(c, earth.gravityRatio());
        m.specificForceVariance = Eigen::Vector3d::Constant(accel2 / m.samples);
        out.positions.push_back(m);
    }
    out.endTime = startTime + stationRigTime(programme, lim);

    StationSettings st = settings.station;
    st.budget = ErrorBudget::fromToolModel(tool);
    Result<StationResult> solved = solveStation(out.positions, earth, st);
    if (!solved)
        return Error{solved.error()};
    out.result = std::move(solved).value();
    if (out.result.azimuthDefined) {
        out.quadrantSigmas = quadrantSignificance(out.result, earth);
        out.quadrantWeak = out.quadrantSigmas < 3.0;
    }
    out.sigmaAzimuthRms = out.sigmaAzimuthMax = out.result.azimuth.sigma;
    return out;
}

}  // namespace

Result<StationPrediction> predictStation(const SurveyStation& at, const StationProgramme& programme,
                                         double latitude, const ToolModel& tool,
                                         const PredictionSettings& settings, double startTime) {
    if (settings.housingToolface)
        return predictAt(at, programme, latitude, tool, settings, *settings.housingToolface,
                         startTime);
    std::vector<StationPrediction> all;
    double sum = 0.0, largest = 0.0;
    for (int k = 0; k < 8; ++k) {
        Result<StationPrediction> p =
            predictAt(at, programme, latitude, tool, settings, units::kPi / 4.0 * k, startTime);
        if (!p)
            return p;
        sum += p->result.azimuth.sigma * p->result.azimuth.sigma;
        largest = std::max(largest, p->result.azimuth.sigma);
        all.push_back(std::move(p).value());
    }
    const double rms = std::sqrt(sum / 8.0);
    std::size_t best = 0;
    for (std::size_t k = 1; k < all.size(); ++k)
        if (std::abs(all[k].result.azimuth.sigma - rms) <
            std::abs(all[best].result.azimuth.sigma - rms))
            best = k;
    StationPrediction out = std::move(all[best]);
    out.sigmaAzimuthRms = rms;
    out.sigmaAzimuthMax = largest;
    return out;
}

}  // namespace apsida::core
