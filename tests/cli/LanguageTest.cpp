// One language (issue 14): the Russian passport's text (pdftotext) holds no Latin word outside the
// allow-list (tests/support/LatinWords.h) and the run's own names (the log's header values and
// file name, the grid's registered name); its QC section lists the reader's warnings in the
// passport's language; it names the log by its file name and SHA-256, never by a path; the CLI's
// warnings keep "warning:" and the kind code in every language.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "CliRunner.h"
#include "support/LatinWords.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las";
const std::string kInOut = std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-inout.las";
const std::string kRepeated = std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn/time-repeated.las";

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

/// The values of the log's ~W and ~P items ("MNEM.UNIT VALUE : DESCRIPTION") and its file name:
/// the run's own words, which the passport prints as they are.
std::set<std::string> ownWords(const std::string& log) {
    std::string values = fs::path(log).filename().string();
    bool inItems = false;
    for (const std::string& line : splitLines(readText(log))) {
        if (line.rfind("~", 0) == 0) {
            inItems = line.rfind("~W", 0) == 0 || line.rfind("~P", 0) == 0;
            continue;
        }
        const std::size_t dot = line.find('.'), colon = line.rfind(':');
        if (!inItems || dot == std::string::npos || colon == std::string::npos || colon < dot)
            continue;
        const std::size_t space = line.find(' ', dot);
        if (space != std::string::npos && space < colon) {
            values += ' ';
            values.append(line, space, colon - space);
        }
    }
    return apsida::test::latinWordsOf(values);
}

struct Passport {
    std::string text, out, err;
    std::set<std::string> own;
};

Passport passport(const std::string& log, const std::string& lang, const std::string& tag) {
    const fs::path dir =
        fs::temp_directory_path() / ("apsida-lang-" + tag + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string pdf = (dir / "passport.pdf").string();
    const CliRun r =
        runCli({"process", log, "--out", dir.string(), "--report", pdf, "--lang", lang});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const std::string txt = (dir / "passport.txt").string();
    EXPECT_EQ(std::system(("pdftotext -layout '" + pdf + "' '" + txt + "'").c_str()), 0);
    Passport p{readText(txt), r.out, r.err, ownWords(log)};
    // The grid's registered name, as the summary states it ("grid NAME: wellhead ...", in
    // Russian "сетка NAME: устье ...").
    for (const std::string& line : splitLines(r.out))
        for (const std::string prefix : {"grid ", "сетка "})
            if (line.rfind(prefix, 0) == 0)
                for (const std::string& w :
                     apsida::test::latinWordsOf(line.substr(prefix.size(), line.find(':'))))
                    p.own.insert(w);
    return p;
}

void expectNoLatinWords(const Passport& p) {
    const std::set<std::string> latin = apsida::test::latinWordsOutside(p.text, p.own);
    std::string list;
    for (const std::string& w : latin)
        list += w + " ";
    EXPECT_TRUE(latin.empty()) << "Latin words in the Russian passport: " << list;
}

TEST(Language, TheRussianPassportHasNoLatinWordOutsideTheAllowList) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Passport sample = passport(kSample, "ru", "sample");
    ASSERT_NE(sample.text.find("Паспорт скважины"), std::string::npos);
    expectNoLatinWords(sample);
    const Passport odd = passport(kRepeated, "ru", "odd");
    expectNoLatinWords(odd);
    // The in-run / out-run sample: the comparison with its expected band, in Russian too.
    const Passport inout = passport(kInOut, "ru", "inout");
    EXPECT_NE(inout.text.find("ожидаемое σ ΔАз"), std::string::npos) << inout.text;
    EXPECT_NE(inout.text.find("в пределах ±2σ"), std::string::npos);
    expectNoLatinWords(inout);
}

// The check can fail: the English passport of the same run is full of Latin words.
TEST(Language, TheEnglishPassportFailsTheSameCheck) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Passport en = passport(kSample, "en", "sample-en");
    EXPECT_GT(apsida::test::latinWordsOutside(en.text, en.own).size(), 20U);
}

TEST(Language, ThePassportListsTheWarningsInItsLanguage) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Passport ru = passport(kRepeated, "ru", "warn-ru");
    EXPECT_NE(ru.text.find("Предупреждения при чтении и обработке"), std::string::npos);
    EXPECT_NE(ru.text.find("повторяет предыдущую строку (строка 56)"), std::string::npos)
        << ru.text;
    EXPECT_NE(ru.text.find("строка 57"), std::string::npos);
    const Passport en = passport(kRepeated, "en", "warn-en");
    EXPECT_NE(en.text.find("TIME 0.18 s repeats the previous row (line 56)"), std::string::npos);
    // A clean log: the section says none.
    const Passport clean = passport(kSample, "en", "warn-clean");
    const std::size_t at = clean.text.find("Warnings of the reading and the processing");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NE(clean.text.find("none", at), std::string::npos);
}

