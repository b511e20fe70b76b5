#include "ErrorModelReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "FileBytes.h"
#include "InputError.h"
#include "NumberParsing.h"
#include "core/base/Units.h"
#include "io/ErrorModelData.h"

namespace apsida::io {
namespace {

using core::ErrorModel;
using core::ErrorTerm;
using core::InclinationGate;
using core::PropagationMode;
using core::WeightingFunction;
namespace units = core::units;

constexpr double kMetresPerHour = 1.0 / 3600.0;  // m/s per m/h

std::string trim(std::string s) {
    const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
    s.erase(s.begin(), std::find_if(s.begin(), s.end(), notSpace));
    s.erase(std::find_if(s.rbegin(), s.rend(), notSpace).base(), s.end());
    return s;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::vector<std::string> split(const std::string& s, char delimiter) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, delimiter))
        out.push_back(trim(cell));
    if (!s.empty() && s.back() == delimiter)
        out.emplace_back();
    return out;
}

PropagationMode propagationMode(const std::string& text, const std::string& path,
                                std::size_t line) {
    const std::string t = lower(text);
    if (t == "random" || t == "r")
        return PropagationMode::Random;
    if (t == "sys" || t == "systematic" || t == "s")
        return PropagationMode::Systematic;
    if (t == "well" || t == "w")
        return PropagationMode::PerWell;
    if (t == "global" || t == "g")
        return PropagationMode::Global;
    throw InputError(path, line, "unknown propagation mode '" + text + "'");
}

// ---------------------------------------------------------------------------------------------
// SPE 90408 example models

/// The tool parameters of the six models, from the header comments of the CSV (the paper's
/// Appendix D): noise-reduction factor, running speed 2160 m/h, end of the stationary section,
/// the 17° accelerometer cant of model 4.
core::ToolParameters speParameters(int number) {
    core::ToolParameters p;
    if (number >= 2 && number <= 5)
        p.runningSpeed = 2160.0 * kMetresPerHour;
    if (number == 3) {
        p.noiseReductionFactor = 0.5;
        p.staticEndInclination = units::degToRad(17.0);
    }
    if (number == 4) {
        p.staticEndInclination = units::degToRad(3.0);
        p.accelerometerCant = units::degToRad(17.0);
    }
    return p;
}

struct SpeRow {
    std::size_t line = 0;
    int model = 0;  // 0: common to all models
    std::string names, value, unit, prop, depth, inc, azi, gate;
};

