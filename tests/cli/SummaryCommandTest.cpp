// apsida-cli summary DIR (shared/spec/cli.md): several logs processed each into its own folder —
// spread over processes by GNU parallel (or xargs -P when parallel is not installed), as
// docs/MANY-LOGS.md says — then every result.json below DIR gathered into one CSV row per run with
// the spec's columns; the numbers are the runs' own; a folder without a run, or a result.json that
// is not one, is bad input (exit 2, FILE: what).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(Summary, LogsProcessedInParallelGatherIntoOneCsv) {
    const fs::path dir =
        fs::temp_directory_path() / ("apsida-summary-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "logs");
    fs::copy_file(std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las",
                  dir / "logs" / "a.las");
    fs::copy_file(std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn/time-repeated.las",
                  dir / "logs" / "b.las");
    // The documented line (docs/MANY-LOGS.md): each log to its own folder under runs/.
    const std::string cli = APSIDA_CLI;
    const std::string spread =
        have("parallel")
            ? "parallel --will-cite -j 2 '" + cli + " process {} --out " + (dir / "runs").string() +
                  "/{/.} > /dev/null 2>&1' ::: " + (dir / "logs").string() + "/*.las"
            : "ls " + (dir / "logs").string() + "/*.las | xargs -P 2 -I{} sh -c '" + cli +
                  " process {} --out " + (dir / "runs").string() +
                  "/$(basename {} .las) > /dev/null 2>&1'";
    ASSERT_EQ(std::system(spread.c_str()), 0) << spread;
    ASSERT_TRUE(fs::exists(dir / "runs" / "a" / "result.json"));
    ASSERT_TRUE(fs::exists(dir / "runs" / "b" / "result.json"));

    const std::string out = (dir / "summary.csv").string();
    const CliRun r = runCli({"summary", (dir / "runs").string(), "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = readCsvRows(readText(out));
    ASSERT_EQ(rows.size(), 2U);
    EXPECT_EQ(splitLines(readText(out)).front(),
              "path,well,run_start,stations_ok,stations_rejected,spans,qc_flags,warnings,td_md_m,"
              "ellipse95_major_m,ellipse95_minor_m,tvd95_m");
    const auto& a = rows[0];
    EXPECT_EQ(a.at("path"), "a");
    EXPECT_EQ(a.at("well"), "apsida-stations");
    EXPECT_EQ(a.at("stations_ok"), "14");
    EXPECT_EQ(a.at("stations_rejected"), "0");
    EXPECT_EQ(a.at("warnings"), "0");
    const nlohmann::json ja =
        nlohmann::json::parse(readText((dir / "runs" / "a" / "result.json").string()));
    const auto& at = ja.at("uncertainty").at("atTd");
    EXPECT_NEAR(std::stod(a.at("td_md_m")), at.at("md_m").get<double>(), 0.005);
    EXPECT_NEAR(std::stod(a.at("ellipse95_major_m")), at.at("ellipse95Major_m").get<double>(),
                0.0005);
    EXPECT_NEAR(std::stod(a.at("tvd95_m")), at.at("tvd95_m").get<double>(), 0.0005);
    std::size_t flags = ja.at("qc").at("flags").size();
    for (const auto& s : ja.at("stations"))
        flags += s.at("flags").size();
    EXPECT_EQ(a.at("qc_flags"), std::to_string(flags));
    const auto& b = rows[1];
    EXPECT_EQ(b.at("path"), "b");
    EXPECT_EQ(b.at("warnings"), "1");  // the repeated timestamp
    EXPECT_EQ(b.at("ellipse95_major_m").empty(), b.at("td_md_m").empty());

    // To standard output without --out: the same CSV.
    const CliRun s = runCli({"summary", (dir / "runs").string()});
    EXPECT_EQ(s.exitCode, 0);
    EXPECT_EQ(s.out, readText(out));
}

TEST(Summary, AFolderWithoutRunsOrABadResultIsBadInput) {
    const fs::path dir =
        fs::temp_directory_path() / ("apsida-summary-bad-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "x");
    CliRun r = runCli({"summary", dir.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.rfind(dir.string() + ": no result.json", 0), 0U) << r.err;
    EXPECT_EQ(r.out, "");
    std::ofstream(dir / "x" / "result.json") << "{ not json";
    r = runCli({"summary", dir.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.rfind((dir / "x" / "result.json").string() + ": not a result.json", 0), 0U)
        << r.err;
}

}  // namespace
}  // namespace apsida::cli::test
