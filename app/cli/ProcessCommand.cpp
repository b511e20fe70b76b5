#include "ProcessCommand.h"

#include <unistd.h>

#include <QtGlobal>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <system_error>

#include "core/base/Units.h"
#include "core/uncertainty/OneAxisUncertainty.h"
#include "io/CsvFormat.h"
#include "io/InputError.h"
#include "io/RunDescription.h"
#include "io/Warning.h"
#include "run/Run.h"
#include "text/Wording.h"

namespace apsida::cli {

namespace fs = std::filesystem;
using io::formatDegrees;
using io::formatFixed;

namespace {

std::string say(const QString& text) {
    return text.toStdString();
}

// The summary's words: English sources of the context "apsida::cli" in the text library's
// catalogues (resources/translations/apsida_text_*.ts), worded in the language of --lang. The
// English catalogue holds each source as it is, so `--lang en` prints what the summary always
// printed (scripts read it; tests/cli/ProcessSummaryTest.cpp pins it).
#define T(s) QT_TRANSLATE_NOOP("apsida::cli", s)
constexpr const char* kContext = "apsida::cli";

/// The summary's patterns in the wording's language, their %1 … %9 filled in one pass (a value
/// holding "%2", a path, stays as it is).
class Words {
  public:
    explicit Words(const text::Wording& w) : w_(w) {}

    [[nodiscard]] const text::Wording& wording() const { return w_; }

    template <typename... Args>
    [[nodiscard]] std::string operator()(const char* pattern, const Args&... args) const {
        const QString p = w_.translate(kContext, pattern);
        if constexpr (sizeof...(Args) == 0)
            return say(p);
        else
            return say(p.arg(QString::fromStdString(std::string(args))...));
    }

