#include "run/Outputs.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "io/AtomicFile.h"
#include "io/NumberParsing.h"
#include "io/ProcessedLasWriter.h"
#include "io/ResultJson.h"
#include "io/StationTable.h"
#include "io/TrajectoryTable.h"
#include "io/WitsmlTrajectoryWriter.h"
#include "run/PassportModule.h"
#include "run/Version.h"

namespace apsida::run {

namespace fs = std::filesystem;

std::optional<ExportFormat> exportFormatFromString(std::string_view name) {
    for (ExportFormat f : kAllExports)
        if (toString(f) == name)
            return f;
    return std::nullopt;
}

std::string_view toString(ExportFormat format) {
    switch (format) {
        case ExportFormat::Csv:
            return "csv";
        case ExportFormat::Las:
            return "las";
        case ExportFormat::Witsml:
            return "witsml";
        case ExportFormat::Json:
            return "json";
    }
    return "json";
}

std::string_view exportFileName(ExportFormat format) {
    switch (format) {
        case ExportFormat::Csv:
            return "survey.csv";
        case ExportFormat::Las:
            return "survey.las";
        case ExportFormat::Witsml:
            return "trajectory.xml";
        case ExportFormat::Json:
            return "result.json";
    }
    return "result.json";
}

io::ExportContext exportContext(const Run& run) {
    io::ExportContext context;
    context.strings = run.log->header.strings;
    if (!run.settings.well.pad.empty())
        context.strings.location = run.settings.well.pad;  // the project's pad wins
    context.site = run.site;
    if (run.grid)
        context.grid = run.grid->values;
    context.softwareVersion = kVersion;
    context.sourceFile = run.description.logName;
    context.description = run.description;
    context.warnings = run.warnings;
    return context;
}

std::string exportText(const Run& run, ExportFormat format, io::CsvLocale csvLocale) {
    const io::ExportContext context = exportContext(run);
    switch (format) {
        case ExportFormat::Csv: {
            io::SurveyCsvOptions options;
            options.locale = csvLocale;
            return io::surveyCsv(run.result, context, options);
        }
        case ExportFormat::Las:
            return io::processedLas(run.result, context);
        case ExportFormat::Witsml: {
            // The project's vertical-section azimuth (true north, as the trajectory is written):
            // aziVertSect and each station's vertSect. Without one the file states none and a
            // reader takes its own (the passport's is the bottom's direction).
            io::WitsmlOptions options;
            options.verticalSectionAzimuth = run.description.sectionAzimuth;
            return io::witsmlTrajectory(run.result, context, options);
        }
        case ExportFormat::Json:
            return io::resultJson(run.result, processingSettings(run.settings, run.overrides),
                                  context);
    }
    throw std::logic_error("unknown export format");
}

std::int64_t processedAt(const OutputRequest& request) {
    if (request.processedAt)
        return *request.processedAt;
    if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch != nullptr)
        if (const auto v = io::parseDouble(epoch); v && *v >= 0.0)
            return static_cast<std::int64_t>(*v);
    return std::chrono::duration_cast<std::chrono::seconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

std::vector<OutputFile> renderOutputs(const Run& run, const OutputRequest& request) {
    const fs::path folder(request.folder);
    const core::ProcessedRun& r = run.result;
    std::vector<OutputFile> files;
    const auto add = [&](std::string_view name, std::string bytes) {
        files.push_back({(folder / name).string(), std::move(bytes)});
    };
    add("stations.csv", io::stationsCsv(r.run.point.stations, run.log->log.probe.whipstockOffset));
    add("trajectory.csv",
        run.grid ? io::trajectoryCsv(r.trajectory, r.run.survey, r.accuracy, run.grid->values)
                 : io::trajectoryCsv(r.trajectory, r.run.survey, r.accuracy));
    if (!r.comparison.empty())
        add("inrun-outrun.csv", io::comparisonCsv(r.comparison));
    for (ExportFormat f : kAllExports) {
        const bool asked =
            f == ExportFormat::Json ||
            std::find(request.exports.begin(), request.exports.end(), f) != request.exports.end();
        if (asked)
            add(exportFileName(f), exportText(run, f, request.csvLocale));
    }
    if (!request.passportPath.empty())
        files.push_back(
            {request.passportPath, renderPassport(run, request.language, processedAt(request))});
    return files;
}

std::vector<std::string> commitFiles(const std::string& folder,
                                     const std::vector<OutputFile>& files) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw std::runtime_error(folder + ": cannot create the folder: " + ec.message());
    io::AtomicFileSet set;
    std::vector<std::string> paths;
    for (const OutputFile& f : files) {
        set.add(f.path, f.bytes);
        paths.push_back(f.path);
    }
    set.commit();
    return paths;
}

std::vector<std::string> writeOutputs(const Run& run, const OutputRequest& request) {
    return commitFiles(request.folder, renderOutputs(run, request));
}

}  // namespace apsida::run
