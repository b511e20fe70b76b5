#include "ProjectFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "AtomicFile.h"
#include "FileBytes.h"
#include "InputError.h"
#include "ToolModelFile.h"

namespace apsida::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr int kVersion = 2;  // 2: "well" (WellData), settings "tool" (the tool model); 1 still read

}  // namespace

bool ProjectSettings::operator==(const ProjectSettings& o) const {
    auto sameTie = [](const std::optional<core::TieOn>& a, const std::optional<core::TieOn>& b) {
        if (a.has_value() != b.has_value())
            return false;
        if (!a)
            return true;
        return a->measuredDepth == b->measuredDepth && a->verticalDepth == b->verticalDepth &&
               a->north == b->north && a->east == b->east && a->inclination == b->inclination &&
               a->azimuth == b->azimuth;
    };
    return latitudeDeg == o.latitudeDeg && estimator == o.estimator && formula == o.formula &&
           step == o.step && doglegPer == o.doglegPer && grid == o.grid &&
           openEnded == o.openEnded && sameTie(tieOn, o.tieOn) && well == o.well &&
           toolModelJson(tool) == toolModelJson(o.tool);
}

std::string fileChecksum(const std::string& path) {
    InputFile in(path);  // the same messages as every reader (a directory, not openable)
    std::uint64_t h = 0xcbf29ce484222325ULL;
    std::string buf;
    buf.reserve(1 << 16);
    for (;;) {
        buf.clear();
        if (in.readInto(buf, 1 << 16) == 0)
            break;
        for (const char c : buf) {
            h ^= static_cast<unsigned char>(c);
            h *= 0x100000001b3ULL;
        }
    }
    char hex[32];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return std::string("fnv1a64:") + hex;
}

std::string formatProject(const std::string& path, const Project& p) {
    json j;
    j["format"] = "apsida-project";
    j["version"] = kVersion;
    fs::path log(p.logPath);
    const fs::path base = fs::absolute(fs::path(path)).parent_path();
    std::error_code ec;
    const fs::path relative = fs::relative(fs::absolute(log), base, ec);
    j["log"] = {{"path", (!ec && !relative.empty() ? relative : log).generic_string()},
                {"size", p.logSize},
                {"checksum", p.logChecksum}};
    const ProjectSettings& s = p.settings;
    json settings;
    settings["latitude_deg"] = s.latitudeDeg ? json(*s.latitudeDeg) : json(nullptr);
    settings["estimator"] = std::string(core::toString(s.estimator));
    settings["formula"] = std::string(core::toString(s.formula));
    settings["step_m"] = s.step;
    settings["dogleg_per_m"] = s.doglegPer;
    settings["grid"] = s.grid;
    settings["open_ended"] = s.openEnded;
    if (s.tieOn) {
        json t = {{"md_m", s.tieOn->measuredDepth},
                  {"tvd_m", s.tieOn->verticalDepth},
                  {"north_m", s.tieOn->north},
                  {"east_m", s.tieOn->east}};
        if (s.tieOn->inclination)
            t["inclination_deg"] = *s.tieOn->inclination / core::units::kDegree;
        if (s.tieOn->azimuth)
            t["azimuth_deg"] = *s.tieOn->azimuth / core::units::kDegree;
        settings["tie_on"] = t;
    } else {
        settings["tie_on"] = nullptr;
    }
    settings["tool"] = toolModelJson(s.tool);
    j["settings"] = settings;
    const WellData& w = s.well;
    j["well"] = {
        {"rotary_table_elevation_m",
         w.rotaryTableElevation ? json(*w.rotaryTableElevation) : json(nullptr)},
        {"section_azimuth_deg", w.sectionAzimuthDeg ? json(*w.sectionAzimuthDeg) : json(nullptr)},
        {"pad", w.pad},
        {"crew", w.crew},
        {"calibration_date", w.calibrationDate}};
    json overrides = json::array();
    for (const auto& [index, o] : p.overrides) {
        if (o.change.empty())
            continue;
        json e = {{"station", index + 1}, {"t_start_s", o.startTime}};
        e["excluded"] = o.change.excluded;
        e["formula"] =
            o.change.formula ? json(std::string(core::toString(*o.change.formula))) : json(nullptr);
        json positions = json::array();
        for (const std::size_t k : o.change.excludedPositions)
            positions.push_back(k + 1);
        e["excluded_positions"] = positions;
        e["quadrant"] = o.change.quadrant ? json(std::string(core::toString(*o.change.quadrant)))
                                          : json(nullptr);
        overrides.push_back(e);
    }
    j["overrides"] = overrides;
    return j.dump(2) + "\n";
}

void writeProject(const std::string& path, const Project& project) {
    writeFileAtomically(path, formatProject(path, project));
}

bool isIsoDate(std::string_view t) {
    if (t.size() != 10 || t[4] != '-' || t[7] != '-')
        return false;
    const auto digits = [&](std::size_t from, std::size_t count) {
        int v = 0;
        for (std::size_t i = from; i < from + count; ++i) {
            if (t[i] < '0' || t[i] > '9')
                return -1;
            v = 10 * v + (t[i] - '0');
        }
        return v;
    };
    const int year = digits(0, 4), month = digits(5, 2), day = digits(8, 2);
    if (year < 1000 || month < 1 || month > 12 || day < 1)
        return false;
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return day <= kDays[month - 1] + (month == 2 && leap ? 1 : 0);
}

