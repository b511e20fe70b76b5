// The tool model file: every magnitude written and read back in the trade's units, the data sheet's
// defaults for a key left out, and a typo, a text where a number goes or a negative magnitude
// refused with FILE:LINE (never a silent default).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "core/base/Units.h"
#include "io/ToolModelFile.h"

namespace apsida::io {
namespace {

namespace fs = std::filesystem;
namespace u = core::units;

std::string writeTemp(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

TEST(ToolModelFile, WrittenAndReadBackTheSame) {
    core::ToolModel t = core::defaultToolModel();
    t.name = "gyro-x 42";
    t.gyro.instabilitySigma = u::degphToRadps(0.08);
    t.gyro.instabilityTime = 120.0;
    t.frame.indexingSigma = 0.3 * u::kDegree;
    t.depth.offsetSigma = 0.5;
    t.limits.maxDwell = 240.0;
    const fs::path p = fs::temp_directory_path() / "apsida-tool-roundtrip.json";
    writeToolModel(p.string(), t);
    const core::ToolModel r = readToolModel(p.string());
    EXPECT_EQ(formatToolModel(r), formatToolModel(t));
    EXPECT_EQ(r.name, "gyro-x 42");
    EXPECT_NEAR(u::radpsToDegph(r.gyro.instabilitySigma), 0.08, 1e-12);
    EXPECT_DOUBLE_EQ(r.gyro.instabilityTime, 120.0);
    EXPECT_NEAR(r.frame.indexingSigma / u::kDegree, 0.3, 1e-12);
    EXPECT_DOUBLE_EQ(r.limits.maxDwell, 240.0);
}

TEST(ToolModelFile, TradeUnitsOnTheFile) {
    const nlohmann::json j = toolModelJson(core::defaultToolModel());
    EXPECT_NEAR(j["gyro"]["arw_deg_per_sqrt_h"].get<double>(), 0.01, 1e-12);
    EXPECT_NEAR(j["gyro"]["instability_deg_per_h"].get<double>(), 0.05, 1e-12);
    EXPECT_NEAR(j["gyro"]["trend_deg_per_h_per_h"].get<double>(), 0.05, 1e-12);
    EXPECT_NEAR(j["gyro"]["misalignment_y_deg"].get<double>(), 0.05, 1e-12);
    EXPECT_NEAR(j["frame"]["indexing_deg"].get<double>(), 0.15, 1e-12);
    EXPECT_NEAR(j["depth"]["scale_factor_ppm"].get<double>(), 500.0, 1e-9);
    EXPECT_NEAR(j["depth"]["offset_m"].get<double>(), 0.2, 1e-12);
}

// The shipped file that lists every key (the README points to it) is the data sheet, key by key.
TEST(ToolModelFile, TheShippedDataSheetIsTheDefault) {
    const core::ToolModel shipped =
        readToolModel(std::string(APSIDA_RESOURCES_DIR) + "/tools/datasheet-1ax.json");
    const auto a = toolModelEntries(shipped);
    const auto b = toolModelEntries(core::defaultToolModel());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i].value, b[i].value, 1e-12 * std::max(1.0, std::abs(b[i].value)))
            << a[i].section << "/" << a[i].key;
    EXPECT_EQ(shipped.name, core::defaultToolModel().name);
    // The data sheet is named apart from the error model that propagates it (apsida-1ax).
    EXPECT_EQ(shipped.name, "datasheet-1ax");
    // ... and it names every key the reader knows.
    const nlohmann::json j = nlohmann::json::parse(
        std::ifstream(std::string(APSIDA_RESOURCES_DIR) + "/tools/datasheet-1ax.json"));
    for (const ToolModelEntry& e : b)
        EXPECT_TRUE(e.section.empty() ? j.contains(e.key) : j[e.section].contains(e.key))
            << e.section << "/" << e.key;
}

// The tool the planner's Monte Carlo evidence ran (docs/ACCURACY.md, `apsida_plan_check --rate
// 10`): the data sheet at 10 Hz, key by key, so that `apsida-cli plan --tool` with it prints the
// very programmes that evidence checked.
TEST(ToolModelFile, TheShippedTenHertzToolIsTheDataSheetAtTenHertz) {
    const core::ToolModel shipped =
        readToolModel(std::string(APSIDA_RESOURCES_DIR) + "/tools/datasheet-1ax-10hz.json");
    core::ToolModel expected = core::defaultToolModel();
    expected.limits.sampleRate = 10.0;
    EXPECT_EQ(shipped.limits.sampleRate, 10.0);
    const auto a = toolModelEntries(shipped);
    const auto b = toolModelEntries(expected);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i].value, b[i].value, 1e-12 * std::max(1.0, std::abs(b[i].value)))
            << a[i].section << "/" << a[i].key;
    EXPECT_EQ(shipped.name, "apsida-1ax-10hz");
}

