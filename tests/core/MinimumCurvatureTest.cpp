// Minimum curvature (conventions §7) against the ISCWSA reference wells of
// shared/reference/iscwsa/: well #1 (ISCWSA MWD Rev 5 workbook: TVD 3521.06 m at 8000 m), wells
// #2 and #3 (N/E/TVD to the millimetre; #3's published check point MD 4030 m: N 721.338,
// E −791.284, TVD 2417.428) and the clearance set r4 (2017; printed to the centimetre, so matched
// to half a centimetre, the printing's own limit). Plus the arc interpolation's properties.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/Units.h"
#include "core/trajectory/MinimumCurvature.h"

namespace apsida::core {
namespace {

constexpr double kDeg = units::kDegree;
const std::string kIscwsa = std::string(APSIDA_SHARED_DIR) + "/reference/iscwsa";

/// Numeric rows of a CSV with one header row and '#' comments.
std::vector<std::vector<double>> readRows(const std::string& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << path;
    std::vector<std::vector<double>> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (header) {
            header = false;
            continue;
        }
        std::vector<double> row;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ','))
            row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

std::vector<SurveyStation> surveyOf(const std::vector<std::vector<double>>& rows) {
    std::vector<SurveyStation> s;
    for (const auto& r : rows)
        s.push_back({r[0], r[1] * kDeg, r[2] * kDeg});
    return s;
}

TEST(MinimumCurvature, IscwsaWell1) {
    const auto rows = readRows(kIscwsa + "/iscwsa1_wellpath.csv");
    const auto path = minimumCurvature(surveyOf(rows));
    ASSERT_TRUE(path.ok()) << path.error();
    for (std::size_t i = 0; i < rows.size(); ++i)
        EXPECT_NEAR(path.value()[i].verticalDepth, rows[i][3], 0.005) << "MD " << rows[i][0];
    EXPECT_NEAR(path.value().back().station.measuredDepth, 8000.0, 0.0);
    EXPECT_NEAR(path.value().back().verticalDepth, 3521.06, 0.005);
}

void expectWellMatches(const std::string& file) {
    // MD, Inc, Az, N, E, TVD, DLS °/30 m, printed to 1 mm.
    const auto rows = readRows(kIscwsa + "/" + file);
    const auto path = minimumCurvature(surveyOf(rows));
    ASSERT_TRUE(path.ok()) << path.error();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const TrajectoryPoint& p = path.value()[i];
        SCOPED_TRACE("MD " + std::to_string(rows[i][0]));
        EXPECT_NEAR(p.north, rows[i][3], 0.0005 + 1e-9);
        EXPECT_NEAR(p.east, rows[i][4], 0.0005 + 1e-9);
        EXPECT_NEAR(p.verticalDepth, rows[i][5], 0.0005 + 1e-9);
        EXPECT_NEAR(p.doglegPer(30.0) / kDeg, rows[i][6], 0.0005 + 1e-9);
    }
}

TEST(MinimumCurvature, IscwsaWell2) {
    expectWellMatches("iscwsa2_m_wellpath_mc.csv");
}

TEST(MinimumCurvature, IscwsaWell3AndItsCheckPoint) {
    expectWellMatches("iscwsa3_wellpath_mc.csv");
    const auto rows = readRows(kIscwsa + "/iscwsa3_wellpath_mc.csv");
    const auto path = minimumCurvature(surveyOf(rows));
    ASSERT_TRUE(path.ok());
    const TrajectoryPoint& last = path.value().back();
    ASSERT_DOUBLE_EQ(last.station.measuredDepth, 4030.0);
    EXPECT_NEAR(last.north, 721.338, 0.001);
    EXPECT_NEAR(last.east, -791.284, 0.001);
    EXPECT_NEAR(last.verticalDepth, 2417.428, 0.001);
}

