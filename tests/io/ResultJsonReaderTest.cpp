// io::readRunSummary, the reader beside result.json's writer (io/ResultJson.h): what it reads back
// of a written result.json is the run's own (stations solved and rejected, spans, QC flags,
// warnings, MD at TD, the accuracy there), a run stating no accuracy reads none, and a file that is
// not a result.json is refused with "FILE: what" (io/FileBytes.h's cases: InputFileTest).

#include "io/ResultJsonReader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ExportTestSupport.h"
#include "TestSupport.h"
#include "io/ResultJson.h"

namespace apsida::io {
namespace {

std::string written(const std::string& name, const std::string& text) {
    const std::filesystem::path path = test::exportTempPath(name);
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

TEST(ResultJsonReader, ReadsBackWhatTheWriterWrote) {
    const core::ProcessedRun& run = test::exportRun();
    ExportContext context = test::exportContext();
    context.warnings.push_back(Warning::make("a.las", 7, WarningKind::NoVersionSection, {}));
    context.warnings.push_back(Warning::make("a.las", 9, WarningKind::NoVersionSection, {}));
    const std::string path = written("result.json", resultJson(run, {}, context));
    const RunSummary s = readRunSummary(path);
    std::filesystem::remove(path);

    EXPECT_EQ(s.well, "1234Б");
    EXPECT_EQ(s.runStart, "2024-05-14");  // no timeStart in the context: the date
    std::size_t ok = 0, flags = run.qc.flags.size();
    for (const core::StationReport& st : run.run.point.stations) {
        ok += st.ok ? 1 : 0;
        flags += st.flags.size();
    }
    for (const core::ContinuousSpanReport& c : run.run.continuous)
        flags += c.result ? c.result->flags.size() : 0;
    ASSERT_GT(ok, 0U);
    EXPECT_EQ(s.stationsOk, ok);
    EXPECT_EQ(s.stationsRejected, run.run.point.stations.size() - ok);
    EXPECT_EQ(s.spans, run.run.continuous.size());
    EXPECT_EQ(s.qcFlags, flags);
    EXPECT_EQ(s.warnings, 2U);
    ASSERT_FALSE(run.accuracy.empty());
    ASSERT_TRUE(s.tdMeasuredDepth && s.ellipse95Major && s.ellipse95Minor && s.tvd95);
    EXPECT_NEAR(*s.tdMeasuredDepth, run.trajectory.back().station.measuredDepth, 1e-9);
    EXPECT_NEAR(*s.ellipse95Major, run.accuracy.back().horizontal.semiMajor, 1e-9);
    EXPECT_NEAR(*s.ellipse95Minor, run.accuracy.back().horizontal.semiMinor, 1e-9);
    EXPECT_NEAR(*s.tvd95, run.accuracy.back().vertical95, 1e-9);
}

TEST(ResultJsonReader, ARunWithoutAccuracyReadsTheTrajectorysDepthAndNoAxes) {
    core::ProcessedRun run = test::exportRun();
    run.accuracy.clear();
    const RunSummary s = parseRunSummary(resultJson(run, {}, test::exportContext()), "r.json");
    ASSERT_TRUE(s.tdMeasuredDepth);
    EXPECT_NEAR(*s.tdMeasuredDepth, run.trajectory.back().station.measuredDepth, 1e-9);
    EXPECT_FALSE(s.ellipse95Major);
    EXPECT_FALSE(s.ellipse95Minor);
    EXPECT_FALSE(s.tvd95);
}

TEST(ResultJsonReader, WhatIsNotAResultJsonIsRefusedWithItsFile) {
    const std::string notJson = written("not.json", "stations: none\n");
    EXPECT_EQ(test::inputErrorOf([&] {
                  readRunSummary(notJson);
              }).rfind(notJson + ": not a result.json: ", 0),
              0U);
    for (const char* text :
         {"[1, 2]", R"({"format": "apsida-result"})", R"({"format": "other", "stations": []})",
          R"({"stations": {"ok": true}})"}) {
        SCOPED_TRACE(text);
        const std::string path = written("bad.json", text);
        EXPECT_EQ(test::inputErrorOf([&] { readRunSummary(path); }),
                  path + ": not a result.json of apsida-cli process");
        std::filesystem::remove(path);
    }
    std::filesystem::remove(notJson);
    // The least a result.json holds: its stations.
    const RunSummary empty = parseRunSummary(R"({"stations": [{"ok": false}]})", "r.json");
    EXPECT_EQ(empty.stationsRejected, 1U);
    EXPECT_FALSE(empty.tdMeasuredDepth);
}

}  // namespace
}  // namespace apsida::io