TEST(Language, ThePassportNamesTheLogByItsFileAndChecksumNeverItsPath) {
    if (!have("pdftotext") || !have("sha256sum"))
        GTEST_SKIP() << "poppler-utils or coreutils not installed";
    const Passport en = passport(kSample, "en", "sum");
    const std::string folder = fs::path(kSample).parent_path().string();
    // pdftotext may break a long line; a path's folder never shows, whole or in part.
    EXPECT_EQ(en.text.find(folder), std::string::npos);
    EXPECT_EQ(en.text.find("/samples/"), std::string::npos);
    EXPECT_NE(en.text.find("sample-stations.las"), std::string::npos);
    const fs::path sum = fs::temp_directory_path() / ("apsida-sum-" + std::to_string(::getpid()));
    ASSERT_EQ(std::system(("sha256sum '" + kSample + "' > '" + sum.string() + "'").c_str()), 0);
    const std::string digest = readText(sum.string()).substr(0, 64);
    EXPECT_NE(en.text.find(digest), std::string::npos) << digest;
    EXPECT_NE(en.text.find("SHA-256"), std::string::npos);
}

/// `text` with every run of white space (a line break of pdftotext -layout, a table's padding)
/// as one space.
std::string collapsed(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f';
        if (space && (out.empty() || out.back() == ' '))
            continue;
        out += space ? ' ' : c;
    }
    return out;
}

// Where the trajectory starts is worded once (text::Wording::tieSource): the CLI's summary line
// "trajectory: N points; <sentence>" and the passport's "Trajectory start" row say the same, in
// English and Russian, with and without a tie-on (the passport said "the path above the first
// point is taken as vertical from the wellhead" where the CLI said "from MD 0 to the first
// station").
TEST(Language, TheSummaryAndThePassportWordTheTieOnAlike) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    struct Case {
        std::string lang, tag;
        std::vector<std::string> extra;
    };
    for (const Case& c : {Case{"en", "tie-en", {}}, Case{"ru", "tie-ru", {}},
                          Case{"ru", "tie-user", {"--tie-on", "0,0,0,0"}}}) {
        SCOPED_TRACE(c.tag);
        const fs::path dir =
            fs::temp_directory_path() / ("apsida-lang-" + c.tag + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        const std::string pdf = (dir / "passport.pdf").string();
        std::vector<std::string> args{"process",  kSample, "--out",  dir.string(),
                                      "--report", pdf,     "--lang", c.lang};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        const CliRun r = runCli(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::string sentence;
        for (const std::string& line : splitLines(r.out))
            if (line.rfind("trajectory: ", 0) == 0 || line.rfind("траектория: ", 0) == 0)
                sentence = line.substr(line.find("; ") + 2);
        ASSERT_FALSE(sentence.empty()) << r.out;
        EXPECT_NE(sentence.find(c.lang == "en" ? "tie-on" : "привяз"), std::string::npos)
            << sentence;
        const std::string txt = (dir / "passport.txt").string();
        ASSERT_EQ(std::system(("pdftotext -layout '" + pdf + "' '" + txt + "'").c_str()), 0);
        EXPECT_NE(collapsed(readText(txt)).find(sentence), std::string::npos)
            << "the summary's \"" << sentence << "\" is not in the passport";
    }
}

TEST(Language, TheWarningTokenAndKindStayInRussian) {
    const fs::path out =
        fs::temp_directory_path() / ("apsida-lang-cli-" + std::to_string(::getpid()));
    fs::remove_all(out);
    const CliRun r = runCli({"process", kRepeated, "--out", out.string(), "--lang", "ru"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string prefix = kRepeated + ":57: warning: time-repeated: TIME 0.18 ";
    ASSERT_EQ(r.err.rfind(prefix, 0), 0U) << r.err;
    EXPECT_NE(r.err.find("повторяет предыдущую строку"), std::string::npos) << r.err;
    const CliRun e = runCli({"process", kRepeated, "--out", out.string()});
    EXPECT_EQ(e.err, kRepeated +
                         ":57: warning: time-repeated: TIME 0.18 s repeats the previous row (line "
                         "56); this row is dropped\n");
}

}  // namespace
}  // namespace apsida::cli::test
