// The result JSON parses back and holds every station with its solution and σ, every continuous
// span, the survey, the trajectory, the comparison, the QC and the settings.

#include "io/ResultJson.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ExportTestSupport.h"

namespace apsida::io {
namespace {

using core::units::radToDeg;
using nlohmann::json;

TEST(ResultJson, ParsesBackWithEveryStation) {
    const core::ProcessedRun& run = test::exportRun();
    core::ProcessingSettings settings;
    settings.run.point.overrides[3].excluded = true;
    const json doc = json::parse(resultJson(run, settings, test::exportContext(true)));

    EXPECT_EQ(doc["format"], kResultJsonFormat);
    EXPECT_EQ(doc["formatVersion"], kResultJsonVersion);
    EXPECT_EQ(doc["software"]["version"], "0.1.0");
    EXPECT_EQ(doc["source"]["well"], "1234Б");
    EXPECT_DOUBLE_EQ(doc["site"]["rotaryTableElevation_m"].get<double>(), 182.5);

    const json& stations = doc["stations"];
    ASSERT_EQ(stations.size(), run.run.point.stations.size());
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const core::StationReport& st = run.run.point.stations[i];
        const json& s = stations[i];
        EXPECT_EQ(s["index"], i);
        EXPECT_EQ(s["ok"], st.ok);
        EXPECT_EQ(s["positions"].size(), st.positions.size());
        EXPECT_NEAR(s["depth_m"].get<double>(), st.segment.depth, 1e-9);
        if (!st.result) {
            EXPECT_TRUE(s["result"].is_null());
            continue;
        }
        const json& r = s["result"];
        EXPECT_NEAR(r["inclination"]["value_deg"].get<double>(),
                    radToDeg(st.result->inclination.value), 1e-9);
        EXPECT_NEAR(r["inclination"]["sigma_deg"].get<double>(),
                    radToDeg(st.result->inclination.sigma), 1e-9);
        EXPECT_NEAR(r["azimuth"]["sigma_deg"].get<double>(), radToDeg(st.result->azimuth.sigma),
                    1e-9);
        for (const char* key : {"azimuthSin", "azimuthTg", "azimuthMl", "housingToolface",
                                "housingHeading", "housingHeadingPaper"})
            EXPECT_TRUE(r[key].contains("sigma_deg")) << key;
        EXPECT_EQ(r["state_si"].size(), static_cast<std::size_t>(core::kStateSize));
        EXPECT_EQ(r["stateCovariance_si"].size(), static_cast<std::size_t>(core::kStateSize));
        EXPECT_EQ(r["formula"], std::string(core::toString(st.result->formula)));
    }

    EXPECT_EQ(doc["continuous"].size(), run.run.continuous.size());
    EXPECT_EQ(doc["survey"].size(), run.run.survey.size());
    ASSERT_EQ(doc["trajectory"].size(), run.trajectory.size());
    for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
        const json& t = doc["trajectory"][i];
        EXPECT_NEAR(t["tvd_m"].get<double>(), run.trajectory[i].verticalDepth, 1e-9);
        EXPECT_TRUE(t.contains("grid"));
        EXPECT_NEAR(t["absoluteDepth_m"].get<double>(), 182.5 - run.trajectory[i].verticalDepth,
                    1e-9);
        // The tool's own position covariance (1σ NEV, m²), key by key.
        ASSERT_LT(i, run.positionCovariance.size());
        const Eigen::Matrix3d& c = run.positionCovariance[i];
        const json& cov = t["covarianceNev_m2"];
        EXPECT_NEAR(cov["nn"].get<double>(), c(0, 0), 1e-12);
        EXPECT_NEAR(cov["ne"].get<double>(), c(0, 1), 1e-12);
        EXPECT_NEAR(cov["nv"].get<double>(), c(0, 2), 1e-12);
        EXPECT_NEAR(cov["ee"].get<double>(), c(1, 1), 1e-12);
        EXPECT_NEAR(cov["ev"].get<double>(), c(1, 2), 1e-12);
        EXPECT_NEAR(cov["vv"].get<double>(), c(2, 2), 1e-12);
    }
    EXPECT_EQ(doc["uncertainty"]["model"], "apsida-1ax");
    EXPECT_EQ(doc["uncertainty"]["stated"], true);
    EXPECT_EQ(doc["comparison"].size(), run.comparison.size());
    EXPECT_EQ(doc["qc"]["flags"].size(), run.qc.flags.size());
    EXPECT_EQ(doc["settings"]["estimator"],
              std::string(core::toString(settings.run.point.station.estimator)));
    ASSERT_EQ(doc["settings"]["overrides"].size(), 1U);
    EXPECT_EQ(doc["settings"]["overrides"][0]["station"], 3);
    EXPECT_EQ(doc["tieOn"]["source"], std::string(tieSourceCode(run.tieSource)));
}

TEST(ResultJson, NotANumberIsNull) {
    core::ProcessedRun run = test::exportRun();
    ASSERT_FALSE(run.run.point.stations.empty());
    run.run.point.stations[0].gravityError = std::numeric_limits<double>::quiet_NaN();
    ExportContext context = test::exportContext();
    context.site.groundElevation.reset();
    const json doc = json::parse(resultJson(run, {}, context, -1));
    EXPECT_TRUE(doc["stations"][0]["gravityError_g"].is_null());
    EXPECT_TRUE(doc["site"]["groundElevation_m"].is_null());
}

}  // namespace
}  // namespace apsida::io
