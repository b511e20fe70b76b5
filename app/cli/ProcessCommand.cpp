#include "ProcessCommand.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <system_error>

#include "app/Version.h"
#include "core/base/Units.h"
#include "core/processing/PointSurvey.h"
#include "core/processing/Processing.h"
#include "core/uncertainty/ErrorEllipse.h"
#include "core/uncertainty/OneAxisUncertainty.h"
#include "geodesy/GridProjection.h"
#include "geodesy/GridSystem.h"
#include "io/AtomicFile.h"
#include "io/CsvFormat.h"
#include "io/ExportContext.h"
#include "io/InputError.h"
#include "io/ProcessedLasWriter.h"
#include "io/RawLogReader.h"
#include "io/ResultJson.h"
#include "io/StationTable.h"
#include "io/SurveyCsvExport.h"
#include "io/TrajectoryTable.h"
#include "io/WitsmlTrajectoryWriter.h"
#include "report/GuiEnvironment.h"
#include "report/PassportReport.h"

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

/// The accuracy at the deepest point by the tool's own model (the passport states the same).
void printUncertainty(const core::ProcessedRun& r, std::ostream& out) {
    if (r.positionCovariance.empty()) {
        if (!r.uncertaintyNote.empty())
            out << "uncertainty: " << r.uncertaintyNote << '\n';
        return;
    }
    const core::TrajectoryPoint& p = r.trajectory.back();
    const core::PointAccuracy a =
        core::pointAccuracy(r.positionCovariance.back(), p.station.inclination, p.station.azimuth);
    out << "uncertainty " << core::kOneAxisModelName << " at MD "
        << formatFixed(p.station.measuredDepth, 1) << " m: 95 % horizontal ellipse "
        << formatFixed(a.horizontal.semiMajor, 2) << " x " << formatFixed(a.horizontal.semiMinor, 2)
        << " m"
        << (a.orientationDefined
                ? ", major axis at " + formatFixed(radToDeg(a.horizontal.orientation), 1) + " deg"
                : std::string{})
        << "; TVD +/- " << formatFixed(a.vertical95, 2) << " m (95 %), relative to MD "
        << formatFixed(r.trajectory.front().station.measuredDepth, 1) << " m\n";
}

std::string settingsText(const ProcessOptions& o, const core::ProcessedRun& r) {
    std::string s = "estimator " + std::string(core::toString(o.estimator)) + "\nformula " +
                    std::string(core::toString(o.formula)) + "\nstep " + formatFixed(o.step, 2) +
                    " m\ngrid " + o.grid + "\ncontinuous spans " +
                    (o.openEnded ? "open-ended" : "closed on the next station") + "\n" + r.tieNote +
                    "\nlog " + o.logPath;
    if (o.latitudeDeg)
        s += "\nlatitude " + formatFixed(*o.latitudeDeg, 6) + " deg (option)";
    return s;
}

}  // namespace

