// `apsida-cli --version` (shared/spec/cli.md: "prints the version and exits 0"). The expected
// version is the project's (APSIDA_VERSION, from project(Apsida VERSION 0.1.0) in the top-level
// CMakeLists.txt), printed as "apsida-cli 0.1.0".
//
// The program file is a launcher (app/cli/Launcher.cpp) that answers --version before Qt is
// mapped and loads the module libapsida_cli.so for every other command line (issue 17). Seen
// from outside, by the dynamic loader's trace (LD_DEBUG=files), not by the program's word.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

TEST(CliVersion, MapsNeitherQtNorTheModule) {
    const CliRun run = tracedRun({"--version"});
    ASSERT_TRUE(run.exited);
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.out, std::string("apsida-cli ") + APSIDA_VERSION + "\n");
    EXPECT_NE(run.err.find("libc.so"), std::string::npos) << "the trace is not the loader's";
    EXPECT_EQ(run.err.find("libQt6"), std::string::npos) << run.err.substr(0, 2000);
    EXPECT_EQ(run.err.find("libapsida_cli"), std::string::npos);
}

TEST(CliVersion, EveryOtherCommandLineRunsInTheModule) {
    const CliRun help = tracedRun({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.err.find("libapsida_cli.so"), std::string::npos);
    EXPECT_NE(help.err.find("libQt6Core"), std::string::npos);
    EXPECT_NE(help.out.find("process"), std::string::npos) << help.out;
}

TEST(CliVersion, AModuleThatDoesNotLoadIsAClearFailure) {
    const std::filesystem::path bogus = scratchPath("launcher", "libapsida_cli.so");
    {
        std::FILE* f = std::fopen(bogus.c_str(), "w");
        ASSERT_NE(f, nullptr);
        std::fputs("not a shared object", f);
        std::fclose(f);
    }
    ::setenv("APSIDA_CLI_MODULE", bogus.c_str(), 1);
    const CliRun run = runCli({"summary", "nothing.json"});
    const CliRun version = runCli({"--version"});
    ::unsetenv("APSIDA_CLI_MODULE");
    std::filesystem::remove(bogus);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.out, "");
    EXPECT_NE(run.err.find("the program module libapsida_cli.so was not found or did not load"),
              std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find(bogus.string()), std::string::npos) << run.err;
    // --version needs no module.
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_EQ(version.out, std::string("apsida-cli ") + APSIDA_VERSION + "\n");
}

}  // namespace
}  // namespace apsida::cli::test
