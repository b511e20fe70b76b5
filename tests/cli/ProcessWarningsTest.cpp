// apsida-cli process on odd raw logs that are read on (tests/data/rawlog/warn/, its EXPECTED.csv):
// exit 0, the summary on standard output, and after it on standard error each warning as
// "FILE:LINE: warning: what" ("FILE: warning: what" where no line applies), at most 20 then
// "FILE: warning: and N more"; result.json lists every one with its file, line and kind code
// (shared/spec/cli.md "Warnings"). An override for a station the log does not have is one too.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kWarn = std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn";

nlohmann::json resultOf(const fs::path& out) {
    return nlohmann::json::parse(readText((out / "result.json").string()));
}

TEST(ProcessWarnings, EveryOddLogIsProcessedAndItsWarningsPrintedAndListed) {
    const auto rows = readCsvRows(readText(kWarn + "/EXPECTED.csv"));
    ASSERT_GE(rows.size(), 8U);
    for (const auto& row : rows) {
        SCOPED_TRACE(row.at("file"));
        const std::string path = kWarn + "/" + row.at("file");
        const fs::path out = fs::temp_directory_path() / ("apsida-warn-" + row.at("file"));
        fs::remove_all(out);
        const CliRun run = runCli({"process", path, "--out", out.string()});
        ASSERT_EQ(run.exitCode, 0) << run.err;
        EXPECT_NE(run.out.find("stations:"), std::string::npos);  // the summary, on stdout
        EXPECT_EQ(run.out.find("warning:"), std::string::npos);   // warnings go to stderr
        const std::string prefix = row.at("line") == "0"
                                       ? path + ": warning: "
                                       : path + ":" + row.at("line") + ": warning: ";
        bool printed = false;
        for (const std::string& line : splitLines(run.err)) {
            EXPECT_NE(line.find(": warning: "), std::string::npos) << line;
            printed = printed || (line.rfind(prefix, 0) == 0 &&
                                  line.find(row.at("message_contains")) != std::string::npos);
        }
        EXPECT_TRUE(printed) << run.err;
        bool listed = false;
        const nlohmann::json result = resultOf(out);
        for (const auto& w : result.at("warnings"))
            listed = listed || (w.at("file") == path &&
                                std::to_string(w.at("line").get<int>()) == row.at("line") &&
                                w.at("kind") == row.at("kind"));
        EXPECT_TRUE(listed);
    }
}

// More than 20: the first 20, then one line with the count of the rest; result.json has them all.
TEST(ProcessWarnings, AtMostTwentyThenAndNMore) {
    std::string text = readText(std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/good-small.las");
    // Every TEMP (the last value of a row) and five DEPT values beyond a double: 20 + 5 overflows
    // and TEMP without a usable sample, 26 warnings.
    std::string changed;
    bool data = false;
    int row = 0;
    for (const std::string& line : splitLines(text)) {
        std::string l = line;
        if (data) {
            l = l.substr(0, l.rfind(' ')) + " 1e400";
            if (row >= 3 && row < 8)
                l.replace(l.find("50.000"), 6, "-1e999");
            ++row;
        }
        data = data || line.rfind("~A", 0) == 0;
        changed += l + "\n";
    }
    const fs::path dir = fs::temp_directory_path() / "apsida-many-warnings";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string log = (dir / "many.las").string();
    std::ofstream(log) << changed;
    const CliRun run = runCli({"process", log, "--out", (dir / "out").string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto lines = splitLines(run.err);
    ASSERT_EQ(lines.size(), 21U) << run.err;
    for (std::size_t i = 0; i < 20; ++i)
        EXPECT_EQ(lines[i].rfind(log + ":", 0), 0U) << lines[i];
    EXPECT_EQ(lines[20], log + ": warning: and 6 more");
    EXPECT_EQ(resultOf(dir / "out").at("warnings").size(), 26U);
}

// A clean log: no warning line, an empty list.
TEST(ProcessWarnings, ACleanLogHasNone) {
    const fs::path out = fs::temp_directory_path() / "apsida-clean-warnings";
    fs::remove_all(out);
    const CliRun run =
        runCli({"process", std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las",
                "--out", out.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, "");
    EXPECT_TRUE(resultOf(out).at("warnings").empty());
    EXPECT_FALSE(resultOf(out).at("uncertainty").at("atTd").is_null());
}

}  // namespace
}  // namespace apsida::cli::test
