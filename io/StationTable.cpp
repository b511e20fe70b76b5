#include "StationTable.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "CsvFormat.h"
#include "MessageText.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

using core::units::radpsToDegph;

constexpr const char* kHeader =
    "station,status,reason,md_m,t_start_s,t_end_s,positions,inclination_deg,azimuth_deg,"
    "sigma_azimuth_deg,formula,azimuth_ml_deg,housing_toolface_deg,sigma_toolface_deg,"
    "housing_heading_deg,sigma_heading_deg,omega1_degph,omega2_degph,bias_degph,"
    "earth_rate_check_degph,"
    // beyond the contract
    "sigma_inclination_deg,azimuth_sin_deg,sigma_azimuth_sin_deg,azimuth_tg_deg,"
    "sigma_azimuth_tg_deg,sigma_azimuth_ml_deg,whipstock_toolface_deg,housing_heading_paper_deg,"
    "sigma_heading_paper_deg,bias_trend_degph_per_h,sigma_earth_rate_check_degph,"
    "lsq_residual_dof,gravity_error_mg,flags,reason_kind,flag_kinds\n";

/// An angle [rad] as degree text where it is defined, an empty cell where not.
std::string degreesWhere(bool defined, double rad) {
    return defined ? formatDegrees(rad) : std::string{};
}

/// The flags' English, then the kind codes of the reason and of the flags (the last columns).
std::string flagsAndKinds(const core::StationReport& s) {
    return csvField(englishText(s.flags)) + ',' + csvField(kindCodes(s.reason)) + ',' +
           csvField(kindCodes(s.flags));
}

}  // namespace

std::string stationsCsv(std::span<const core::StationReport> stations, double whipstockOffset) {
    std::ostringstream csv;
    csv << kHeader;
    int number = 0;
    for (const core::StationReport& s : stations) {
        const core::StationSegment& seg = s.segment;
        csv << ++number << ',' << (s.ok ? "ok" : "rejected") << ','
            << csvField(englishText(s.reason)) << ',' << formatFixed(seg.depth, 3) << ','
            << formatFixed(seg.startTime, 3) << ',' << formatFixed(seg.endTime, 3) << ','
            << seg.positions.size() << ',';
        if (!s.ok || !s.result) {
            csv << std::string(13, ',') << std::string(13, ',') << flagsAndKinds(s) << '\n';
            continue;
        }
        const core::StationResult& r = *s.result;
        const bool az = r.azimuthDefined, tf = r.toolfaceDefined;
        csv << formatDegrees(r.inclination.value) << ',' << degreesWhere(az, r.azimuth.value) << ','
            << degreesWhere(az, r.azimuth.sigma) << ',' << core::toString(r.formula) << ','
            << degreesWhere(az, r.azimuthMl.value) << ','
            << degreesWhere(tf, r.housingToolface.value) << ','
            << degreesWhere(tf, r.housingToolface.sigma) << ','
            << formatDegrees(r.housingHeading.value) << ',' << formatDegrees(r.housingHeading.sigma)
            << ',' << formatFixed(radpsToDegph(r.rates.omega1)) << ','
            << formatFixed(radpsToDegph(r.rates.omega2)) << ','
            << formatFixed(radpsToDegph(r.rates.bias)) << ','
            << formatFixed(radpsToDegph(r.earthRateCheck)) << ',';
        csv << formatDegrees(r.inclination.sigma) << ',' << degreesWhere(az, r.azimuthSin.value)
            << ',' << degreesWhere(az, r.azimuthSin.sigma) << ','
            << degreesWhere(az, r.azimuthTg.value) << ',' << degreesWhere(az, r.azimuthTg.sigma)
            << ',' << degreesWhere(az, r.azimuthMl.sigma) << ','
            << degreesWhere(tf, core::units::wrapTwoPi(r.housingToolface.value + whipstockOffset))
            << ',' << formatDegrees(r.housingHeadingPaper.value) << ','
            << formatDegrees(r.housingHeadingPaper.sigma) << ','
            << formatFixed(radpsToDegph(r.rates.biasTrend) * core::units::kHour) << ','
            << formatFixed(radpsToDegph(r.earthRateCheckSigma)) << ',' << r.rates.degreesOfFreedom
            << ',' << formatFixed(s.gravityError * 1e3) << ',' << flagsAndKinds(s) << '\n';
    }
    return csv.str();
}

}  // namespace apsida::io
