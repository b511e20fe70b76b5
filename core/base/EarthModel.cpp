#include "core/base/EarthModel.h"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::core {

EarthModel::EarthModel(double latitude, double height) : latitude_(latitude), height_(height) {
    const GeographicLib::NormalGravity& wgs84 = GeographicLib::NormalGravity::WGS84();
    double gammaY = 0.0, gammaZ = 0.0;
    wgs84.Gravity(units::radToDeg(latitude), height, gammaY, gammaZ);
    gravity_ = std::hypot(gammaY, gammaZ);
}

double EarthModel::earthRate() {
    return GeographicLib::Constants::WGS84_omega<double>();
}
double EarthModel::horizontalRate() const {
    return earthRate() * std::cos(latitude_);
}
double EarthModel::verticalRate() const {
    return earthRate() * std::sin(latitude_);
}
double EarthModel::gravityRatio() const {
    return gravity_ / units::kStandardGravity;
}

}  // namespace apsida::core
