#include "GridProjection.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/Math.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <cmath>

#include "ProjContext.h"
#include "core/base/Units.h"

namespace apsida::geodesy {

namespace {

using GeographicLib::UTMUPS;

/// Tolerance on PROJ's angular distortion ω [rad] for a projection to count as conformal
/// (PROJ differentiates numerically; a transverse Mercator gives ~1e-9).
constexpr double kConformalTolerance = 1e-6;

double degrees(double radians) {
    return radians / GeographicLib::Math::degree();
}
double radians(double degrees) {
    return degrees * GeographicLib::Math::degree();
}

bool finite(const PJ_COORD& c) {
    return std::isfinite(c.xy.x) && std::isfinite(c.xy.y) && c.xy.x != HUGE_VAL &&
           c.xy.y != HUGE_VAL;
}

}  // namespace

struct GridProjection::Proj {
    ProjContext context;  // first: outlives the objects below
    ProjContext::Object target;
    ProjContext::Object wgs84ToGrid;  // lon, lat [deg] → easting, northing [m]
    ProjContext::Object baseToGrid;   // the CRS's own lon, lat [deg] → easting, northing [m]
    double baseLatitude = 0.0;        // the wellhead in the CRS's own geographic CRS [deg]
    double baseLongitude = 0.0;
    double equatorialRadius = 0.0;  // of the CRS's ellipsoid, from PROJ [m]
    double flattening = 0.0;
};

GridProjection::GridProjection(GridSystem system, std::unique_ptr<Proj> proj)
    : system_(std::move(system)), proj_(std::move(proj)) {}
GridProjection::GridProjection(GridProjection&&) noexcept = default;
GridProjection& GridProjection::operator=(GridProjection&&) noexcept = default;
GridProjection::~GridProjection() = default;

core::Result<GridProjection> GridProjection::create(const GridSystem& requested, double latitude,
                                                    double longitude) {
    auto resolved = requested.forSite(latitude, longitude);
    if (!resolved)
        return core::Error{resolved.error()};
    const GridSystem& system = resolved.value();

    if (system.kind() == GridSystem::Kind::Utm) {
        GridProjection grid(system, nullptr);
        grid.latitude_ = latitude;
        grid.longitude_ = longitude;
        const bool north = system.hemisphere() == GridSystem::Hemisphere::North;
        grid.crsName_ = "WGS 84 / UTM zone " + std::to_string(*system.zone()) + (north ? "N" : "S");
        grid.operationName_ = "GeographicLib UTMUPS";
        try {
            int zone = 0;
            bool northp = true;
            double gammaDeg = 0.0;
            double k = 1.0;
            UTMUPS::Forward(degrees(latitude), degrees(longitude), zone, northp,
                            grid.wellhead_.easting, grid.wellhead_.northing, gammaDeg, k,
                            *system.zone());
            if (northp != north)
                grid.wellhead_.northing += north ? -UTMUPS::UTMShift() : UTMUPS::UTMShift();
            grid.convergence_ = radians(gammaDeg);
            grid.scale_ = k;
            // A standard zone's band (the Norway and Svalbard exceptions aside) is 6° wide.
            grid.withinAreaOfUse_ =
                zone == UTMUPS::StandardZone(degrees(latitude), degrees(longitude), UTMUPS::UTM);
        } catch (const std::exception& e) {
            return core::Error{"UTM zone " + std::to_string(*system.zone()) +
                               " cannot hold the wellhead: " + e.what()};
        }
        return grid;
    }

    if (const auto& loaded = loadProj(); !loaded)
        return core::Error{loaded.error()};
    auto proj = std::make_unique<Proj>();
    ProjContext& context = proj->context;
    const std::string code = "EPSG:" + std::to_string(*system.epsgCode());
    auto target = context.create(code);
    if (!target)
        return core::Error{target.error()};
    if (pj().proj_get_type(target->get()) != PJ_TYPE_PROJECTED_CRS)
        return core::Error{code + " (" + pj().proj_get_name(target->get()) +
                           ") is not a projected CRS"};
    auto wgs84 = context.create("EPSG:4326");
    if (!wgs84)
        return core::Error{wgs84.error()};
    auto toGrid = context.crsToCrs(wgs84->get(), target->get());
    if (!toGrid)
        return core::Error{toGrid.error()};
    proj->target = std::move(target).value();
    proj->wgs84ToGrid = std::move(toGrid).value();

    GridProjection grid(system, std::move(proj));
    grid.latitude_ = latitude;
    grid.longitude_ = longitude;
    PJ_CONTEXT* ctx = grid.proj_->context.get();
    PJ* crs = grid.proj_->target.get();
    grid.crsName_ = pj().proj_get_name(crs);

    auto head = grid.project(latitude, longitude);
    if (!head)
        return core::Error{head.error()};
    grid.wellhead_ = *head;
    const ProjContext::Object used(
        pj().proj_trans_get_last_used_operation(grid.proj_->wgs84ToGrid.get()));
    grid.operationName_ =
        used ? pj().proj_get_name(used.get()) : pj().proj_get_name(grid.proj_->wgs84ToGrid.get());

    double west = 0.0, south = 0.0, east = 0.0, north = 0.0;
    if (pj().proj_get_area_of_use(ctx, crs, &west, &south, &east, &north, nullptr) != 0) {
        const double lat = degrees(latitude);
        const double lon = GeographicLib::Math::AngNormalize(degrees(longitude));
        const bool inLon =
            west <= east ? (lon >= west && lon <= east) : (lon >= west || lon <= east);
        grid.withinAreaOfUse_ = inLon && lat >= south && lat <= north;
    }

    // γ and k from PROJ's factors of the projection, at the wellhead in the CRS's own geographic
    // CRS (for SK-42: Pulkovo 1942 on Krassovsky), reached by the exact inverse projection.
    const ProjContext::Object base(pj().proj_crs_get_geodetic_crs(ctx, crs));
    if (!base)
        return core::Error{grid.proj_->context.error(code + ": no geodetic CRS")};
    auto gridToBase = grid.proj_->context.crsToCrs(crs, base.get());
    if (!gridToBase)
        return core::Error{gridToBase.error()};
    const PJ_COORD onBase =
        pj().proj_trans(gridToBase->get(), PJ_FWD,
                        projCoord(grid.wellhead_.easting, grid.wellhead_.northing, 0.0, 0.0));
    if (!finite(onBase))
        return core::Error{grid.proj_->context.error(code + ": the inverse projection failed")};
    grid.proj_->baseLongitude = onBase.lp.lam;
    grid.proj_->baseLatitude = onBase.lp.phi;
    auto baseToGrid = grid.proj_->context.crsToCrs(base.get(), crs);
    if (!baseToGrid)
        return core::Error{baseToGrid.error()};
    grid.proj_->baseToGrid = std::move(baseToGrid).value();
    const ProjContext::Object ellipsoid(pj().proj_get_ellipsoid(ctx, crs));
    double semiMinor = 0.0;
    double inverseFlattening = 0.0;
    int computed = 0;
    if (!ellipsoid ||
        pj().proj_ellipsoid_get_parameters(ctx, ellipsoid.get(), &grid.proj_->equatorialRadius,
                                           &semiMinor, &computed, &inverseFlattening) == 0) {
        return core::Error{grid.proj_->context.error(code + ": no ellipsoid")};
    }
    grid.proj_->flattening = inverseFlattening != 0.0 ? 1.0 / inverseFlattening : 0.0;
    // proj_factors on the CRS with its axes normalised to easting, northing: PROJ 9.1 returns
    // nonsense (k ≈ 7·10⁶ for EPSG:28413) for a CRS whose first axis is northing, as the
    // Gauss–Krüger CRSs' X is.
    const ProjContext::Object eastNorth(pj().proj_normalize_for_visualization(ctx, crs));
    if (!eastNorth)
        return core::Error{grid.proj_->context.error(code + ": cannot normalise the axis order")};
    pj().proj_errno_reset(eastNorth.get());
    const PJ_FACTORS f = pj().proj_factors(
        eastNorth.get(), projCoord(radians(onBase.lp.lam), radians(onBase.lp.phi), 0.0, 0.0));
    if (pj().proj_errno(eastNorth.get()) != 0)
        return core::Error{grid.proj_->context.error(code + ": PROJ gives no scale factors")};
    if (!(std::abs(f.angular_distortion) < kConformalTolerance)) {
        return core::Error{code + " (" + grid.crsName_ +
                           ") is not conformal: the trajectory cannot be put on it by a rotation "
                           "and a scale"};
    }
    grid.convergence_ = f.meridian_convergence;
    grid.scale_ = f.meridional_scale;
    return grid;
}

double GridProjection::gridAzimuth(double trueAzimuth) const {
    return core::units::wrapTwoPi(trueAzimuth - convergence_);
}

GridOffset GridProjection::gridOffset(double north, double east) const {
    const double c = std::cos(convergence_);
    const double s = std::sin(convergence_);
    return {scale_ * (east * c - north * s), scale_ * (north * c + east * s)};
}

core::Result<GridPoint> GridProjection::toGridExact(double north, double east) const {
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double h = 0.0;
    if (!proj_) {
        const GeographicLib::LocalCartesian local(degrees(latitude_), degrees(longitude_), 0.0);
        local.Reverse(east, north, 0.0, latDeg, lonDeg, h);
        return project(radians(latDeg), radians(lonDeg));
    }
    const GeographicLib::Geocentric earth(proj_->equatorialRadius, proj_->flattening);
    const GeographicLib::LocalCartesian local(proj_->baseLatitude, proj_->baseLongitude, 0.0,
                                              earth);
    local.Reverse(east, north, 0.0, latDeg, lonDeg, h);
    const PJ_COORD c =
        pj().proj_trans(proj_->baseToGrid.get(), PJ_FWD, projCoord(lonDeg, latDeg, 0.0, 0.0));
    if (!finite(c))
        return core::Error{proj_->context.error("PROJ cannot take the point to " + crsName_)};
    return GridPoint{c.xy.x, c.xy.y};
}

core::Result<GridPoint> GridProjection::project(double latitude, double longitude) const {
    if (!proj_) {
        const bool north = system_.hemisphere() == GridSystem::Hemisphere::North;
        try {
            int zone = 0;
            bool northp = true;
            GridPoint p;
            UTMUPS::Forward(degrees(latitude), degrees(longitude), zone, northp, p.easting,
                            p.northing, *system_.zone());
            if (northp != north)
                p.northing += north ? -UTMUPS::UTMShift() : UTMUPS::UTMShift();
            return p;
        } catch (const std::exception& e) {
            return core::Error{std::string("UTM: ") + e.what()};
        }
    }
    const PJ_COORD c = pj().proj_trans(proj_->wgs84ToGrid.get(), PJ_FWD,
                                       projCoord(degrees(longitude), degrees(latitude), 0.0, 0.0));
    if (!finite(c)) {
        return core::Error{proj_->context.error("PROJ cannot take the point to " + crsName_)};
    }
    return GridPoint{c.xy.x, c.xy.y};
}

core::Result<GeographicPoint> GridProjection::unproject(const GridPoint& point) const {
    if (!proj_) {
        try {
            double latDeg = 0.0;
            double lonDeg = 0.0;
            UTMUPS::Reverse(*system_.zone(), system_.hemisphere() == GridSystem::Hemisphere::North,
                            point.easting, point.northing, latDeg, lonDeg);
            return GeographicPoint{radians(latDeg), radians(lonDeg)};
        } catch (const std::exception& e) {
            return core::Error{std::string("UTM: ") + e.what()};
        }
    }
    const PJ_COORD c = pj().proj_trans(proj_->wgs84ToGrid.get(), PJ_INV,
                                       projCoord(point.easting, point.northing, 0.0, 0.0));
    if (!finite(c))
        return core::Error{
            proj_->context.error("PROJ cannot take the point back from " + crsName_)};
    return GeographicPoint{radians(c.lp.phi), radians(c.lp.lam)};
}

}  // namespace apsida::geodesy
