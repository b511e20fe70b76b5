// apsida-cli process --report: the well passport as PDF without a display (DISPLAY unset, the
// offscreen platform). Rendered to text and images with poppler: every section is there, the
// inclinometry table's numbers equal trajectory.csv to the printed precision (2 decimals), the
// Russian passport's text is Cyrillic, the fonts are embedded; the accuracy statement's numbers are
// trajectory.csv's ellipse columns of the same run (the apsida-1ax model).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las";

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

std::string run(const std::string& command) {
    // One output file per process and call: the tests run in parallel (ctest -j).
    static int calls = 0;
    const fs::path out =
        fs::temp_directory_path() / ("apsida-report-tool-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(++calls) + ".txt");
    const int rc = std::system((command + " > '" + out.string() + "' 2>&1").c_str());
    EXPECT_EQ(rc, 0) << command;
    return readText(out.string());
}

std::string fixed2(const std::string& csvValue) {
    char buf[64];
    double v = std::stod(csvValue);
    std::snprintf(buf, sizeof buf, "%.2f", v);
    std::string s(buf);
    return s == "-0.00" ? "0.00" : s;
}

struct Report {
    fs::path dir;
    std::string text;
};

/// The passport of the sample in `lang`, in a folder of its own per `tag` (tests run in parallel).
Report makeReport(const std::string& lang, const std::string& tag = "") {
    if (!have("pdftotext") || !have("pdffonts"))
        return {};
    ::unsetenv("DISPLAY");
    ::unsetenv("QT_QPA_PLATFORM");
    const fs::path dir = fs::temp_directory_path() / ("apsida-report-" + lang + tag);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string pdf = (dir / "passport.pdf").string();
    const CliRun r = runCli({"process", kSample, "--out", dir.string(), "--report", pdf, "--lang",
                             lang, "--grid", "gk-sk42"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "") << "one line at most, and none on success";
    return {dir, run("pdftotext -layout '" + pdf + "' -")};
}

TEST(Report, EnglishPassportHasEverySectionAndTheTrajectoryNumbers) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Report rep = makeReport("en");
    for (const char* section :
         {"Well passport", "Well data", "Inclinometry", "Station QC", "Plots", "Plan view",
          "Vertical section", "Azimuth error against depth", "Processing settings", "Software",
          "Meridian convergence", "Gauss-Kruger zone 13"})
        EXPECT_NE(rep.text.find(section), std::string::npos) << section;
    const auto rows = readCsvRows(readText((rep.dir / "trajectory.csv").string()));
    ASSERT_EQ(rows.size(), 14U);
    const auto lines = splitLines(rep.text);
    for (const auto& row : rows) {
        // The row of the passport that starts with this MD holds the same numbers.
        const std::string md = fixed2(row.at("md_m"));
        bool found = false;
        for (const std::string& line : lines) {
            const auto first = line.find_first_not_of(' ');
            if (first == std::string::npos || line.compare(first, md.size(), md) != 0)
                continue;
            found = true;
            // The numbers of the line, each compared with the CSV's to the passport's 2 decimals
            // (the CSV carries 4: rounding its rounded value again could differ by one unit).
            std::vector<double> values;
            std::stringstream tokens(line);
            std::string token;
            while (tokens >> token) {
                try {
                    values.push_back(std::stod(token));
                } catch (...) {
                }
            }
            for (const char* column : {"inclination_deg", "azimuth_deg", "tvd_m", "north_m",
                                       "east_m", "dls_deg_per_10m", "grid_azimuth_deg"}) {
                const double expected = std::stod(row.at(column));
                EXPECT_TRUE(
                    std::any_of(values.begin(), values.end(),
                                [&](double v) { return std::abs(v - expected) <= 0.00501 + 5e-5; }))
                    << column << " of MD " << md << " in: " << line;
            }
            break;
        }
        EXPECT_TRUE(found) << "no passport row for MD " << md;
    }
}

/// Runs of white space (line breaks of a wrapped paragraph included) as one space.
std::string squeezed(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool space = c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f';
        if (!space)
            out += c;
        else if (!out.empty() && out.back() != ' ')
            out += ' ';
    }
    return out;
}

/// The number that follows `prefix` in `text` (NaN when the prefix is not there).
double numberAfter(const std::string& text, const std::string& prefix) {
    const auto at = text.find(prefix);
    if (at == std::string::npos)
        return std::nan("");
    return std::stod(text.substr(at + prefix.size()));
}