/// The weighting function of an SPE 90408 term: by name within the family of the model (XY gyros
/// for models 1–4, XYZ for 5–6; SPE 90408 Tables 2–3), the GRN variant by whether its formula
/// applies the noise-reduction factor.
std::optional<WeightingFunction> speFunction(std::string name, bool xyz, const SpeRow& row) {
    using F = WeightingFunction;
    if (name.size() > 2 && name.ends_with("-I"))
        name = name.substr(0, name.size() - 2);  // model 5: the initialisation at the first station
    static const std::map<std::string, F> common{
        {"MIS1", F::Xym1},
        {"MIS2", F::Xym2},
        {"MIS3", F::Xym3},
        {"MIS4", F::Xym4},
        {"VSAG", F::Sag},
        {"DRE", F::DepthReference},
        {"DSR", F::DepthReference},
        {"DSC", F::DepthScale},
        {"DST", F::DepthStretch},
        {"AXY-B", F::AxyBias},
        {"AXY-SF", F::AxyScale},
        {"AXY-MIS", F::AxyMisalignment},
        {"AXY-GB", F::AxyGravityBias},
        {"AXYZ-B", F::AxyzXyBias},
        {"AZ-B", F::AxyzZBias},
        {"AXYZ-SF", F::AxyzScale},
        {"AXYZ-MIS", F::AxyzMisalignment},
        {"EXTREF", F::ExternalReference},
        {"Z-GD", F::GzDrift},
        {"Z-GRW", F::GzRandomWalk},
        {"GXY-GD", F::GxyDrift},
        {"GXY-GRW", F::GxyRandomWalk},
        {"XY-GD", F::GxyDrift},
        {"XY-GRW", F::GxyRandomWalk},
        {"XYZ-GD", F::GxyzDrift},
        {"XYZ-GRW", F::GxyzRandomWalk},
    };
    static const std::map<std::string, F> xyGyro{
        {"GB1", F::GxyB1}, {"GB2", F::GxyB2}, {"GD1", F::GxyG1},    {"GD2", F::GxyG2},
        {"GD3", F::GxyG3}, {"GD4", F::GxyG4}, {"GSF", F::GxyScale}, {"GMIS", F::GxyMisalignment},
    };
    static const std::map<std::string, F> xyzGyro{
        {"GB1", F::GxyzXyB1},          {"GB2", F::GxyzXyB2}, {"GRN", F::GxyzXyRandomNoise},
        {"GD1", F::GxyzXyG1},          {"GD2", F::GxyzXyG2}, {"GD3", F::GxyzXyG3},
        {"GD4", F::GxyzXyG4},          {"ZB", F::GxyzZB},    {"ZRN", F::GxyzZRandomNoise},
        {"ZD1", F::GxyzZG1},           {"ZD2", F::GxyzZG2},  {"GSF", F::GxyzScale},
        {"GMIS", F::GxyzMisalignment},
    };
    if (auto it = common.find(name); it != common.end())
        return it->second;
    if (!xyz && (name == "GRN" || name == "GRN-INIT"))
        return lower(row.azi).find("noisereductionfactor") != std::string::npos
                   ? F::GxyRandomNoise
                   : F::GxyRandomNoiseRaw;
    const auto& family = xyz ? xyzGyro : xyGyro;
    if (auto it = family.find(name); it != family.end())
        return it->second;
    return std::nullopt;
}

/// The gate column: "inc_max=17,carry", "inc_min=17,carry_only", "inc 0-17, carry above",
/// "recurrence, active inc>17", "carry_only (init)", "canted 17deg" (a tool parameter), "".
InclinationGate parseGate(const std::string& text, const std::string& path, std::size_t line) {
    InclinationGate g;
    static const std::regex incMax(R"(inc_max\s*=\s*([0-9.]+))");
    static const std::regex incMin(R"(inc_min\s*=\s*([0-9.]+))");
    static const std::regex range(R"(inc\s+([0-9.]+)\s*-\s*([0-9.]+))");
    static const std::regex activeAbove(R"(active\s+inc\s*>\s*([0-9.]+))");
    for (const std::string& raw : split(text, ',')) {
        const std::string token = lower(raw);
        std::smatch m;
        if (token.empty() || token == "recurrence" || token.starts_with("canted"))
            continue;
        if (std::regex_match(token, m, incMax)) {
            g.maximum = units::degToRad(std::stod(m[1]));
        } else if (std::regex_match(token, m, incMin)) {
            g.minimum = units::degToRad(std::stod(m[1]));
        } else if (std::regex_match(token, m, range)) {
            g.minimum = units::degToRad(std::stod(m[1]));
            g.maximum = units::degToRad(std::stod(m[2]));
        } else if (std::regex_match(token, m, activeAbove)) {
            g.minimum = units::degToRad(std::stod(m[1]));
        } else if (token == "carry" || token == "carry above") {
            g.carry = InclinationGate::Carry::AboveMaximum;
        } else if (token.starts_with("carry_only")) {
            g.carry = InclinationGate::Carry::OnlyCarried;
        } else {
            throw InputError(path, line, "gate '" + raw + "' not understood");
        }
    }
    return g;
}

/// "a..b" over the referenced model's order, or "a,b,c".
std::vector<std::string> expandNames(const std::string& names, const std::vector<SpeRow>& ref,
                                     const std::vector<std::string>& explicitNames) {
    const auto dots = names.find("..");
    if (dots == std::string::npos)
        return split(names, ',');
    const std::string first = names.substr(0, dots);
    const std::string last = names.substr(dots + 2);
    std::vector<std::string> out;
    bool inside = false;
    for (const SpeRow& r : ref) {
        for (const std::string& n : split(r.names, ',')) {
            if (n == first)
                inside = true;
            if (inside &&
                std::find(explicitNames.begin(), explicitNames.end(), n) == explicitNames.end())
                out.push_back(n);
            if (n == last)
                inside = false;
        }
    }
    return out;
}

