// trajectory.csv of `process` (io/TrajectoryTable): the position-uncertainty columns beyond the
// contract — the horizontal 95 % ellipse and σ_TVD — from a known covariance, and empty cells
// (never zeros) where there is none. Numbers: a diagonal covariance whose ellipse is read by hand.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/base/Units.h"
#include "core/processing/RunSurvey.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/ErrorEllipse.h"
#include "io/TrajectoryTable.h"

namespace apsida::io {
namespace {

using core::units::degToRad;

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

TEST(TrajectoryTable, EllipseColumnsFromTheCovariance) {
    const Sample s = twoStations();
    // North σ 1 m, east σ 3 m, uncorrelated: the 95 % ellipse is 2.4477 × (3, 1) m, the major
    // axis east (azimuth 90°); σ_TVD 0.2 m.
    const std::vector<Eigen::Matrix3d> cov = {Eigen::Matrix3d::Zero(),
                                              Eigen::Vector3d(1.0, 9.0, 0.04).asDiagonal()};
    const auto rows = lines(trajectoryCsv(s.points, s.survey, cov));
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
    const auto rows = lines(trajectoryCsv(s.points, s.survey, std::vector<Eigen::Matrix3d>{c, c}));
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

}  // namespace
}  // namespace apsida::io
