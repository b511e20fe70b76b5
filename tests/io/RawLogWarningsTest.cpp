// Odd raw logs that are read on (shared/spec/raw-log.md "Bad files"): every file of
// tests/data/rawlog/warn/ is read, keeps the samples warn/EXPECTED.csv says, and carries each
// warning the table lists — its file, line (0: none applies), stable kind code and a fragment of
// its English — whether read streamed or whole. make_bad_files.py makes the files and the table;
// the CLI tests print them from the same table.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "io/RawLogReader.h"
#include "io/Warning.h"

namespace apsida::io {
namespace {

const std::filesystem::path kWarn = std::filesystem::path(APSIDA_TEST_DATA_DIR) / "rawlog/warn";

struct Expected {
    std::string file;
    std::size_t line = 0;
    std::string kind;
    std::string fragment;
    std::size_t samples = 0;
};

void PrintTo(const Expected& e, std::ostream* os) {
    *os << e.file << ":" << e.line << ": " << e.kind;
}

std::vector<Expected> table() {
    std::vector<Expected> rows;
    for (const std::string& line : test::expectedRows(kWarn / "EXPECTED.csv")) {
        // file,line,kind,fragment,samples: the fragment may hold commas, the rest do not.
        const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
        const auto last = line.rfind(',');
        const std::vector<std::string> f{line.substr(0, c1), line.substr(c1 + 1, c2 - c1 - 1),
                                         line.substr(c2 + 1, c3 - c2 - 1),
                                         line.substr(c3 + 1, last - c3 - 1)};
        rows.push_back({f[0], std::stoul(f[1]), f[2], f[3], std::stoul(line.substr(last + 1))});
    }
    return rows;
}

bool hasWarning(const RawLogFile& f, const Expected& e, const std::string& path) {
    for (const Warning& w : f.warnings)
        if (w.file == path && w.line == e.line && warningCode(w.kind) == e.kind &&
            w.text.find(e.fragment) != std::string::npos &&
            w.text == warningEnglish(w.kind, w.values))
            return true;
    return false;
}

TEST(RawLogWarnings, TheTableListsEveryFileAndEveryKindOfTheSpec) {
    std::set<std::string> listed, kinds;
    for (const Expected& e : table()) {
        listed.insert(e.file);
        kinds.insert(e.kind);
    }
    std::set<std::string> present;
    for (const auto& entry : std::filesystem::directory_iterator(kWarn))
        if (entry.path().filename() != "EXPECTED.csv")
            present.insert(entry.path().filename().string());
    EXPECT_EQ(listed, present);
    // raw-log.md "Bad files": each oddity it names is among the cases.
    for (const char* k : {"no-version-section", "no-null", "stop-mismatch", "run-on-split",
                          "time-gap", "time-repeated", "last-row-cut", "number-overflow"})
        EXPECT_EQ(kinds.count(k), 1u) << k;
}

class RawLogWarningFile : public ::testing::TestWithParam<Expected> {};

TEST_P(RawLogWarningFile, ReadWithTheWarning) {
    const Expected& e = GetParam();
    const std::string path = (kWarn / e.file).string();
    const RawLogFile f = readRawLog(path);
    EXPECT_EQ(f.log.samples.size(), e.samples);
    EXPECT_TRUE(hasWarning(f, e, path)) << [&] {
        std::string all;
        for (const Warning& w : f.warnings)
            all += w.file + ":" + std::to_string(w.line) + ": " + std::string(warningCode(w.kind)) +
                   ": " + w.text + "\n";
        return all;
    }();
    // The whole-file parser (the fuzzer's, and the one for encodings that cannot stream) agrees.
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const RawLogFile whole = parseRawLog(bytes.str(), path);
    EXPECT_EQ(whole.log.samples.size(), e.samples);
    EXPECT_TRUE(hasWarning(whole, e, path));
}

std::string nameOf(const ::testing::TestParamInfo<Expected>& info) {
    std::string name = info.param.file + "_" + info.param.kind;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Files, RawLogWarningFile, ::testing::ValuesIn(table()), nameOf);

// The last row cut short loses only that row: the rows before keep their values and lines.
TEST(RawLogWarnings, ACutLastRowKeepsTheRowsBefore) {
    const RawLogFile cut = readRawLog((kWarn / "truncated-mid-row.las").string());
    const RawLogFile good = readRawLog(
        (std::filesystem::path(APSIDA_TEST_DATA_DIR) / "rawlog/good-small.las").string());
    ASSERT_EQ(cut.log.samples.size(), 19u);
    for (std::size_t i = 0; i < 19; ++i) {
        EXPECT_EQ(cut.log.samples.gyroRate[i], good.log.samples.gyroRate[i]);
        EXPECT_EQ(cut.lineOf(i), good.lineOf(i));
    }
}

// Every kind has its own stable code and an English without a placeholder left.
TEST(Warning, EveryKindHasACodeAndItsEnglish) {
    std::set<std::string> codes;
    for (WarningKind kind : allWarningKinds()) {
        const std::string code(warningCode(kind));
        EXPECT_NE(code, "unknown");
        EXPECT_TRUE(codes.insert(code).second) << code;
        const std::vector<std::string> values{"a", "b", "c"};
        const std::string text = warningEnglish(kind, values);
        EXPECT_FALSE(text.empty()) << code;
        EXPECT_EQ(text.find('{'), std::string::npos) << code;
    }
}

TEST(Warning, TheCliLine) {
    const Warning w = Warning::make("a/b.las", 57, WarningKind::TimeRepeated, {"0.18", "56"}, 0.18);
    EXPECT_EQ(warningLine(w, w.text),
              "a/b.las:57: warning: TIME 0.18 s repeats the previous row (line 56); this row is "
              "dropped");
    const Warning none = Warning::make("a/b.las", 0, WarningKind::NoVersionSection);
    EXPECT_EQ(warningLine(none, none.text),
              "a/b.las: warning: no ~VERSION (~V) section; read as LAS 2.0");
    EXPECT_EQ(warningNumber(1.0200000000000002), "1.02");
}

}  // namespace
}  // namespace apsida::io
