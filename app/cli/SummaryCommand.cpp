#include "SummaryCommand.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <vector>

#include "io/CsvFormat.h"
#include "io/InputError.h"

namespace apsida::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string number(const json& v, int decimals) {
    return v.is_number() ? io::formatFixed(v.get<double>(), decimals) : std::string();
}

std::string text(const json& doc, const char* section, const char* key) {
    const json* s = doc.contains(section) ? &doc.at(section) : nullptr;
    return s && s->contains(key) && s->at(key).is_string() ? s->at(key).get<std::string>() : "";
}

std::size_t count(const json& v) {
    return v.is_array() ? v.size() : 0;
}

std::string row(const fs::path& file, const fs::path& dir) {
    std::ifstream in(file, std::ios::binary);
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::exception& e) {
        throw io::InputError(file.string(), std::string("not a result.json: ") + e.what());
    }
    if (!doc.is_object() || !doc.contains("stations") || !doc.at("stations").is_array())
        throw io::InputError(file.string(), "not a result.json of apsida-cli process");
    std::size_t ok = 0, rejected = 0,
                flags = count(doc.value("qc", json::object()).value("flags", json::array()));
    for (const json& s : doc.at("stations")) {
        (s.value("ok", false) ? ok : rejected) += 1;
        flags += count(s.value("flags", json::array()));
    }
    const json spans = doc.value("continuous", json::array());
    for (const json& c : spans)
        if (c.is_object() && c.contains("result") && c.at("result").is_object())
            flags += count(c.at("result").value("flags", json::array()));
    std::string start = text(doc, "source", "timeStart");
    if (start.empty())
        start = text(doc, "source", "date");
    const json at = doc.contains("uncertainty") && doc.at("uncertainty").is_object()
                        ? doc.at("uncertainty").value("atTd", json())
                        : json();
    std::string md;
    if (at.is_object())
        md = number(at.value("md_m", json()), 2);
    else if (doc.contains("trajectory") && doc.at("trajectory").is_array() &&
             !doc.at("trajectory").empty())
        md = number(doc.at("trajectory").back().value("md_m", json()), 2);
    const auto acc = [&at](const char* key) {
        return at.is_object() ? number(at.value(key, json()), 3) : std::string();
    };
    std::ostringstream r;
    r << field(fs::relative(file.parent_path(), dir).generic_string()) << ','
      << field(text(doc, "source", "well")) << ',' << field(start) << ',' << ok << ',' << rejected
      << ',' << count(spans) << ',' << flags << ',' << count(doc.value("warnings", json::array()))
      << ',' << md << ',' << acc("ellipse95Major_m") << ',' << acc("ellipse95Minor_m") << ','
      << acc("tvd95_m");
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
