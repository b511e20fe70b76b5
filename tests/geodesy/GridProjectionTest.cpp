// Grid coordinates, meridian convergence and scale at a wellhead (conventions §7), checked
// against GeographicLib directly (UTM), against PROJ's own command-line tool cs2cs (SK-42 and
// GSK-2011 Gauss–Krüger) and against GeographicLib's transverse Mercator on the Krassovsky
// ellipsoid; and the error a local similarity would make for trajectory offsets, measured against
// the exact projection of each offset point (toGridExact, what the trajectory goes through).
#include "geodesy/GridProjection.h"

#include <gtest/gtest.h>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace apsida::geodesy {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kArcSecond = kDeg / 3600.0;

GridProjection at(const char* system, double latDeg, double lonDeg) {
    auto grid =
        GridProjection::create(GridSystem::parse(system).value(), latDeg * kDeg, lonDeg * kDeg);
    EXPECT_TRUE(grid) << system << ": " << grid.error();
    return std::move(grid).value();
}

double distance(const GridPoint& a, const GridPoint& b) {
    return std::hypot(a.easting - b.easting, a.northing - b.northing);
}

/// The local similarity at the wellhead from γ and k alone: the wellhead plus the offsets turned
/// by −γ and scaled by k (computed here; the trajectory goes through toGridExact).
GridPoint similarity(const GridProjection& grid, double north, double east) {
    const double c = std::cos(grid.convergence());
    const double s = std::sin(grid.convergence());
    return {grid.wellhead().easting + grid.scale() * (east * c - north * s),
            grid.wellhead().northing + grid.scale() * (north * c + east * s)};
}

/// The largest distance between the similarity and toGridExact over eight offsets of length d [m].
double similarityError(const GridProjection& grid, double d) {
    double worst = 0.0;
    for (int i = 0; i < 8; ++i) {
        const double az = i * 45.0 * kDeg;
        const double n = d * std::cos(az);
        const double e = d * std::sin(az);
        const auto exact = grid.toGridExact(n, e);
        EXPECT_TRUE(exact) << exact.error();
        worst = std::max(worst, distance(similarity(grid, n, e), exact.value()));
    }
    return worst;
}

// (a) UTM at 60° N 5° E: the standard zone is 32 (the Norway exception), 4° west of its central
// meridian 9° E. Everything equals GeographicLib's UTMUPS::Forward; γ has the sign of the classic
// γ ≈ (λ − λ0) sin φ, whose neglected terms are ~(Δλ)³ (here 0.0014°).
TEST(GridProjection, UtmEqualsGeographicLib) {
    for (const auto& [system, zone] : {std::pair{"utm", 32}, std::pair{"utm:31", 31}}) {
        SCOPED_TRACE(system);
        const GridProjection grid = at(system, 60.0, 5.0);
        EXPECT_EQ(grid.system().zone(), zone);
        int z = 0;
        bool northp = false;
        double x = 0.0, y = 0.0, gammaDeg = 0.0, k = 0.0;
        GeographicLib::UTMUPS::Forward(60.0, 5.0, z, northp, x, y, gammaDeg, k, zone);
        // Equal but for the last bits of the radian → degree conversion.
        EXPECT_NEAR(grid.wellhead().easting, x, 1e-8);
        EXPECT_NEAR(grid.wellhead().northing, y, 1e-8);
        EXPECT_NEAR(grid.convergence(), gammaDeg * kDeg, 1e-15);
        EXPECT_NEAR(grid.scale(), k, 1e-15);
        const double lambda0 = 6.0 * zone - 183.0;  // the zone's central meridian [deg]
        const double classic = (5.0 - lambda0) * std::sin(60.0 * kDeg);
        EXPECT_NEAR(grid.convergence() / kDeg, classic, 0.005);
        EXPECT_EQ(grid.convergence() > 0, zone == 31);  // east of 3° E: +1.73°; west of 9°: −3.47°
    }
    EXPECT_TRUE(at("utm", 60.0, 5.0).withinAreaOfUse());
    EXPECT_FALSE(at("utm:31", 60.0, 5.0).withinAreaOfUse());
}

