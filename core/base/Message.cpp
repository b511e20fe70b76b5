#include "core/base/Message.h"

#include <array>
#include <utility>

namespace apsida::core {

namespace {

// The codes are part of result.json: never rename one, add new kinds at the end of their group.
constexpr std::array<std::pair<MessageKind, std::string_view>, 66> kCodes{{
    {MessageKind::None, "none"},
    {MessageKind::FormulaVertical, "formula-vertical"},
    {MessageKind::FormulaAutoSin, "formula-auto-sin"},
    {MessageKind::FormulaAutoTg, "formula-auto-tg"},
    {MessageKind::FormulaRuleSin, "formula-rule-sin"},
    {MessageKind::FormulaRuleTg, "formula-rule-tg"},
    {MessageKind::FormulaForcedSin, "formula-forced-sin"},
    {MessageKind::FormulaForcedTg, "formula-forced-tg"},
    {MessageKind::FormulaForcedMl, "formula-forced-ml"},
    {MessageKind::PositionTooShort, "position-too-short"},
    {MessageKind::TooFewPositions, "too-few-positions"},
    {MessageKind::PositionsTooClose, "positions-too-close"},
    {MessageKind::TooFewUsableSamples, "too-few-usable-samples"},
    {MessageKind::NoUsableAccelerometer, "no-usable-accelerometer"},
    {MessageKind::HousingTurned, "housing-turned"},
    {MessageKind::ExcludedByUser, "excluded-by-user"},
    {MessageKind::PositionsExcludedByUser, "positions-excluded-by-user"},
    {MessageKind::FormulaSetByUser, "formula-set-by-user"},
    {MessageKind::QuadrantSetByUser, "quadrant-set-by-user"},
    {MessageKind::ClosedFormPositionCount, "closed-form-position-count"},
    {MessageKind::ClosedFormNot90Apart, "closed-form-not-90-apart"},
    {MessageKind::LeastSquaresPositionCount, "least-squares-position-count"},
    {MessageKind::PositionRateUnusable, "position-rate-unusable"},
    {MessageKind::RateModelUndetermined, "rate-model-undetermined"},
    {MessageKind::AccelerometerPositionCount, "accelerometer-position-count"},
    {MessageKind::PositionAccelerometerUnusable, "position-accelerometer-unusable"},
    {MessageKind::AccelerometerSpreadTooSmall, "accelerometer-spread-too-small"},
    {MessageKind::QuadrantWeak, "quadrant-weak"},
    {MessageKind::QuadrantWeakMirrored, "quadrant-weak-mirrored"},
    {MessageKind::QuadrantTaken, "quadrant-taken"},
    {MessageKind::QuadrantKept, "quadrant-kept"},
    {MessageKind::QuadrantUserMirror, "quadrant-user-mirror"},
    {MessageKind::QuadrantUserFormula, "quadrant-user-formula"},
    {MessageKind::EarthRateCheck, "earth-rate-check"},
    {MessageKind::AnglesOffNominal, "angles-off-nominal"},
    {MessageKind::RateResidual, "rate-residual"},
    {MessageKind::GravityCheck, "gravity-check"},
    {MessageKind::SpanNoStationBefore, "span-no-station-before"},
    {MessageKind::SpanClosed, "span-closed"},
    {MessageKind::SpanOpenClosureOff, "span-open-closure-off"},
    {MessageKind::SpanOpenNoStationAfter, "span-open-no-station-after"},
    {MessageKind::SpanSettingsOutOfRange, "span-settings-out-of-range"},
    {MessageKind::SpanTooShort, "span-too-short"},
    {MessageKind::SpanNoTimeStep, "span-no-time-step"},
    {MessageKind::SpanNoUsableSamples, "span-no-usable-samples"},
    {MessageKind::SpanSingular, "span-singular"},
    {MessageKind::SpanSingularToEnd, "span-singular-to-end"},
    {MessageKind::ClosureMisfit, "closure-misfit"},
    {MessageKind::DepthJump, "depth-jump"},
    {MessageKind::DepthReversal, "depth-reversal"},
    {MessageKind::TemperatureReversal, "temperature-reversal"},
    {MessageKind::DepthSpikes, "depth-spikes"},
    {MessageKind::NoSurvey, "no-survey"},
    {MessageKind::UncertaintyNotComputed, "uncertainty-not-computed"},
    {MessageKind::RunNoSurveyPoints, "run-no-survey-points"},
    {MessageKind::SurveyPointWithoutStation, "survey-point-without-station"},
    {MessageKind::PlanTooFewRows, "plan-too-few-rows"},
    {MessageKind::PlanPointTooFewStations, "plan-point-too-few-stations"},
    {MessageKind::PlanDepthsNotIncreasing, "plan-depths-not-increasing"},
    {MessageKind::PlanContinuousNeedsStations, "plan-continuous-needs-stations"},
    {MessageKind::ProfileTooFewPoints, "profile-too-few-points"},
    {MessageKind::ProfilePointNotFinite, "profile-point-not-finite"},
    {MessageKind::ProfileNegativeMd, "profile-negative-md"},
    {MessageKind::ProfileMdNotIncreasing, "profile-md-not-increasing"},
    {MessageKind::ProfileInclinationOutOfRange, "profile-inclination-out-of-range"},
    {MessageKind::Unworded, "unworded"},
}};

constexpr std::array<MessageKind, 65> kKinds = [] {
    std::array<MessageKind, 65> out{};
    for (std::size_t i = 1; i < kCodes.size(); ++i)
        out[i - 1] = kCodes[i].first;
    return out;
}();

}  // namespace

std::string_view kindCode(MessageKind kind) {
    for (const auto& [k, code] : kCodes)
        if (k == kind)
            return code;
    return "unknown";
}

std::span<const MessageKind> allMessageKinds() {
    return kKinds;
}

}  // namespace apsida::core
