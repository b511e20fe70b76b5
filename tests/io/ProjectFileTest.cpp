// The project file: written atomically, read back to the same settings and overrides, the log's
// path stored relative to the project and resolved on reading, the checksum of the log's bytes;
// broken files refused with FILE:LINE.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestSupport.h"
#include "core/base/Units.h"
#include "io/InputError.h"
#include "io/ProjectFile.h"

namespace apsida::io {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / name;
    fs::remove_all(d);
    fs::create_directories(d / "logs");
    return d;
}

void writeText(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

Project sampleProject(const fs::path& dir) {
    writeText(dir / "logs" / "run.las", "~V\n");
    Project p;
    p.logPath = (dir / "logs" / "run.las").string();
    p.logSize = 3;
    p.logChecksum = fileChecksum(p.logPath);
    p.settings.latitudeDeg = 61.25;
    p.settings.estimator = core::RateEstimator::Corrected;
    p.settings.formula = core::FormulaPolicy::Rule;
    p.settings.step = 5.0;
    p.settings.doglegPer = 30;
    p.settings.grid = "gk-sk42:13";
    p.settings.openEnded = true;
    p.settings.tieOn = core::TieOn{100.0, 99.5, 1.5, -2.0, 0.1, 2.0};
    p.settings.well.rotaryTableElevation = 187.4;
    p.settings.well.sectionAzimuthDeg = 123.5;
    p.settings.well.pad = "Куст 12";
    p.settings.well.crew = "Иванов, Петров";
    p.settings.well.calibrationDate = "2025-11-03";
    p.settings.tool.name = "tool-b";
    p.settings.tool.depth.scaleFactorSigma = 1e-3;
    p.settings.tool.gyro.misalignmentZSigma = 0.1 * core::units::kDegree;
    p.overrides[0].change.excluded = true;
    p.overrides[0].startTime = 12.5;
    p.overrides[3].change.formula = core::FormulaPolicy::Ml;
    p.overrides[3].change.excludedPositions = {1, 4};
    p.overrides[5].change.quadrant = core::QuadrantChoice::Mirror;
    p.overrides[3].startTime = 900.25;
    return p;
}

TEST(ProjectFile, RoundTripKeepsEverything) {
    const fs::path dir = freshDir("apsida-project-roundtrip");
    const Project p = sampleProject(dir);
    const std::string file = (dir / "run.apsida").string();
    writeProject(file, p);
    const Project q = readProject(file);
    EXPECT_EQ(fs::path(q.logPath), fs::path(p.logPath).lexically_normal());
    EXPECT_EQ(q.logSize, p.logSize);
    EXPECT_EQ(q.logChecksum, p.logChecksum);
    EXPECT_TRUE(q.settings == p.settings);
    EXPECT_EQ(q.settings.tool.name, "tool-b");
    EXPECT_DOUBLE_EQ(q.settings.tool.depth.scaleFactorSigma, 1e-3);
    ASSERT_EQ(q.overrides.size(), 3U);
    EXPECT_TRUE(q.overrides.at(0).change.excluded);
    EXPECT_DOUBLE_EQ(q.overrides.at(0).startTime, 12.5);
    EXPECT_EQ(q.overrides.at(3).change.formula, core::FormulaPolicy::Ml);
    EXPECT_EQ(q.overrides.at(3).change.excludedPositions, (std::vector<std::size_t>{1, 4}));
    EXPECT_EQ(q.overrides.at(5).change.quadrant, core::QuadrantChoice::Mirror);
    EXPECT_FALSE(q.overrides.at(3).change.quadrant);
    // Written twice, byte for byte the same; the path is relative to the project.
    EXPECT_EQ(formatProject(file, q), formatProject(file, p));
    EXPECT_NE(formatProject(file, p).find("\"logs/run.las\""), std::string::npos);
}

// Version 2 keeps the well data (WellData); a version 1 file, written before it, is read with
// none, and a version from the future is refused.
TEST(ProjectFile, WellDataRoundTripsAndVersionOneIsStillRead) {
    const fs::path dir = freshDir("apsida-project-well");
    const Project p = sampleProject(dir);
    const std::string file = (dir / "run.apsida").string();
    writeProject(file, p);
    const Project q = readProject(file);
    EXPECT_EQ(q.settings.well, p.settings.well);
    EXPECT_EQ(q.settings.well.pad, "Куст 12");
    EXPECT_NE(formatProject(file, p).find("\"version\": 2"), std::string::npos);

    writeText(dir / "old.apsida",
              "{\"format\": \"apsida-project\", \"version\": 1, \"log\": {\"path\": "
              "\"logs/run.las\"}, \"settings\": {\"grid\": \"utm\", \"tie_on\": null}}");
    const Project old = readProject((dir / "old.apsida").string());
    EXPECT_EQ(old.settings.well, WellData{});
    EXPECT_EQ(old.settings.grid, "utm");
    writeText(dir / "future.apsida",
              "{\"format\": \"apsida-project\", \"version\": 3, \"log\": {\"path\": "
              "\"x.las\"}, \"settings\": {}}");
    EXPECT_NE(test::inputErrorOf([&] {
                  readProject((dir / "future.apsida").string());
              }).find("project version 3"),
              std::string::npos);
}

TEST(ProjectFile, MovedTogetherTheProjectFindsItsLog) {
    const fs::path dir = freshDir("apsida-project-move");
    writeProject((dir / "run.apsida").string(), sampleProject(dir));
    const fs::path moved = fs::temp_directory_path() / "apsida-project-moved";
    fs::remove_all(moved);
    fs::rename(dir, moved);
    const Project q = readProject((moved / "run.apsida").string());
    EXPECT_EQ(fs::path(q.logPath), (moved / "logs" / "run.las").lexically_normal());
    EXPECT_EQ(fileChecksum(q.logPath), q.logChecksum);
}

TEST(ProjectFile, ChecksumSeesAChange) {
    const fs::path dir = freshDir("apsida-project-checksum");
    writeText(dir / "a.las", "abc");
    const std::string before = fileChecksum((dir / "a.las").string());
    EXPECT_EQ(before.rfind("fnv1a64:", 0), 0U);
    writeText(dir / "a.las", "abd");
    EXPECT_NE(fileChecksum((dir / "a.las").string()), before);
}

TEST(ProjectFile, TheCalibrationDateIsAnIsoDate) {
    for (const char* good : {"2026-03-14", "2024-02-29", "2000-02-29", "1999-12-31"})
        EXPECT_TRUE(isIsoDate(good)) << good;
    for (const char* bad :
         {"foo", "", "2026-3-14", "14.03.2026", "2026-13-01", "2026-00-10", "2026-04-31",
          "2025-02-29", "1900-02-29", "2026-03-1x", "2026/03/14", "2026-03-14 "})
        EXPECT_FALSE(isIsoDate(bad)) << bad;
}

TEST(ProjectFile, BrokenFilesSayWhereAndWhat) {
    const fs::path dir = freshDir("apsida-project-bad");
    const std::string f = (dir / "bad.apsida").string();
    writeText(f, "{\n  \"format\": \"apsida-project\",\n  \"version\": 1,\n  oops\n}\n");
    EXPECT_EQ(test::inputErrorLineOf([&] { readProject(f); }), 4U);
    writeText(f, "{\"format\": \"something else\"}");
    EXPECT_NE(test::inputErrorOf([&] { readProject(f); }).find("not an Apsida project"),
              std::string::npos);
    writeText(f,
              "{\n\"format\": \"apsida-project\",\n\"version\": 1,\n\"log\": {\"path\": \"x.las\"},"
              "\n\"settings\": {\n\"estimator\": \"magic\"\n}\n}\n");
    EXPECT_EQ(test::inputErrorLineOf([&] { readProject(f); }), 6U);
    writeText(
        f,
        "{\n\"format\": \"apsida-project\",\n\"version\": 1,\n\"log\": {\"path\": \"x.las\"},"
        "\n\"settings\": {},\n\"overrides\": [{\"station\": 2, \"quadrant\": \"sideways\"}]\n}\n");
    EXPECT_NE(test::inputErrorOf([&] { readProject(f); }).find("quadrant"), std::string::npos);
    // A calibration date that is no date yyyy-mm-dd (what the old free-text field let through).
    writeText(f,
              "{\n\"format\": \"apsida-project\",\n\"version\": 2,\n\"log\": {\"path\": \"x.las\"},"
              "\n\"settings\": {},\n\"well\": {\n\"calibration_date\": \"foo\"\n}\n}\n");
    EXPECT_EQ(test::inputErrorLineOf([&] { readProject(f); }), 7U);
    EXPECT_NE(test::inputErrorOf([&] { readProject(f); }).find("yyyy-mm-dd"), std::string::npos);
    writeText(f, "");
    EXPECT_NE(test::inputErrorOf([&] { readProject(f); }).find("empty"), std::string::npos);
    EXPECT_NE(test::inputErrorOf([&] { readProject((dir / "none.apsida").string()); }), "");
}

}  // namespace
}  // namespace apsida::io