// PROJ's proj_factors gives the convergence with GeographicLib's sign: EPSG:32632 through PROJ
// against zone 32 through GeographicLib (PROJ's tmerc and GeographicLib's agree to < 0.1 mm).
TEST(GridProjection, ProjConvergenceHasGeographicLibSign) {
    const GridProjection viaProj = at("EPSG:32632", 60.0, 5.0);
    const GridProjection viaGeographicLib = at("utm:32N", 60.0, 5.0);
    EXPECT_EQ(viaProj.crsName(), "WGS 84 / UTM zone 32N");
    EXPECT_LT(distance(viaProj.wellhead(), viaGeographicLib.wellhead()), 1e-4);
    EXPECT_NEAR(viaProj.convergence(), viaGeographicLib.convergence(), 1e-9);
    EXPECT_LT(viaProj.convergence(), -3.4 * kDeg);
    EXPECT_NEAR(viaProj.scale(), viaGeographicLib.scale(), 1e-9);
}

// (b) SK-42 Gauss–Krüger zone 13 at the Bystrinskoye field, 61.1° N 72.4° E (conventions §7).
TEST(GridProjection, GaussKrugerSk42AtBystrinskoye) {
    const GridProjection grid = at("gk-sk42", 61.1, 72.4);
    EXPECT_EQ(grid.system().text(), "gk-sk42:13");
    EXPECT_EQ(grid.crsName(), "Pulkovo 1942 / Gauss-Kruger zone 13");
    // The GOST 32453 Helmert (x = 23.57, y = −140.95, z = −79.8 m, ry = −0.35″, rz = −0.79″,
    // s = −0.22 ppm), which PROJ 9.1 prefers in Russia to the older (16), 4.5 m.
    EXPECT_NE(grid.operationName().find("Pulkovo 1942 to WGS 84 (20)"), std::string::npos)
        << grid.operationName();
    EXPECT_TRUE(grid.withinAreaOfUse());
    // Y begins with the zone number: false easting 13 500 000 m, 72.4° E is west of 75° E.
    EXPECT_EQ(static_cast<int>(grid.wellhead().easting / 1e6), 13);
    EXPECT_LT(grid.wellhead().easting, 13'500'000.0);

    // The independent reference: PROJ's command-line tool (proj-bin 9.1.1),
    //   echo "61.1 72.4" | cs2cs -d 6 EPSG:4326 EPSG:28413  →  6779466.450763 13359845.697432
    // (X north, Y east).
    EXPECT_NEAR(grid.wellhead().northing, 6779466.450763, 1e-3);
    EXPECT_NEAR(grid.wellhead().easting, 13359845.697432, 1e-3);

    // Test-only comparison: the WGS84 latitude and longitude put straight onto the Krassovsky
    // ellipsoid (a = 6378245 m, f = 1/298.3, the ellipsoid's definition) without the datum
    // transformation. That is the ~100 m mistake the conventions warn of.
    const GeographicLib::TransverseMercator krassovsky(6378245.0, 1.0 / 298.3, 1.0);
    double x = 0.0, y = 0.0;
    krassovsky.Forward(75.0, 61.1, 72.4, x, y);
    const GridPoint naive{x + 13'500'000.0, y};
    EXPECT_GT(distance(grid.wellhead(), naive), 80.0);  // measured 95.1 m
    EXPECT_LT(distance(grid.wellhead(), naive), 120.0);

    // γ and k from proj_factors equal GeographicLib's transverse Mercator on Krassovsky at the
    // same grid point (γ ≈ (λ − 75°) sin φ ≈ −2.28°: west of the central meridian, negative).
    double lat = 0.0, lon = 0.0, gammaDeg = 0.0, k = 0.0;
    krassovsky.Reverse(75.0, grid.wellhead().easting - 13'500'000.0, grid.wellhead().northing, lat,
                       lon, gammaDeg, k);
    EXPECT_NEAR(grid.convergence(), gammaDeg * kDeg, 1e-8);
    EXPECT_NEAR(grid.scale(), k, 1e-9);
    EXPECT_NEAR(grid.convergence() / kDeg, -2.2755, 1e-4);

    // The round trip grid → WGS84 → grid within 1 mm, and the wellhead back within 1e-10 rad.
    const auto back = grid.unproject(grid.wellhead());
    ASSERT_TRUE(back) << back.error();
    EXPECT_NEAR(back->latitude, 61.1 * kDeg, 1e-10);
    EXPECT_NEAR(back->longitude, 72.4 * kDeg, 1e-10);
    const GridPoint far{grid.wellhead().easting + 3000.0, grid.wellhead().northing - 4000.0};
    const auto farBack = grid.unproject(far);
    ASSERT_TRUE(farBack) << farBack.error();
    EXPECT_LT(distance(grid.project(farBack->latitude, farBack->longitude).value(), far), 1e-3);
}

