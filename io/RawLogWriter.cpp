#include "RawLogWriter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "LasWriter.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

namespace u = core::units;

/// A header number: 12 significant digits, enough for any parameter and free of the noise of
/// the unit conversions ("0.02", not "0.020000000000000004").
std::string headerNumber(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
    return std::string(buf, r.ptr);
}

LasHeaderItem item(std::string mnemonic, std::string unit, std::string value,
                   std::string description) {
    return {mnemonic, mnemonic, std::move(unit), std::move(value), std::move(description), 0};
}

/// Digits after the point for time: 3, or enough that the smallest step keeps ten units of the
/// last digit (so rounding never makes two times equal).
int timeDecimals(const std::vector<double>& t) {
    double minStep = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < t.size(); ++i)
        minStep = std::min(minStep, t[i] - t[i - 1]);
    if (!(minStep > 0.0) || !std::isfinite(minStep))
        return 3;
    // 1e-9: a step of 0.01 summed in floating point (0.00999999...) still needs 3 digits
    const int d = static_cast<int>(std::ceil(-std::log10(minStep) - 1e-9)) + 1;
    return std::clamp(d, 3, 9);
}

LasDocument document(const core::RawLog& log, const RawLogHeader& header) {
    const core::RawSamples& s = log.samples;
    const std::size_t n = s.time.size();
    for (const std::vector<double>* v :
         {&s.depth, &s.gyroRate, &s.accelX, &s.accelY, &s.accelZ, &s.frameAngle}) {
        if (v->size() != n)
            throw std::invalid_argument("raw log: the sample vectors differ in length");
    }
    if (!s.temperature.empty() && s.temperature.size() != n)
        throw std::invalid_argument("raw log: the temperature differs in length from time");
    for (const RawLogExtraCurve& c : header.extraCurves) {
        if (c.values.size() != n)
            throw std::invalid_argument("raw log: curve " + c.mnemonic +
                                        " differs in length from time");
    }
    if (n == 0)
        throw std::invalid_argument("raw log: no samples");

    LasDocument doc;
    const RawLogStrings& str = header.strings;
    const core::WellSite& site = log.site;
    doc.well = {
        item("COMP", "", str.company, "COMPANY"),
        item("WELL", "", str.well, "WELL"),
        item("FLD", "", str.field, "FIELD"),
        item("LOC", "", str.location, "LOCATION"),
        item("SRVC", "", str.serviceCompany, "SERVICE COMPANY"),
        item("DATE", "", str.date, "LOG DATE"),
        item("UWI", "", str.uwi, "UNIQUE WELL ID"),
        item("LATI", "DEG", headerNumber(site.latitude / u::kDegree), "WELLHEAD LATITUDE"),
        item("LONG", "DEG", headerNumber(site.longitude / u::kDegree), "WELLHEAD LONGITUDE")};
    if (site.groundElevation)
        doc.well.push_back(
            item("ELEV", "M", headerNumber(*site.groundElevation), "WELLHEAD ELEVATION"));
    if (site.rotaryTableElevation)
        doc.well.push_back(
            item("EKB", "M", headerNumber(*site.rotaryTableElevation), "ROTARY TABLE ELEVATION"));

    const core::ProbeParameters& p = log.probe;
    doc.parameters = {
        item("TOOL", "", str.tool, "TOOL MODEL"),
        item("SNUM", "", str.serialNumber, "TOOL SERIAL"),
        item("GKX", "DEG/H/G", headerNumber(p.gyro.gSensitivity.x() / u::kDegreePerHour),
             "GYRO G-SENSITIVITY X"),
        item("GKY", "DEG/H/G", headerNumber(p.gyro.gSensitivity.y() / u::kDegreePerHour),
             "GYRO G-SENSITIVITY Y"),
        item("GKZ", "DEG/H/G", headerNumber(p.gyro.gSensitivity.z() / u::kDegreePerHour),
             "GYRO G-SENSITIVITY Z"),
        item("GSF", "PPM", headerNumber(p.gyro.scaleFactor / u::kPpm), "GYRO SCALE-FACTOR ERROR"),
        item("FOFS", "DEG", headerNumber(p.whipstockOffset / u::kDegree), "WHIPSTOCK OFFSET")};
    if (p.tieOn) {
        const core::TieOn& t = *p.tieOn;
        doc.parameters.push_back(item("TIEMD", "M", headerNumber(t.measuredDepth), "TIE-ON MD"));
        doc.parameters.push_back(item("TIETVD", "M", headerNumber(t.verticalDepth), "TIE-ON TVD"));
        doc.parameters.push_back(item("TIEN", "M", headerNumber(t.north), "TIE-ON NORTH"));
        doc.parameters.push_back(item("TIEE", "M", headerNumber(t.east), "TIE-ON EAST"));
        if (t.inclination)
            doc.parameters.push_back(item(
                "TIEINC", "DEG", headerNumber(*t.inclination / u::kDegree), "TIE-ON INCLINATION"));
        if (t.azimuth)
            doc.parameters.push_back(
                item("TIEAZ", "DEG", headerNumber(*t.azimuth / u::kDegree), "TIE-ON TRUE AZIMUTH"));
    }
    doc.parameters.insert(doc.parameters.end(), header.otherParameters.begin(),
                          header.otherParameters.end());
    doc.otherText = header.otherText;

    doc.curves = {{"TIME", "S", "ELAPSED TIME", &s.time, timeDecimals(s.time), 1.0},
                  {"DEPT", "M", "CABLE DEPTH", &s.depth, 3, 1.0},
                  {"GYRO", "DEG/H", "ANGULAR RATE ALONG GYRO INPUT AXIS", &s.gyroRate, 4,
                   1.0 / u::kDegreePerHour},
                  {"ACCX", "G", "ACCELEROMETER X", &s.accelX, 7, 1.0},
                  {"ACCY", "G", "ACCELEROMETER Y", &s.accelY, 7, 1.0},
                  {"ACCZ", "G", "ACCELEROMETER Z", &s.accelZ, 7, 1.0},
                  {"FRAM", "DEG", "FRAME ANGLE TO HOUSING", &s.frameAngle, 2, 1.0 / u::kDegree}};
    if (!s.temperature.empty())
        doc.curves.push_back({"TEMP", "DEGC", "PROBE TEMPERATURE", &s.temperature, 2, 1.0});
    for (const RawLogExtraCurve& c : header.extraCurves)
        doc.curves.push_back({c.mnemonic, c.unit, c.description, &c.values, std::nullopt, 1.0});
    return doc;
}

}  // namespace

void writeRawLog(const std::string& path, const core::RawLog& log, const RawLogHeader& header) {
    writeLas(path, document(log, header));
}

void writeRawLog(const std::string& path, const RawLogFile& file) {
    writeRawLog(path, file.log, file.header);
}

std::string formatRawLog(const core::RawLog& log, const RawLogHeader& header) {
    return formatLas(document(log, header));
}

}  // namespace apsida::io
