#include "ToolModelFile.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "AtomicFile.h"
#include "FileBytes.h"
#include "InputError.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

using nlohmann::json;
namespace u = core::units;
constexpr int kVersion = 1;

/// One magnitude: where it lives in the model and the factor from the file's unit to SI.
struct Field {
    const char* section;
    const char* key;
    const char* unit;
    double toSi;
    std::function<double&(core::ToolModel&)> member;
};

const std::vector<Field>& fields() {
    static const std::vector<Field> all = {
        {"gyro", "arw_deg_per_sqrt_h", "deg/sqrt(h)", u::kDegree / 60.0,
         [](core::ToolModel& t) -> double& { return t.gyro.angleRandomWalk; }},
        {"gyro", "bias_deg_per_h", "deg/h", u::kDegreePerHour,
         [](core::ToolModel& t) -> double& { return t.gyro.biasSigma; }},
        {"gyro", "trend_deg_per_h_per_h", "deg/h/h", u::kDegreePerHour / u::kHour,
         [](core::ToolModel& t) -> double& { return t.gyro.trendSigma; }},
        {"gyro", "instability_deg_per_h", "deg/h", u::kDegreePerHour,
         [](core::ToolModel& t) -> double& { return t.gyro.instabilitySigma; }},
        {"gyro", "instability_tau_s", "s", 1.0,
         [](core::ToolModel& t) -> double& { return t.gyro.instabilityTime; }},
        {"gyro", "temperature_coefficient_deg_per_h_per_degc", "deg/h/degC", u::kDegreePerHour,
         [](core::ToolModel& t) -> double& { return t.gyro.temperatureCoefficient; }},
        {"gyro", "reference_temperature_degc", "degC", 1.0,
         [](core::ToolModel& t) -> double& { return t.gyro.referenceTemperature; }},
        {"gyro", "g_sensitivity_deg_per_h_per_g", "deg/h/g", u::kDegreePerHour,
         [](core::ToolModel& t) -> double& { return t.gyro.gSensitivitySigma; }},
        {"gyro", "scale_factor_ppm", "ppm", u::kPpm,
         [](core::ToolModel& t) -> double& { return t.gyro.scaleFactorSigma; }},
        {"gyro", "misalignment_y_deg", "deg", u::kDegree,
         [](core::ToolModel& t) -> double& { return t.gyro.misalignmentYSigma; }},
        {"gyro", "misalignment_z_deg", "deg", u::kDegree,
         [](core::ToolModel& t) -> double& { return t.gyro.misalignmentZSigma; }},
        {"accelerometers", "bias_g", "g", 1.0,
         [](core::ToolModel& t) -> double& { return t.accelerometers.biasSigma; }},
        {"accelerometers", "noise_g", "g", 1.0,
         [](core::ToolModel& t) -> double& { return t.accelerometers.noise; }},
        {"accelerometers", "scale_factor_ppm", "ppm", u::kPpm,
         [](core::ToolModel& t) -> double& { return t.accelerometers.scaleFactorSigma; }},
        {"frame", "indexing_deg", "deg", u::kDegree,
         [](core::ToolModel& t) -> double& { return t.frame.indexingSigma; }},
        {"frame", "quantum_deg", "deg", u::kDegree,
         [](core::ToolModel& t) -> double& { return t.frame.quantum; }},
        {"depth", "scale_factor_ppm", "ppm", u::kPpm,
         [](core::ToolModel& t) -> double& { return t.depth.scaleFactorSigma; }},
        {"depth", "offset_m", "m", 1.0,
         [](core::ToolModel& t) -> double& { return t.depth.offsetSigma; }},
        {"", "latitude_sigma_deg", "deg", u::kDegree,
         [](core::ToolModel& t) -> double& { return t.latitudeSigma; }},
        {"limits", "turn_time_s", "s", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.turnTime; }},
        {"limits", "settle_time_s", "s", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.settleTime; }},
        {"limits", "min_dwell_s", "s", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.minDwell; }},
        {"limits", "max_dwell_s", "s", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.maxDwell; }},
        {"limits", "min_speed_m_per_s", "m/s", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.minSpeed; }},
        {"limits", "max_speed_m_per_s", "m/s", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.maxSpeed; }},
        {"limits", "sample_rate_hz", "Hz", 1.0,
         [](core::ToolModel& t) -> double& { return t.limits.sampleRate; }},
    };
    return all;
}

const char* const kSections[] = {"gyro", "accelerometers", "frame", "depth", "limits"};

