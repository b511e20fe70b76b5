#include "ResultJsonReader.h"

#include <nlohmann/json.hpp>

#include "FileBytes.h"
#include "InputError.h"
#include "ResultJson.h"

namespace apsida::io {

namespace {

using nlohmann::json;

std::optional<double> number(const json& object, const char* key) {
    if (!object.is_object() || !object.contains(key) || !object.at(key).is_number())
        return std::nullopt;
    return object.at(key).get<double>();
}

std::string text(const json& doc, const char* section, const char* key) {
    const json* s = doc.contains(section) ? &doc.at(section) : nullptr;
    return s && s->is_object() && s->contains(key) && s->at(key).is_string()
               ? s->at(key).get<std::string>()
               : std::string();
}

/// The size of an array member of `object`; 0 when it has none.
std::size_t count(const json& object, const char* key) {
    return object.is_object() && object.contains(key) && object.at(key).is_array()
               ? object.at(key).size()
               : 0;
}

}  // namespace

RunSummary parseRunSummary(const std::string& bytes, const std::string& path) {
    json doc;
    try {
        doc = json::parse(bytes);
    } catch (const json::exception& e) {
        throw InputError(path, std::string("not a result.json: ") + e.what());
    }
    if (!doc.is_object() || !doc.contains("stations") || !doc.at("stations").is_array() ||
        (doc.contains("format") && doc.at("format") != kResultJsonFormat))
        throw InputError(path, "not a result.json of apsida-cli process");
    RunSummary out;
    out.well = text(doc, "source", "well");
    out.runStart = text(doc, "source", "timeStart");
    if (out.runStart.empty())
        out.runStart = text(doc, "source", "date");
    out.qcFlags = doc.contains("qc") ? count(doc.at("qc"), "flags") : 0;
    for (const json& s : doc.at("stations")) {
        (s.is_object() && s.value("ok", false) ? out.stationsOk : out.stationsRejected) += 1;
        out.qcFlags += count(s, "flags");
    }
    if (doc.contains("continuous") && doc.at("continuous").is_array()) {
        out.spans = doc.at("continuous").size();
        for (const json& c : doc.at("continuous"))
            if (c.is_object() && c.contains("result"))
                out.qcFlags += count(c.at("result"), "flags");
    }
    out.warnings = count(doc, "warnings");
    const json at = doc.contains("uncertainty") && doc.at("uncertainty").is_object() &&
                            doc.at("uncertainty").contains("atTd")
                        ? doc.at("uncertainty").at("atTd")
                        : json();
    if (at.is_object()) {
        out.tdMeasuredDepth = number(at, "md_m");
        out.ellipse95Major = number(at, "ellipse95Major_m");
        out.ellipse95Minor = number(at, "ellipse95Minor_m");
        out.tvd95 = number(at, "tvd95_m");
    } else if (count(doc, "trajectory") > 0) {
        out.tdMeasuredDepth = number(doc.at("trajectory").back(), "md_m");
    }
    return out;
}

RunSummary readRunSummary(const std::string& path) {
    return parseRunSummary(readFileBytes(path), path);
}

}  // namespace apsida::io