int runProcess(const ProcessOptions& options, std::ostream& out, std::ostream& err) {
    io::RawLogReadOptions read;
    read.latitudeDeg = options.latitudeDeg;
    const io::RawLogFile file = io::readRawLog(options.logPath, read);

    core::ProcessingSettings settings;
    settings.run.point.station.estimator = options.estimator;
    settings.run.point.station.formula = options.formula;
    settings.run.continuous.outputStep = options.step;
    settings.run.continuous.closeOnStations = !options.openEnded;
    settings.tieOn = options.tieOn;
    const core::Result<core::ProcessedRun> processed = core::processLog(file.log, settings);
    if (!processed)
        throw io::InputError(options.logPath, processed.error());
    const core::ProcessedRun& result = processed.value();

    // Everything is computed before anything is written; the files land together or not at all.
    const std::string stations =
        io::stationsCsv(result.run.point.stations, file.log.probe.whipstockOffset);
    std::string trajectory, gridNote;
    report::PassportInput passport;
    if (options.grid == "none") {
        trajectory =
            io::trajectoryCsv(result.trajectory, result.run.survey, result.positionCovariance);
    } else {
        const auto system = geodesy::GridSystem::parse(options.grid);
        if (!system)
            throw io::InputError("--grid", system.error());
        const auto projection = geodesy::GridProjection::create(
            system.value(), file.log.site.latitude, file.log.site.longitude);
        if (!projection)
            throw io::InputError(options.logPath,
                                 "grid " + options.grid + ": " + projection.error());
        std::vector<io::GridValues> grid;
        for (const core::TrajectoryPoint& p : result.trajectory) {
            const auto g = projection->toGridExact(p.north, p.east);
            if (!g)
                throw std::runtime_error("grid " + options.grid + ": " + g.error());
            grid.push_back({g->easting, g->northing, projection->gridAzimuth(p.station.azimuth)});
        }
        trajectory = io::trajectoryCsv(result.trajectory, result.run.survey,
                                       result.positionCovariance, grid);
        passport.grid = grid;
        passport.gridName = QString::fromStdString(projection->crsName());
        passport.wellheadGrid =
            io::GridValues{projection->wellhead().easting, projection->wellhead().northing, 0.0};
        passport.convergence = projection->convergence();
        gridNote = "grid " + projection->crsName() + ": wellhead E " +
                   formatFixed(projection->wellhead().easting, 2) + " N " +
                   formatFixed(projection->wellhead().northing, 2) + ", convergence " +
                   formatFixed(radToDeg(projection->convergence()), 4) + " deg, scale " +
                   formatFixed(projection->scale(), 6) +
                   (projection->withinAreaOfUse() ? "" : " (wellhead outside its area of use)");
    }
    // Every text first (an export can still refuse), then the passport, then the tables: a
    // failure leaves no file of this run behind.
    std::vector<std::pair<std::string, std::string>> texts = {{"stations.csv", stations},
                                                              {"trajectory.csv", trajectory}};
    if (!result.comparison.empty())
        texts.emplace_back("inrun-outrun.csv", io::comparisonCsv(result.comparison));
    std::vector<std::string> exported;
    if (!options.exports.empty()) {
        io::ExportContext context;
        context.strings = file.header.strings;
        context.site = file.log.site;
        context.grid = passport.grid;
        context.softwareVersion = apsida::kVersion;
        context.sourceFile = fs::path(options.logPath).filename().string();
        for (const std::string& format : options.exports) {
            if (format == "csv") {
                io::SurveyCsvOptions csv;
                csv.locale =
                    options.csvLocale == "comma" ? io::CsvLocale::Comma : io::CsvLocale::Point;
                texts.emplace_back("survey.csv", io::surveyCsv(result, context, csv));
            } else if (format == "las") {
                texts.emplace_back("survey.las", io::processedLas(result, context));
            } else if (format == "witsml") {
                texts.emplace_back("trajectory.xml", io::witsmlTrajectory(result, context));
            } else if (format == "json") {
                texts.emplace_back("result.json", io::resultJson(result, settings, context));
            } else {
                continue;
            }
            exported.push_back(texts.back().first);
        }
    }
    const fs::path folder = outputFolder(options, err);
    if (!options.reportPath.empty()) {
        passport.run = &result;
        passport.log = &file;
        passport.language = QString::fromStdString(options.language);
        passport.version = QString::fromUtf8(apsida::kVersion);
        passport.settingsText = QString::fromStdString(settingsText(options, result));
        QString error;
        report::ensureGuiApplication();
        if (!report::writePassport(QString::fromStdString(options.reportPath), passport, &error))
            throw std::runtime_error(error.toStdString());
    }
    io::AtomicFileSet files;
    for (const auto& [name, text] : texts)
        files.add((folder / name).string(), text);
    files.commit();

    printSummary(file, result.run.point, options, out);
    printContinuous(result.run, out);
    printComparison(result.comparison, out);
    for (const std::string& flag : result.qc.flags)
        out << "QC run: " << flag << '\n';
    if (!result.trajectory.empty())
        out << "trajectory: " << result.trajectory.size() << " points; " << result.tieNote << '\n';
    printUncertainty(result, out);
    if (!gridNote.empty())
        out << gridNote << '\n';
    if (!options.reportPath.empty())
        out << "wrote the well passport " << options.reportPath << '\n';
    for (const std::string& name : exported)
        out << "exported " << (folder / name).string() << '\n';
    out << "wrote " << (folder / "stations.csv").string() << ", "
        << (folder / "trajectory.csv").string()
        << (result.comparison.empty() ? "" : " and inrun-outrun.csv") << '\n';
    return 0;
}

}  // namespace apsida::cli
