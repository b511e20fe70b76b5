#include "SummaryCommand.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

#include "io/CsvFormat.h"
#include "io/InputError.h"
#include "io/ResultJsonReader.h"

namespace apsida::cli {

namespace {

namespace fs = std::filesystem;

/// One row of the CSV: the run's folder below DIR and io's summary of its result.json.
std::string row(const fs::path& file, const fs::path& dir) {
    const io::RunSummary s = io::readRunSummary(file.string());
    std::ostringstream r;
    r << io::csvField(fs::relative(file.parent_path(), dir).generic_string()) << ','
      << io::csvField(s.well) << ',' << io::csvField(s.runStart) << ',' << s.stationsOk << ','
      << s.stationsRejected << ',' << s.spans << ',' << s.qcFlags << ',' << s.warnings << ','
      << io::formatFixed(s.tdMeasuredDepth, 2) << ',' << io::formatFixed(s.ellipse95Major, 3) << ','
      << io::formatFixed(s.ellipse95Minor, 3) << ',' << io::formatFixed(s.tvd95, 3);
    return r.str();
}

}  // namespace

int runSummary(const std::string& dirPath, const std::string& outPath, std::ostream& out,
               std::ostream&) {
    const fs::path dir(dirPath);
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw io::InputError(dirPath, "not a folder");
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(
             dir, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec) && it->path().filename() == "result.json")
            files.push_back(it->path());
    if (files.empty())
        throw io::InputError(dirPath,
                             "no result.json below it (apsida-cli process writes one per run)");
    std::sort(files.begin(), files.end());
    std::string csv =
        "path,well,run_start,stations_ok,stations_rejected,spans,qc_flags,warnings,td_md_m,"
        "ellipse95_major_m,ellipse95_minor_m,tvd95_m\n";
    for (const fs::path& f : files)
        csv += row(f, dir) + '\n';
    if (outPath.empty()) {
        out << csv;
        return 0;
    }
    std::ofstream file(outPath, std::ios::binary | std::ios::trunc);
    file << csv;
    file.close();
    if (!file)
        throw io::InputError(outPath, "cannot be written");
    out << "wrote " << outPath << " (" << files.size() << " runs)\n";
    return 0;
}

}  // namespace apsida::cli
