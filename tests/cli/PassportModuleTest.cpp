// The passport is the one output that needs Qt Gui: it is the module libapsida_passport.so, which
// apsida-cli maps only when --report asks for a passport (run/PassportModule.h). Seen from outside,
// by the dynamic loader's own trace (LD_DEBUG=files lists every object it maps), so that the test
// does not take the program's word for it. Every output of a run is committed together: a run
// whose passport cannot be written leaves none of its tables behind.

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
    return scratchPath("module", name);
}

TEST(PassportModule, AProcessRunWithoutAPassportMapsNoQtGui) {
    const fs::path out = scratch("plain");
    const CliRun r = tracedRun({"process", kSample, "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("libQt6Core"), std::string::npos) << "the trace is not the loader's";
    EXPECT_EQ(r.err.find("libQt6Gui"), std::string::npos);
    EXPECT_EQ(r.err.find("libapsida_passport"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "stations.csv"));
    fs::remove_all(out);
}

TEST(PassportModule, APassportLoadsTheModule) {
    const fs::path out = scratch("report");
    const CliRun r = tracedRun(
        {"process", kSample, "--out", out.string(), "--report", (out / "passport.pdf").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("libapsida_passport"), std::string::npos);
    EXPECT_NE(r.err.find("libQt6Gui"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "passport.pdf"));
    fs::remove_all(out);
}

TEST(PassportModule, APassportThatCannotBeWrittenLeavesNoTableBehind) {
    // The passport's folder does not exist: its file fails after every table was computed, and
    // none of them may land (the old order wrote the PDF first and the tables after).
    const fs::path out = scratch("unwritable");
    const CliRun r = runCli({"process", kSample, "--out", out.string(), "--report",
                             "/nonexistent-folder/passport.pdf"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent-folder/passport.pdf"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "stations.csv"));
    EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
    EXPECT_FALSE(fs::exists(out / "result.json"));
    fs::remove_all(out);
}

TEST(PassportModule, AModuleThatDoesNotLoadIsPassedOver) {
    // APSIDA_PASSPORT_MODULE is tried first; a file that is not a shared object is passed over
    // for the next candidate, so the passport is still written from the build tree's module.
    const fs::path out = scratch("bogus");
    fs::create_directories(out);
    const fs::path bogus = out / "libapsida_passport.so";
    {
        std::FILE* f = std::fopen(bogus.c_str(), "w");
        ASSERT_NE(f, nullptr);
        std::fputs("not a shared object", f);
        std::fclose(f);
    }
    ::setenv("APSIDA_PASSPORT_MODULE", bogus.c_str(), 1);
    const CliRun r = runCli({"process", kSample, "--out", (out / "run").string(), "--report",
                             (out / "run" / "passport.pdf").string()});
    ::unsetenv("APSIDA_PASSPORT_MODULE");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "run" / "passport.pdf"));
    fs::remove_all(out);
}

}  // namespace
}  // namespace apsida::cli::test
