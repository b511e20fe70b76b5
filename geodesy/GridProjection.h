#pragma once
// A grid at one wellhead (conventions §7): the wellhead's grid coordinates, the meridian
// convergence γ and point scale factor k there, and the trajectory's offsets (north, east from the
// wellhead, true north, metres) put on the grid, each point projected exactly (toGridExact), with
//
//     grid azimuth = true azimuth − γ.
//
// γ is the bearing of grid north measured clockwise from true north (GeographicLib's sign; east
// of the central meridian in the northern hemisphere γ > 0). gridOffset is the local similarity
// at the wellhead, grid north = k (n cos γ + e sin γ), grid east = k (e cos γ − n sin γ); it
// neglects the change of k and the curvature of the geodesic's image across the offsets (second
// order in the offset, growing with the distance from the central meridian) and the elevation
// factor (offsets are put on at the ellipsoid's scale). Measured at 5 km (1 km): 69 mm (2.7 mm)
// 222 km off the central meridian, 43 mm (1.7 mm) 140 km off it, 1 mm on it
// (tests/geodesy/GridProjectionTest.cpp), which is why the trajectory goes through toGridExact.
//
// "True north" is the north of the CRS's own ellipsoid (WGS84 for UTM, Krassovsky for SK-42): γ is
// the projection's convergence there (proj_factors). WGS84 north differs from Pulkovo 1942 north
// at Bystrinskoye by 4.5″ (the datum shift tilts the normal), below the deflection of the vertical
// a gyro's north carries; it is not applied.
//
// UTM goes through GeographicLib::UTMUPS; every other system through PROJ by EPSG code, from
// WGS84 (EPSG:4326) with the datum transformation PROJ picks for the wellhead (for SK-42 in
// Russia the GOST 32453 Helmert, "Pulkovo 1942 to WGS 84 (20)"). Gauss–Krüger CRSs have the axes
// X north, Y east (Y with the zone number in front: 13 500 000 m false easting in zone 13); here
// easting is always Y and northing always X.

#include <memory>
#include <string>

#include "core/base/Result.h"
#include "geodesy/GridSystem.h"

namespace apsida::geodesy {

struct GridPoint {
    double easting = 0.0;   ///< [m] (Gauss–Krüger Y, with the zone prefix)
    double northing = 0.0;  ///< [m] (Gauss–Krüger X)
};

/// Offsets from the wellhead along the grid's axes [m].
struct GridOffset {
    double east = 0.0;
    double north = 0.0;
};

struct GeographicPoint {
    double latitude = 0.0;   ///< WGS84 [rad]
    double longitude = 0.0;  ///< WGS84 [rad]
};

class GridProjection {
  public:
    /// The grid of `system` at a wellhead at WGS84 latitude and longitude [rad]; the zone, when
    /// open, comes from the wellhead (GridSystem::forSite). Errors: invalid coordinates, an EPSG
    /// code PROJ does not know or that is not a projected CRS, a projection that is not conformal
    /// (the similarity would be wrong), a wellhead PROJ or GeographicLib cannot project.
    static core::Result<GridProjection> create(const GridSystem& system, double latitude,
                                               double longitude);

    GridProjection(GridProjection&&) noexcept;
    GridProjection& operator=(GridProjection&&) noexcept;
    ~GridProjection();

    /// The system with its zone and hemisphere fixed.
    [[nodiscard]] const GridSystem& system() const { return system_; }
    /// The CRS's name ("WGS 84 / UTM zone 32N", "Pulkovo 1942 / Gauss-Kruger zone 13").
    [[nodiscard]] const std::string& crsName() const { return crsName_; }
    /// The operation that took the wellhead from WGS84 to the grid (PROJ's name; for UTM
    /// "GeographicLib UTMUPS").
    [[nodiscard]] const std::string& operationName() const { return operationName_; }
    /// False when the wellhead lies outside the CRS's area of use (the numbers are still given).
    [[nodiscard]] bool withinAreaOfUse() const { return withinAreaOfUse_; }

    [[nodiscard]] const GridPoint& wellhead() const { return wellhead_; }
    /// Meridian convergence γ at the wellhead [rad]: grid azimuth = true azimuth − γ.
    [[nodiscard]] double convergence() const { return convergence_; }
    /// Point scale factor k at the wellhead.
    [[nodiscard]] double scale() const { return scale_; }

    /// A true azimuth [rad] as a grid azimuth [rad, 0…2π).
    [[nodiscard]] double gridAzimuth(double trueAzimuth) const;
    /// Offsets north, east of true north [m] rotated by γ and scaled by k (the similarity).
    [[nodiscard]] GridOffset gridOffset(double north, double east) const;

    /// A trajectory point's offsets north, east [m] on the grid, exactly: taken as east, north in
    /// the tangent plane at the wellhead of the CRS's own ellipsoid (WGS84 for UTM, Krassovsky for
    /// SK-42; GeographicLib::LocalCartesian, height 0) and that point projected exactly. The
    /// wellhead plus gridOffset differs from it by the similarity's second-order terms only.
    [[nodiscard]] core::Result<GridPoint> toGridExact(double north, double east) const;

    /// Exact: a WGS84 point [rad] through the same transformation as the wellhead.
    [[nodiscard]] core::Result<GridPoint> project(double latitude, double longitude) const;
    /// Exact inverse of project().
    [[nodiscard]] core::Result<GeographicPoint> unproject(const GridPoint& point) const;

  private:
    struct Proj;  // PROJ's context and operations; null for UTM

    GridProjection(GridSystem system, std::unique_ptr<Proj> proj);

    GridSystem system_;
    std::unique_ptr<Proj> proj_;
    std::string crsName_;
    std::string operationName_;
    bool withinAreaOfUse_ = true;
    double latitude_ = 0.0;   ///< wellhead, WGS84 [rad]
    double longitude_ = 0.0;  ///< [rad]
    GridPoint wellhead_;
    double convergence_ = 0.0;
    double scale_ = 1.0;
};

}  // namespace apsida::geodesy
