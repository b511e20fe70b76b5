// run::Run::warnings: the log's warnings as read, then the run's own — an override for a station
// the log does not have (a project made for another log, or edited by hand) is ignored by the
// processing and said, naming the station and how many the log has.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/Warning.h"
#include "run/Run.h"

namespace apsida::run {
namespace {

const std::string kSample = std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las";

TEST(RunWarnings, AnOverrideForAStationTheLogDoesNotHave) {
    const io::ProjectSettings settings;
    const auto log = readLog(kSample, settings);
    Overrides overrides;
    overrides[3].excluded = true;   // the log has it
    overrides[40].excluded = true;  // it has not
    overrides[41] = {};             // nothing changed there: nothing to say
    const run::Run run = process(log, settings, overrides);
    ASSERT_EQ(run.result.run.point.stations.size(), 14u);
    ASSERT_EQ(run.warnings.size(), 1u);
    const io::Warning& w = run.warnings[0];
    EXPECT_EQ(w.kind, io::WarningKind::OverrideUnknownStation);
    EXPECT_EQ(w.file, kSample);
    EXPECT_EQ(w.line, 0u);
    EXPECT_EQ(w.values, (std::vector<std::string>{"41", "14"}));
    EXPECT_EQ(w.text,
              "an override for station 41, which the log does not have (14 stations); "
              "ignored");
    EXPECT_FALSE(run.result.run.point.stations[3].ok);  // the one it has is applied
}

TEST(RunWarnings, TheLogsWarningsComeFirst) {
    const std::string odd = std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn/time-repeated.las";
    const io::ProjectSettings settings;
    const auto log = readLog(odd, settings);
    Overrides overrides;
    overrides[5].excluded = true;
    const run::Run run = process(log, settings, overrides);
    ASSERT_GE(run.warnings.size(), 2u);
    EXPECT_EQ(run.warnings.front().kind, io::WarningKind::TimeRepeated);
    EXPECT_EQ(run.warnings.front().time, 0.18);
    EXPECT_EQ(run.warnings.back().kind, io::WarningKind::OverrideUnknownStation);
}

// The simulator's truth beside the log is read for the azimuth-error view; one that cannot be read
// is a warning naming it, and the run goes on.
TEST(RunTruth, TheTruthBesideTheLogIsReadAndABadOneIsAWarning) {
    const io::ProjectSettings settings;
    const run::Run run = process(readLog(kSample, settings), settings, {});
    ASSERT_EQ(run.truth.size(), 14u);
    EXPECT_DOUBLE_EQ(run.truth.front().measuredDepth, 50.0);
    EXPECT_TRUE(run.warnings.empty());

    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "apsida-run-truth";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(kSample, dir / "odd.las");
    std::ofstream(dir / "odd.truth.csv") << "md_m,inclination_deg,azimuth_deg\n50,1,x\n";
    const run::Run odd = process(readLog((dir / "odd.las").string(), settings), settings, {});
    EXPECT_TRUE(odd.truth.empty());
    ASSERT_EQ(odd.warnings.size(), 1u);
    EXPECT_EQ(odd.warnings[0].kind, io::WarningKind::TruthUnreadable);
    EXPECT_EQ(odd.warnings[0].file, (dir / "odd.truth.csv").string());
    // Read as every CSV table (io::CsvTable): the cell's own complaint, with its line.
    EXPECT_NE(
        odd.warnings[0].text.find("odd.truth.csv:2: column 'azimuth_deg': 'x' is not a number"),
        std::string::npos)
        << odd.warnings[0].text;
}

}  // namespace
}  // namespace apsida::run
