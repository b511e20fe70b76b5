#pragma once
// A raw probe log as the processing sees it (shared/spec/raw-log.md), in SI units: the sampled
// curves, where the well is, and the tool's calibration. io reads it from LAS and writes it back;
// the simulator makes one; core segments and processes it. Missing samples are NaN.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace apsida::core {

/// The samples, one entry per row, all vectors of equal length (temperature may be empty).
struct RawSamples {
    std::vector<double> time;         ///< elapsed time [s], strictly increasing, never NaN
    std::vector<double> depth;        ///< cable depth from the rotary table [m]
    std::vector<double> gyroRate;     ///< rate along the gyro input axis x, as logged [rad/s]
    std::vector<double> accelX;       ///< specific force along frame x [g0]
    std::vector<double> accelY;       ///< ... y [g0]
    std::vector<double> accelZ;       ///< ... z [g0]
    std::vector<double> frameAngle;   ///< frame angle to the housing F [rad], [0, 2π)
    std::vector<double> temperature;  ///< probe temperature [°C]; empty when not logged

    [[nodiscard]] std::size_t size() const { return time.size(); }
    void reserve(std::size_t rows);
};

/// Where the well is (the log's ~W LATI, LONG, ELEV, EKB).
struct WellSite {
    double latitude = 0.0;   ///< WGS84 latitude [rad], north positive
    double longitude = 0.0;  ///< [rad], east positive
    /// Ground elevation above MSL [m] (ELEV); used as the height for normal gravity.
    std::optional<double> groundElevation;
    /// Rotary-table elevation above MSL [m] (EKB): the zero of depth and TVD.
    std::optional<double> rotaryTableElevation;
};

/// A known point above the survey (an old survey above a sidetrack): the log's TIE* parameters.
struct TieOn {
    double measuredDepth = 0.0;         ///< [m]
    double verticalDepth = 0.0;         ///< TVD [m]
    double north = 0.0;                 ///< from the wellhead [m]
    double east = 0.0;                  ///< [m]
    std::optional<double> inclination;  ///< [rad]
    std::optional<double> azimuth;      ///< true azimuth [rad]
};

/// Factory calibration of the gyro, removed before the rate model (conventions §2).
struct GyroCalibration {
    /// g-dependent drift per specific force along x, y, z [rad/s per g0] (the log's GKX..GKZ).
    Eigen::Vector3d gSensitivity = Eigen::Vector3d::Zero();
    /// Scale-factor error: true rate = logged / (1 + scaleFactor) (the log's GSF × 1e-6).
    double scaleFactor = 0.0;
};

/// The tool's calibration and the rig's measurements (the log's ~P).
struct ProbeParameters {
    GyroCalibration gyro;          ///< GKX..GKZ, GSF
    double whipstockOffset = 0.0;  ///< FOFS [rad], in the trade's clockwise toolface sense
    std::optional<TieOn> tieOn;
};

struct RawLog {
    RawSamples samples;
    WellSite site;
    ProbeParameters probe;
};

inline void RawSamples::reserve(std::size_t rows) {
    for (auto* v : {&time, &depth, &gyroRate, &accelX, &accelY, &accelZ, &frameAngle}) {
        v->reserve(rows);
    }
}

}  // namespace apsida::core
