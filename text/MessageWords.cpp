// The words of core's messages (core/base/Message.h) and the readers' warnings (io/Warning.h):
// each kind's English source with %1, %2, … for its values, marked for Qt's translation
// (context "apsida::text"; resources/translations/apsida_text_*.ts).

#include "MessageWords.h"

#include <QtGlobal>
#include <array>

namespace apsida::text {

namespace {

using core::MessageKind;
using io::WarningKind;

#define W(s) QT_TRANSLATE_NOOP("apsida::text", s)

constexpr std::array<MessagePattern, 72> kMessages{{
    {MessageKind::FormulaVertical, W("inclination %1° below %2°: housing-mark heading only"), "44"},
    {MessageKind::FormulaAutoSin, W("auto: σ sin %1° < σ tg %2°"), "44"},
    {MessageKind::FormulaAutoTg, W("auto: σ tg %1° ≤ σ sin %2°"), "44"},
    {MessageKind::FormulaRuleSin, W("rule: |tan A| %1 < sec θ %2"), "44"},
    {MessageKind::FormulaRuleTg, W("rule: |tan A| %1 ≥ sec θ %2"), "44"},
    {MessageKind::FormulaForcedSin, W("set: sin"), ""},
    {MessageKind::FormulaForcedTg, W("set: tg"), ""},
    {MessageKind::FormulaForcedMl, W("set: ML"), ""},
    {MessageKind::PositionTooShort, W("position %1 steady for only %2 s (at least %3 s)"), "011"},
    {MessageKind::TooFewPositions, W("only %1 frame positions (at least %2)"), "00"},
    {MessageKind::PositionsTooClose, W("positions %1 and %2 only %3° apart (at least %4°)"),
     "0011"},
    {MessageKind::TooFewUsableSamples, W("position %1: only %2 of %3 samples usable"), "000"},
    {MessageKind::NoUsableAccelerometer, W("no usable accelerometer samples"), ""},
    {MessageKind::HousingTurned,
     W("the housing turned during the station: transverse gravity moved %1 g (limit %2 g), up to "
       "%3°"),
     "551"},
    {MessageKind::ExcludedByUser, W("excluded by the user"), ""},
    {MessageKind::PositionsExcludedByUser, W("positions %1 excluded by the user"), "L"},
    {MessageKind::FormulaSetByUser, W("formula set by the user"), ""},
    {MessageKind::QuadrantSetByUser, W("quadrant set by the user"), ""},
    {MessageKind::ClosedFormPositionCount,
     W("the closed form needs exactly five positions, got %1"), "0"},
    {MessageKind::ClosedFormNot90Apart,
     W("the closed form needs positions 90° apart; position %1 is at %2°"), "02"},
    {MessageKind::LeastSquaresPositionCount,
     W("least squares needs at least four positions, got %1"), "0"},
    {MessageKind::PositionRateUnusable, W("position %1 has no usable rate or no positive variance"),
     "0"},
    {MessageKind::RateModelUndetermined,
     W("the positions' angles and times do not determine the rate model"), ""},
    {MessageKind::AccelerometerPositionCount,
     W("the accelerometer fit needs at least three positions, got %1"), "0"},
    {MessageKind::PositionAccelerometerUnusable,
     W("position %1 has no usable accelerometer means or no positive variance"), "0"},
    {MessageKind::AccelerometerSpreadTooSmall,
     W("the frame positions are not spread enough in angle to fit the accelerometers"), ""},
    {MessageKind::QuadrantWeak,
     W("quadrant: R cos A cos θ is %1 σ from zero; the azimuth may be %2° (180° − A)"), "12"},
    {MessageKind::QuadrantWeakMirrored,
     W("quadrant: R cos A cos θ is %1 σ from zero; the formulas gave %2° (180° − A)"), "12"},
    {MessageKind::QuadrantTaken,
     W("quadrant: %1° taken for %2°, nearer the neighbouring stations' %3°"), "222"},
    {MessageKind::QuadrantKept,
     W("quadrant: %1° kept; the neighbouring stations give %2° (the mirror %3° would have to lie "
       "%4° nearer)"),
     "2221"},
    {MessageKind::QuadrantUserMirror,
     W("quadrant: %1° set by the user (180° − A of the formulas' %2°)"), "22"},
    {MessageKind::QuadrantUserFormula,
     W("quadrant: %1°, the formulas' branch, set by the user (not %2°)"), "22"},
    {MessageKind::EarthRateCheck, W("Earth rate: %1 °/h off (%2 σ)"), "41"},
    {MessageKind::RateResidual, W("residual: position %1 off by %2 °/h"), "04"},
    {MessageKind::GravityCheck, W("gravity: %1 mg off the normal gravity (limit %2 mg)"), "22"},
    {MessageKind::AnglesOffNominal,
     W("angles: a position %1° off the nominal 90° steps (limit %2°); the closed form takes the "
       "nominal ones, the error that costs is in σ"),
     "22"},
    {MessageKind::SpanNoStationBefore,
     W("no solved, inclined station before the span: not integrated"), ""},
    {MessageKind::SpanClosed, W("closed on the station after the span"), ""},
    {MessageKind::SpanOpenClosureOff, W("open-ended (closure switched off)"), ""},
    {MessageKind::SpanOpenNoStationAfter, W("open-ended: no solved station after the span"), ""},
    {MessageKind::SpanSettingsOutOfRange, W("continuous survey settings out of range"), ""},
    {MessageKind::SpanTooShort, W("the span in motion is too short to integrate"), ""},
    {MessageKind::SpanNoTimeStep, W("no time step in the span"), ""},
    {MessageKind::SpanNoUsableSamples,
     W("no usable gyro, accelerometer or depth sample in the span"), ""},
    {MessageKind::SpanSingular,
     W("singular (inclination or frame toolface) from %1 m to %2 m: azimuth held, not integrated"),
     "11"},
    {MessageKind::SpanSingularToEnd,
     W("singular from %1 m to the end of the span at %2 m: azimuth held, not integrated"), "11"},
    {MessageKind::ClosureMisfit, W("closure misfit %1° is beyond 3σ (%2°)"), "33"},
    {MessageKind::DepthJump, W("depth: jumps by %1 m at %2 m (pass from %3 m)"), "211"},
    {MessageKind::DepthReversal, W("depth: the pass from %1 m goes back by %2 m at %3 m"), "121"},
    {MessageKind::TemperatureReversal,
     W("temperature: not monotonic on the pass %1 to %2 m (back by %3 °C)"), "112"},
    {MessageKind::DepthSpikes, W("depth: %1 spikes (single samples off their neighbours) skipped"),
     "0"},
    {MessageKind::NoSurvey, W("no survey: no position uncertainty"), ""},
    {MessageKind::UncertaintyNotComputed, W("position uncertainty not computed"), ""},
    {MessageKind::RunNoSurveyPoints, W("the run has no survey points"), ""},
    {MessageKind::SurveyPointWithoutStation, W("survey point at %1 m: no solved station"), "2"},
    {MessageKind::PlanTooFewRows, W("a plan needs at least two rows (MD, inclination, azimuth)"),
     ""},
    {MessageKind::PlanPointTooFewStations, W("a point survey needs at least two stations"), ""},
    {MessageKind::PlanDepthsNotIncreasing, W("the stations' depths must increase"), ""},
    {MessageKind::PlanContinuousNeedsStations,
     W("a continuous survey needs an initial and a closing station"), ""},
    {MessageKind::ProfileTooFewPoints, W("a well profile needs at least two points"), ""},
    {MessageKind::ProfilePointNotFinite, W("profile point %1: a value is not a finite number"),
     "0"},
    {MessageKind::ProfileNegativeMd, W("profile point %1 has a negative MD"), "0"},
    {MessageKind::ProfileMdNotIncreasing, W("profile MDs must increase (point %1)"), "0"},
    {MessageKind::ProfileInclinationOutOfRange, W("profile point %1 has θ outside 0…180°"), "0"},
    // Not kinds of core: the words that join them.
    {MessageKind::None, W("; "), ""},
    {MessageKind::None, W(": "), ""},
    {MessageKind::None, W("and %1 more"), ""},
    {MessageKind::None, W("rejected: %1"), ""},
    {MessageKind::None, W("not solved: %1"), ""},
    {MessageKind::None, W("position uncertainty not stated: %1"), ""},
    {MessageKind::None, W("line %1"), ""},
    {MessageKind::None, W("warnings"), ""},
}};

constexpr std::array<WarningPattern, 31> kWarnings{{
    {WarningKind::NoVersionSection, W("no ~VERSION (~V) section; read as LAS 2.0")},
    {WarningKind::NoVersItem, W("no VERS item; read as LAS 2.0")},
    {WarningKind::UnknownVersion, W("VERS '%1' is not 1.2, 2.0 or 3.0")},
    {WarningKind::NoWrapItem, W("no WRAP item; read as WRAP NO")},
    {WarningKind::UnknownWrap, W("WRAP '%1' is neither YES nor NO; read as NO")},
    {WarningKind::UnknownDelimiter, W("DLM '%1' unknown; read as SPACE")},
    {WarningKind::SectionAfterData, W("a section after ~A, kept as text")},
    {WarningKind::SecondDataSection, W("a second ~A section, kept as text")},
    {WarningKind::SecondSection, W("a second ~%1 section, its lines added to the first")},
    {WarningKind::StrayHeaderLine, W("header line without '.' or ':', ignored: '%1'")},
    {WarningKind::RepeatedMnemonic, W("mnemonic '%1' repeated; read as '%2'")},
    {WarningKind::CommaDelimited, W("the data are comma-delimited")},
    {WarningKind::RunOnSplit, W("run-on numbers '%1' split at the minus sign")},
    {WarningKind::RunOnLost, W("run-on numbers '%1' cannot be split; read as two missing values")},
    {WarningKind::RunOnTotal, W("run-on numbers on %1 values in all")},
    {WarningKind::NullNotNumber, W("NULL '%1' is not a number; ignored")},
    {WarningKind::NoNull, W("no NULL item: no value stands for missing data")},
    {WarningKind::NoData, W("the ~A section holds no data")},
    {WarningKind::StartMismatch, W("STRT %1 differs from the first index value %2")},
    {WarningKind::StopMismatch, W("STOP %1 differs from the last index value %2")},
    {WarningKind::NumberOverflow,
     W("curve '%1': '%2' is beyond the range of a double; read as missing")},
    {WarningKind::NumberOverflowTotal,
     W("%1 numbers beyond the range of a double in all, read as missing")},
    {WarningKind::LastRowCut,
     W("the last row has %1 of %2 values (the file ends inside it); dropped")},
    {WarningKind::TimeNotFirst, W("TIME is not the first curve (the index)")},
    {WarningKind::TemperatureUnusable, W("curve TEMP has no usable sample")},
    {WarningKind::TimeGap, W("a gap in time of %1 s before this row (median step %2 s)")},
    {WarningKind::TimeGapsTotal, W("%1 gaps in time in all (the first %2 reported)")},
    {WarningKind::TimeRepeated,
     W("TIME %1 s repeats the previous row (line %2); this row is dropped")},
    {WarningKind::TimeRepeatedTotal,
     W("%1 rows repeating the previous time dropped in all (the first %2 reported)")},
    {WarningKind::OverrideUnknownStation,
     W("an override for station %1, which the log does not have (%2 stations); ignored")},
    {WarningKind::TruthUnreadable, W("the truth file beside the log is not read: %1")},
}};

// Where the trajectory starts (core::TieSource: User, Log, VerticalAbove, in that order): the CLI's
// summary and the passport's "Trajectory start" word it from here; the English is io's
// tieSourceSentence (the exchange files' comments) word for word.
constexpr std::array<const char*, 3> kTieSources{
    W("tie-on given by the user"), W("tie-on from the log's TIE*"),
    W("no tie-on: the path is taken as vertical from MD 0 to the first station")};

#undef W

}  // namespace

std::span<const MessagePattern> messagePatterns() {
    return kMessages;
}

std::span<const WarningPattern> warningPatterns() {
    return kWarnings;
}

const MessagePattern* messagePattern(core::MessageKind kind) {
    if (kind == MessageKind::None)
        return nullptr;
    for (const MessagePattern& p : kMessages)
        if (p.kind == kind)
            return &p;
    return nullptr;
}

const WarningPattern* warningPattern(io::WarningKind kind) {
    for (const WarningPattern& p : kWarnings)
        if (p.kind == kind)
            return &p;
    return nullptr;
}

const char* tieSourcePattern(core::TieSource source) {
    const auto i = static_cast<std::size_t>(source);
    return i < kTieSources.size() ? kTieSources[i] : kTieSources.back();
}

}  // namespace apsida::text
