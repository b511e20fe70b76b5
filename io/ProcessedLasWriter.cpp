#include "ProcessedLasWriter.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "LasWriter.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

namespace u = core::units;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The shortest text that reads back exactly.
std::string headerNumber(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return {buf, r.ptr};
}

/// Degrees from radians to 1e-9° (0.1 mm on the ground), without the conversion's last-bit
/// noise: 60, not 59.99999999999999.
std::string headerDegrees(double rad) {
    const double v = std::round(rad / u::kDegree * 1e9) / 1e9;
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return {buf, r.ptr};
}

LasHeaderItem item(std::string mnemonic, std::string unit, std::string value,
                   std::string description) {
    LasHeaderItem i;
    i.mnemonic = mnemonic;
    i.originalMnemonic = std::move(mnemonic);
    i.unit = std::move(unit);
    i.value = std::move(value);
    i.description = std::move(description);
    return i;
}

struct Columns {
    std::vector<double> md, inc, az, tvd, ns, ew, dls, azSigma, gridAz;
};

/// The document; its curves point into c, which must outlive it.
LasDocument document(const core::ProcessedRun& run, const ExportContext& context, Columns& c) {
    const std::size_t n = run.trajectory.size();
    for (auto* v : {&c.md, &c.inc, &c.az, &c.tvd, &c.ns, &c.ew, &c.dls, &c.azSigma, &c.gridAz})
        v->reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        c.md.push_back(p.station.measuredDepth);
        c.inc.push_back(p.station.inclination);
        c.az.push_back(p.station.azimuth);
        c.tvd.push_back(p.verticalDepth);
        c.ns.push_back(p.north);
        c.ew.push_back(p.east);
        c.dls.push_back(p.doglegPer(10.0));
        const core::SurveyPoint* sp = i < run.run.survey.size() ? &run.run.survey[i] : nullptr;
        c.azSigma.push_back(sp && sp->azimuthDefined ? sp->azimuthSigma : kNaN);
        const GridValues* g = context.gridAt(i);
        c.gridAz.push_back(g ? u::wrapTwoPi(g->gridAzimuth) : kNaN);
    }

    LasDocument doc;
    const RawLogStrings& s = context.strings;
    doc.well = {item("COMP", "", s.company, "COMPANY"),
                item("WELL", "", s.well, "WELL"),
                item("FLD", "", s.field, "FIELD"),
                item("LOC", "", s.location, "LOCATION"),
                item("SRVC", "", s.serviceCompany, "SERVICE COMPANY"),
                item("DATE", "", s.date, "LOG DATE"),
                item("UWI", "", s.uwi, "UNIQUE WELL ID"),
                item("LATI", "DEG", headerDegrees(context.site.latitude), "WELLHEAD LATITUDE"),
                item("LONG", "DEG", headerDegrees(context.site.longitude), "WELLHEAD LONGITUDE")};
    if (context.site.groundElevation)
        doc.well.push_back(
            item("ELEV", "M", headerNumber(*context.site.groundElevation), "WELLHEAD ELEVATION"));
    if (context.site.rotaryTableElevation)
        doc.well.push_back(item("EKB", "M", headerNumber(*context.site.rotaryTableElevation),
                                "ROTARY TABLE ELEVATION"));
    doc.parameters = {item("AZRF", "", "TRUE NORTH", "AZIMUTH REFERENCE OF AZIM"),
                      item("TRMT", "", "MINIMUM CURVATURE", "TRAJECTORY METHOD"),
                      item("DLSL", "M", "10", "DOGLEG SEVERITY COURSE LENGTH")};
    doc.otherText = "Processed by Apsida " + context.softwareVersion;
    if (!context.sourceFile.empty())
        doc.otherText += " from " + context.sourceFile;
    doc.otherText += ".\n";
    if (!run.trajectory.empty())
        doc.otherText +=
            "Trajectory start: " + std::string(tieSourceSentence(run.tieSource)) + "\n";

    doc.curves = {
        {"DEPT", "M", "MEASURED DEPTH", &c.md, 3, 1.0},
        {"INCL", "DEG", "INCLINATION", &c.inc, 4, 1.0 / u::kDegree},
        {"AZIM", "DEG", "AZIMUTH, TRUE NORTH", &c.az, 4, 1.0 / u::kDegree},
        {"TVD", "M", "TRUE VERTICAL DEPTH", &c.tvd, 3, 1.0},
        {"NS", "M", "NORTH(+)/SOUTH(-) FROM WELLHEAD", &c.ns, 3, 1.0},
        {"EW", "M", "EAST(+)/WEST(-) FROM WELLHEAD", &c.ew, 3, 1.0},
        {"DLS", "DEG/10M", "DOGLEG SEVERITY", &c.dls, 4, 1.0 / u::kDegree},  // rad/10 m → °/10 m
        {"AZSD", "DEG", "AZIMUTH 1 SIGMA", &c.azSigma, 4, 1.0 / u::kDegree},
    };
    if (!context.grid.empty())
        doc.curves.push_back(
            {"GAZM", "DEG", "AZIMUTH, GRID NORTH", &c.gridAz, 4, 1.0 / u::kDegree});
    return doc;
}

}  // namespace

std::string processedLas(const core::ProcessedRun& run, const ExportContext& context) {
    Columns columns;
    return formatLas(document(run, context, columns));
}

}  // namespace apsida::io
