// Every broken raw log of tests/data/rawlog/bad/ is refused with an InputError naming the file,
// the line of bad/EXPECTED.csv (0: none applies) and a fragment of its message. The files and the
// table are made by tests/data/rawlog/make_bad_files.py from good-small.las; the CLI tests use
// the same table for `apsida-cli process` (exit 2, "FILE:LINE:" on stderr).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "io/InputError.h"
#include "io/RawLogReader.h"

namespace apsida::io {
namespace {

const std::filesystem::path kDir = std::filesystem::path(APSIDA_TEST_DATA_DIR) / "rawlog";
const std::filesystem::path kBad = kDir / "bad";

struct Expected {
    std::string file;
    long line = 0;
    std::string fragment;
};

void PrintTo(const Expected& e, std::ostream* os) {
    *os << e.file << ":" << e.line << ": " << e.fragment;
}

std::vector<Expected> expectedTable() {
    std::vector<Expected> rows;
    for (const std::string& line : test::expectedRows(kBad / "EXPECTED.csv")) {
        const auto a = line.find(',');
        const auto b = line.find(',', a + 1);
        rows.push_back(
            {line.substr(0, a), std::stol(line.substr(a + 1, b - a - 1)), line.substr(b + 1)});
    }
    return rows;
}

/// Files that a --latitude makes readable (they lack nothing but the latitude).
const std::set<std::string> kFixedByLatitudeOption{"no-latitude.las", "latitude-empty.las"};

TEST(RawLogBadInput, GoodSmallIsRead) {
    const RawLogFile f = readRawLog((kDir / "good-small.las").string());
    EXPECT_EQ(f.log.samples.size(), 20u);
}

TEST(RawLogBadInput, TheTableListsEveryFileAndAtLeast24) {
    std::set<std::string> listed;
    for (const Expected& e : expectedTable())
        EXPECT_TRUE(listed.insert(e.file).second) << e.file << " listed twice";
    std::set<std::string> present;
    for (const auto& entry : std::filesystem::directory_iterator(kBad)) {
        const std::string name = entry.path().filename().string();
        if (name != "EXPECTED.csv")
            present.insert(name);
    }
    EXPECT_EQ(listed, present);
    EXPECT_GE(listed.size(), 24u);
}

class RawLogBadFile : public ::testing::TestWithParam<Expected> {};

TEST_P(RawLogBadFile, RefusedWithFileLineAndReason) {
    const Expected& e = GetParam();
    const std::string path = (kBad / e.file).string();
    try {
        (void)readRawLog(path);
        FAIL() << e.file << " was read";
    } catch (const InputError& error) {
        EXPECT_EQ(error.file(), path);
        EXPECT_EQ(static_cast<long>(error.line()), e.line) << error.what();
        EXPECT_NE(std::string(error.what()).find(e.fragment), std::string::npos) << error.what();
        const std::string prefix =
            e.line > 0 ? path + ":" + std::to_string(e.line) + ": " : path + ": ";
        EXPECT_EQ(std::string(error.what()).rfind(prefix, 0), 0u) << error.what();
    } catch (const std::exception& other) {
        FAIL() << e.file << ": not an InputError: " << other.what();
    }
    // The same bytes through the parser of the fuzzer give the same answer.
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    EXPECT_EQ(test::inputErrorLineOf([&] { (void)parseRawLog(bytes.str(), path); }), e.line);
}

TEST_P(RawLogBadFile, NotRequiringTheLatitudeFixesOnlyAMissingLatitude) {
    const Expected& e = GetParam();
    RawLogReadOptions options;
    options.requireLatitude = false;  // the settings give one (run::readLog)
    const std::string path = (kBad / e.file).string();
    if (kFixedByLatitudeOption.count(e.file) > 0) {
        const RawLogFile f = readRawLog(path, options);
        EXPECT_FALSE(f.hasLatitude());
        EXPECT_EQ(f.log.samples.size(), 20u);
    } else if (e.fragment.find("LATI") == std::string::npos &&
               e.fragment.find("latitude") == std::string::npos &&
               e.file.find("latitude") == std::string::npos) {
        EXPECT_GE(test::inputErrorLineOf([&] { (void)readRawLog(path, options); }), 0) << e.file;
    }
}

std::string nameOf(const ::testing::TestParamInfo<Expected>& info) {
    std::string name = info.param.file;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(Files, RawLogBadFile, ::testing::ValuesIn(expectedTable()), nameOf);

TEST(RawLogBadInput, ADirectoryIsRefused) {
    // Made here: git keeps no empty directory, so it is not in EXPECTED.csv.
    const auto dir = std::filesystem::path(::testing::TempDir()) / "rawlog-dir.las";
    std::filesystem::create_directories(dir);
    try {
        (void)readRawLog(dir.string());
        FAIL() << "a directory was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 0u);
        EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, not a file");
    }
    std::filesystem::remove(dir);
}

TEST(RawLogBadInput, AMissingFileIsRefused) {
    EXPECT_EQ(test::inputErrorOf([] { (void)readRawLog("/nonexistent/raw.las"); }),
              "/nonexistent/raw.las: cannot open the file");
}

TEST(RawLogBadInput, ALatitudeThatIsThereIsCheckedEvenWhenNotRequired) {
    RawLogReadOptions options;
    options.requireLatitude = false;
    EXPECT_NE(test::inputErrorOf([&] {
                  (void)readRawLog((kBad / "latitude-out-of-range.las").string(), options);
              }).find("out of range"),
              std::string::npos);
}

}  // namespace
}  // namespace apsida::io