TEST(MinimumCurvature, IscwsaClearanceWellsFromTheirTieOn) {
    int wells = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kIscwsa + "/clearance")) {
        const auto rows = readRows(entry.path().string());
        ASSERT_GT(rows.size(), 10U) << entry.path();
        SCOPED_TRACE(entry.path().filename().string());
        // MD, Inc, Azi, TVD, North, East: the first row is the well's tie-on.
        TieOn tie;
        tie.measuredDepth = rows[0][0];
        tie.verticalDepth = rows[0][3];
        tie.north = rows[0][4];
        tie.east = rows[0][5];
        const auto path = minimumCurvature(surveyOf(rows), tie);
        ASSERT_TRUE(path.ok()) << path.error();
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const TrajectoryPoint& p = path.value()[i];
            EXPECT_NEAR(p.verticalDepth, rows[i][3], 0.005 + 1e-9) << "MD " << rows[i][0];
            EXPECT_NEAR(p.north, rows[i][4], 0.005 + 1e-9) << "MD " << rows[i][0];
            EXPECT_NEAR(p.east, rows[i][5], 0.005 + 1e-9) << "MD " << rows[i][0];
        }
        ++wells;
    }
    EXPECT_EQ(wells, 12);
}

TEST(MinimumCurvature, ArcInterpolationStaysOnTheCircle) {
    // A quarter circle of radius R in the north-down plane: from vertical to horizontal north.
    const double r = 300.0, length = r * units::kPi / 2.0;
    const std::vector<SurveyStation> s = {{100.0, 0.0, 0.0}, {100.0 + length, 90.0 * kDeg, 0.0}};
    const auto path = minimumCurvature(s);
    ASSERT_TRUE(path.ok());
    EXPECT_NEAR(path.value()[1].north, r, 1e-9);
    EXPECT_NEAR(path.value()[1].verticalDepth, r, 1e-9);
    for (double f : {0.1, 0.25, 0.5, 0.9}) {
        const TrajectoryPoint p =
            interpolateOnArc(path.value()[0], path.value()[1], 100.0 + f * length);
        const double phi = f * units::kPi / 2.0;
        EXPECT_NEAR(p.station.inclination, phi, 1e-12);
        EXPECT_NEAR(p.north, r * (1.0 - std::cos(phi)), 1e-9);
        EXPECT_NEAR(p.verticalDepth, r * std::sin(phi), 1e-9);
        EXPECT_NEAR(p.doglegSeverity, 1.0 / r, 1e-12);
    }
}

TEST(MinimumCurvature, DoglegSeverityAndDisplacement) {
    const std::vector<SurveyStation> s = {{0.0, 10.0 * kDeg, 30.0 * kDeg},
                                          {10.0, 12.0 * kDeg, 30.0 * kDeg}};
    const auto path = minimumCurvature(s);
    ASSERT_TRUE(path.ok());
    EXPECT_NEAR(path.value()[1].doglegPer(10.0) / kDeg, 2.0, 1e-12);  // °/10 m
    // Over a course as long as the interval the severity gives back the interval's dogleg.
    EXPECT_NEAR(path.value()[1].doglegPer(10.0), path.value()[1].dogleg, 1e-15);
    EXPECT_NEAR(path.value()[1].doglegPer(30.0), 3.0 * path.value()[1].dogleg, 1e-15);
    EXPECT_NEAR(path.value()[1].displacementAzimuth(), 30.0 * kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(path.value()[0].dogleg, 0.0);
}

TEST(MinimumCurvature, RefusesBadSurveys) {
    EXPECT_FALSE(minimumCurvature({}).ok());
    const std::vector<SurveyStation> back = {{10.0, 0.0, 0.0}, {10.0, 0.1, 0.0}};
    EXPECT_FALSE(minimumCurvature(back).ok());
    TieOn below;
    below.measuredDepth = 20.0;
    const std::vector<SurveyStation> one = {{10.0, 0.0, 0.0}};
    EXPECT_FALSE(minimumCurvature(one, below).ok());
}

}  // namespace
}  // namespace apsida::core
