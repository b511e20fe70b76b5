// apsida-cli summary DIR (shared/spec/cli.md): several logs processed each into its own folder —
// spread over processes by GNU parallel and by xargs -P with docs/MANY-LOGS.md's own lines, taken
// from the file — then every result.json below DIR gathered into one CSV row per run with
// the spec's columns; the numbers are the runs' own; a folder without a run, or a result.json that
// is not one, is bad input (exit 2, FILE: what).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

/// The ```sh blocks of docs/MANY-LOGS.md, in order, as written.
std::vector<std::string> documentedBlocks() {
    const std::string doc = readText(std::string(APSIDA_RESOURCES_DIR) + "/../docs/MANY-LOGS.md");
    EXPECT_FALSE(doc.empty());
    std::vector<std::string> blocks;
    const std::string open = "```sh\n", close = "```\n";
    for (std::size_t at = doc.find(open); at != std::string::npos; at = doc.find(open, at)) {
        at += open.size();
        const std::size_t end = doc.find(close, at);
        if (end == std::string::npos)
            break;
        blocks.push_back(doc.substr(at, end - at));
        at = end + close.size();
    }
    return blocks;
}

/// The block of the documented blocks that holds `what`; empty when none does.
std::string blockWith(const std::string& what) {
    for (const std::string& b : documentedBlocks())
        if (b.find(what) != std::string::npos)
            return b;
    return {};
}

/// Runs a documented block as it stands with sh -e in a fresh folder `dir` that holds only logs/
/// (two logs: the bundled sample and one with a repeated timestamp), apsida-cli first on the PATH.
void runDocumented(const std::string& block, const fs::path& dir) {
    fs::remove_all(dir);
    fs::create_directories(dir / "logs");
    fs::copy_file(std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las",
                  dir / "logs" / "a.las");
    fs::copy_file(std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn/time-repeated.las",
                  dir / "logs" / "b.las");
    const fs::path script = dir.parent_path() / (dir.filename().string() + ".sh");
    std::ofstream(script) << block;
    const std::string bin = fs::path(APSIDA_CLI).parent_path().string();
    const std::string command =
        "cd '" + dir.string() + "' && PATH='" + bin + "':\"$PATH\" sh -e '" + script.string() + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << block;
    fs::remove(script);
}

/// The summary.csv the block wrote against the runs' result.json files.
void expectSummary(const fs::path& dir) {
    ASSERT_TRUE(fs::exists(dir / "runs" / "a" / "result.json"));
    ASSERT_TRUE(fs::exists(dir / "runs" / "b" / "result.json"));
    // Each run's own printout beside its folder.
    EXPECT_NE(readText((dir / "runs" / "a.log").string()).find("a.las"), std::string::npos);
    EXPECT_NE(readText((dir / "runs" / "b.log").string()).find("warning: time-repeated"),
              std::string::npos);
    const std::string out = (dir / "summary.csv").string();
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

// docs/MANY-LOGS.md's lines exactly as written (taken from the file at test time), each in a
// fresh folder: the GNU parallel line once failed there ("runs/a.log: No such file or directory",
// the redirection opened before anything had made runs/), which a test that wrote its own line
// (to /dev/null) never saw.
TEST(Summary, TheDocumentedGnuParallelLinesRunAsWrittenOnAFreshFolder) {
    if (!have("parallel"))
        GTEST_SKIP() << "GNU parallel not installed";
    const std::string block = blockWith("parallel --will-cite");
    ASSERT_FALSE(block.empty()) << "docs/MANY-LOGS.md has no GNU parallel block";
    ASSERT_NE(block.find("apsida-cli summary runs --out summary.csv"), std::string::npos);
    const fs::path dir =
        fs::temp_directory_path() / ("apsida-summary-par-" + std::to_string(::getpid()));
    runDocumented(block, dir);
    expectSummary(dir);
}

TEST(Summary, TheDocumentedXargsLinesRunAsWrittenOnAFreshFolder) {
    const std::string block = blockWith("xargs -P");
    ASSERT_FALSE(block.empty()) << "docs/MANY-LOGS.md has no xargs block";
    const fs::path dir =
        fs::temp_directory_path() / ("apsida-summary-xargs-" + std::to_string(::getpid()));
    runDocumented(block, dir);
    expectSummary(dir);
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
