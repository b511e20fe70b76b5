// run::Run::warnings: the log's warnings as read, then the run's own — an override for a station
// the log does not have (a project made for another log, or edited by hand) is ignored by the
// processing and said, naming the station and how many the log has.

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace apsida::run
