#pragma once
// What a run writes, from one dispatch for both front ends: the tables of shared/spec/cli.md
// (stations.csv, trajectory.csv, inrun-outrun.csv when the well was surveyed twice), result.json
// (always), the exports asked for (survey.csv, survey.las, trajectory.xml) and the well passport.
// Everything is computed first and committed together: a failure leaves none of them behind.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/ExportContext.h"
#include "io/SurveyCsvExport.h"
#include "run/Run.h"

namespace apsida::run {

enum class ExportFormat { Csv, Las, Witsml, Json };

/// "csv", "las", "witsml", "json"; none for anything else (an unknown format is refused, never
/// skipped).
std::optional<ExportFormat> exportFormatFromString(std::string_view name);
std::string_view toString(ExportFormat format);
/// The file an export is written to inside the output folder.
std::string_view exportFileName(ExportFormat format);
/// Every format, in the order they are written.
inline constexpr ExportFormat kAllExports[] = {ExportFormat::Csv, ExportFormat::Las,
                                               ExportFormat::Witsml, ExportFormat::Json};

struct OutputRequest {
    std::string folder;  ///< the tables, result.json and the exports go here
    /// Beside the tables and result.json (json may be named; result.json is written anyway).
    std::vector<ExportFormat> exports;
    std::string passportPath;                        ///< the well passport (PDF); empty: none
    std::string language = "en";                     ///< of the passport: en or ru
    io::CsvLocale csvLocale = io::CsvLocale::Point;  ///< of survey.csv
    /// When the run was processed, stated in the passport [s since 1970, UTC]; none: the
    /// environment's SOURCE_DATE_EPOCH if set (reproducible outputs), else now.
    std::optional<std::int64_t> processedAt;
};

/// What every export of the run needs beside the run (the log's strings, the site as processed,
/// the grid values, the software, the source file's name, the description).
io::ExportContext exportContext(const Run& run);

/// The text of one export (the desktop's single-format export writes exactly this).
std::string exportText(const Run& run, ExportFormat format,
                       io::CsvLocale csvLocale = io::CsvLocale::Point);

/// One file of the set, before it is written.
struct OutputFile {
    std::string path;
    std::string bytes;
};

/// Every file of the request, computed (nothing is written). The passport is rendered through
/// run/PassportModule.h. Throws std::runtime_error when one cannot be made.
std::vector<OutputFile> renderOutputs(const Run& run, const OutputRequest& request);

/// Files computed beforehand committed together (io::AtomicFileSet): all or none. Creates the
/// folder. Returns the paths written, in order. Throws std::runtime_error naming the file.
std::vector<std::string> commitFiles(const std::string& folder,
                                     const std::vector<OutputFile>& files);

/// renderOutputs, then commitFiles into the request's folder.
std::vector<std::string> writeOutputs(const Run& run, const OutputRequest& request);

/// The processing time of a request: its own, else SOURCE_DATE_EPOCH, else now.
std::int64_t processedAt(const OutputRequest& request);

}  // namespace apsida::run