Project readProject(const std::string& path) {
    const std::string text = readFileBytes(path);
    if (text.empty())
        throw InputError(path, "the file is empty");
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        const std::string what = e.what();
        const auto colon = what.find("syntax error");
        throw InputError(
            path, lineOfByte(text, e.byte > 0 ? e.byte - 1 : 0),
            "not a project file: " + (colon == std::string::npos ? what : what.substr(colon)));
    }
    auto fail = [&](const std::string& key, const std::string& what) -> void {
        throw InputError(path, lineOfJsonKey(text, key), what);
    };
    try {
        if (!j.is_object() || j.value("format", "") != "apsida-project")
            fail("format", "not an Apsida project (\"format\": \"apsida-project\" missing)");
        const int version = j.value("version", 0);
        if (version < 1 || version > kVersion)
            fail("version", "project version " + j.value("version", json(0)).dump() +
                                " is not 1 to " + std::to_string(kVersion));
        Project p;
        const json& log = j.at("log");
        fs::path logPath(log.at("path").get<std::string>());
        if (logPath.is_relative())
            logPath = fs::absolute(fs::path(path)).parent_path() / logPath;
        p.logPath = logPath.lexically_normal().string();
        p.logSize = log.value("size", std::uintmax_t{0});
        p.logChecksum = log.value("checksum", "");
        const json& s = j.at("settings");
        if (s.contains("latitude_deg") && !s["latitude_deg"].is_null()) {
            const double lat = s["latitude_deg"].get<double>();
            if (!(std::abs(lat) <= 90.0))
                fail("latitude_deg", "latitude out of range");
            p.settings.latitudeDeg = lat;
        }
        const auto estimator = core::rateEstimatorFromString(s.value("estimator", "lsq"));
        if (!estimator)
            fail("estimator", estimator.error());
        p.settings.estimator = *estimator;
        const auto formula = core::formulaPolicyFromString(s.value("formula", "auto"));
        if (!formula)
            fail("formula", formula.error());
        p.settings.formula = *formula;
        p.settings.step = s.value("step_m", 10.0);
        if (!(p.settings.step > 0.0))
            fail("step_m", "the output step must be positive");
        p.settings.doglegPer = s.value("dogleg_per_m", 10);
        if (p.settings.doglegPer != 10 && p.settings.doglegPer != 30)
            fail("dogleg_per_m", "dogleg severity is per 10 or per 30 m");
        p.settings.grid = s.value("grid", "utm");
        p.settings.openEnded = s.value("open_ended", false);
        if (s.contains("tie_on") && !s["tie_on"].is_null()) {
            const json& t = s["tie_on"];
            core::TieOn tie{t.at("md_m").get<double>(),
                            t.at("tvd_m").get<double>(),
                            t.at("north_m").get<double>(),
                            t.at("east_m").get<double>(),
                            std::nullopt,
                            std::nullopt};
            if (t.contains("inclination_deg"))
                tie.inclination = t["inclination_deg"].get<double>() * core::units::kDegree;
            if (t.contains("azimuth_deg"))
                tie.azimuth = t["azimuth_deg"].get<double>() * core::units::kDegree;
            p.settings.tieOn = tie;
        }
        if (j.contains("well") && j["well"].is_object()) {
            const json& w = j["well"];
            const auto number = [&](const char* key, double lo,
                                    double hi) -> std::optional<double> {
                if (!w.contains(key) || w[key].is_null())
                    return std::nullopt;
                const double v = w[key].get<double>();
                if (!(v >= lo && v <= hi))
                    fail(key, std::string(key) + " out of range");
                return v;
            };
            p.settings.well.rotaryTableElevation =
                number("rotary_table_elevation_m", -12000.0, 9000.0);
            p.settings.well.sectionAzimuthDeg = number("section_azimuth_deg", 0.0, 360.0);
            p.settings.well.pad = w.value("pad", "");
            p.settings.well.crew = w.value("crew", "");
            p.settings.well.calibrationDate = w.value("calibration_date", "");
            if (!p.settings.well.calibrationDate.empty() &&
                !isIsoDate(p.settings.well.calibrationDate))
                fail("calibration_date", "calibration_date \"" + p.settings.well.calibrationDate +
                                             "\" is not a date yyyy-mm-dd");
        }
        if (s.contains("tool") && !s["tool"].is_null())
            p.settings.tool = toolModelFromJson(s["tool"], path, text);
        for (const json& e : j.value("overrides", json::array())) {
            const auto station = e.at("station").get<std::size_t>();
            if (station == 0)
                fail("station", "stations are numbered from 1");
            ProjectOverride o;
            o.startTime = e.value("t_start_s", 0.0);
            o.change.excluded = e.value("excluded", false);
            if (e.contains("formula") && !e["formula"].is_null()) {
                const auto f = core::formulaPolicyFromString(e["formula"].get<std::string>());
                if (!f)
                    fail("formula", f.error());
                o.change.formula = *f;
            }
            if (e.contains("quadrant") && !e["quadrant"].is_null()) {
                const auto q = core::quadrantChoiceFromString(e["quadrant"].get<std::string>());
                if (!q)
                    fail("quadrant", q.error());
                o.change.quadrant = *q;
            }
            for (const json& k : e.value("excluded_positions", json::array())) {
                const auto position = k.get<std::size_t>();
                if (position == 0)
                    fail("excluded_positions", "positions are numbered from 1");
                o.change.excludedPositions.push_back(position - 1);
            }
            p.overrides[station - 1] = o;
        }
        return p;
    } catch (const json::exception& e) {
        throw InputError(path, "not a valid project: " + std::string(e.what()));
    }
}

}  // namespace apsida::io
