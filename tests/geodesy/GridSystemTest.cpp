// Parsing of the grid systems' names (conventions §7) and the zones taken from a wellhead.
#include "geodesy/GridSystem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace apsida::geodesy {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using Kind = GridSystem::Kind;
using Hemisphere = GridSystem::Hemisphere;

TEST(GridSystem, ParsesEveryForm) {
    struct Case {
        const char* text;
        Kind kind;
        std::optional<int> zone;
        Hemisphere hemisphere;
        std::optional<int> epsg;
        const char* canonical;
    };
    const Case cases[] = {
        {"utm", Kind::Utm, std::nullopt, Hemisphere::FromLatitude, std::nullopt, "utm"},
        {"UTM:43", Kind::Utm, 43, Hemisphere::FromLatitude, std::nullopt, "utm:43"},
        {"utm:43N", Kind::Utm, 43, Hemisphere::North, 32643, "utm:43N"},
        {" utm:7s ", Kind::Utm, 7, Hemisphere::South, 32707, "utm:7S"},
        {"gk-sk42", Kind::GaussKrugerSk42, std::nullopt, Hemisphere::North, std::nullopt,
         "gk-sk42"},
        {"gk-sk42:13", Kind::GaussKrugerSk42, 13, Hemisphere::North, 28413, "gk-sk42:13"},
        {"GK-SK42:2", Kind::GaussKrugerSk42, 2, Hemisphere::North, 28402, "gk-sk42:2"},
        {"gk-gsk2011:13", Kind::GaussKrugerGsk2011, 13, Hemisphere::North, 20913, "gk-gsk2011:13"},
        {"EPSG:28413", Kind::Epsg, std::nullopt, Hemisphere::FromLatitude, 28413, "EPSG:28413"},
        {"epsg:32632", Kind::Epsg, std::nullopt, Hemisphere::FromLatitude, 32632, "EPSG:32632"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const auto system = GridSystem::parse(c.text);
        ASSERT_TRUE(system) << system.error();
        EXPECT_EQ(system->kind(), c.kind);
        EXPECT_EQ(system->zone(), c.zone);
        EXPECT_EQ(system->hemisphere(), c.hemisphere);
        EXPECT_EQ(system->epsgCode(), c.epsg);
        EXPECT_EQ(system->text(), c.canonical);
        EXPECT_EQ(GridSystem::parse(system->text()).value(), system.value());
    }
}

TEST(GridSystem, RejectsWithClearErrors) {
    struct Case {
        const char* text;
        const char* message;  // a part of the error
    };
    const Case cases[] = {
        {"", "no grid system given"},
        {"mercator", "grid system 'mercator': unknown; expected utm"},
        {"utm:", "nothing after ':'"},
        {"utm:0", "UTM zone 0 is not in 1…60"},
        {"utm:61N", "UTM zone 61 is not in 1…60"},
        {"utm:43x", "the UTM zone must be a number 1…60 with an optional N or S"},
        {"utm:-3", "the UTM zone must be a number"},
        {"gk-sk42:1", "SK-42 Gauss-Kruger zone 1 is not one of EPSG's zones 2…32"},
        {"gk-sk42:33", "zone 33 is not one of EPSG's zones 2…32"},
        {"gk-sk42:13.5", "the Gauss-Kruger zone must be a number"},
        {"gk-gsk2011:3", "GSK-2011 Gauss-Kruger zone 3 is not one of EPSG's zones 4…32"},
        {"EPSG", "EPSG needs a positive code"},
        {"EPSG:0", "EPSG needs a positive code"},
        {"EPSG:28413x", "EPSG needs a positive code"},
        {"EPSG:99999999999", "EPSG needs a positive code"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const auto system = GridSystem::parse(c.text);
        ASSERT_FALSE(system);
        EXPECT_NE(system.error().find(c.message), std::string::npos) << system.error();
    }
}

TEST(GridSystem, ZoneFromTheWellhead) {
    // UTM: the standard zone, with the Norway exception (60° N 5° E is in 32V, not 31V).
    auto utm = GridSystem::parse("utm")->forSite(60 * kDeg, 5 * kDeg);
    ASSERT_TRUE(utm);
    EXPECT_EQ(utm->zone(), 32);
    EXPECT_EQ(utm->hemisphere(), Hemisphere::North);
    EXPECT_EQ(utm->epsgCode(), 32632);
    EXPECT_EQ(GridSystem::parse("utm")->forSite(-33 * kDeg, 151 * kDeg)->text(), "utm:56S");
    // A forced zone and hemisphere stay.
    EXPECT_EQ(GridSystem::parse("utm:31S")->forSite(60 * kDeg, 5 * kDeg)->text(), "utm:31S");

    // Gauss–Krüger: N = floor(λ/6°) + 1; the Bystrinskoye field at 72.4° E is in zone 13.
    EXPECT_EQ(GridSystem::parse("gk-sk42")->forSite(61.1 * kDeg, 72.4 * kDeg)->epsgCode(), 28413);
    EXPECT_EQ(GridSystem::parse("gk-gsk2011")->forSite(61.1 * kDeg, 72.4 * kDeg)->epsgCode(),
              20913);
    EXPECT_EQ(GridSystem::parse("gk-sk42")->forSite(55.75 * kDeg, 37.62 * kDeg)->zone(), 7);
    // Beyond 180° E: zone 32 covers 186°…192° E, i.e. 174° W…168° W.
    EXPECT_EQ(GridSystem::parse("gk-sk42")->forSite(65 * kDeg, -170 * kDeg)->zone(), 32);
    // West of zone 2 there is no SK-42 Gauss–Krüger zone in EPSG.
    const auto west = GridSystem::parse("gk-sk42")->forSite(50 * kDeg, 3 * kDeg);
    ASSERT_FALSE(west);
    EXPECT_NE(west.error().find("zone 1"), std::string::npos) << west.error();
    // Bad coordinates.
    EXPECT_FALSE(GridSystem::parse("utm")->forSite(91 * kDeg, 0));
    EXPECT_FALSE(GridSystem::parse("utm")->forSite(std::nan(""), 0));
}

}  // namespace
}  // namespace apsida::geodesy
