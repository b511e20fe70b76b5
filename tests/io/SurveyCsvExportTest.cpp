// The survey table in both locales, parsed back: every trajectory point, the columns that depend
// on the context (grid azimuth, absolute depth), ';' and ',' for Russian spreadsheets.

#include "io/SurveyCsvExport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>

#include "ExportTestSupport.h"
#include "io/CsvTable.h"

namespace apsida::io {
namespace {

using core::units::radToDeg;

double cellNumber(std::string cell, bool comma) {
    if (comma) {
        EXPECT_EQ(cell.find('.'), std::string::npos) << cell;
        std::replace(cell.begin(), cell.end(), ',', '.');
    }
    double v = 0.0;
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    EXPECT_TRUE(ec == std::errc() && end == cell.data() + cell.size()) << "'" << cell << "'";
    return v;
}

void expectMatchesRun(const CsvTable& table, bool comma, bool grid) {
    const core::ProcessedRun& run = test::exportRun();
    ASSERT_EQ(table.rows().size(), run.trajectory.size());
    ASSERT_EQ(table.header().size(), grid ? 12U : 11U);
    const std::size_t off = grid ? 1 : 0;
    for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
        const auto& cells = table.rows()[i].cells;
        ASSERT_EQ(cells.size(), table.header().size()) << "row " << i;
        const core::TrajectoryPoint& p = run.trajectory[i];
        const auto at = [&](std::size_t k) { return cellNumber(cells[k], comma); };
        EXPECT_NEAR(at(0), p.station.measuredDepth, 0.005);
        EXPECT_NEAR(at(1), radToDeg(p.station.inclination), 0.005);
        EXPECT_NEAR(at(2), radToDeg(p.station.azimuth), 0.005);
        if (grid) {
            EXPECT_NEAR(core::units::wrap180(at(3) - radToDeg(p.station.azimuth) + 1.5), 0.0,
                        0.006);
        }
        EXPECT_NEAR(at(3 + off), p.verticalDepth, 0.005);
        EXPECT_NEAR(at(4 + off), p.station.measuredDepth - p.verticalDepth, 0.005);
        EXPECT_NEAR(at(5 + off), 182.5 - p.verticalDepth, 0.005);
        EXPECT_NEAR(at(6 + off), p.north, 0.005);
        EXPECT_NEAR(at(7 + off), p.east, 0.005);
        EXPECT_NEAR(at(8 + off), p.displacement(), 0.005);
        EXPECT_NEAR(at(10 + off), radToDeg(p.doglegSeverity) * 10.0, 0.0005);
    }
}

TEST(SurveyCsvExport, PointLocaleParsesBack) {
    const std::string csv = surveyCsv(test::exportRun(), test::exportContext());
    EXPECT_EQ(csv.rfind("md_m,inclination_deg,azimuth_deg,tvd_m,md_minus_tvd_m,absolute_depth_m,"
                        "north_m,east_m,displacement_m,displacement_azimuth_deg,dls_deg_per_10m\n",
                        0),
              0U);
    EXPECT_EQ(csv.find(';'), std::string::npos);
    expectMatchesRun(CsvTable::parse(csv, "survey.csv", ','), false, false);
}

TEST(SurveyCsvExport, CommaLocaleUsesSemicolonsAndDecimalCommas) {
    const std::string csv = surveyCsv(test::exportRun(), test::exportContext(), {CsvLocale::Comma});
    EXPECT_EQ(csv.rfind("\xEF\xBB\xBF", 0), 0U) << "a UTF-8 BOM for Excel";
    EXPECT_NE(csv.find("Удлинение, м"), std::string::npos);
    EXPECT_NE(csv.find("Абсолютная отметка, м"), std::string::npos);
    const CsvTable table = CsvTable::parse(csv, "survey.csv", ';');
    EXPECT_EQ(table.header().front(), "Глубина по стволу, м");
    expectMatchesRun(table, true, false);
}

TEST(SurveyCsvExport, GridAzimuthColumnOnlyWithAGrid) {
    const std::string csv = surveyCsv(test::exportRun(), test::exportContext(true));
    const CsvTable table = CsvTable::parse(csv, "survey.csv", ',');
    EXPECT_EQ(table.header()[3], "grid_azimuth_deg");
    expectMatchesRun(table, false, true);
    expectMatchesRun(
        CsvTable::parse(surveyCsv(test::exportRun(), test::exportContext(true), {CsvLocale::Comma}),
                        "survey.csv", ';'),
        true, true);
}

TEST(SurveyCsvExport, NoAbsoluteDepthWithoutEkb) {
    ExportContext context = test::exportContext();
    context.site.rotaryTableElevation.reset();
    const CsvTable table =
        CsvTable::parse(surveyCsv(test::exportRun(), context), "survey.csv", ',');
    EXPECT_FALSE(table.findColumn("absolute_depth_m").has_value());
    EXPECT_EQ(table.header().size(), 10U);
    EXPECT_EQ(table.rows().size(), test::exportRun().trajectory.size());
}

}  // namespace
}  // namespace apsida::io
