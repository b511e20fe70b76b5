#pragma once
// What core tells a user about a station, a span or a run — a QC flag, why a formula was chosen,
// why a station was rejected, a note on the run — as a kind and its numbers, never as a sentence:
// the front ends word it in the user's language (text/ through Qt's translation), the machine files
// in their stable English (io/MessageText.h). Each kind's comment gives its values, in order, in
// the units the wording states them (degrees, deg/h, metres, seconds, g0, mg: the edge's units).

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace apsida::core {

enum class MessageKind : std::uint8_t {
    None,  ///< nothing to say (an accepted segment's reason)

    // Why the station's azimuth formula was chosen (StationResult::reason).
    FormulaVertical,   ///< {inclination °, limit °}: housing-mark heading only
    FormulaAutoSin,    ///< {σ sin °, σ tg °}: sin had the smaller σ
    FormulaAutoTg,     ///< {σ tg °, σ sin °}: tg had the smaller or equal σ
    FormulaRuleSin,    ///< {|tan A|, sec θ}: |tan A| < sec θ
    FormulaRuleTg,     ///< {|tan A|, sec θ}: |tan A| ≥ sec θ
    FormulaForcedSin,  ///< {}
    FormulaForcedTg,   ///< {}
    FormulaForcedMl,   ///< {}

    // Why the segmenter rejected a station (StationSegment::reason).
    PositionTooShort,       ///< {position, steady s, minimum s}
    TooFewPositions,        ///< {positions, minimum}
    PositionsTooClose,      ///< {position k, position k+1, apart °, minimum °}
    TooFewUsableSamples,    ///< {position, usable, total}
    NoUsableAccelerometer,  ///< {}
    HousingTurned,          ///< {transverse gravity moved g0, limit g0, turn °}

    // What the user changed at a station (StationReport::reason, before the formula's reason).
    ExcludedByUser,           ///< {}: the whole station
    PositionsExcludedByUser,  ///< {position, position, ...} (1-based)
    FormulaSetByUser,         ///< {}
    QuadrantSetByUser,        ///< {}

    // Why a station could not be solved (the solvers' errors, StationReport::reason).
    ClosedFormPositionCount,        ///< {positions}: the closed form needs exactly five
    ClosedFormNot90Apart,           ///< {position, its angle °}: the closed form needs 90° steps
    LeastSquaresPositionCount,      ///< {positions}: least squares needs at least four
    PositionRateUnusable,           ///< {position}: no usable rate or no positive variance
    RateModelUndetermined,          ///< {}: the angles and times do not determine the rate model
    AccelerometerPositionCount,     ///< {positions}: the fit needs at least three
    PositionAccelerometerUnusable,  ///< {position}: no usable means or no positive variance
    AccelerometerSpreadTooSmall,    ///< {}: the positions are not spread enough in angle

    // A station's QC flags (StationReport::flags, quadrantNote).
    QuadrantWeak,          ///< {σ from zero, the mirror 180° − A °}
    QuadrantWeakMirrored,  ///< {σ from zero, the formulas' own 180° − A °}
    QuadrantTaken,         ///< {taken °, the formulas' °, the neighbours' °}
    QuadrantKept,          ///< {kept °, the neighbours' °, the mirror °, margin °}
    QuadrantUserMirror,    ///< {set °, the formulas' °}
    QuadrantUserFormula,   ///< {set °, the mirror not taken °}
    EarthRateCheck,        ///< {off deg/h, in σ}
    RateResidual,          ///< {position, off deg/h}
    GravityCheck,          ///< {off mg, limit mg}
    AnglesOffNominal,      ///< {off °, limit °}: a closed form's position off its 90° step

    // A continuous span: how it was closed or why not solved (ContinuousSpanReport::reason),
    // its flags (ContinuousResult::flags).
    SpanNoStationBefore,     ///< {}: no solved, inclined station before it
    SpanClosed,              ///< {}: closed on the station after it
    SpanOpenClosureOff,      ///< {}: open-ended, the closure switched off
    SpanOpenNoStationAfter,  ///< {}: open-ended, no solved station after it
    SpanSettingsOutOfRange,  ///< {}
    SpanTooShort,            ///< {}: too short to integrate
    SpanNoTimeStep,          ///< {}
    SpanNoUsableSamples,     ///< {}: no usable gyro, accelerometer or depth sample
    SpanSingular,            ///< {from m, to m}: azimuth held, not integrated
    SpanSingularToEnd,       ///< {from m, end of the span m}
    ClosureMisfit,           ///< {misfit °, σ °}: beyond 3σ

    // The run's QC flags (RunQc::flags).
    DepthJump,            ///< {jump m, at m, the pass from m}
    DepthReversal,        ///< {the pass from m, back m, at m}
    TemperatureReversal,  ///< {the pass from m, to m, back °C}
    DepthSpikes,          ///< {count}

    // Notes on the run (ProcessedRun::uncertaintyNote).
    NoSurvey,                   ///< {}: no survey, no position uncertainty
    UncertaintyNotComputed,     ///< {}: the messages after it say why
    RunNoSurveyPoints,          ///< {}
    SurveyPointWithoutStation,  ///< {MD m}

    // Why a survey could not be planned (planSurvey's errors) and why a well profile is refused.
    PlanTooFewRows,               ///< {}: a plan needs at least two rows (MD, inclination, azimuth)
    PlanPointTooFewStations,      ///< {}: a point survey needs at least two stations
    PlanDepthsNotIncreasing,      ///< {}: the stations' depths must increase
    PlanContinuousNeedsStations,  ///< {}: a continuous survey needs an initial and a closing
                                  ///< station
    ProfileTooFewPoints,          ///< {}: a well profile needs at least two points
    ProfilePointNotFinite,        ///< {point}: a value is not a finite number
    ProfileNegativeMd,            ///< {point}
    ProfileMdNotIncreasing,       ///< {point}: its MD not above the one before
    ProfileInclinationOutOfRange,  ///< {point}: θ outside 0…180°
    /// A core error that has no kind of its own (an inconsistency inside core, not a user's
    /// matter): Message::text holds core's own English, shown as it is.
    Unworded,
};

/// The stable code of a kind ("formula-auto-tg"): result.json's `kind` fields, scripts, tests.
std::string_view kindCode(MessageKind kind);
/// Every kind but None, in order (tests: every kind has a code and a wording).
std::span<const MessageKind> allMessageKinds();

struct Message {
    MessageKind kind = MessageKind::None;
    std::vector<double> values;  ///< the kind's numbers, in its order (see MessageKind)
    std::string text;            ///< Unworded only: core's English

    Message() = default;
    Message(MessageKind k, std::initializer_list<double> v = {}) : kind(k), values(v) {}
    Message(MessageKind k, std::vector<double> v) : kind(k), values(std::move(v)) {}

    [[nodiscard]] bool empty() const { return kind == MessageKind::None; }
    /// The i-th value, 0 when absent (a wording never reads beyond its kind's values).
    [[nodiscard]] double value(std::size_t i) const { return i < values.size() ? values[i] : 0.0; }
    friend bool operator==(const Message&, const Message&) = default;
};

/// A reason made of several messages: what the user changed, then the formula's reason or the
/// rejection (a station); the note, then its cause (a run's uncertainty).
using Messages = std::vector<Message>;

/// An Unworded message carrying core's English text.
inline Message unworded(std::string text) {
    Message m(MessageKind::Unworded);
    m.text = std::move(text);
    return m;
}

}  // namespace apsida::core
