#include "ProcessCommand.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <system_error>

#include "core/MinimumCurvature.h"
#include "core/PointSurvey.h"
#include "core/RunComparison.h"
#include "core/RunQc.h"
#include "core/RunSurvey.h"
#include "core/Units.h"
#include "io/AtomicFile.h"
#include "io/CsvFormat.h"
#include "io/InputError.h"
#include "io/RawLogReader.h"
#include "io/StationTable.h"
#include "io/TrajectoryTable.h"

namespace apsida::cli {

namespace fs = std::filesystem;
using core::units::radToDeg;
using io::formatFixed;

namespace {

/// The folder the results go to: the option, else `<stem>-apsida/` beside the log, else the same
/// name in the current folder when the log's folder is not writable.
fs::path outputFolder(const ProcessOptions& options, std::ostream& err) {
    if (!options.outDir.empty()) {
        std::error_code ec;
        fs::create_directories(options.outDir, ec);
        if (ec)
            throw std::runtime_error(options.outDir +
                                     ": cannot create the folder: " + ec.message());
        return options.outDir;
    }
    const fs::path log(options.logPath);
    const std::string name = log.stem().string() + "-apsida";
    const fs::path beside = log.parent_path() / name;
    std::error_code ec;
    fs::create_directories(beside, ec);
    if (!ec && ::access(beside.c_str(), W_OK) == 0)
        return beside;
    err << "apsida-cli: " << beside.string() << " is not writable; writing to ./" << name << '\n';
    fs::create_directories(name, ec);
    if (ec)
        throw std::runtime_error(name + ": cannot create the folder: " + ec.message());
    return name;
}

void printSummary(const io::RawLogFile& file, const core::PointSurvey& survey,
                  const ProcessOptions& options, std::ostream& out) {
    const core::RawSamples& s = file.log.samples;
    out << file.path << ": " << s.size() << " samples, " << formatFixed(s.time.front(), 1) << " to "
        << formatFixed(s.time.back(), 1) << " s; latitude "
        << formatFixed(radToDeg(file.log.site.latitude), 6) << " deg ("
        << (file.latitudeFromOption ? "--latitude" : "LATI") << "); estimator "
        << core::toString(options.estimator) << ", formula " << core::toString(options.formula)
        << '\n';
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
            out << "REJECTED: " << r.reason << '\n';
            continue;
        }
        const core::StationResult& q = *r.result;
        out << "inc " << formatFixed(radToDeg(q.inclination.value), 2) << "  ";
        if (q.azimuthDefined)
            out << "az " << formatFixed(radToDeg(q.azimuth.value), 2) << " +- "
                << formatFixed(radToDeg(q.azimuth.sigma), 2) << " (" << core::toString(q.formula)
                << ")  TF " << formatFixed(radToDeg(q.housingToolface.value), 1) << "  ";
        else
            out << "vertical  ";
        out << "heading " << formatFixed(radToDeg(q.housingHeading.value), 2) << " +- "
            << formatFixed(radToDeg(q.housingHeading.sigma), 2) << '\n';
        if (!r.flags.empty())
            ++flagged;
        for (const std::string& flag : r.flags)
            out << "     QC " << flag << '\n';
    }
    out << "QC: "
        << (flagged == 0 ? std::string("no flags")
                         : std::to_string(flagged) + " station(s) flagged")
        << '\n';
}

void printContinuous(const core::RunSurvey& run, std::ostream& out) {
    for (const core::ContinuousSpanReport& c : run.continuous) {
        out << "continuous " << formatFixed(c.span.startDepth, 1) << " to "
            << formatFixed(c.span.endDepth, 1) << " m: ";
        if (!c.solved) {
            out << "NOT SOLVED: " << c.reason << '\n';
            continue;
        }
        const core::ContinuousResult& r = *c.result;
        out << r.points.size() << " points, " << c.reason;
        if (r.closure.closed)
            out << "; misfit " << formatFixed(radToDeg(r.closure.misfit), 3) << " +- "
                << formatFixed(radToDeg(r.closure.misfitSigma), 3) << " deg, initial azimuth "
                << "corrected by " << formatFixed(-radToDeg(r.closure.initialAzimuthCorrection), 3)
                << " deg";
        if (!r.points.empty())
            out << "; sigma A at the end " << formatFixed(radToDeg(r.points.back().azimuthSigma), 3)
                << " deg";
        out << '\n';
        for (const std::string& flag : r.flags)
            out << "     QC " << flag << '\n';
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
        << "largest dInc " << formatFixed(radToDeg(worstInc), 3) << ", dAz "
        << formatFixed(radToDeg(worstAz), 3) << " deg\n";
}

}  // namespace

int runProcess(const ProcessOptions& options, std::ostream& out, std::ostream& err) {
    io::RawLogReadOptions read;
    read.latitudeDeg = options.latitudeDeg;
    const io::RawLogFile file = io::readRawLog(options.logPath, read);

    core::RunSettings settings;
    settings.point.station.estimator = options.estimator;
    settings.point.station.formula = options.formula;
    settings.continuous.outputStep = options.step;
    settings.continuous.closeOnStations = !options.openEnded;
    const core::Result<core::RunSurvey> run = core::processRun(file.log, settings);
    if (!run)
        throw std::runtime_error(options.logPath + ": " + run.error());
    const core::PointSurvey* survey = &run->point;

    // Everything is computed before anything is written; the files land together or not at all.
    const std::string stations = io::stationsCsv(survey->stations, file.log.probe.whipstockOffset);
    const std::vector<core::SurveyStation> points = core::surveyStations(run->survey);
    std::string trajectory = io::trajectoryCsv(std::span<const core::TrajectoryPoint>{},
                                               std::span<const core::SurveyPoint>{});
    std::string tieNote;
    if (!points.empty()) {
        std::optional<core::TieOn> tie = options.tieOn ? options.tieOn : file.log.probe.tieOn;
        if (tie) {
            tieNote = options.tieOn ? "tie-on from --tie-on" : "tie-on from the log's TIE*";
        } else {
            tie = core::TieOn{points.front().measuredDepth,
                              points.front().measuredDepth,
                              0.0,
                              0.0,
                              std::nullopt,
                              std::nullopt};
            tieNote = "no tie-on: the path is taken as vertical from MD 0 to the first station";
        }
        const auto path = core::minimumCurvature(points, tie);
        if (!path)
            throw io::InputError(options.logPath, path.error());
        trajectory = io::trajectoryCsv(path.value(), run->survey);
    }
    const fs::path folder = outputFolder(options, err);
    const std::vector<core::ComparisonRow> comparison = core::compareInRunOutRun(*run);
    const core::RunQc qc = core::checkRun(file.log.samples, run->point.segmentation);
    io::AtomicFileSet files;
    files.add((folder / "stations.csv").string(), stations);
    files.add((folder / "trajectory.csv").string(), trajectory);
    if (!comparison.empty())
        files.add((folder / "inrun-outrun.csv").string(), io::comparisonCsv(comparison));
    files.commit();

    printSummary(file, *survey, options, out);
    printContinuous(*run, out);
    printComparison(comparison, out);
    for (const std::string& flag : qc.flags)
        out << "QC run: " << flag << '\n';
    if (!tieNote.empty())
        out << "trajectory: " << points.size() << " stations; " << tieNote << '\n';
    out << "wrote " << (folder / "stations.csv").string() << ", "
        << (folder / "trajectory.csv").string()
        << (comparison.empty() ? "" : " and inrun-outrun.csv") << '\n';
    return 0;
}

}  // namespace apsida::cli