// True north of WGS84 and of Pulkovo 1942 differ at the wellhead: the datum shift tilts the
// ellipsoid's normal (about Δλ sin φ = 3.6″ from the longitude shift Δλ = 4.2″, plus the Helmert
// rotations), measured 4.5″. γ is the projection's convergence on the CRS's own ellipsoid; azimuths
// referenced to WGS84 north would need these further 4.5″ (11 cm across 5 km), within the
// deflection of the vertical (several arcseconds) that a gyro's true north carries anyway.
TEST(GridProjection, Wgs84AndPulkovoNorthDifferBySeconds) {
    const GridProjection grid = at("gk-sk42", 61.1, 72.4);
    const double step = 1e-6;  // [rad] of WGS84 latitude, about 6 m
    const GridPoint a = grid.project((61.1 * kDeg) - step, 72.4 * kDeg).value();
    const GridPoint b = grid.project((61.1 * kDeg) + step, 72.4 * kDeg).value();
    // The grid bearing of WGS84 north, −γ_WGS84, against −γ.
    const double wgs84NorthOnGrid = std::atan2(b.easting - a.easting, b.northing - a.northing);
    const double difference = wgs84NorthOnGrid + grid.convergence();
    EXPECT_GT(difference, 3.5 * kArcSecond);  // measured +4.49″
    EXPECT_LT(difference, 5.5 * kArcSecond);
}

TEST(GridProjection, GaussKrugerGsk2011) {
    const GridProjection grid = at("gk-gsk2011", 61.1, 72.4);
    EXPECT_EQ(grid.crsName(), "GSK-2011 / Gauss-Kruger zone 13");
    EXPECT_NE(grid.operationName().find("GSK-2011 to WGS 84 (1)"), std::string::npos)
        << grid.operationName();
    // echo "61.1 72.4" | cs2cs -d 6 EPSG:4326 EPSG:20913  →  6779421.802888 13359788.677656
    EXPECT_NEAR(grid.wellhead().northing, 6779421.802888, 1e-3);
    EXPECT_NEAR(grid.wellhead().easting, 13359788.677656, 1e-3);
    EXPECT_NEAR(grid.convergence() / kDeg, -2.2766, 1e-4);
}

// (c) Offsets to the grid: on the central meridian γ = 0 and the offsets are only scaled by k.
TEST(GridProjection, OffsetsOnTheCentralMeridianAreScaled) {
    const GridProjection grid = at("utm", 60.0, 9.0);  // zone 32's central meridian
    EXPECT_EQ(grid.convergence(), 0.0);
    EXPECT_NEAR(grid.scale(), 0.9996, 1e-12);
    const GridOffset d = grid.gridOffset(1234.5, -678.9);
    EXPECT_NEAR(d.north, 0.9996 * 1234.5, 1e-9);
    EXPECT_NEAR(d.east, 0.9996 * -678.9, 1e-9);
    EXPECT_NEAR(grid.gridAzimuth(1.0), 1.0, 1e-15);
}

// … and off it they are turned by −γ (grid azimuth = true azimuth − γ) and scaled by k.
TEST(GridProjection, OffsetsAreRotatedByTheConvergence) {
    const GridProjection grid = at("utm", 60.0, 5.0);
    const double gamma = grid.convergence();
    const double k = grid.scale();
    ASSERT_LT(gamma, -3.0 * kDeg);
    // Due north on the ground is east of grid north when γ < 0.
    const GridOffset north = grid.gridOffset(1000.0, 0.0);
    EXPECT_NEAR(north.east, -1000.0 * k * std::sin(gamma), 1e-9);
    EXPECT_NEAR(north.north, 1000.0 * k * std::cos(gamma), 1e-9);
    EXPECT_GT(north.east, 0.0);
    for (int i = 0; i < 12; ++i) {
        const double az = i * 30.0 * kDeg;
        const GridOffset d = grid.gridOffset(500.0 * std::cos(az), 500.0 * std::sin(az));
        EXPECT_NEAR(std::hypot(d.east, d.north), 500.0 * k, 1e-9);
        const double gridAz = std::atan2(d.east, d.north);
        EXPECT_NEAR(std::remainder(gridAz - grid.gridAzimuth(az), 2 * std::numbers::pi), 0.0,
                    1e-12);
    }
    EXPECT_NEAR(grid.gridAzimuth(0.0), -gamma, 1e-15);  // [0, 2π): γ < 0 gives +|γ|
    // gridOffset is the similarity the error test below measures.
    const GridPoint g = similarity(grid, 300.0, 400.0);
    const GridOffset o = grid.gridOffset(300.0, 400.0);
    EXPECT_NEAR(g.easting, grid.wellhead().easting + o.east, 1e-6);
    EXPECT_NEAR(g.northing, grid.wellhead().northing + o.north, 1e-6);
}

