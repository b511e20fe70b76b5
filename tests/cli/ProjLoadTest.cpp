// PROJ (and what it pulls in: curl, TLS, Kerberos, LDAP, sqlite, libtiff) is loaded on demand
// (geodesy/ProjContext.h): a run on the default UTM grid, or --version, maps none of it; a run on
// a Gauss–Krüger grid loads it and projects. Seen from outside through the dynamic loader's own
// trace (LD_DEBUG=files), as in PassportModuleTest.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las";

fs::path scratch(const std::string& name) {
    return scratchPath("proj", name);
}

TEST(ProjLoad, TheModuleStartsWithoutProjOrItsNetworkLibraries) {
    // --help runs in the module libapsida_cli.so (--version is the launcher's alone).
    const CliRun r = tracedRun({"--help"});
    ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("libapsida_cli.so"), std::string::npos);
    EXPECT_NE(r.err.find("libQt6Core"), std::string::npos) << "the trace is not the loader's";
    for (const char* lib :
         {"libproj", "libcurl", "libgnutls", "libsqlite3", "libtiff", "libQt6Gui", "libQt6DBus"})
        EXPECT_EQ(r.err.find(lib), std::string::npos) << lib;
}

TEST(ProjLoad, AUtmRunDoesNotLoadProj) {
    const fs::path out = scratch("utm");
    const CliRun r = tracedRun({"process", kSample, "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("libQt6Core"), std::string::npos) << "the trace is not the loader's";
    EXPECT_EQ(r.err.find("libproj"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
    fs::remove_all(out);
}

TEST(ProjLoad, AGaussKrugerRunLoadsProjAndProjects) {
    const fs::path out = scratch("gk");
    const CliRun r = tracedRun({"process", kSample, "--out", out.string(), "--grid", "gk-sk42"});
    ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("libproj"), std::string::npos);
    EXPECT_NE(r.out.find("Pulkovo 1942 / Gauss-Kruger zone"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(out / "result.json"));
    fs::remove_all(out);
}

}  // namespace
}  // namespace apsida::cli::test
