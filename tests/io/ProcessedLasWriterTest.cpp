// The processed LAS reads back through our own reader and gives the same survey: the curves and
// their units, the ~W items, and the trajectory recomputed from DEPT, INCL, AZIM by minimum
// curvature from the file's first point.

#include "io/ProcessedLasWriter.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "ExportTestSupport.h"
#include "core/trajectory/MinimumCurvature.h"
#include "io/AtomicFile.h"
#include "io/LasReader.h"

namespace apsida::io {
namespace {

using core::units::kDegree;

const LasCurve& curve(const LasFile& las, const char* mnemonic, const char* unit) {
    const LasCurve* c = las.curve(mnemonic);
    if (c == nullptr)
        throw std::runtime_error(std::string("no curve ") + mnemonic);
    EXPECT_EQ(c->info.unit, unit) << mnemonic;
    return *c;
}

void expectSameSurvey(const LasFile& las) {
    const core::ProcessedRun& run = test::exportRun();
    const std::size_t n = run.trajectory.size();
    ASSERT_EQ(las.rowCount(), n);
    ASSERT_EQ(las.curves.front().info.mnemonic, "DEPT");
    const auto& md = curve(las, "DEPT", "M").values;
    const auto& inc = curve(las, "INCL", "DEG").values;
    const auto& az = curve(las, "AZIM", "DEG").values;
    const auto& tvd = curve(las, "TVD", "M").values;
    const auto& ns = curve(las, "NS", "M").values;
    const auto& ew = curve(las, "EW", "M").values;
    const auto& dls = curve(las, "DLS", "DEG/10M").values;
    const auto& azsd = curve(las, "AZSD", "DEG").values;

    std::vector<core::SurveyStation> stations;
    for (std::size_t i = 0; i < n; ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        EXPECT_NEAR(md[i], p.station.measuredDepth, 5e-4);
        EXPECT_NEAR(inc[i] * kDegree, p.station.inclination, 1e-4 * kDegree);
        EXPECT_NEAR(az[i] * kDegree, p.station.azimuth, 1e-4 * kDegree);
        EXPECT_NEAR(tvd[i], p.verticalDepth, 5e-4);
        EXPECT_NEAR(ns[i], p.north, 5e-4);
        EXPECT_NEAR(ew[i], p.east, 5e-4);
        EXPECT_NEAR(dls[i], core::units::radToDeg(p.doglegSeverity) * 10.0, 1e-4);
        const core::SurveyPoint& sp = run.run.survey[i];
        if (sp.azimuthDefined) {
            EXPECT_NEAR(azsd[i] * kDegree, sp.azimuthSigma, 1e-4 * kDegree);
        } else {
            EXPECT_TRUE(std::isnan(azsd[i]));
        }
        stations.push_back({md[i], inc[i] * kDegree, az[i] * kDegree});
    }
    // The same survey: minimum curvature over the file's stations, tied on at its first point.
    const core::TieOn tie{md[0], tvd[0], ns[0], ew[0], std::nullopt, std::nullopt};
    const auto again = core::minimumCurvature(stations, tie);
    ASSERT_TRUE(again.ok()) << again.error();
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR((*again)[i].verticalDepth, tvd[i], 0.01) << "MD " << md[i];
        EXPECT_NEAR((*again)[i].north, ns[i], 0.01) << "MD " << md[i];
        EXPECT_NEAR((*again)[i].east, ew[i], 0.01) << "MD " << md[i];
    }
}

TEST(ProcessedLasWriter, ReadsBackAsTheSameSurvey) {
    const std::string text = processedLas(test::exportRun(), test::exportContext());
    const LasFile las = parseLas(text, "processed.las");
    EXPECT_EQ(las.version, "2.0");
    EXPECT_TRUE(las.warnings.empty()) << las.warnings.front().text;
    expectSameSurvey(las);

    EXPECT_EQ(las.wellSection.find("WELL")->value, "1234Б");
    EXPECT_EQ(las.wellSection.find("FLD")->value, "Ромашкинское");
    EXPECT_EQ(las.wellSection.find("COMP")->value, "ООО «Татнефть»");
    EXPECT_EQ(las.wellSection.find("DATE")->value, "2024-05-14");
    EXPECT_EQ(las.wellSection.find("STEP")->value, "0");
    EXPECT_NEAR(*las.wellNumber("STRT"), test::exportRun().trajectory.front().station.measuredDepth,
                5e-4);
    EXPECT_NEAR(*las.wellNumber("STOP"), test::exportRun().trajectory.back().station.measuredDepth,
                5e-4);
    EXPECT_NEAR(*las.wellNumber("NULL"), -999.25, 0.0);
    EXPECT_NEAR(*las.wellNumber("LATI") * kDegree, test::exportContext().site.latitude,
                1e-9 * kDegree);
    EXPECT_NEAR(*las.wellNumber("LONG") * kDegree, test::exportContext().site.longitude,
                1e-9 * kDegree);
    EXPECT_DOUBLE_EQ(*las.wellNumber("EKB"), 182.5);
    EXPECT_EQ(las.curve("GAZM"), nullptr);
    EXPECT_NE(las.otherSection.text.find("Apsida 0.1.0"), std::string::npos);
}

TEST(ProcessedLasWriter, WrittenFileReadsBackWithTheGridAzimuth) {
    const auto path = test::exportTempPath("processed.las");
    writeFileAtomically(path.string(), processedLas(test::exportRun(), test::exportContext(true)));
    const LasFile las = readLas(path.string());
    std::filesystem::remove(path);
    expectSameSurvey(las);
    const auto& gazm = curve(las, "GAZM", "DEG").values;
    const auto& az = curve(las, "AZIM", "DEG").values;
    for (std::size_t i = 0; i < gazm.size(); ++i)
        EXPECT_NEAR(core::units::wrap180(az[i] - gazm[i]), 1.5, 2e-4);
}

}  // namespace
}  // namespace apsida::io