std::vector<SpeRow> readSpeRows(const std::string& text, const std::string& path) {
    std::vector<SpeRow> rows;
    std::stringstream ss(text);
    std::string line;
    std::size_t number = 0;
    bool header = false;
    while (std::getline(ss, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.starts_with("# ALL,")) {  // the terms common to all six models
            for (std::string part : split(line.substr(6), ';')) {
                if (const auto bracket = part.find('['); bracket != std::string::npos)
                    part = trim(part.substr(0, bracket));
                if (part.starts_with("ALL,"))
                    part = part.substr(4);
                const auto f = split(part, ',');
                if (f.size() < 7)
                    throw InputError(path, number, "common term '" + part + "' is incomplete");
                rows.push_back({number, 0, f[0], f[1], f[2], f[3], f[4], f[5], f[6], ""});
            }
            continue;
        }
        if (trim(line).empty() || line.starts_with('#'))
            continue;
        if (!header) {
            header = true;
            if (!line.starts_with("model|term|value"))
                throw InputError(path, number, "expected the header model|term|value|...");
            continue;
        }
        auto f = split(line, '|');
        f.resize(9);
        const std::optional<double> model = parseDouble(f[0]);
        if (!model)
            throw InputError(path, number, "model '" + f[0] + "' is not a number");
        rows.push_back(
            {number, static_cast<int>(*model), f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8]});
    }
    return rows;
}

}  // namespace

double magnitudeInSi(double value, const std::string& unit, const std::string& path,
                     std::size_t line) {
    const std::string u = lower(trim(unit));
    if (u == "m" || u == "-" || u.empty() || u == "1/m" || u == "m/s2" || u == "rad")
        return value;
    if (u == "deg")
        return units::degToRad(value);
    if (u == "deg/hr" || u == "deg/h")
        return units::degphToRadps(value);
    if (u == "deg/sqr(hr)" || u == "deg/sqrt(hr)" || u == "deg/rt-hr")
        return units::degToRad(value) / std::sqrt(units::kHour);
    if (u == "rad/hr")
        return value / units::kHour;
    throw InputError(path, line, "unknown unit '" + unit + "'");
}

