#include "ProcessCommand.h"

#include <unistd.h>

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

void printSummary(const run::Run& run, const text::Wording& w, std::ostream& out) {
    const io::RawLogFile& file = *run.log;
    const core::PointSurvey& survey = run.result.run.point;
    const io::RunDescription& d = run.description;
    const core::RawSamples& s = file.log.samples;
    out << file.path << ": " << s.size() << " samples, " << formatFixed(s.time.front(), 1) << " to "
        << formatFixed(s.time.back(), 1) << " s; latitude " << formatDegrees(d.latitudeUsed, 6)
        << " deg (" << (d.latitudeFromSettings ? "--latitude" : "LATI");
    // Both where they differ: the log keeps its own value, the option is the processing's.
    if (d.latitudeFromSettings && d.latitudeOfLog && *d.latitudeOfLog != d.latitudeUsed)
        out << "; the log's LATI " << formatDegrees(*d.latitudeOfLog, 6) << " deg";
    out << "); estimator " << core::toString(d.estimator) << ", formula "
        << core::toString(d.formula) << '\n';
    for (const io::RawLogTimeGap& gap : file.timeGaps)
        out << "  gap in time at line " << gap.line << ": " << formatFixed(gap.seconds, 3)
            << " s\n";
    std::size_t ok = 0;
    std::map<std::string, int> formulas;
    for (const core::StationReport& r : survey.stations) {
        if (r.ok) {
            ++ok;
            ++formulas[std::string(core::toString(r.result->formula))];
        }
    }
    out << "stations: " << survey.stations.size() << " found, " << ok << " solved, "
        << survey.stations.size() - ok << " rejected";
    for (const auto& [name, count] : formulas)
        out << "; " << name << ' ' << count;
    out << "\nstops without frame turns: " << survey.segmentation.stops.size()
        << "; spans in motion: " << survey.segmentation.moving.size() << '\n';
    int number = 0;
    std::size_t flagged = 0;
    for (const core::StationReport& r : survey.stations) {
        ++number;
        out << "  " << number << "  md " << formatFixed(r.segment.depth, 2) << " m  ";
        if (!r.ok) {
            out << "REJECTED: " << say(w.messages(r.reason)) << '\n';
            continue;
        }
        const core::StationResult& q = *r.result;
        out << "inc " << formatDegrees(q.inclination.value, 2) << "  ";
        if (q.azimuthDefined)
            out << "az " << formatDegrees(q.azimuth.value, 2) << " +- "
                << formatDegrees(q.azimuth.sigma, 2) << " (" << core::toString(q.formula)
                << ")  TF " << formatDegrees(q.housingToolface.value, 1) << "  ";
        else
            out << "vertical  ";
        out << "heading " << formatDegrees(q.housingHeading.value, 2) << " +- "
            << formatDegrees(q.housingHeading.sigma, 2) << '\n';
        if (!r.flags.empty())
            ++flagged;
        for (const core::Message& flag : r.flags)
            out << "     QC " << say(w.message(flag)) << '\n';
    }
    out << "QC: "
        << (flagged == 0 ? std::string("no flags")
                         : std::to_string(flagged) + " station(s) flagged")
        << '\n';
}

void printContinuous(const core::RunSurvey& run, const text::Wording& w, std::ostream& out) {
    for (const core::ContinuousSpanReport& c : run.continuous) {
        out << "continuous " << formatFixed(c.span.startDepth, 1) << " to "
            << formatFixed(c.span.endDepth, 1) << " m: ";
        if (!c.solved) {
            out << "NOT SOLVED: " << say(w.message(c.reason)) << '\n';
            continue;
        }
        const core::ContinuousResult& r = *c.result;
        out << r.points.size() << " points, " << say(w.message(c.reason));
        if (r.closure.closed)
            out << "; misfit " << formatDegrees(r.closure.misfit, 3) << " +- "
                << formatDegrees(r.closure.misfitSigma, 3) << " deg, initial azimuth "
                << "corrected by " << formatDegrees(-r.closure.initialAzimuthCorrection, 3)
                << " deg";
        if (!r.points.empty())
            out << "; sigma A at the end " << formatDegrees(r.points.back().azimuthSigma, 3)
                << " deg";
        out << '\n';
        for (const core::Message& flag : r.flags)
            out << "     QC " << say(w.message(flag)) << '\n';
    }
}

void printComparison(const std::vector<core::ComparisonRow>& rows, std::ostream& out) {
    if (rows.empty())
        return;
    std::size_t accepted = 0;
    double worstInc = 0.0, worstAz = 0.0;
    for (const core::ComparisonRow& r : rows) {
        accepted += r.accepted ? 1 : 0;
        worstInc = std::max(worstInc, std::abs(r.inclinationDifference));
        worstAz = std::max(worstAz, std::abs(r.azimuthDifference));
    }
    out << "in-run / out-run: " << rows.size() << " depths compared, " << accepted
        << " within the acceptance (dInc <= 0.23, dAz <= 1.0 deg above 10 deg, 5.0 below); "
        << "largest dInc " << formatDegrees(worstInc, 3) << ", dAz " << formatDegrees(worstAz, 3)
        << " deg\n";
}

/// The accuracy at the deepest point by the tool's own model (the passport states the same).
void printUncertainty(const core::ProcessedRun& r, const text::Wording& w, std::ostream& out) {
    if (r.accuracy.empty()) {
        if (!r.uncertaintyNote.empty())
            out << "uncertainty: " << say(w.messages(r.uncertaintyNote)) << '\n';
        return;
    }
    const core::TrajectoryPoint& p = r.trajectory.back();
    const core::PointAccuracy& a = r.accuracy.back();
    out << "uncertainty " << core::kOneAxisModelName << " at MD "
        << formatFixed(p.station.measuredDepth, 1) << " m: 95 % horizontal ellipse "
        << formatFixed(a.horizontal.semiMajor, 2) << " x " << formatFixed(a.horizontal.semiMinor, 2)
        << " m"
        << (a.orientationDefined
                ? ", major axis at " + formatDegrees(a.horizontal.orientation, 1) + " deg"
                : std::string{})
        << "; TVD +/- " << formatFixed(a.vertical95, 2) << " m (95 %), relative to MD "
        << formatFixed(r.trajectory.front().station.measuredDepth, 1) << " m\n";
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

    // The summary is English; the warnings' text after the untranslated "warning: KIND:" is in
    // the language of --lang (cli.md "Warnings").
    const text::Wording english(QStringLiteral("en"));
    printSummary(processed, english, out);
    printContinuous(result.run, english, out);
    printComparison(result.comparison, out);
    for (const core::Message& flag : result.qc.flags)
        out << "QC run: " << say(english.message(flag)) << '\n';
    if (!result.trajectory.empty())
        out << "trajectory: " << result.trajectory.size() << " points; "
            << io::tieSourceSentence(result.tieSource) << '\n';
    printUncertainty(result, english, out);
    if (processed.grid) {
        const run::GridTrajectory& g = *processed.grid;
        out << "grid " << g.crsName << ": wellhead E " << formatFixed(g.wellhead.easting, 2)
            << " N " << formatFixed(g.wellhead.northing, 2) << ", convergence "
            << formatDegrees(g.convergence, 4) << " deg, scale " << formatFixed(g.scale, 6)
            << (g.withinAreaOfUse ? "" : " (wellhead outside its area of use)") << '\n';
    }
    for (const std::string& path : written)
        out << "wrote " << path << '\n';
    out.flush();
    printWarnings(processed, text::Wording(QString::fromStdString(outputs.language)), err);
    return 0;
}

}  // namespace apsida::cli
