// apsida-cli process --report: the well passport as PDF without a display (DISPLAY unset, the
// offscreen platform). Rendered to text and images with poppler: every section is there, the
// inclinometry table's numbers equal trajectory.csv to the printed precision (2 decimals), the
// Russian passport's text is Cyrillic, the fonts are embedded.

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

Report makeReport(const std::string& lang) {
    if (!have("pdftotext") || !have("pdffonts"))
        return {};
    ::unsetenv("DISPLAY");
    ::unsetenv("QT_QPA_PLATFORM");
    const fs::path dir = fs::temp_directory_path() / ("apsida-report-" + lang);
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

TEST(Report, RussianPassportIsCyrillicWithEmbeddedFonts) {
    if (!have("pdftotext") || !have("pdffonts"))
        GTEST_SKIP() << "poppler-utils not installed";
    const Report rep = makeReport("ru");
    for (const char* s :
         {"Паспорт скважины", "Инклинометрия", "Зенитный угол", "Интенсивность", "Удлинение",
          "Сближение меридианов", "Контроль качества по точкам", "Параметры обработки"})
        EXPECT_NE(rep.text.find(s), std::string::npos) << s;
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
