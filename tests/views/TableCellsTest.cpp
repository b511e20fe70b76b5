// The desktop's tables print numbers as the passport and the CSV files do (io::formatFixed,
// io::formatDegrees through text::degrees): fixed decimals, rounded to the nearest (std::to_chars
// of the binary value), and never "-0.000" for a value that rounds to zero (the station table's
// Earth-rate column printed
// "-0.000" where the passport printed "0.000").

#include <gtest/gtest.h>

#include <limits>

#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "text/Numbers.h"
#include "views/ContinuousTableModel.h"
#include "views/StationTableModel.h"

namespace apsida::views {
namespace {

using core::units::kDegree;

QString cell(const QAbstractItemModel& m, int column) {
    return m.data(m.index(0, column), Qt::DisplayRole).toString();
}

TEST(TableCells, TheStationTableWritesNoNegativeZeroAndRoundsAsTheFiles) {
    core::ProcessedRun run;
    core::StationReport s;
    s.ok = true;
    s.segment.depth = -0.001;  // "-0.00" before
    core::StationResult r;
    r.inclination.value = -0.0001 * kDegree;  // "-0.00" before
    r.azimuthDefined = true;
    r.azimuth.value = 123.456 * kDegree;  // 123.46
    r.azimuth.sigma = 0.126 * kDegree;    // 0.13
    r.toolfaceDefined = true;
    r.housingToolface.value = -0.04 * kDegree;                 // "-0.0" before
    r.housingHeading.value = 359.996 * kDegree;                // 360.00: no wrapping
    r.earthRateCheck = -0.0004 * core::units::kDegreePerHour;  // "-0.000" before
    s.result = r;
    run.run.point.stations.push_back(s);
    StationTableModel model;
    model.setRun(&run, {});
    EXPECT_EQ(cell(model, StationTableModel::Depth), QStringLiteral("0.00"));
    EXPECT_EQ(cell(model, StationTableModel::Inclination), QStringLiteral("0.00"));
    EXPECT_EQ(cell(model, StationTableModel::Azimuth), QStringLiteral("123.46"));
    EXPECT_EQ(cell(model, StationTableModel::SigmaAzimuth), QStringLiteral("0.13"));
    EXPECT_EQ(cell(model, StationTableModel::Toolface), QStringLiteral("0.0"));
    EXPECT_EQ(cell(model, StationTableModel::Heading), QStringLiteral("360.00"));
    EXPECT_EQ(cell(model, StationTableModel::EarthRateCheck), QStringLiteral("0.000"));
    // A value that does not round to zero keeps its sign.
    run.run.point.stations[0].result->earthRateCheck = -0.0006 * core::units::kDegreePerHour;
    model.setRun(&run, {});
    EXPECT_EQ(cell(model, StationTableModel::EarthRateCheck), QStringLiteral("-0.001"));
}

TEST(TableCells, TheSharedFormatterIsIosOwn) {
    EXPECT_EQ(text::degrees(-1e-9), QStringLiteral("0.00"));
    EXPECT_EQ(text::degrees(-1e-9, 4), QStringLiteral("0.0000"));
    EXPECT_EQ(text::degrees(0.4 * kDegree, 0), QStringLiteral("0"));
    EXPECT_EQ(text::degrees(1.6 * kDegree, 0), QStringLiteral("2"));
    EXPECT_EQ(text::degrees(-0.4 * kDegree, 0), QStringLiteral("0"));
    EXPECT_EQ(text::degrees(-90.0 * kDegree, 1), QStringLiteral("-90.0"));
    EXPECT_EQ(text::degrees(std::numeric_limits<double>::quiet_NaN()), QString());
    EXPECT_EQ(text::fixed(-0.0, 3), QStringLiteral("0.000"));
    EXPECT_EQ(text::fixed(2.675, 2), QStringLiteral("2.67"));  // the binary value is below .675
}

}  // namespace
}  // namespace apsida::views
