// Every reader of io starts at io/FileBytes.h (InputFile, readFileBytes): a directory, a file that
// does not exist and one that cannot be read give the same "FILE: what" everywhere — the LAS and
// raw-log readers, the static-record analysis, the CSV tables (bench, survey), the project file,
// an error-model JSON, the
// simulator's truth table and result.json. And readFileBytes returns the bytes as they are.

#include "io/FileBytes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "io/BenchTableReader.h"
#include "io/CsvTable.h"
#include "io/ErrorModelReader.h"
#include "io/LasReader.h"
#include "io/ProjectFile.h"
#include "io/RawLogReader.h"
#include "io/ResultJsonReader.h"
#include "io/StaticRecordAnalysis.h"
#include "io/TrajectoryTable.h"
#include "io/TruthTable.h"

namespace apsida::io {
namespace {

struct Reader {
    const char* name;
    std::function<void(const std::string&)> read;
    bool onlyJsonNames = false;  ///< takes a path only when it ends in ".json"
};

const std::vector<Reader>& readers() {
    static const std::vector<Reader> all = {
        {"readLas", [](const std::string& p) { readLas(p); }},
        {"readLasChunked", [](const std::string& p) { readLasChunked(p, {}, 7); }},
        {"readRawLog", [](const std::string& p) { readRawLog(p); }},
        {"analyseStaticRecord", [](const std::string& p) { analyseStaticRecord(p); }},
        {"CsvTable::read", [](const std::string& p) { CsvTable::read(p); }},
        {"readBenchTable", [](const std::string& p) { readBenchTable(p); }},
        {"readSurveyTable", [](const std::string& p) { readSurveyTable(p); }},
        {"readProject", [](const std::string& p) { readProject(p); }},
        {"loadErrorModel", [](const std::string& p) { loadErrorModel(p); }, true},
        {"readTruthTable", [](const std::string& p) { readTruthTable(p); }},
        {"readRunSummary", [](const std::string& p) { readRunSummary(p); }},
        {"readFileBytes", [](const std::string& p) { readFileBytes(p); }},
    };
    return all;
}

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "apsida-input-file" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// The error-model reader takes a path by its ".json" ending; every name ends so.
TEST(InputFile, ADirectoryIsRefusedAlikeByEveryReader) {
    const auto dir = scratch("directory") / "input.json";
    std::filesystem::create_directories(dir);
    for (const Reader& r : readers()) {
        SCOPED_TRACE(r.name);
        EXPECT_EQ(test::inputErrorOf([&] { r.read(dir.string()); }),
                  dir.string() + ": is a directory, not a file");
    }
}

TEST(InputFile, AMissingFileIsRefusedAlikeByEveryReader) {
    const auto path = scratch("missing") / "absent.json";
    for (const Reader& r : readers()) {
        SCOPED_TRACE(r.name);
        EXPECT_EQ(test::inputErrorOf([&] { r.read(path.string()); }),
                  path.string() + ": cannot open the file");
    }
}

TEST(InputFile, AnUnreadableFileIsRefusedAlikeByEveryReader) {
    const auto path = scratch("unreadable") / "locked.json";
    std::ofstream(path) << "md,inc,az\n0,0,0\n";
    std::filesystem::permissions(path, std::filesystem::perms::none);
    if (::access(path.c_str(), R_OK) == 0)
        GTEST_SKIP() << "running with the right to read any file (root): nothing to refuse";
    for (const Reader& r : readers()) {
        SCOPED_TRACE(r.name);
        EXPECT_EQ(test::inputErrorOf([&] { r.read(path.string()); }),
                  path.string() + ": cannot open the file");
    }
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
}

// A file that opens but fails to read: /proc/self/mem reads EIO at offset 0 (Linux).
TEST(InputFile, AReadErrorIsRefusedAlikeByEveryReader) {
    const std::string path = "/proc/self/mem";
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        std::fclose(f);
    } else {
        GTEST_SKIP() << path << " cannot be opened here";
    }
    for (const Reader& r : readers()) {
        if (r.onlyJsonNames)
            continue;
        SCOPED_TRACE(r.name);
        EXPECT_EQ(test::inputErrorOf([&] { r.read(path); }), path + ": cannot read the file");
    }
}

TEST(InputFile, ReadsTheBytesAsTheyAre) {
    const auto path = scratch("bytes") / "bytes.bin";
    std::string bytes;
    for (int i = 0; i < 200000; ++i)
        bytes += static_cast<char>(i % 251);  // NUL, CR and LF among them, longer than a chunk
    std::ofstream(path, std::ios::binary) << bytes;
    EXPECT_EQ(readFileBytes(path.string()), bytes);

    InputFile file(path.string());
    EXPECT_EQ(file.path(), path.string());
    ASSERT_TRUE(file.size());
    EXPECT_EQ(*file.size(), bytes.size());
    std::string buffer = "x";
    EXPECT_EQ(file.readInto(buffer, 10), 10U);
    ASSERT_EQ(buffer.size(), 11U);
    EXPECT_EQ(buffer.compare(1, 10, bytes, 0, 10), 0);
    EXPECT_EQ(file.readInto(buffer, bytes.size()), bytes.size() - 10);  // short: the end
    ASSERT_EQ(buffer.size(), bytes.size() + 1);
    EXPECT_EQ(buffer.compare(1, bytes.size(), bytes), 0);
    EXPECT_EQ(file.readInto(buffer, 5), 0U);

    const auto empty = scratch("bytes") / "empty.bin";
    std::ofstream(empty, std::ios::binary).flush();
    EXPECT_EQ(readFileBytes(empty.string()), "");
}

}  // namespace
}  // namespace apsida::io
