// `apsida-cli --version` (shared/spec/cli.md: "prints the version and exits 0"). The expected
// version is the project's (APSIDA_VERSION, from project(Apsida VERSION 0.1.0) in the top-level
// CMakeLists.txt), printed as "apsida-cli 0.1.0".

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

TEST(CliVersion, PrintsNameAndVersionAndExitsZero) {
    const CliRun run = runCli({"--version"});
    ASSERT_TRUE(run.exited);
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.out, std::string("apsida-cli ") + APSIDA_VERSION + "\n");
    EXPECT_TRUE(std::regex_match(run.out, std::regex(R"(apsida-cli \d+\.\d+\.\d+\n)"))) << run.out;
    EXPECT_EQ(run.err, "");
}

}  // namespace
}  // namespace apsida::cli::test
