#include "StationTable.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "CsvFormat.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

using core::units::radpsToDegph;
using core::units::radToDeg;

constexpr const char* kHeader =
    "station,status,reason,md_m,t_start_s,t_end_s,positions,inclination_deg,azimuth_deg,"
    "sigma_azimuth_deg,formula,azimuth_ml_deg,housing_toolface_deg,sigma_toolface_deg,"
    "housing_heading_deg,sigma_heading_deg,omega1_degph,omega2_degph,bias_degph,"
    "earth_rate_check_degph,"
    // beyond the contract
    "sigma_inclination_deg,azimuth_sin_deg,sigma_azimuth_sin_deg,azimuth_tg_deg,"
    "sigma_azimuth_tg_deg,sigma_azimuth_ml_deg,whipstock_toolface_deg,housing_heading_paper_deg,"
    "sigma_heading_paper_deg,bias_trend_degph_per_h,sigma_earth_rate_check_degph,"
    "lsq_residual_dof,gravity_error_mg,flags\n";

std::optional<double> deg(bool defined, double rad) {
    return defined ? std::optional<double>(radToDeg(rad)) : std::nullopt;
}

std::string join(const std::vector<std::string>& flags) {
    std::string out;
    for (const std::string& f : flags)
        out += (out.empty() ? "" : "; ") + f;
    return out;
}

}  // namespace

std::string stationsCsv(std::span<const core::StationReport> stations, double whipstockOffset) {
    std::ostringstream csv;
    csv << kHeader;
    int number = 0;
    for (const core::StationReport& s : stations) {
        const core::StationSegment& seg = s.segment;
        csv << ++number << ',' << (s.ok ? "ok" : "rejected") << ',' << csvField(s.reason) << ','
            << formatFixed(seg.depth, 3) << ',' << formatFixed(seg.startTime, 3) << ','
            << formatFixed(seg.endTime, 3) << ',' << seg.positions.size() << ',';
        if (!s.ok || !s.result) {
            csv << std::string(13, ',') << std::string(13, ',') << csvField(join(s.flags)) << '\n';
            continue;
        }
        const core::StationResult& r = *s.result;
        const bool az = r.azimuthDefined, tf = r.toolfaceDefined;
        csv << formatFixed(radToDeg(r.inclination.value)) << ','
            << formatFixed(deg(az, r.azimuth.value)) << ',' << formatFixed(deg(az, r.azimuth.sigma))
            << ',' << core::toString(r.formula) << ',' << formatFixed(deg(az, r.azimuthMl.value))
            << ',' << formatFixed(deg(tf, r.housingToolface.value)) << ','
            << formatFixed(deg(tf, r.housingToolface.sigma)) << ','
            << formatFixed(radToDeg(r.housingHeading.value)) << ','
            << formatFixed(radToDeg(r.housingHeading.sigma)) << ','
            << formatFixed(radpsToDegph(r.rates.omega1)) << ','
            << formatFixed(radpsToDegph(r.rates.omega2)) << ','
            << formatFixed(radpsToDegph(r.rates.bias)) << ','
            << formatFixed(radpsToDegph(r.earthRateCheck)) << ',';
        csv << formatFixed(radToDeg(r.inclination.sigma)) << ','
            << formatFixed(deg(az, r.azimuthSin.value)) << ','
            << formatFixed(deg(az, r.azimuthSin.sigma)) << ','
            << formatFixed(deg(az, r.azimuthTg.value)) << ','
            << formatFixed(deg(az, r.azimuthTg.sigma)) << ','
            << formatFixed(deg(az, r.azimuthMl.sigma)) << ','
            << formatFixed(
                   deg(tf, core::units::wrapTwoPi(r.housingToolface.value + whipstockOffset)))
            << ',' << formatFixed(radToDeg(r.housingHeadingPaper.value)) << ','
            << formatFixed(radToDeg(r.housingHeadingPaper.sigma)) << ','
            << formatFixed(radpsToDegph(r.rates.biasTrend) * core::units::kHour) << ','
            << formatFixed(radpsToDegph(r.earthRateCheckSigma)) << ',' << r.rates.degreesOfFreedom
            << ',' << formatFixed(s.gravityError * 1e3) << ',' << csvField(join(s.flags)) << '\n';
    }
    return csv.str();
}

}  // namespace apsida::io
