// The summary `apsida-cli process` prints on standard output (issue 14): in English by default and
// with `--lang en` exactly as it was before it could be worded in Russian (scripts read it): the
// lines of the bundled samples are pinned in tests/data/cli/process-summary-*.en.txt, taken from
// the summary as it stood (the log's path written LOG, the output folder OUT); the one line added
// since, the count inside the expected band of the in-run / out-run comparison, is the only
// difference allowed. With `--lang ru` the summary is Russian: no Latin word outside the allow-list
// (tests/support/LatinWords.h) and the run's own names (the log's header values, the paths).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "CliRunner.h"
#include "support/LatinWords.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kSamples = std::string(APSIDA_RESOURCES_DIR) + "/samples/";
const std::string kGolden = std::string(APSIDA_TEST_DATA_DIR) + "/cli/";

fs::path freshDir(const std::string& tag) {
    const fs::path dir =
        fs::temp_directory_path() / ("apsida-summary-" + tag + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
}

struct Summary {
    std::string out, err;
    std::string log, dir;
};

Summary summary(const std::string& sample, const std::vector<std::string>& more,
                const std::string& tag) {
    const fs::path dir = freshDir(tag);
    std::vector<std::string> args = {"process", kSamples + sample, "--out", dir.string()};
    args.insert(args.end(), more.begin(), more.end());
    const CliRun r = runCli(args, 120);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    Summary s{r.out, r.err, kSamples + sample, dir.string()};
    fs::remove_all(dir);
    return s;
}

/// The summary with the log's path as LOG and the output folder as OUT.
std::string normalised(const Summary& s) {
    std::string t = s.out;
    replaceAll(t, s.dir, "OUT");
    replaceAll(t, s.log, "LOG");
    return t;
}

/// The lines of the expected band, added after the golden files were taken.
std::string withoutExpectedBand(const std::string& text) {
    std::string out;
    for (const std::string& line : splitLines(text))
        if (line.find("within the expected +-2 sigma") == std::string::npos)
            out += line + '\n';
    return out;
}

TEST(ProcessSummary, EnglishLinesAreThoseOfBefore) {
    for (const char* sample : {"sample-stations", "sample-inout"}) {
        const std::string golden = readText(kGolden + "process-summary-" + sample + ".en.txt");
        ASSERT_FALSE(golden.empty()) << sample;
        const Summary plain = summary(std::string(sample) + ".las", {}, "plain");
        const Summary en = summary(std::string(sample) + ".las", {"--lang", "en"}, "en");
        EXPECT_EQ(withoutExpectedBand(normalised(plain)), golden) << sample;
        // --lang en: the same bytes as no --lang.
        EXPECT_EQ(normalised(en), normalised(plain)) << sample;
    }
}

TEST(ProcessSummary, InRunOutRunCountsTheExpectedBand) {
    const Summary s = summary("sample-inout.las", {}, "band");
    std::size_t acceptance = 0, band = 0;
    for (const std::string& line : splitLines(s.out)) {
        acceptance += line.rfind("in-run / out-run: ", 0) == 0 &&
                      line.find("within the acceptance") != std::string::npos;
        if (line.find("within the expected +-2 sigma of both runs") != std::string::npos) {
            ++band;
            // "in-run / out-run: N of M depths within …", N ≤ M, M > 0.
            unsigned n = 0, m = 0;
            ASSERT_EQ(std::sscanf(line.c_str(), "in-run / out-run: %u of %u depths", &n, &m), 2)
                << line;
            EXPECT_GT(m, 50U) << line;
            EXPECT_LE(n, m) << line;
        }
    }
    EXPECT_EQ(acceptance, 1U) << s.out;
    EXPECT_EQ(band, 1U) << s.out;
}

TEST(ProcessSummary, InRunOutRunCsvHasTheExpectedBandAfterItsColumns) {
    const fs::path dir = freshDir("csv");
    const CliRun r = runCli({"process", kSamples + "sample-inout.las", "--out", dir.string()}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string text = readText((dir / "inrun-outrun.csv").string());
    const std::vector<std::string> header = splitFields(splitLines(text).front());
    const std::vector<std::string> expected = {"md_m",
                                               "kind",
                                               "inclination_in_deg",
                                               "inclination_out_deg",
                                               "azimuth_in_deg",
                                               "azimuth_out_deg",
                                               "inclination_difference_deg",
                                               "azimuth_difference_deg",
                                               "azimuth_tolerance_deg",
                                               "accepted",
                                               "sigma_daz_deg",
                                               "sigma_dinc_deg",
                                               "within_expected"};
    EXPECT_EQ(header, expected);
    const auto rows = readCsvRows(text);
    ASSERT_GT(rows.size(), 60U);
    std::size_t inside = 0;
    for (const auto& row : rows) {
        const double daz = std::stod(row.at("azimuth_difference_deg"));
        const double dinc = std::stod(row.at("inclination_difference_deg"));
        const double saz = std::stod(row.at("sigma_daz_deg"));
        const double sinc = std::stod(row.at("sigma_dinc_deg"));
        EXPECT_GT(saz, 0.0);
        EXPECT_GT(sinc, 0.0);
        // 4 decimals: the rule read back, away from the edge.
        const double z = std::max(std::abs(daz) / saz, std::abs(dinc) / sinc);
        if (std::abs(z - 2.0) > 0.01) {
            EXPECT_EQ(row.at("within_expected"), z <= 2.0 ? "yes" : "no") << row.at("md_m");
        }
        inside += row.at("within_expected") == "yes" ? 1 : 0;
    }
    EXPECT_GT(inside, rows.size() / 2);
    fs::remove_all(dir);
}

/// The log's ~W and ~P values and its file name, as LanguageTest takes them.
std::set<std::string> ownWords(const std::string& log, const std::string& dir) {
    std::string values = log + ' ' + dir;
    bool inItems = false;
    for (const std::string& line : splitLines(readText(log))) {
        if (line.rfind("~", 0) == 0) {
            inItems = line.rfind("~W", 0) == 0 || line.rfind("~P", 0) == 0;
            continue;
        }
        if (line.rfind("~A", 0) == 0)
            break;
        const std::size_t dot = line.find('.'), colon = line.rfind(':');
        if (!inItems || dot == std::string::npos || colon == std::string::npos || colon < dot)
            continue;
        const std::size_t space = line.find(' ', dot);
        if (space != std::string::npos && space < colon)
            values += ' ' + line.substr(space, colon - space);
    }
    return apsida::test::latinWordsOf(values);
}

TEST(ProcessSummary, RussianHasNoLatinWords) {
    for (const char* sample : {"sample-stations", "sample-inout"}) {
        const Summary s = summary(std::string(sample) + ".las", {"--lang", "ru"}, "ru");
        ASSERT_FALSE(s.out.empty());
        // The paths the summary names (the log, the files written) are the run's own words.
        std::set<std::string> own = ownWords(s.log, s.dir);
        // … and the map grid's registered name ("сетка NAME: устье …").
        for (const std::string& line : splitLines(s.out)) {
            if (line.rfind("записан ", 0) == 0)
                for (const std::string& w : apsida::test::latinWordsOf(line.substr(15)))
                    own.insert(w);
            const std::string grid = "сетка ";
            if (line.rfind(grid, 0) == 0)
                for (const std::string& w :
                     apsida::test::latinWordsOf(line.substr(grid.size(), line.find(':'))))
                    own.insert(w);
        }
        const std::set<std::string> latin = apsida::test::latinWordsOutside(s.out, own);
        std::string list;
        for (const std::string& w : latin)
            list += w + ' ';
        EXPECT_TRUE(latin.empty()) << sample << ": " << list << "\n" << s.out;
        // Russian indeed: the English words are gone.
        EXPECT_EQ(s.out.find("stations:"), std::string::npos) << s.out;
        EXPECT_NE(s.out.find("станции:"), std::string::npos) << s.out;
    }
    const Summary inout = summary("sample-inout.las", {"--lang", "ru"}, "ru-band");
    EXPECT_NE(inout.out.find("в пределах ожидаемых ±2σ"), std::string::npos) << inout.out;
}

}  // namespace
}  // namespace apsida::cli::test