// The similarity's error: the similarity against toGridExact (the offset point in the tangent plane
// of the CRS's ellipsoid, projected exactly), eight directions; what the trajectory would lose
// were it put on the grid by the similarity instead. Measured with GeographicLib 2.1.2 and
// PROJ 9.1.1; the error is second order in the offset (the change of k and the curvature of the
// geodesic's image across the offset), so it grows with the distance from the central meridian:
//   UTM 32, 60° N 5° E (222 km west of the meridian):  69 mm at 5 km, 2.7 mm at 1 km;
//   SK-42 zone 13, 61.1° N 72.4° E (140 km west):      43 mm at 5 km, 1.7 mm at 1 km;
//   UTM 32, 60° N 9° E (on the meridian):             1.0 mm at 5 km.
TEST(GridProjection, SimilarityErrorAgainstExactProjection) {
    const GridProjection utm = at("utm", 60.0, 5.0);
    EXPECT_LT(similarityError(utm, 5000.0), 0.075);
    EXPECT_GT(similarityError(utm, 5000.0), 0.060);
    EXPECT_LT(similarityError(utm, 1000.0), 0.003);
    const GridProjection sk42 = at("gk-sk42", 61.1, 72.4);
    EXPECT_LT(similarityError(sk42, 5000.0), 0.048);
    EXPECT_LT(similarityError(sk42, 1000.0), 0.002);
    const GridProjection meridian = at("utm", 60.0, 9.0);
    EXPECT_LT(similarityError(meridian, 5000.0), 0.0015);

    // The tangent-plane point and the geodesic of the same azimuth and length differ by < 2 mm at
    // 5 km, so the exact reference does not depend on which of the two the offsets mean.
    const auto& geodesic = GeographicLib::Geodesic::WGS84();
    for (int i = 0; i < 8; ++i) {
        const double azDeg = i * 45.0;
        double lat = 0.0, lon = 0.0;
        geodesic.Direct(60.0, 5.0, azDeg, 5000.0, lat, lon);
        const GridPoint viaGeodesic = utm.project(lat * kDeg, lon * kDeg).value();
        const GridPoint viaPlane =
            utm.toGridExact(5000.0 * std::cos(azDeg * kDeg), 5000.0 * std::sin(azDeg * kDeg))
                .value();
        EXPECT_LT(distance(viaGeodesic, viaPlane), 2e-3) << azDeg;
    }
}

// (d) What cannot be a grid.
TEST(GridProjection, Errors) {
    struct Case {
        const char* system;
        const char* message;
    };
    const Case cases[] = {
        {"EPSG:4326", "EPSG:4326 (WGS 84) is not a projected CRS"},
        {"EPSG:3857", "is not conformal"},  // Pseudo-Mercator on the ellipsoid
        {"EPSG:3035", "is not conformal"},  // LAEA Europe
        {"EPSG:999999", "PROJ does not know EPSG:999999"},
        {"utm:20", "UTM zone 20 cannot hold the wellhead"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.system);
        const auto grid =
            GridProjection::create(GridSystem::parse(c.system).value(), 60 * kDeg, 5 * kDeg);
        ASSERT_FALSE(grid);
        EXPECT_NE(grid.error().find(c.message), std::string::npos) << grid.error();
    }
    EXPECT_FALSE(GridProjection::create(GridSystem::parse("gk-sk42").value(), 50 * kDeg, 3 * kDeg));
}

}  // namespace
}  // namespace apsida::geodesy
