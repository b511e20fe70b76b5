// trajectory.csv of `process` (io/TrajectoryTable): the position-uncertainty columns beyond the
// contract — the horizontal 95 % ellipse and σ_TVD — from a known covariance, and empty cells
// (never zeros) where there is none. Numbers: a diagonal covariance whose ellipse is read by hand.
// And its reader, readSurveyTable: the first three columns, the σ and source columns found by
// name where the file has them, bad cells refused at their line, and trajectory.csv read back.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "TestSupport.h"

#include "core/base/Units.h"
#include "core/processing/RunSurvey.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/ErrorEllipse.h"
#include "io/TrajectoryTable.h"

namespace apsida::io {
namespace {

using core::units::degToRad;
using core::units::radToDeg;

struct Sample {
    std::vector<core::SurveyPoint> survey;
    std::vector<core::TrajectoryPoint> points;
};

Sample twoStations() {
    Sample s;
    s.survey.push_back({{100.0, degToRad(10.0), degToRad(30.0)}});
    s.survey.push_back({{200.0, degToRad(20.0), degToRad(40.0)}});
    s.survey[0].azimuthSigma = degToRad(0.5);
    s.survey[1].azimuthSigma = degToRad(0.6);
    s.points = core::minimumCurvature(core::surveyStations(s.survey)).value();
    return s;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out(1);
    for (char c : line) {
        if (c == ',')
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        out.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

/// Each point's accuracy as core::processLog states it once per run.
std::vector<core::PointAccuracy> accuracyOf(std::span<const core::TrajectoryPoint> points,
                                            const std::vector<Eigen::Matrix3d>& cov) {
    std::vector<core::PointAccuracy> out;
    for (std::size_t i = 0; i < cov.size(); ++i)
        out.push_back(
            core::pointAccuracy(cov[i], points[i].station.inclination, points[i].station.azimuth));
    return out;
}

TEST(TrajectoryTable, EllipseColumnsFromTheCovariance) {
    const Sample s = twoStations();
    // North σ 1 m, east σ 3 m, uncorrelated: the 95 % ellipse is 2.4477 × (3, 1) m, the major
    // axis east (azimuth 90°); σ_TVD 0.2 m.
    const std::vector<Eigen::Matrix3d> cov = {Eigen::Matrix3d::Zero(),
                                              Eigen::Vector3d(1.0, 9.0, 0.04).asDiagonal()};
    const auto rows = lines(trajectoryCsv(s.points, s.survey, accuracyOf(s.points, cov)));
    ASSERT_EQ(rows.size(), 3U);
    const auto header = fields(rows[0]);
    const std::vector<std::string> tail = {"ellipse95_major_m", "ellipse95_minor_m",
                                           "ellipse95_major_azimuth_deg", "sigma_tvd_m"};
    ASSERT_GE(header.size(), 17U);
    for (std::size_t k = 0; k < tail.size(); ++k)
        EXPECT_EQ(header[13 + k], tail[k]);
    const auto first = fields(rows[1]);
    EXPECT_DOUBLE_EQ(std::stod(first[13]), 0.0);
    EXPECT_TRUE(first[15].empty()) << "no error, no major axis: not defined, not 0";
    const auto second = fields(rows[2]);
    ASSERT_EQ(second.size(), header.size());
    EXPECT_NEAR(std::stod(second[13]), 3.0 * core::kEllipseScale95, 1e-4);
    EXPECT_NEAR(std::stod(second[14]), 1.0 * core::kEllipseScale95, 1e-4);
    EXPECT_NEAR(std::stod(second[15]), 90.0, 1e-4);
    EXPECT_NEAR(std::stod(second[16]), 0.2, 1e-4);
}

// A correlated covariance: the major axis at azimuth 30° (north-east), not 150° — the sign of the
// north/east term decides, and a mirrored convention would swap them.
TEST(TrajectoryTable, MajorAxisAzimuthIsClockwiseFromNorth) {
    const Sample s = twoStations();
    const double a = degToRad(30.0);
    Eigen::Matrix2d turn;
    turn << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);  // (N, E) of the major axis
    const Eigen::Matrix2d ne = turn * Eigen::Vector2d(9.0, 1.0).asDiagonal() * turn.transpose();
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    c.topLeftCorner<2, 2>() = ne;
    c(2, 2) = 0.01;
    ASSERT_GT(c(0, 1), 0.0);
    const auto rows = lines(trajectoryCsv(s.points, s.survey, accuracyOf(s.points, {c, c})));
    const auto f = fields(rows[2]);
    EXPECT_NEAR(std::stod(f[15]), 30.0, 1e-4);
    EXPECT_NEAR(std::stod(f[13]), 3.0 * core::kEllipseScale95, 1e-4);
    EXPECT_NEAR(std::stod(f[14]), 1.0 * core::kEllipseScale95, 1e-4);
}

TEST(TrajectoryTable, NoCovarianceLeavesTheCellsEmpty) {
    const Sample s = twoStations();
    const auto rows = lines(trajectoryCsv(s.points, s.survey, {}));
    ASSERT_EQ(rows.size(), 3U);
    const auto header = fields(rows[0]);
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto f = fields(rows[r]);
        ASSERT_EQ(f.size(), header.size());
        for (std::size_t k = 13; k < 17; ++k)
            EXPECT_TRUE(f[k].empty()) << header[k];
    }
}

std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

TEST(SurveyTableReader, WithoutTheOptionalColumns) {
    const std::string path = writeFile("survey-plain.csv",
                                       "# a survey\n"
                                       "md,inc,az\n"
                                       "0,0,0\n"
                                       "100,10.5,-30\n");
    const SurveyTable t = readSurveyTable(path);
    EXPECT_EQ(t.headerLine, 2U);
    EXPECT_FALSE(t.hasSigmaAzimuth);
    EXPECT_FALSE(t.hasSigmaInclination);
    EXPECT_FALSE(t.hasSource);
    ASSERT_EQ(t.rows.size(), 2U);
    EXPECT_EQ(t.rows[0].line, 3U);
    EXPECT_EQ(t.rows[1].line, 4U);
    EXPECT_DOUBLE_EQ(t.rows[1].station.measuredDepth, 100.0);
    EXPECT_NEAR(t.rows[1].station.inclination, degToRad(10.5), 1e-15);
    EXPECT_NEAR(t.rows[1].station.azimuth, degToRad(330.0), 1e-12);  // wrapped to 0…360°
    for (const SurveyRow& r : t.rows) {
        EXPECT_FALSE(r.sigmaAzimuth);
        EXPECT_FALSE(r.sigmaInclination);
        EXPECT_EQ(r.source, core::SurveySource::Station);
    }
    const std::vector<core::SurveyStation> st = t.stations();
    ASSERT_EQ(st.size(), 2U);
    EXPECT_DOUBLE_EQ(st[1].measuredDepth, 100.0);
    EXPECT_DOUBLE_EQ(st[1].azimuth, t.rows[1].station.azimuth);
}

TEST(SurveyTableReader, SigmaAndSourceColumnsFoundByName) {
    // In any order after the first three, with other columns between; an empty σ cell is "not
    // defined" (a vertical station's azimuth), never 0.
    const std::string path =
        writeFile("survey-sigma.csv",
                  "md_m,inclination_deg,azimuth_deg,sigma_inclination_deg,source,tvd_m,"
                  "sigma_azimuth_deg\n"
                  "0,0.2,0,0.01,station,0,\n"
                  "50,5,45,0.02,continuous,49.9,0.25\n"
                  "100,10,90,0.03,station,99.5,0.5\n");
    const SurveyTable t = readSurveyTable(path);
    EXPECT_TRUE(t.hasSigmaAzimuth);
    EXPECT_TRUE(t.hasSigmaInclination);
    EXPECT_TRUE(t.hasSource);
    ASSERT_EQ(t.rows.size(), 3U);
    EXPECT_FALSE(t.rows[0].sigmaAzimuth);
    ASSERT_TRUE(t.rows[1].sigmaAzimuth);
    EXPECT_NEAR(*t.rows[1].sigmaAzimuth, degToRad(0.25), 1e-15);
    EXPECT_NEAR(*t.rows[2].sigmaAzimuth, degToRad(0.5), 1e-15);
    for (std::size_t k = 0; k < 3; ++k) {
        ASSERT_TRUE(t.rows[k].sigmaInclination) << k;
        EXPECT_NEAR(*t.rows[k].sigmaInclination, degToRad(0.01 * static_cast<double>(k + 1)),
                    1e-15);
    }
    EXPECT_EQ(t.rows[0].source, core::SurveySource::Station);
    EXPECT_EQ(t.rows[1].source, core::SurveySource::Continuous);
    EXPECT_EQ(t.rows[2].source, core::SurveySource::Station);
}

TEST(SurveyTableReader, BadCellsOfTheOptionalColumnsAreRefusedAtTheirLine) {
    const std::string header = "md_m,inclination_deg,azimuth_deg,source,sigma_azimuth_deg\n";
    const std::string good = "0,10,0,station,0.1\n";
    const auto message = [&](const std::string& name, const std::string& row) {
        const std::string path = writeFile(name, header + good + row);
        return test::inputErrorOf([&] { readSurveyTable(path); });
    };
    const std::string dir = ::testing::TempDir();
    EXPECT_EQ(message("survey-bad-source.csv", "100,10,0,stationary,0.1\n"),
              dir +
                  "survey-bad-source.csv:3: column 'source': 'stationary' is neither station "
                  "nor continuous");
    EXPECT_EQ(message("survey-empty-source.csv", "100,10,0,,0.1\n"),
              dir +
                  "survey-empty-source.csv:3: column 'source': '' is neither station nor "
                  "continuous");
    EXPECT_EQ(message("survey-case-source.csv", "100,10,0,Continuous,0.1\n"),
              dir +
                  "survey-case-source.csv:3: column 'source': 'Continuous' is neither station "
                  "nor continuous");
    EXPECT_EQ(message("survey-text-sigma.csv", "100,10,0,station,small\n"),
              dir + "survey-text-sigma.csv:3: column 'sigma_azimuth_deg': 'small' is not a number");
    EXPECT_EQ(message("survey-negative-sigma.csv", "100,10,0,station,-0.1\n"),
              dir +
                  "survey-negative-sigma.csv:3: column 'sigma_azimuth_deg': -0.1000 deg is "
                  "negative (a 1 sigma)");
    EXPECT_EQ(message("survey-short-row.csv", "100,10,0\n"),
              dir + "survey-short-row.csv:3: expected 5 values, found 3");
}

// What io::trajectoryCsv writes for `process` reads back with the same MD, angles, σ (to their
// written decimals: 4, and 6 for σ_θ) and sources; a vertical station's undefined σ_A stays
// undefined.
TEST(SurveyTableReader, ReadsBackTheTrajectoryCsvOfProcess) {
    std::vector<core::SurveyPoint> survey(4);
    survey[0].station = {0.0, degToRad(0.3), degToRad(12.0)};
    survey[0].azimuthDefined = false;
    survey[0].inclinationSigma = degToRad(0.012345);
    survey[1].station = {100.0, degToRad(15.25), degToRad(48.123456)};
    survey[1].source = core::SurveySource::Continuous;
    survey[1].azimuthSigma = degToRad(0.31);
    survey[1].inclinationSigma = degToRad(0.0234567);
    survey[2].station = {200.0, degToRad(30.5), degToRad(359.99)};
    survey[2].source = core::SurveySource::Continuous;
    survey[2].azimuthSigma = degToRad(0.42);
    survey[2].inclinationSigma = degToRad(0.03);
    survey[3].station = {310.5, degToRad(45.0), degToRad(2.5)};
    survey[3].azimuthSigma = degToRad(0.2);
    survey[3].inclinationSigma = degToRad(0.04);
    const auto points = core::minimumCurvature(core::surveyStations(survey)).value();
    const std::vector<Eigen::Matrix3d> covariance(points.size(), Eigen::Matrix3d::Identity());
    const std::string path = writeFile(
        "trajectory-roundtrip.csv", trajectoryCsv(points, survey, accuracyOf(points, covariance)));

    const SurveyTable t = readSurveyTable(path);
    EXPECT_TRUE(t.hasSigmaAzimuth);
    EXPECT_TRUE(t.hasSigmaInclination);
    EXPECT_TRUE(t.hasSource);
    ASSERT_EQ(t.rows.size(), survey.size());
    for (std::size_t i = 0; i < survey.size(); ++i) {
        SCOPED_TRACE(i);
        const SurveyRow& r = t.rows[i];
        const core::SurveyPoint& w = survey[i];
        EXPECT_EQ(r.line, i + 2);
        EXPECT_NEAR(r.station.measuredDepth, w.station.measuredDepth, 5e-5);
        EXPECT_NEAR(radToDeg(r.station.inclination), radToDeg(w.station.inclination), 5e-5);
        EXPECT_NEAR(radToDeg(r.station.azimuth), radToDeg(w.station.azimuth), 5e-5);
        EXPECT_EQ(r.source, w.source);
        if (w.azimuthDefined) {
            ASSERT_TRUE(r.sigmaAzimuth);
            EXPECT_NEAR(radToDeg(*r.sigmaAzimuth), radToDeg(w.azimuthSigma), 5e-5);
        } else {
            EXPECT_FALSE(r.sigmaAzimuth);
        }
        ASSERT_TRUE(r.sigmaInclination);
        EXPECT_NEAR(radToDeg(*r.sigmaInclination), radToDeg(w.inclinationSigma), 5e-7);
    }
}

}  // namespace
}  // namespace apsida::io