TEST(ToolModelFile, KeysLeftOutTakeTheDataSheet) {
    const std::string path = writeTemp(
        "apsida-tool-partial.json",
        R"({"format": "apsida-tool-model", "version": 1, "name": "partial-tool", "depth": {"offset_m": 0.7}})");
    const core::ToolModel r = readToolModel(path);
    EXPECT_DOUBLE_EQ(r.depth.offsetSigma, 0.7);
    core::ToolModel expected = core::defaultToolModel();
    expected.name = r.name;
    EXPECT_EQ(r.name, "partial-tool");
    expected.depth.offsetSigma = 0.7;
    EXPECT_EQ(formatToolModel(r), formatToolModel(expected));
}

TEST(ToolModelFile, BadFilesSayWhereAndWhat) {
    struct Case {
        const char* text;
        const char* what;
        long line;
    };
    const Case cases[] = {
        {"{\"format\": \"apsida-tool-model\", \"version\": 1,\n \"gyro\": {\"bias_deg_per_hr\": "
         "1}}",
         "unknown key \"bias_deg_per_hr\" in \"gyro\"", 2},
        {"{\"format\": \"apsida-tool-model\", \"version\": 1,\n\n \"depth\": {\"offset_m\": "
         "\"0.2\"}}",
         "\"offset_m\" is not a number", 3},
        {"{\"format\": \"apsida-tool-model\", \"version\": 1,\n \"frame\": {\"indexing_deg\": "
         "-0.1}}",
         "\"indexing_deg\" must be zero or above", 2},
        {"{\"format\": \"apsida-tool-model\", \"version\": 1,\n \"gyro\": {\"instability_tau_s\": "
         "0}}",
         "\"instability_tau_s\" must be above zero", 2},
        {"{\"format\": \"apsida-tool-model\", \"version\": 1, \"colour\": 3}",
         "unknown key \"colour\"", 1},
        {"{\"format\": \"apsida-project\", \"version\": 1}", "not a tool model", 1},
        {"{\"format\": \"apsida-tool-model\", \"version\": 2}", "version 2 is not 1", 1},
        {"{\"format\": \"apsida-tool-model\",\n \"version\": 1,\n \"gyro\": {", "not a tool model",
         3},
        {"{\"format\": \"apsida-tool-model\", \"version\": 1,\n \"limits\": {\"min_dwell_s\": 50, "
         "\"max_dwell_s\": 40}}",
         "\"max_dwell_s\" is below \"min_dwell_s\"", 2},
    };
    for (const Case& c : cases) {
        const std::string path = writeTemp("apsida-tool-bad.json", c.text);
        const std::string what = test::inputErrorOf([&] { (void)readToolModel(path); });
        EXPECT_NE(what.find(c.what), std::string::npos) << c.text << "\n -> " << what;
        EXPECT_NE(what.find("apsida-tool-bad.json"), std::string::npos) << what;
        EXPECT_EQ(test::inputErrorLineOf([&] { (void)readToolModel(path); }), c.line) << c.text;
    }
}

}  // namespace
}  // namespace apsida::io