TEST(Report, AccuracyStatementHasTheTrajectoryCsvEllipses) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Report rep = makeReport("en", "-accuracy");
    const auto title = rep.text.find("Accuracy statement");
    ASSERT_NE(title, std::string::npos) << rep.text;
    const std::string section = rep.text.substr(title);
    const std::string flat = squeezed(section);
    for (const char* s :
         {"Model: apsida-1ax", "95 % in 2D", "k = 2.45", "1.96 σ",
          "Relative to the first survey point (MD 50.00 m)", "Semi-minor, m", "Major-axis azimuth",
          "High side", "Lateral", "TVD ± 95 %",
          // what the statement leaves out: the path between the survey points
          "between them the path is taken as minimum curvature", "is not included."})
        EXPECT_NE(flat.find(s), std::string::npos) << s;
    // The tool model is named apart from the error model (issue 13).
    EXPECT_NE(squeezed(rep.text).find("datasheet-1ax"), std::string::npos) << "tool model's name";
    EXPECT_NE(rep.text.find("95 % ellipses (apsida-1ax)"), std::string::npos) << "plan caption";

    const auto rows = readCsvRows(readText((rep.dir / "trajectory.csv").string()));
    ASSERT_FALSE(rows.empty());
    const auto& deepest = rows.back();
    const std::string md = fixed2(deepest.at("md_m"));
    const double major = std::stod(deepest.at("ellipse95_major_m"));
    const double minor = std::stod(deepest.at("ellipse95_minor_m"));
    const double sigmaTvd = std::stod(deepest.at("sigma_tvd_m"));
    ASSERT_GT(major, 0.01) << "a real ellipse at the bottom";
    // The bottom-hole sentence, to the passport's 2 decimals (the CSV carries 4).
    const std::string sentence =
        "At MD " + md + " m the bottom-hole position lies within an ellipse of ";
    const auto at = flat.find(sentence);
    ASSERT_NE(at, std::string::npos) << flat;
    const std::string bottom = flat.substr(at);
    EXPECT_NEAR(numberAfter(bottom, sentence), major, 0.00501 + 5e-5);
    EXPECT_NEAR(numberAfter(bottom, " m × "), minor, 0.00501 + 5e-5);
    EXPECT_NEAR(numberAfter(bottom, "; TVD ± "), 1.959964 * sigmaTvd, 0.00501 + 1e-4);

    // Every station is a row of the table (the sample has no continuous points), the deepest one
    // with the same semi-axes and azimuth as the CSV.
    int tableRows = 0;
    bool deepestFound = false;
    for (const std::string& line : splitLines(section)) {
        std::stringstream tokens(line);
        std::string first, source;
        tokens >> first >> source;
        if (source != "station")
            continue;
        ++tableRows;
        if (first != md)
            continue;
        deepestFound = true;
        std::vector<double> values;
        for (std::string t; tokens >> t;)
            values.push_back(std::stod(t));
        ASSERT_GE(values.size(), 7U) << line;
        EXPECT_NEAR(values[0], major, 0.00501 + 5e-5) << line;
        EXPECT_NEAR(values[1], minor, 0.00501 + 5e-5) << line;
        EXPECT_NEAR(values[2], std::stod(deepest.at("ellipse95_major_azimuth_deg")), 0.0501)
            << line;
        EXPECT_NEAR(values[5], sigmaTvd, 0.00501 + 5e-5) << line;
    }
    EXPECT_EQ(tableRows, static_cast<int>(rows.size()));
    EXPECT_TRUE(deepestFound) << "no table row at MD " << md;
}

TEST(Report, RussianPassportIsCyrillicWithEmbeddedFonts) {
    if (!have("pdftotext") || !have("pdffonts"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Report rep = makeReport("ru");
    for (const char* s :
         {"Паспорт скважины", "Инклинометрия", "Зенитный угол", "Интенсивность", "Удлинение",
          "Сближение меридианов", "Контроль качества по точкам", "Параметры обработки",
          "Оценка точности", "Эллипсы погрешностей 95 % (apsida-1ax)", "положение забоя"})
        EXPECT_NE(rep.text.find(s), std::string::npos) << s;
    EXPECT_NE(squeezed(rep.text).find("в указанную точность не входит"), std::string::npos)
        << "the path between the survey points left out";
    const std::string fonts = run("pdffonts '" + (rep.dir / "passport.pdf").string() + "'");
    const auto lines = splitLines(fonts);
    ASSERT_GT(lines.size(), 2U) << fonts;
    for (std::size_t i = 2; i < lines.size(); ++i) {
        if (lines[i].empty())
            continue;
        EXPECT_NE(lines[i].find(" yes "), std::string::npos) << "not embedded: " << lines[i];
    }
    if (have("pdftoppm")) {
        run("pdftoppm -r 40 -png -f 1 -l 1 '" + (rep.dir / "passport.pdf").string() + "' '" +
            (rep.dir / "page").string() + "'");
        EXPECT_TRUE(fs::exists(rep.dir / "page-1.png") || fs::exists(rep.dir / "page-01.png"));
    }
}

TEST(Report, UnwritableReportWritesNothing) {
    const fs::path dir = fs::temp_directory_path() / "apsida-report-bad";
    fs::remove_all(dir);
    ::unsetenv("DISPLAY");
    const CliRun r = runCli(
        {"process", kSample, "--out", dir.string(), "--report", "/nonexistent-folder/x.pdf"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "stations.csv"));
}

}  // namespace
}  // namespace apsida::cli::test
