// The accuracy statement's rows: every station, a readable subset of the continuous points, the
// deepest point always; the numbers those of core::ellipseOf at 95 % (2D) and 1.96σ for TVD;
// no rows (and the run's reason) without a covariance. A made-up run: stations every 100 m, a
// continuous span every 1 m between two of them.

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/Units.h"
#include "report/AccuracyStatement.h"

namespace apsida::report {
namespace {

using core::units::kDegree;

void add(core::ProcessedRun& run, double md, core::SurveySource source) {
    core::SurveyPoint s;
    s.station = {md, 30 * kDegree, 60 * kDegree};
    s.source = source;
    run.run.survey.push_back(s);
    core::TrajectoryPoint p;
    p.station = s.station;
    p.north = 0.1 * md;
    p.east = 0.2 * md;
    run.trajectory.push_back(p);
    // Growing with depth, elongated east; zero at the first point (the reference).
    const double g = md - 100.0;
    run.positionCovariance.push_back(Eigen::Vector3d(1e-4 * g, 4e-4 * g, 1e-5 * g).asDiagonal());
    // As core::processLog states every point once.
    run.accuracy.push_back(core::pointAccuracy(run.positionCovariance.back(), s.station.inclination,
                                               s.station.azimuth));
}

core::ProcessedRun makeRun(double continuousStep) {
    core::ProcessedRun run;
    for (double md = 100.0; md <= 300.0; md += 100.0)
        add(run, md, core::SurveySource::Station);
    for (double md = 300.0 + continuousStep; md < 800.0 - 1e-9; md += continuousStep)
        add(run, md, core::SurveySource::Continuous);
    for (double md = 800.0; md <= 1000.0; md += 100.0)
        add(run, md, core::SurveySource::Station);
    // A last continuous stretch after the last station, to a deepest point off any interval.
    add(run, 1003.0, core::SurveySource::Continuous);
    add(run, 1007.5, core::SurveySource::Continuous);
    return run;
}

TEST(AccuracyStatement, KeepsStationsAReadableSubsetAndTheDeepestPoint) {
    const core::ProcessedRun run = makeRun(1.0);
    const AccuracyStatement st = accuracyStatement(run, 40);
    ASSERT_TRUE(st.stated);
    EXPECT_DOUBLE_EQ(st.referenceDepth, 100.0);
    // 501 continuous points over 500 m: 20 m keeps 26, 10 m would keep 51.
    EXPECT_DOUBLE_EQ(st.continuousInterval, 20.0);
    std::size_t stations = 0, continuous = 0;
    for (const AccuracyRow& r : st.rows)
        (r.source == core::SurveySource::Station ? stations : continuous) += 1;
    EXPECT_EQ(stations, 6U);
    EXPECT_LE(continuous, 41U);  // at most 40, plus the deepest point
    ASSERT_FALSE(st.rows.empty());
    EXPECT_EQ(st.rows.back().point, run.trajectory.size() - 1);
    EXPECT_DOUBLE_EQ(st.rows.back().measuredDepth, 1007.5);
    for (std::size_t k = 1; k < st.rows.size(); ++k)
        EXPECT_LT(st.rows[k - 1].measuredDepth, st.rows[k].measuredDepth);
    // The first continuous point of each 20 m: 301, 320, 340, …
    EXPECT_DOUBLE_EQ(st.rows[3].measuredDepth, 301.0);
    EXPECT_DOUBLE_EQ(st.rows[4].measuredDepth, 320.0);
}

TEST(AccuracyStatement, ListsEveryPointOfAShortRun) {
    const core::ProcessedRun run = makeRun(25.0);
    const AccuracyStatement st = accuracyStatement(run, 40);
    EXPECT_DOUBLE_EQ(st.continuousInterval, 0.0);
    EXPECT_EQ(st.rows.size(), run.trajectory.size());
}

TEST(AccuracyStatement, NumbersAreTheErrorEllipsesAt95Percent) {
    const core::ProcessedRun run = makeRun(25.0);
    const AccuracyStatement st = accuracyStatement(run);
    const AccuracyRow& r = st.rows.back();
    const Eigen::Matrix3d& c = run.positionCovariance.back();
    const core::Ellipse e = core::ellipseOf(c.topLeftCorner<2, 2>(), core::kEllipseScale95);
    EXPECT_DOUBLE_EQ(r.accuracy.horizontal.semiMajor, e.semiMajor);
    EXPECT_DOUBLE_EQ(r.accuracy.horizontal.semiMinor, e.semiMinor);
    EXPECT_NEAR(r.accuracy.horizontal.orientation, 90 * kDegree, 1e-12);  // elongated east
    EXPECT_NEAR(r.accuracy.horizontal.semiMajor, core::kEllipseScale95 * std::sqrt(c(1, 1)), 1e-12);
    EXPECT_NEAR(r.accuracy.sigmaVertical, std::sqrt(c(2, 2)), 1e-15);
    EXPECT_NEAR(r.accuracy.vertical95, 1.959964 * r.accuracy.sigmaVertical,
                1e-6 * r.accuracy.sigmaVertical);
    // High side (cos θ cos A, cos θ sin A, −sin θ) and right (−sin A, cos A, 0): k σ along each.
    const double th = 30 * kDegree, az = 60 * kDegree;
    const Eigen::Vector3d hs(std::cos(th) * std::cos(az), std::cos(th) * std::sin(az),
                             -std::sin(th));
    const Eigen::Vector3d rt(-std::sin(az), std::cos(az), 0.0);
    EXPECT_NEAR(r.accuracy.highSide, core::kEllipseScale95 * std::sqrt(hs.dot(c * hs)), 1e-9);
    EXPECT_NEAR(r.accuracy.lateral, core::kEllipseScale95 * std::sqrt(rt.dot(c * rt)), 1e-9);
    EXPECT_DOUBLE_EQ(st.rows.front().accuracy.horizontal.semiMajor, 0.0);  // the reference point
    EXPECT_FALSE(st.rows.front().accuracy.orientationDefined);             // has no major axis
    EXPECT_TRUE(r.accuracy.orientationDefined);
}

TEST(AccuracyStatement, WithoutACovarianceStatesTheReasonAndNoNumbers) {
    core::ProcessedRun run = makeRun(25.0);
    run.positionCovariance.clear();
    run.accuracy.clear();
    run.uncertaintyNote = {core::Message(core::MessageKind::UncertaintyNotComputed),
                           core::unworded("MD not increasing")};
    const AccuracyStatement st = accuracyStatement(run);
    EXPECT_FALSE(st.stated);
    EXPECT_TRUE(st.rows.empty());
    EXPECT_EQ(st.note, run.uncertaintyNote);
    run.uncertaintyNote.clear();
    EXPECT_EQ(accuracyStatement(run).note,
              core::Messages{core::Message(core::MessageKind::UncertaintyNotComputed)});
}

}  // namespace
}  // namespace apsida::report