ErrorModel parseSpe90408Model(const std::string& text, const std::string& path, int number) {
    if (number < 1 || number > 6)
        throw InputError(path, "SPE 90408 example models are numbered 1 to 6");
    const std::vector<SpeRow> rows = readSpeRows(text, path);
    const auto rowsOf = [&rows](int m) {
        std::vector<SpeRow> out;
        std::copy_if(rows.begin(), rows.end(), std::back_inserter(out),
                     [m](const SpeRow& r) { return r.model == m; });
        return out;
    };
    const bool xyz = number >= 5;
    ErrorModel model;
    model.name = "spe90408-" + std::to_string(number);
    model.parameters = speParameters(number);

    // Terms of model m, resolving "as model N" against the referenced model's own rows.
    const std::function<std::vector<std::pair<ErrorTerm, SpeRow>>(int, int)> termsOf =
        [&](int m, int depth) -> std::vector<std::pair<ErrorTerm, SpeRow>> {
        if (depth > 3)
            throw InputError(path, "'as model' references nest too deep");
        const std::vector<SpeRow> own = rowsOf(m);
        std::vector<std::string> explicitNames;
        for (const SpeRow& r : own) {
            if (r.value.find("as model") == std::string::npos)
                for (const std::string& n : split(r.names, ','))
                    explicitNames.push_back(n);
        }
        for (const SpeRow& r : own) {  // names listed in "as model" rows are explicit too
            if (r.value.find("as model") != std::string::npos &&
                r.names.find("..") == std::string::npos)
                for (const std::string& n : split(r.names, ','))
                    explicitNames.push_back(n);
        }
        std::vector<std::pair<ErrorTerm, SpeRow>> out;
        for (const SpeRow& r : own) {
            static const std::regex asModel(R"(as model (\d)(.*))");
            std::smatch m2;
            if (std::regex_match(r.value, m2, asModel)) {
                const int ref = std::stoi(m2[1]);
                const auto refTerms = termsOf(ref, depth + 1);
                for (const std::string& name : expandNames(r.names, rowsOf(ref), explicitNames)) {
                    const auto it =
                        std::find_if(refTerms.begin(), refTerms.end(), [&](const auto& t) {
                            return t.first.name == name || t.first.name == "G" + name;
                        });
                    if (it == refTerms.end())
                        throw InputError(path, r.line,
                                         "term " + name + " not found in model " + m2[1].str());
                    ErrorTerm t = it->first;
                    t.name = name;
                    t.gate = parseGate(r.gate, path, r.line);
                    SpeRow source = it->second;
                    source.line = r.line;
                    out.emplace_back(t, source);
                }
                continue;
            }
            if (r.names.find(',') != std::string::npos)
                throw InputError(path, r.line, "a list of terms needs 'as model N'");
            const std::optional<double> value = parseDouble(r.value);
            if (!value)
                throw InputError(path, r.line, "magnitude '" + r.value + "' is not a number");
            ErrorTerm t;
            t.name = r.names;
            const auto f = speFunction(r.names, m >= 5, r);
            if (!f)
                throw InputError(path, r.line, "term " + r.names + ": no weighting function known");
            t.function = *f;
            t.mode = propagationMode(r.prop, path, r.line);
            t.unit = r.unit;
            t.magnitude = magnitudeInSi(*value, r.unit, path, r.line);
            t.gate = parseGate(r.gate, path, r.line);
            out.emplace_back(t, r);
        }
        return out;
    };

    for (const SpeRow& r : rowsOf(0)) {
        const std::optional<double> value = parseDouble(r.value);
        const auto f = speFunction(r.names, xyz, r);
        if (!value || !f)
            throw InputError(path, r.line, "common term " + r.names + " not understood");
        model.terms.push_back({r.names,
                               *f,
                               propagationMode(r.prop, path, r.line),
                               magnitudeInSi(*value, r.unit, path, r.line),
                               r.unit,
                               {}});
    }
    for (auto& [term, row] : termsOf(number, 0)) {
        // A term copied from another model keeps its formula but takes this model's family.
        if (const auto f = speFunction(term.name, xyz, row))
            term.function = *f;
        model.terms.push_back(term);
    }
    if (model.terms.size() <= rowsOf(0).size())
        throw InputError(path, "model " + std::to_string(number) + " has no terms");
    return model;
}

