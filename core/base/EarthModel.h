#pragma once
// The Earth at the wellhead: Earth rate and WGS84 normal gravity, through GeographicLib.

namespace apsida::core {

class EarthModel {
  public:
    /// @param latitude geodetic latitude φ [rad], −π/2…π/2; @param height ellipsoidal height [m].
    EarthModel(double latitude, double height = 0.0);

    [[nodiscard]] double latitude() const { return latitude_; }
    [[nodiscard]] double height() const { return height_; }
    /// Earth's rotation rate Ω [rad/s] (WGS84).
    [[nodiscard]] static double earthRate();
    /// Horizontal Earth rate Ω cos φ [rad/s].
    [[nodiscard]] double horizontalRate() const;
    /// Vertical Earth rate Ω sin φ [rad/s].
    [[nodiscard]] double verticalRate() const;
    /// Magnitude of WGS84 normal gravity at latitude and height [m/s²].
    [[nodiscard]] double normalGravity() const { return gravity_; }
    /// Normal gravity in units of g0 = 9.80665 m/s².
    [[nodiscard]] double gravityRatio() const;

  private:
    double latitude_;
    double height_;
    double gravity_;
};

}  // namespace apsida::core
