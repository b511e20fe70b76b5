#pragma once
// The grid a user asks for (conventions §7): UTM on WGS84, a Gauss–Krüger zone of SK-42 (Pulkovo
// 1942) or of GSK-2011, or any projected CRS PROJ knows by its EPSG code. Plain data: the zone may
// be left open and fixed later from the wellhead (forSite). Parsing gives clear errors.

#include <optional>
#include <string>
#include <string_view>

#include "core/base/Result.h"

namespace apsida::geodesy {

class GridSystem {
  public:
    enum class Kind {
        Utm,                 ///< UTM on WGS84 (GeographicLib::UTMUPS)
        GaussKrugerSk42,     ///< EPSG:28402…28432 "Pulkovo 1942 / Gauss-Kruger zone 2…32"
        GaussKrugerGsk2011,  ///< EPSG:20904…20932 "GSK-2011 / Gauss-Kruger zone 4…32"
        Epsg,                ///< any projected CRS of PROJ's database
    };
    enum class Hemisphere { FromLatitude, North, South };

    static constexpr int kSk42FirstZone = 2;
    static constexpr int kSk42LastZone = 32;
    static constexpr int kGsk2011FirstZone = 4;
    static constexpr int kGsk2011LastZone = 32;

    /// `utm`, `utm:43`, `utm:43N`, `utm:43s`, `gk-sk42`, `gk-sk42:13`, `gk-gsk2011`,
    /// `gk-gsk2011:13`, `EPSG:28413` (case-insensitive; surrounding blanks ignored).
    static core::Result<GridSystem> parse(std::string_view text);

    /// UTM zone 1…60 or, when none is given, the standard zone of the wellhead (with the Norway
    /// and Svalbard exceptions; UPS never). The hemisphere, unless forced, follows the latitude.
    static core::Result<GridSystem> utm(std::optional<int> zone = {},
                                        Hemisphere hemisphere = Hemisphere::FromLatitude);
    /// Zone 2…32, or from the wellhead: N = floor(λ/6°) + 1 with λ in [0°, 360°).
    static core::Result<GridSystem> gaussKrugerSk42(std::optional<int> zone = {});
    /// Zone 4…32, or from the wellhead as for SK-42.
    static core::Result<GridSystem> gaussKrugerGsk2011(std::optional<int> zone = {});
    /// Any positive code; whether PROJ knows it as a projected CRS is checked by GridProjection.
    static core::Result<GridSystem> epsg(int code);

    [[nodiscard]] Kind kind() const { return kind_; }
    /// The UTM or Gauss–Krüger zone; empty while it is to come from the wellhead (and for Epsg).
    [[nodiscard]] std::optional<int> zone() const { return zone_; }
    [[nodiscard]] Hemisphere hemisphere() const { return hemisphere_; }
    /// The EPSG code of the projected CRS once the zone is known (UTM: 326zz / 327zz once the
    /// hemisphere is known too); empty before.
    [[nodiscard]] std::optional<int> epsgCode() const;

    /// The system with zone (and UTM hemisphere) fixed for a wellhead at WGS84 latitude and
    /// longitude [rad]. Errors: coordinates not finite or |φ| > 90°, a default Gauss–Krüger zone
    /// outside the datum's zones.
    [[nodiscard]] core::Result<GridSystem> forSite(double latitude, double longitude) const;

    /// The canonical text; parse(text()) gives the same system.
    [[nodiscard]] std::string text() const;

    bool operator==(const GridSystem&) const = default;

  private:
    GridSystem(Kind kind, std::optional<int> zone, Hemisphere hemisphere, int code)
        : kind_(kind), zone_(zone), hemisphere_(hemisphere), code_(code) {}

    Kind kind_ = Kind::Utm;
    std::optional<int> zone_;
    Hemisphere hemisphere_ = Hemisphere::FromLatitude;
    int code_ = 0;  ///< Epsg only
};

}  // namespace apsida::geodesy