ErrorModel parseIscwsaJsonModel(const std::string& text, const std::string& path) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("not valid JSON: ") + e.what());
    }
    ErrorModel model;
    try {
        model.name = doc.at("metadata").value("short_name", path);
        const nlohmann::json params = doc.value("parameters", nlohmann::json::object());
        if (params.contains("inc_max"))
            model.parameters.maximumInclination =
                units::degToRad(params.at("inc_max").get<double>());
        bool continuous = false;
        for (const auto& t : doc.at("terms")) {
            const std::string fn =
                t.value("x_owsg_weight_function", t.at("name").get<std::string>());
            const auto f = core::weightingFunctionFromName(fn);
            if (f && core::isRecurrence(*f))
                continuous = true;
        }
        // OWSG tools carry these in their workbook header, which the ISCWSA JSON schema has no
        // place for yet; take them from `parameters` when present, else the SPE 90408 values.
        if (params.contains("noise_reduction_factor"))
            model.parameters.noiseReductionFactor =
                params.at("noise_reduction_factor").get<double>();
        else
            model.assumptions.emplace_back("noise-reduction factor 1 (not in the file)");
        if (params.contains("xcl_tortuosity"))
            model.parameters.xclTortuosity = params.at("xcl_tortuosity").get<double>();
        if (continuous) {
            double speed = 2160.0;
            double endInc = 17.0;
            if (params.contains("gxy_running_speed"))
                speed = params.at("gxy_running_speed").get<double>();
            else
                model.assumptions.emplace_back(
                    "continuous running speed 2160 m/h (SPE 90408; not in the file)");
            if (params.contains("xy_static_gyro_end_inc"))
                endInc = params.at("xy_static_gyro_end_inc").get<double>();
            else
                model.assumptions.emplace_back(
                    "stationary gyrocompassing up to 17 deg inclination, continuous above "
                    "(SPE 90408 model 3; not in the file)");
            model.parameters.runningSpeed = speed * kMetresPerHour;
            model.parameters.staticEndInclination = units::degToRad(endInc);
        }
        std::size_t index = 0;
        for (const auto& t : doc.at("terms")) {
            ++index;
            const std::string name = t.at("name").get<std::string>();
            const std::string fn = t.value("x_owsg_weight_function", name);
            const std::string where = "term " + std::to_string(index) + " (" + name + ")";
            const auto f = core::weightingFunctionFromName(fn);
            if (!f)
                throw InputError(path, where + ": weighting function '" + fn + "' is not known");
            ErrorTerm term;
            term.name = name;
            term.function = *f;
            term.mode = propagationMode(t.at("propagation_mode").get<std::string>(), path, 0);
            term.unit = t.value("units", "-");
            term.magnitude = magnitudeInSi(t.at("value").get<double>(), term.unit, path, 0);
            if (continuous && model.parameters.staticEndInclination) {
                const double end = *model.parameters.staticEndInclination;
                const bool stationaryGyro = fn.starts_with("GXY-") && !core::isRecurrence(*f);
                if (core::isRecurrence(*f)) {
                    term.gate.minimum = end;
                } else if (stationaryGyro && term.mode == PropagationMode::Random) {
                    // The stationary noise, and its value at the last gyrocompass station carried
                    // as a systematic initialisation error into the continuous section.
                    term.gate.maximum = end;
                    ErrorTerm init = term;
                    init.name = name + "-INIT";
                    init.mode = PropagationMode::Systematic;
                    init.gate = {end, std::numeric_limits<double>::infinity(),
                                 InclinationGate::Carry::OnlyCarried};
                    model.terms.push_back(term);
                    model.terms.push_back(init);
                    continue;
                } else if (stationaryGyro) {
                    term.gate.maximum = end;
                    term.gate.carry = InclinationGate::Carry::AboveMaximum;
                }
            }
            model.terms.push_back(term);
        }
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("not an ISCWSA error model: ") + e.what());
    }
    return model;
}

std::vector<std::string> builtinErrorModelNames() {
    return {"spe90408-1", "spe90408-2", "spe90408-3", "spe90408-4", "spe90408-5",
            "spe90408-6", "GYRO-NS",    "GYRO-NS-CT", "GYRO-MWD"};
}

ErrorModel loadErrorModel(const std::string& nameOrPath) {
    if (nameOrPath.starts_with("spe90408-") && nameOrPath.size() == 10) {
        const int n = nameOrPath.back() - '0';
        return parseSpe90408Model(builtin::kSpe90408Models,
                                  "<built-in>/spe90408_example_models.csv", n);
    }
    if (nameOrPath == "GYRO-NS")
        return parseIscwsaJsonModel(builtin::kGyroNs, "<built-in>/GYRO-NS.json");
    if (nameOrPath == "GYRO-NS-CT")
        return parseIscwsaJsonModel(builtin::kGyroNsCt, "<built-in>/GYRO-NS-CT.json");
    if (nameOrPath == "GYRO-MWD")
        return parseIscwsaJsonModel(builtin::kGyroMwd, "<built-in>/GYRO-MWD.json");
    if (nameOrPath.ends_with(".json"))
        return parseIscwsaJsonModel(readFileBytes(nameOrPath), nameOrPath);
    std::string known;
    for (const std::string& n : builtinErrorModelNames())
        known += (known.empty() ? "" : ", ") + n;
    throw InputError("--model", "unknown error model '" + nameOrPath + "' (known: " + known +
                                    ", or a .json file)");
}

}  // namespace apsida::io
