// io::readTruthTable, the reader beside truthCsv: the simulator's truth read back row for row
// (degrees through core::units::degToRad), read as every CSV table (comments, CRLF, columns in any
// order), and a file that is not one refused with FILE:LINE: what (the FileBytes cases — a
// directory, a missing or unreadable file — are InputFileTest's, as for every reader).

#include "io/TruthTable.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ExportTestSupport.h"
#include "TestSupport.h"
#include "core/base/Units.h"

namespace apsida::io {
namespace {

using core::units::degToRad;

std::string written(const std::string& name, const std::string& text) {
    const std::filesystem::path path = test::exportTempPath(name);
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

TEST(TruthTable, ReadsBackTheSimulatorsTruth) {
    const core::SimulationTruth& truth = test::exportSimulation().truth;
    ASSERT_FALSE(truth.stations.empty());
    const std::string path = written("truth.csv", truthCsv(truth));
    const std::vector<TruthPoint> read = readTruthTable(path);
    std::filesystem::remove(path);
    ASSERT_EQ(read.size(), truth.stations.size());
    for (std::size_t k = 0; k < read.size(); ++k) {
        EXPECT_NEAR(read[k].measuredDepth, truth.stations[k].measuredDepth, 5e-4);
        EXPECT_NEAR(read[k].inclination, truth.stations[k].inclination, degToRad(5e-6));
        EXPECT_NEAR(read[k].azimuth, truth.stations[k].azimuth, degToRad(5e-6));
    }
}

TEST(TruthTable, ReadsAsEveryCsvTable) {
    const std::string path =
        written("crlf.csv",
                "\xEF\xBB\xBF# a comment\r\nazimuth_deg,x,md_m,inclination_deg\r\n"
                "90,a,10,45\r\n\r\n180,b,20.5,\"90\"\r\n");
    const std::vector<TruthPoint> read = readTruthTable(path);
    std::filesystem::remove(path);
    ASSERT_EQ(read.size(), 2U);
    EXPECT_EQ(read[0].measuredDepth, 10.0);
    EXPECT_EQ(read[0].inclination, degToRad(45.0));
    EXPECT_EQ(read[0].azimuth, degToRad(90.0));
    EXPECT_EQ(read[1].measuredDepth, 20.5);
    EXPECT_EQ(read[1].inclination, degToRad(90.0));
    EXPECT_EQ(read[1].azimuth, degToRad(180.0));
}

TEST(TruthTable, WhatIsNotATruthFileIsRefusedAtItsLine) {
    const struct {
        const char* text;
        std::string error;  ///< after "FILE"
    } cases[] = {
        {"", ": the file is empty"},
        {"md_m,inclination_deg\n1,2\n", ":1: missing column 'azimuth_deg'"},
        {"md_m,inclination_deg,azimuth_deg\n1,2,3\n2,x,3\n",
         ":3: column 'inclination_deg': 'x' is not a number"},
        {"md_m,inclination_deg,azimuth_deg\n1,2\n", ":2: expected 3 values, found 2"},
        {"md_m,inclination_deg,azimuth_deg\n1,,3\n", ":2: column 'inclination_deg' is empty"},
        {"md_m,inclination_deg,azimuth_deg\n1,2,inf\n", ":2: a value is not a finite number"},
        {"md_m,inclination_deg,azimuth_deg\n5,2,3\n4,2,3\n", ":3: MD goes back"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const std::string path = written("bad.csv", c.text);
        const std::string error = test::inputErrorOf([&] { readTruthTable(path); });
        std::filesystem::remove(path);
        EXPECT_EQ(error, path + c.error);
    }
}

}  // namespace
}  // namespace apsida::io
