// The quadrant rule of the point survey (core/processing/PointSurvey resolveQuadrants): near
// horizontal a transverse gyro cannot tell A from 180° − A; a station whose quadrant is weak takes
// the one nearer its firm neighbours, with every azimuth and the heading moved together, the
// toolface kept, and a flag that says what was done. Synthetic reports: the rule reads only
// azimuths, MD and the weak mark.

#include <gtest/gtest.h>

#include <cmath>

#include "MessagePrint.h"
#include "core/base/Units.h"
#include "core/processing/PointSurvey.h"
#include "core/station/StationSolver.h"

namespace apsida::core {
namespace {

using units::degToRad;
using units::radToDeg;

StationReport station(double md, double azimuthDeg, bool weak) {
    StationReport r;
    r.ok = true;
    r.segment.depth = md;
    r.quadrantWeak = weak;
    StationResult s;
    s.azimuthDefined = true;
    for (AngleEstimate* e : {&s.azimuth, &s.azimuthSin, &s.azimuthTg, &s.azimuthMl})
        e->value = degToRad(azimuthDeg);
    s.housingToolface.value = degToRad(30.0);
    s.housingHeading.value = degToRad(azimuthDeg + 30.0);
    r.result = s;
    return r;
}

bool flagged(const StationReport& r, MessageKind kind) {
    return r.quadrantNote.kind == kind;
}

bool mirrored(const StationReport& r) {
    return r.result->quadrantMirrored;
}

TEST(Quadrant, MirroredTowardTheNeighbours) {
    // Neighbours at 40° and 50°; the weak station came out 135° (the mirror of 45°).
    std::vector<StationReport> r = {station(100, 40, false), station(200, 135, true),
                                    station(300, 50, false)};
    resolveQuadrants(r);
    const StationResult& s = *r[1].result;
    EXPECT_TRUE(mirrored(r[1]));
    EXPECT_NEAR(radToDeg(s.azimuth.value), 45.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.azimuthSin.value), 45.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.azimuthMl.value), 45.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.housingHeading.value), 75.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.housingToolface.value), 30.0, 1e-9);
    ASSERT_TRUE(flagged(r[1], MessageKind::QuadrantTaken)) << r[1].quadrantNote;
    EXPECT_NEAR(r[1].quadrantNote.value(0), 45.0, 1e-9);   // taken
    EXPECT_NEAR(r[1].quadrantNote.value(1), 135.0, 1e-9);  // for the formulas'
    EXPECT_NEAR(r[1].quadrantNote.value(2), 45.0, 1e-9);   // the neighbours' at its MD
    // The firm ones are not touched.
    EXPECT_NEAR(radToDeg(r[0].result->azimuth.value), 40.0, 1e-9);
    EXPECT_FALSE(mirrored(r[0]));
}

TEST(Quadrant, KeptWhenAlreadyNearerAndAcrossNorth) {
    // Neighbours at 350° and 10° (across north): a weak 2° stays, a weak 178° becomes 2°.
    std::vector<StationReport> r = {station(100, 350, false), station(200, 2, true),
                                    station(250, 178, true), station(300, 10, false)};
    resolveQuadrants(r);
    EXPECT_FALSE(mirrored(r[1]));
    EXPECT_TRUE(flagged(r[1], MessageKind::QuadrantKept));
    EXPECT_TRUE(mirrored(r[2]));
    EXPECT_NEAR(radToDeg(r[2].result->azimuth.value), 2.0, 1e-9);
}

// Near A = 90° the two branches are close (97° and 83°): the neighbours (85°, 87°) cannot tell them
// apart beyond the allowance for the well's turn (at least 5°, 3σ = 15°), so the formula's stays.
// Random wells at 3°–70° meet this case; mirroring there made the errors worse.
TEST(Quadrant, CloseBranchesAreKept) {
    std::vector<StationReport> r = {station(100, 85, false), station(200, 97, true),
                                    station(300, 87, false)};
    resolveQuadrants(r);
    EXPECT_FALSE(mirrored(r[1]));
    EXPECT_NEAR(radToDeg(r[1].result->azimuth.value), 97.0, 1e-9);
    EXPECT_TRUE(flagged(r[1], MessageKind::QuadrantKept));
}

TEST(Quadrant, OneSidedNeighbourAndNone) {
    std::vector<StationReport> tail = {station(100, 60, false), station(200, 115, true)};
    resolveQuadrants(tail);
    EXPECT_TRUE(mirrored(tail[1]));  // 65° is nearer 60° than 115°
    EXPECT_NEAR(radToDeg(tail[1].result->azimuth.value), 65.0, 1e-9);

    std::vector<StationReport> alone = {station(100, 115, true), station(200, 120, true)};
    resolveQuadrants(alone);
    EXPECT_FALSE(mirrored(alone[0]));
    EXPECT_NEAR(radToDeg(alone[0].result->azimuth.value), 115.0, 1e-9);
    EXPECT_TRUE(alone[0].quadrantNote.empty());
}

// A far neighbour cannot overrule the station: the last build station 800 m above a lateral that
// turned 60° (allowance 1°/10 m: 80°) leaves the weak station's 120° as it is.
TEST(Quadrant, AFarNeighbourDoesNotOverrule) {
    std::vector<StationReport> r = {station(100, 60, false), station(900, 120, true)};
    resolveQuadrants(r);
    EXPECT_FALSE(mirrored(r[1]));
    EXPECT_NEAR(radToDeg(r[1].result->azimuth.value), 120.0, 1e-9);
    EXPECT_TRUE(flagged(r[1], MessageKind::QuadrantKept));
}

// On an out-run MD decreases in time order: the expected azimuth is still interpolated in MD
// (300 m at 10°, 100 m at 50°: 12° at 290 m, said in the note).
TEST(Quadrant, OutRunInterpolatesInMd) {
    std::vector<StationReport> r = {station(300, 10, false), station(290, 168, true),
                                    station(100, 50, false)};
    resolveQuadrants(r);
    EXPECT_TRUE(mirrored(r[1]));
    EXPECT_NEAR(radToDeg(r[1].result->azimuth.value), 12.0, 1e-9);
    ASSERT_TRUE(flagged(r[1], MessageKind::QuadrantTaken)) << r[1].quadrantNote;
    EXPECT_NEAR(r[1].quadrantNote.value(2), 12.0, 1e-9);  // the neighbours' at 290 m
}

// mirrorQuadrant: every azimuth mirrored, both headings turned with the chosen one, the toolface
// kept, the flag toggled; twice is the identity.
TEST(Quadrant, MirrorMovesEveryAzimuthAndBothHeadings) {
    StationReport r = station(100, 47.0, true);
    r.result->azimuthTg.value = degToRad(48.0);
    r.result->housingHeadingPaper.value = degToRad(77.5);
    StationResult s = *r.result;
    mirrorQuadrant(s);
    EXPECT_TRUE(s.quadrantMirrored);
    EXPECT_NEAR(radToDeg(s.azimuth.value), 133.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.azimuthTg.value), 132.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.housingHeading.value), 163.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.housingHeadingPaper.value), 163.5, 1e-9);
    EXPECT_NEAR(radToDeg(s.housingToolface.value), 30.0, 1e-9);
    mirrorQuadrant(s);
    EXPECT_FALSE(s.quadrantMirrored);
    EXPECT_NEAR(radToDeg(s.azimuth.value), 47.0, 1e-9);
    EXPECT_NEAR(radToDeg(s.housingHeading.value), 77.0, 1e-9);
}

}  // namespace
}  // namespace apsida::core
