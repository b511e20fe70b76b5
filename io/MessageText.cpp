#include "MessageText.h"

#include <charconv>
#include <string_view>

namespace apsida::io {

namespace {

using core::MessageKind;

/// The English of a kind: "{i.p}" is value i with p decimals, "{i}" value i as an integer, "{i.f}"
/// value i with six decimals (std::to_string's form, kept where the old text had it).
std::string_view pattern(MessageKind kind) {
    switch (kind) {
        case MessageKind::None:
            return "";
        case MessageKind::FormulaVertical:
            return "inclination {0.4} deg below {1.4} deg: housing-mark heading only";
        case MessageKind::FormulaAutoSin:
            return "auto: sigma sin {0.4} < tg {1.4} deg";
        case MessageKind::FormulaAutoTg:
            return "auto: sigma tg {0.4} <= sin {1.4} deg";
        case MessageKind::FormulaRuleSin:
            return "rule: |tan A| {0.4} < sec inc {1.4}";
        case MessageKind::FormulaRuleTg:
            return "rule: |tan A| {0.4} >= sec inc {1.4}";
        case MessageKind::FormulaForcedSin:
            return "forced: sin";
        case MessageKind::FormulaForcedTg:
            return "forced: tg";
        case MessageKind::FormulaForcedMl:
            return "forced: ml";
        case MessageKind::PositionTooShort:
            return "position {0} steady for only {1.1} s (at least {2.1} s)";
        case MessageKind::TooFewPositions:
            return "only {0} frame positions (at least {1})";
        case MessageKind::PositionsTooClose:
            return "positions {0} and {1} only {2.1} deg apart (at least {3.1} deg)";
        case MessageKind::TooFewUsableSamples:
            return "position {0}: only {1} of {2} samples usable";
        case MessageKind::NoUsableAccelerometer:
            return "no usable accelerometer samples";
        case MessageKind::HousingTurned:
            return "the housing turned during the station: transverse gravity moved {0.5} g "
                   "(limit {1.5} g); up to {2.1} deg";
        case MessageKind::ExcludedByUser:
            return "excluded by the user";
        case MessageKind::PositionsExcludedByUser:
            return "";  // a list: positionsText
        case MessageKind::FormulaSetByUser:
            return "formula set by the user";
        case MessageKind::QuadrantSetByUser:
            return "quadrant set by the user";
        case MessageKind::ClosedFormPositionCount:
            return "the closed form needs exactly five positions, got {0}";
        case MessageKind::ClosedFormNot90Apart:
            return "the closed form needs positions 90 degrees apart; position {0} is at {1.f} "
                   "degrees";
        case MessageKind::LeastSquaresPositionCount:
            return "least squares needs at least four positions, got {0}";
        case MessageKind::PositionRateUnusable:
            return "position {0} has no usable rate or no positive variance";
        case MessageKind::RateModelUndetermined:
            return "the positions' angles and times do not determine the rate model";
        case MessageKind::AccelerometerPositionCount:
            return "the accelerometer fit needs at least three positions, got {0}";
        case MessageKind::PositionAccelerometerUnusable:
            return "position {0} has no usable accelerometer means or no positive variance";
        case MessageKind::AccelerometerSpreadTooSmall:
            return "the frame positions are not spread enough in angle to fit the accelerometers";
        case MessageKind::QuadrantWeak:
            return "quadrant: R cos A cos inc is {0.1} sigma from zero; the azimuth may be {1.2} "
                   "deg (180 - A)";
        case MessageKind::QuadrantWeakMirrored:
            return "quadrant: R cos A cos inc is {0.1} sigma from zero; the formulas gave {1.2} "
                   "deg (180 - A)";
        case MessageKind::QuadrantTaken:
            return "quadrant: {0.2} deg taken for {1.2} deg, nearer the neighbouring stations' "
                   "{2.2} deg";
        case MessageKind::QuadrantKept:
            return "quadrant: {0.2} deg kept, the neighbouring stations give {1.2} deg (the "
                   "mirror {2.2} deg would have to lie {3.1} deg nearer)";
        case MessageKind::QuadrantUserMirror:
            return "quadrant: {0.2} deg set by the user (180 - A of the formulas' {1.2} deg)";
        case MessageKind::QuadrantUserFormula:
            return "quadrant: {0.2} deg, the formulas' branch, set by the user (not {1.2} deg)";
        case MessageKind::EarthRateCheck:
            return "earth-rate: {0.4} deg/h off ({1.1} sigma)";
        case MessageKind::AnglesOffNominal:
            return "angles: a position {0.2} deg off the nominal 90 deg steps (limit {1.2}); the "
                   "closed form takes the nominal ones, the error that costs is in the sigma";
        case MessageKind::RateResidual:
            return "residual: position {0} off by {1.4} deg/h";
        case MessageKind::GravityCheck:
            return "gravity: {0.2} mg off the normal gravity (limit {1.2})";
        case MessageKind::SpanNoStationBefore:
            return "no solved, inclined station before the span: not integrated";
        case MessageKind::SpanClosed:
            return "closed on the station after the span";
        case MessageKind::SpanOpenClosureOff:
            return "open-ended (closure switched off)";
        case MessageKind::SpanOpenNoStationAfter:
            return "open-ended: no solved station after the span";
        case MessageKind::SpanSettingsOutOfRange:
            return "continuous settings out of range";
        case MessageKind::SpanTooShort:
            return "the span in motion is too short to integrate";
        case MessageKind::SpanNoTimeStep:
            return "no time step in the span";
        case MessageKind::SpanNoUsableSamples:
            return "no usable gyro, accelerometer or depth sample in the span";
        case MessageKind::SpanSingular:
            return "singular (inclination or frame toolface) from {0.1} m to {1.1} m: azimuth "
                   "held, not integrated";
        case MessageKind::SpanSingularToEnd:
            return "singular from {0.1} m to the end of the span at {1.1} m: azimuth held, not "
                   "integrated";
        case MessageKind::ClosureMisfit:
            return "closure misfit {0.3} deg is beyond 3 sigma ({1.3} deg)";
        case MessageKind::DepthJump:
            return "depth: jumps by {0.2} m at {1.1} m (pass from {2.1} m)";
        case MessageKind::DepthReversal:
            return "depth: the pass from {0.1} m goes back by {1.2} m at {2.1} m";
        case MessageKind::TemperatureReversal:
            return "temperature: not monotonic on the pass {0.1} to {1.1} m (back by {2.2} degC)";
        case MessageKind::DepthSpikes:
            return "depth: {0} spike(s) (single samples off their neighbours) skipped";
        case MessageKind::NoSurvey:
            return "no survey: no position uncertainty";
        case MessageKind::UncertaintyNotComputed:
            return "position uncertainty not computed";
        case MessageKind::RunNoSurveyPoints:
            return "the run has no survey points";
        case MessageKind::SurveyPointWithoutStation:
            return "survey point at {0.f} m: no solved station";
        case MessageKind::PlanTooFewRows:
            return "a plan needs at least 2 rows";
        case MessageKind::PlanPointTooFewStations:
            return "a point survey needs at least 2 stations";
        case MessageKind::PlanDepthsNotIncreasing:
            return "station depths must increase";
        case MessageKind::PlanContinuousNeedsStations:
            return "a continuous survey needs an initial and a closing station";
        case MessageKind::ProfileTooFewPoints:
            return "a well profile needs at least two points";
        case MessageKind::ProfilePointNotFinite:
            return "profile point {0} is not finite";
        case MessageKind::ProfileNegativeMd:
            return "profile point {0} has a negative MD";
        case MessageKind::ProfileMdNotIncreasing:
            return "profile MDs must increase (point {0})";
        case MessageKind::ProfileInclinationOutOfRange:
            return "profile point {0} has inclination outside 0...180 deg";
        case MessageKind::Unworded:
            return "";  // the message's own text
    }
    return "";
}

void appendFixed(std::string& out, double value, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    out.append(buf, r.ptr);
}

std::string expand(std::string_view pattern, const core::Message& m) {
    std::string out;
    out.reserve(pattern.size() + 16);
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const std::size_t close = pattern[i] == '{' ? pattern.find('}', i) : std::string_view::npos;
        if (close == std::string_view::npos) {
            out += pattern[i];
            continue;
        }
        const std::string_view field = pattern.substr(i + 1, close - i - 1);
        const std::size_t index = static_cast<std::size_t>(field[0] - '0');
        int decimals = 0;
        if (field.size() > 2)
            decimals = field[2] == 'f' ? 6 : field[2] - '0';
        appendFixed(out, m.value(index), decimals);
        i = close;
    }
    return out;
}

}  // namespace

std::string englishText(const core::Message& m) {
    if (m.kind == MessageKind::Unworded)
        return m.text;
    if (m.kind == MessageKind::PositionsExcludedByUser) {
        std::string out = "position ";
        for (std::size_t i = 0; i < m.values.size(); ++i) {
            if (i > 0)
                out += ", ";
            appendFixed(out, m.values[i], 0);
        }
        return out + " excluded by the user";
    }
    return expand(pattern(m.kind), m);
}

std::string englishText(std::span<const core::Message> messages) {
    std::string out;
    for (std::size_t i = 0; i < messages.size(); ++i) {
        if (i > 0)
            out += messages[i - 1].kind == MessageKind::UncertaintyNotComputed ? ": " : "; ";
        out += englishText(messages[i]);
    }
    return out;
}

std::string kindCodes(std::span<const core::Message> messages) {
    std::string out;
    for (const core::Message& m : messages) {
        if (!out.empty())
            out += ';';
        out += core::kindCode(m.kind);
    }
    return out;
}

}  // namespace apsida::io