/// Values that must be strictly positive (a zero would divide: τ, sample rate, speeds, dwell).
bool mustBePositive(const Field& f) {
    const std::string k = f.key;
    return k == "instability_tau_s" || k == "sample_rate_hz" || k == "max_speed_m_per_s" ||
           k == "max_dwell_s" || k == "min_dwell_s" || k == "min_speed_m_per_s";
}

}  // namespace

std::vector<ToolModelEntry> toolModelEntries(const core::ToolModel& tool) {
    core::ToolModel copy = tool;
    std::vector<ToolModelEntry> out;
    out.reserve(fields().size());
    for (const Field& f : fields())
        out.push_back({f.section, f.key, f.unit, f.member(copy) / f.toSi});
    return out;
}

bool setToolModelEntry(core::ToolModel& tool, const std::string& section, const std::string& key,
                       double value) {
    for (const Field& f : fields()) {
        if (section == f.section && key == f.key) {
            f.member(tool) = value * f.toSi;
            return true;
        }
    }
    return false;
}

json toolModelJson(const core::ToolModel& tool) {
    json j;
    j["format"] = "apsida-tool-model";
    j["version"] = kVersion;
    j["name"] = tool.name;
    for (const ToolModelEntry& e : toolModelEntries(tool)) {
        if (e.section.empty())
            j[e.key] = e.value;
        else
            j[e.section][e.key] = e.value;
    }
    return j;
}

std::string formatToolModel(const core::ToolModel& tool) {
    return toolModelJson(tool).dump(2) + "\n";
}

core::ToolModel toolModelFromJson(const json& j, const std::string& file, const std::string& text) {
    auto fail = [&](const std::string& key, const std::string& what) {
        throw InputError(file, lineOfJsonKey(text, key), what);
    };
    if (!j.is_object() || !j.contains("format") || j["format"] != "apsida-tool-model")
        fail("format", "not a tool model (\"format\": \"apsida-tool-model\" missing)");
    if (!j.contains("version") || j["version"] != kVersion)
        fail("version", "tool model version " +
                            (j.contains("version") ? j["version"].dump() : "?") + " is not " +
                            std::to_string(kVersion));
    core::ToolModel tool = core::defaultToolModel();
    if (j.contains("name")) {
        if (!j["name"].is_string())
            fail("name", "\"name\" is not a text");
        tool.name = j["name"].get<std::string>();
    }
    auto known = [](const std::string& section, const std::string& key) {
        for (const Field& f : fields())
            if (section == f.section && key == f.key)
                return true;
        return false;
    };
    auto set = [&](const std::string& section, const std::string& key, const json& v) {
        if (!v.is_number())
            fail(key, "\"" + key + "\" is not a number");
        const double value = v.get<double>();
        for (const Field& f : fields()) {
            if (section != f.section || key != f.key)
                continue;
            if (!std::isfinite(value) || value < 0.0 || (mustBePositive(f) && value == 0.0))
                fail(key, "\"" + key + "\" must be " +
                              (mustBePositive(f) ? "above zero" : "zero or above"));
            f.member(tool) = value * f.toSi;
        }
    };
    for (const auto& [key, v] : j.items()) {
        if (key == "format" || key == "version" || key == "name")
            continue;
        const bool isSection =
            std::find(std::begin(kSections), std::end(kSections), key) != std::end(kSections);
        if (isSection) {
            if (!v.is_object())
                fail(key, "\"" + key + "\" is not an object");
            for (const auto& [inner, value] : v.items()) {
                if (!known(key, inner))
                    fail(inner, "unknown key \"" + inner + "\" in \"" + key + "\"");
                set(key, inner, value);
            }
        } else if (known("", key)) {
            set("", key, v);
        } else {
            fail(key, "unknown key \"" + key + "\"");
        }
    }
    if (tool.limits.maxDwell < tool.limits.minDwell)
        fail("max_dwell_s", "\"max_dwell_s\" is below \"min_dwell_s\"");
    if (tool.limits.maxSpeed < tool.limits.minSpeed)
        fail("max_speed_m_per_s", "\"max_speed_m_per_s\" is below \"min_speed_m_per_s\"");
    return tool;
}

core::ToolModel readToolModel(const std::string& path) {
    const std::string text = readFileBytes(path);
    if (text.empty())
        throw InputError(path, "the file is empty");
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        const std::string what = e.what();
        const auto at = what.find("syntax error");
        throw InputError(path, lineOfByte(text, e.byte > 0 ? e.byte - 1 : 0),
                         "not a tool model: " + (at == std::string::npos ? what : what.substr(at)));
    }
    return toolModelFromJson(j, path, text);
}

void writeToolModel(const std::string& path, const core::ToolModel& tool) {
    writeFileAtomically(path, formatToolModel(tool));
}

}  // namespace apsida::io