  private:
    const text::Wording& w_;
};

/// A code the summary prints as it is in English (the estimator's, the formula's) in the wording's
/// language.
std::string code(const Words& t, std::string_view value) {
    static constexpr const char* kCodes[] = {T("lsq"),  T("corrected"), T("paper"),
                                             T("auto"), T("rule"),      T("sin"),
                                             T("tg"),   T("ml"),        T("vertical")};
    for (const char* c : kCodes)
        if (value == c)
            return t(c);
    return std::string(value);
}

/// The folder the results go to: the option, else `<stem>-apsida/` beside the log, else the same
/// name in the current folder when the log's folder is not writable. Nothing is created here:
/// run::writeOutputs creates it with the files.
fs::path outputFolder(const ProcessRequest& request, std::ostream& err) {
    if (!request.outDir.empty())
        return request.outDir;
    const fs::path log(request.logPath);
    const std::string name = log.stem().string() + "-apsida";
    const fs::path parent = log.parent_path().empty() ? fs::path(".") : log.parent_path();
    const fs::path beside = parent / name;
    const bool writable = fs::exists(beside) ? ::access(beside.c_str(), W_OK) == 0
                                             : ::access(parent.c_str(), W_OK) == 0;
    if (writable)
        return log.parent_path() / name;
    err << "apsida-cli: " << beside.string() << " is not writable; writing to ./" << name << '\n';
    return name;
}

void printSummary(const run::Run& run, const Words& t, std::ostream& out) {
    const text::Wording& w = t.wording();
    const io::RawLogFile& file = *run.log;
    const core::PointSurvey& survey = run.result.run.point;
    const io::RunDescription& d = run.description;
    const core::RawSamples& s = file.log.samples;
    out << t(T("%1: %2 samples, %3 to %4 s; latitude %5 deg (%6"), file.path,
             std::to_string(s.size()), formatFixed(s.time.front(), 1),
             formatFixed(s.time.back(), 1), formatDegrees(d.latitudeUsed, 6),
             d.latitudeFromSettings ? t(T("--latitude")) : t(T("LATI")));
    // Both where they differ: the log keeps its own value, the option is the processing's.
    if (d.latitudeFromSettings && d.latitudeOfLog && *d.latitudeOfLog != d.latitudeUsed)
        out << t(T("; the log's LATI %1 deg"), formatDegrees(*d.latitudeOfLog, 6));
    out << t(T("); estimator %1, formula %2"), code(t, core::toString(d.estimator)),
             code(t, core::toString(d.formula)))
        << '\n';
    for (const io::RawLogTimeGap& gap : file.timeGaps)
        out << t(T("  gap in time at line %1: %2 s"), std::to_string(gap.line),
                 formatFixed(gap.seconds, 3))
            << '\n';
    std::size_t ok = 0;
    std::map<std::string, int> formulas;
    for (const core::StationReport& r : survey.stations) {
        if (r.ok) {
            ++ok;
            ++formulas[std::string(core::toString(r.result->formula))];
        }
    }
    out << t(T("stations: %1 found, %2 solved, %3 rejected"),
             std::to_string(survey.stations.size()), std::to_string(ok),
             std::to_string(survey.stations.size() - ok));
    for (const auto& [name, count] : formulas)
        out << "; " << code(t, name) << ' ' << count;
    out << '\n'
        << t(T("stops without frame turns: %1; spans in motion: %2"),
             std::to_string(survey.segmentation.stops.size()),
             std::to_string(survey.segmentation.moving.size()))
        << '\n';
    int number = 0;
    std::size_t flagged = 0;
    for (const core::StationReport& r : survey.stations) {
        ++number;
        out << t(T("  %1  md %2 m  "), std::to_string(number), formatFixed(r.segment.depth, 2));
        if (!r.ok) {
            out << t(T("REJECTED: %1"), say(w.messages(r.reason))) << '\n';
            continue;
        }
        const core::StationResult& q = *r.result;
        out << t(T("inc %1  "), formatDegrees(q.inclination.value, 2));
        if (q.azimuthDefined)
            out << t(T("az %1 +- %2 (%3)  TF %4  "), formatDegrees(q.azimuth.value, 2),
                     formatDegrees(q.azimuth.sigma, 2), code(t, core::toString(q.formula)),
                     formatDegrees(q.housingToolface.value, 1));
        else
            out << t(T("vertical  "));
        out << t(T("heading %1 +- %2"), formatDegrees(q.housingHeading.value, 2),
                 formatDegrees(q.housingHeading.sigma, 2))
            << '\n';
        if (!r.flags.empty())
            ++flagged;
        for (const core::Message& flag : r.flags)
            out << t(T("     QC %1"), say(w.message(flag))) << '\n';
    }
    out << (flagged == 0 ? t(T("QC: no flags"))
                         : t(T("QC: %1 station(s) flagged"), std::to_string(flagged)))
        << '\n';
}

void printContinuous(const core::RunSurvey& run, const Words& t, std::ostream& out) {
    const text::Wording& w = t.wording();
    for (const core::ContinuousSpanReport& c : run.continuous) {
        out << t(T("continuous %1 to %2 m: "), formatFixed(c.span.startDepth, 1),
                 formatFixed(c.span.endDepth, 1));
        if (!c.solved) {
            out << t(T("NOT SOLVED: %1"), say(w.message(c.reason))) << '\n';
            continue;
        }
        const core::ContinuousResult& r = *c.result;
        out << t(T("%1 points, %2"), std::to_string(r.points.size()), say(w.message(c.reason)));
        if (r.closure.closed)
            out << t(T("; misfit %1 +- %2 deg, initial azimuth corrected by %3 deg"),
                     formatDegrees(r.closure.misfit, 3), formatDegrees(r.closure.misfitSigma, 3),
                     formatDegrees(-r.closure.initialAzimuthCorrection, 3));
        if (!r.points.empty())
            out << t(T("; sigma A at the end %1 deg"),
                     formatDegrees(r.points.back().azimuthSigma, 3));
        out << '\n';
        for (const core::Message& flag : r.flags)
            out << t(T("     QC %1"), say(w.message(flag))) << '\n';
    }
}

void printComparison(const std::vector<core::ComparisonRow>& rows, const Words& t,
                     std::ostream& out) {
    if (rows.empty())
        return;
    std::size_t accepted = 0, stated = 0, expected = 0;
    double worstInc = 0.0, worstAz = 0.0;
    for (const core::ComparisonRow& r : rows) {
        accepted += r.accepted ? 1 : 0;
        stated += r.expectedStated ? 1 : 0;
        expected += r.expectedStated && r.withinExpected ? 1 : 0;
        worstInc = std::max(worstInc, std::abs(r.inclinationDifference));
        worstAz = std::max(worstAz, std::abs(r.azimuthDifference));
    }
    out << t(T("in-run / out-run: %1 depths compared, %2 within the acceptance (dInc <= 0.23, "
               "dAz <= 1.0 deg above 10 deg, 5.0 below); largest dInc %3, dAz %4 deg"),
             std::to_string(rows.size()), std::to_string(accepted), formatDegrees(worstInc, 3),
             formatDegrees(worstAz, 3))
        << '\n';
    // The expected band (core::expectComparison): a line of its own after the acceptance's, so
    // that the acceptance's line reads as it always did.
    if (stated > 0)
        out << t(T("in-run / out-run: %1 of %2 depths within the expected +-2 sigma of both runs "
                   "(the tool's constants counted once)"),
                 std::to_string(expected), std::to_string(stated))
            << '\n';
}

/// The accuracy at the deepest point by the tool's own model (the passport states the same).
void printUncertainty(const core::ProcessedRun& r, const Words& t, std::ostream& out) {
    const text::Wording& w = t.wording();
    if (r.accuracy.empty()) {
        if (!r.uncertaintyNote.empty())
            out << t(T("uncertainty: %1"), say(w.messages(r.uncertaintyNote))) << '\n';
        return;
    }
    const core::TrajectoryPoint& p = r.trajectory.back();
    const core::PointAccuracy& a = r.accuracy.back();
    out << t(T("uncertainty %1 at MD %2 m: 95 % horizontal ellipse %3 x %4 m"),
             core::kOneAxisModelName, formatFixed(p.station.measuredDepth, 1),
             formatFixed(a.horizontal.semiMajor, 2), formatFixed(a.horizontal.semiMinor, 2));
    if (a.orientationDefined)
        out << t(T(", major axis at %1 deg"), formatDegrees(a.horizontal.orientation, 1));
    out << t(T("; TVD +/- %1 m (95 %), relative to MD %2 m"), formatFixed(a.vertical95, 2),
             formatFixed(r.trajectory.front().station.measuredDepth, 1))
        << '\n';
}

/// After the summary, on standard error (cli.md "Warnings"): "FILE:LINE: warning: KIND: what",
/// the kind's stable code untranslated and its text in the wording's language, at most
/// kShownWarnings, then "FILE: warning: and N more"; result.json lists them all.
void printWarnings(const run::Run& run, const text::Wording& w, std::ostream& err) {
    const std::vector<io::Warning>& warnings = run.warnings;
    for (std::size_t i = 0; i < warnings.size() && i < kShownWarnings; ++i)
        err << io::warningLine(warnings[i], std::string(io::warningCode(warnings[i].kind)) + ": " +
                                                say(w.warning(warnings[i])))
            << '\n';
    if (warnings.size() > kShownWarnings) {
        io::Warning more;
        more.file = run.log->path;
        err << io::warningLine(more, say(w.andMore(warnings.size() - kShownWarnings))) << '\n';
    }
}

}  // namespace

int runProcess(const ProcessRequest& request, std::ostream& out, std::ostream& err) {
    const auto log = run::readLog(request.logPath, request.settings);
    const run::Run processed = run::process(log, request.settings, {});
    const core::ProcessedRun& result = processed.result;

    // Everything is computed before anything is written; the files land together or not at all.
    run::OutputRequest outputs = request.outputs;
    outputs.folder = outputFolder(request, err).string();
    const std::vector<std::string> written = run::writeOutputs(processed, outputs);

    // The summary and the warnings' text after the untranslated "warning: KIND:" are in the
    // language of --lang (cli.md "Warnings"); English by default.
    const text::Wording wording(QString::fromStdString(outputs.language));
    const Words t(wording);
    printSummary(processed, t, out);
    printContinuous(result.run, t, out);
    printComparison(result.comparison, t, out);
    for (const core::Message& flag : result.qc.flags)
        out << t(T("QC run: %1"), say(wording.message(flag))) << '\n';
    if (!result.trajectory.empty())
        out << t(T("trajectory: %1 points; %2"), std::to_string(result.trajectory.size()),
                 say(wording.tieSource(result.tieSource)))
            << '\n';
    printUncertainty(result, t, out);
    if (processed.grid) {
        const run::GridTrajectory& g = *processed.grid;
        out << t(T("grid %1: wellhead E %2 N %3, convergence %4 deg, scale %5"), g.crsName,
                 formatFixed(g.wellhead.easting, 2), formatFixed(g.wellhead.northing, 2),
                 formatDegrees(g.convergence, 4), formatFixed(g.scale, 6))
            << (g.withinAreaOfUse ? std::string() : t(T(" (wellhead outside its area of use)")))
            << '\n';
    }
    for (const std::string& path : written)
        out << t(T("wrote %1"), path) << '\n';
    out.flush();
    printWarnings(processed, wording, err);
    return 0;
}

}  // namespace apsida::cli
