// The passport's layout (issue 14, item 3), read back from the PDF with poppler: every plot has
// both axis titles with their units and round-number ticks (at least three per axis, one constant
// step of 1, 2 or 5 × 10^k, the σ axis with decimals), the plan a north arrow and a scale bar, the
// section names its azimuth, the rose states its convention as the GUI's does; no section heading
// stands alone at a page's foot.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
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

std::string tool(const std::string& command, const std::string& tag) {
    const fs::path out = fs::temp_directory_path() /
                         ("apsida-layout-" + tag + "-" + std::to_string(::getpid()) + ".txt");
    EXPECT_EQ(std::system((command + " > '" + out.string() + "' 2>/dev/null").c_str()), 0)
        << command;
    return readText(out.string());
}

/// The passport of `log` in `lang`; its path.
std::string passport(const std::string& log, const std::string& lang, const std::string& tag) {
    const fs::path dir = fs::temp_directory_path() /
                         ("apsida-layout-" + tag + "-" + lang + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string pdf = (dir / "passport.pdf").string();
    const CliRun r =
        runCli({"process", log, "--out", dir.string(), "--report", pdf, "--lang", lang});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return pdf;
}

int pages(const std::string& pdf) {
    const std::string info = tool("pdfinfo '" + pdf + "'", "info");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(info, m, std::regex("Pages:\\s+([0-9]+)")));
    return m.empty() ? 0 : std::stoi(m[1]);
}

struct Word {
    double x0, y0, x1, y1;
    std::string text;
};

std::vector<Word> words(const std::string& pdf, int page, double* width, double* height) {
    const std::string xml = tool("pdftotext -bbox -f " + std::to_string(page) + " -l " +
                                     std::to_string(page) + " '" + pdf + "' -",
                                 "bbox");
    std::smatch pm;
    if (std::regex_search(xml, pm, std::regex("<page width=\"([0-9.]+)\" height=\"([0-9.]+)\""))) {
        *width = std::stod(pm[1]);
        *height = std::stod(pm[2]);
    }
    std::vector<Word> out;
    const std::regex w(
        "<word xMin=\"([0-9.]+)\" yMin=\"([0-9.]+)\" xMax=\"([0-9.]+)\" "
        "yMax=\"([0-9.]+)\">([^<]*)</word>");
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), w); it != std::sregex_iterator();
         ++it)
        out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]),
                       std::stod((*it)[4]), (*it)[5]});
    return out;
}

bool isNumber(const std::string& s) {
    return std::regex_match(s, std::regex("-?[0-9]+(\\.[0-9]+)?"));
}

/// The ticks of one axis: numbers sharing a line (x: the same top) or a right edge (y), at least
/// three; the largest such group in the plot's quarter.
std::vector<Word> axisTicks(const std::vector<Word>& all, bool xAxis) {
    std::vector<Word> best;
    for (const Word& a : all) {
        std::vector<Word> group;
        for (const Word& b : all)
            if (std::abs(xAxis ? a.y0 - b.y0 : a.x1 - b.x1) < 1.5)
                group.push_back(b);
        if (group.size() > best.size())
            best = group;
    }
    std::sort(best.begin(), best.end(),
              [xAxis](const Word& a, const Word& b) { return xAxis ? a.x0 < b.x0 : a.y0 < b.y0; });
    return best;
}

/// At least three ticks, one step between each, the step 1, 2 or 5 × 10^k; their decimals.
void expectRoundTicks(const std::vector<Word>& ticks, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_GE(ticks.size(), 3U);
    std::vector<double> v(ticks.size());
    std::transform(ticks.begin(), ticks.end(), v.begin(),
                   [](const Word& t) { return std::stod(t.text); });
    const double step = std::abs(v.at(1) - v.at(0));
    ASSERT_GT(step, 0.0);
    for (std::size_t i = 1; i < v.size(); ++i)
        EXPECT_NEAR(std::abs(v[i] - v[i - 1]), step, 1e-9 * std::max(1.0, step)) << ticks[i].text;
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                std::abs(mantissa - 5) < 1e-6)
        << step;
}

std::string joined(const std::vector<Word>& ws) {
    std::string s;
    for (const Word& w : ws)
        s += w.text + " ";
    return s;
}

void expectPlots(const std::string& lang, const std::vector<std::vector<std::string>>& titles) {
    const std::string pdf = passport(kSample, lang, "plots");
    const int last = pages(pdf);
    double width = 0, height = 0;
    const std::vector<Word> all = words(pdf, last, &width, &height);
    ASSERT_GT(width, 0.0);
    // The plots' quarters: plan, section, azimuth σ (the rose has no axes).
    const std::pair<bool, bool> quarters[3] = {{false, false}, {true, false}, {false, true}};
    for (int q = 0; q < 3; ++q) {
        SCOPED_TRACE("plot " + std::to_string(q) + " (" + lang + ")");
        std::vector<Word> mine, numbers;
        for (const Word& w : all) {
            const bool right = w.x0 > width / 2, lower = w.y0 > height / 2;
            if (right != quarters[q].first || lower != quarters[q].second)
                continue;
            mine.push_back(w);
            if (isNumber(w.text))
                numbers.push_back(w);
        }
        const std::string text = joined(mine);
        for (const std::string& t : titles[static_cast<std::size_t>(q)])
            EXPECT_NE(text.find(t), std::string::npos) << t << " in: " << text;
        const std::vector<Word> x = axisTicks(numbers, true), y = axisTicks(numbers, false);
        expectRoundTicks(x, "x ticks: " + joined(x));
        expectRoundTicks(y, "y ticks: " + joined(y));
        if (q == 2) {  // σ of azimuth: below a degree, with decimals, not "0 … 1"
            for (const Word& t : y)
                EXPECT_NE(t.text.find('.'), std::string::npos) << joined(y);
        }
    }
}

TEST(PassportLayout, EveryPlotHasTitledAxesAndRoundTicks) {
    if (!have("pdftotext") || !have("pdfinfo"))
        GTEST_SKIP() << "poppler-utils not installed";
    expectPlots("en", {{"East, m", "North, m", "N", "500 m"},
                       {"Vertical section along azimuth", "(of the displacement at TD)",
                        "Displacement along", "TVD, m"},
                       {"MD, m", "σ azimuth, °"}});
    expectPlots("ru", {{"Восток, м", "Север, м", "С", "500 м"},
                       {"Вертикальный профиль по азимуту", "Смещение по азимуту",
                        "Вертикальная глубина, м"},
                       {"Глубина по стволу, м", "σ азимута, °"}});
}

TEST(PassportLayout, TheRoseIsHighSideUpAsTheGuisForAnInclinedRun) {
    if (!have("pdftotext") || !have("pdfinfo"))
        GTEST_SKIP() << "poppler-utils not installed";
    const std::string pdf = passport(kSample, "en", "rose");
    const std::string text =
        tool("pdftotext -raw -f " + std::to_string(pages(pdf)) + " '" + pdf + "' -", "rose");
    EXPECT_NE(text.find("Gravity toolface: high side up"), std::string::npos) << text;
    EXPECT_NE(text.find("HS"), std::string::npos);
    EXPECT_NE(text.find("90 R"), std::string::npos);
}

TEST(PassportLayout, NoHeadingStandsAloneAtAPageFoot) {
    if (!have("pdftotext") || !have("pdfinfo"))
        GTEST_SKIP() << "poppler-utils not installed";
    const std::map<std::string, std::vector<std::string>> headings = {
        {"en",
         {"Well data", "Inclinometry", "Accuracy statement", "Station QC",
          "Warnings of the reading and the processing", "In-run / out-run", "Whipstock orientation",
          "Processing settings"}},
        {"ru",
         {"Данные скважины", "Инклинометрия", "Оценка точности", "Контроль качества по точкам",
          "Предупреждения при чтении и обработке", "Параметры обработки"}}};
    std::vector<std::string> logs = {kSample};
    for (const auto& e : fs::directory_iterator(std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn"))
        if (e.path().extension() == ".las")
            logs.push_back(e.path().string());
    std::size_t pagesChecked = 0;
    for (const std::string& log : logs) {
        for (const auto& [lang, names] : headings) {
            const std::string pdf = passport(log, lang, "orphan");
            const int n = pages(pdf);
            for (int page = 1; page < n; ++page) {
                const std::string text =
                    tool("pdftotext -layout -f " + std::to_string(page) + " -l " +
                             std::to_string(page) + " '" + pdf + "' -",
                         "page");
                std::vector<std::string> lines;
                for (const std::string& l : splitLines(text))
                    if (l.find_first_not_of(" \f") != std::string::npos)
                        lines.push_back(l.substr(l.find_first_not_of(" \f")));
                ASSERT_GE(lines.size(), 2U);
                // The last line is the page number; the one before it ends the page's content.
                const std::string& foot = lines[lines.size() - 2];
                for (const std::string& h : names)
                    EXPECT_NE(foot.rfind(h, 0), 0U)
                        << fs::path(log).filename() << " (" << lang << ") page " << page
                        << " ends with the heading " << h;
                ++pagesChecked;
            }
        }
    }
    EXPECT_GT(pagesChecked, 20U);
}

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// A table that breaks over a page starts the next page with its real column header, or with none:
// the processing parameters (a key/value table) once repeated their first row, "Rate estimator /
// least squares (LSQ)", at the top of the next page, the bundled sample's Russian passport among
// them. Every row of the parameters appears exactly once, and the check runs on passports whose
// parameters do break over a page (at least one of them), so that it can fail.
TEST(PassportLayout, ABrokenTableRepeatsItsColumnHeaderAndNeverADataRow) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    const std::map<std::string, std::vector<std::string>> rows = {
        {"en",
         {"Rate estimator", "Azimuth formula", "Continuous output step", "Trajectory start",
          "Dogleg severity per", "Tool model (1σ)", "Processed on"}},
        {"ru",
         {"Оценка составляющих скорости", "Формула азимута", "Шаг точек непрерывной съёмки",
          "Начало траектории", "Интенсивность искривления на", "Модель прибора (1σ)",
          "Дата обработки"}}};
    // A column of the inclinometry's header that does not wrap in either language.
    const std::map<std::string, std::string> inclinometryHeader = {{"en", "Abs. depth, m"},
                                                                   {"ru", "Удлинение, м"}};
    const std::string data = std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/warn/";
    std::size_t broken = 0;
    for (const std::string& log :
         {kSample, data + "truncated-mid-row.las", data + "time-repeated.las"}) {
        for (const auto& [lang, names] : rows) {
            SCOPED_TRACE(fs::path(log).filename().string() + " (" + lang + ")");
            const std::string pdf = passport(log, lang, "rows");
            const std::string text = tool("pdftotext -layout '" + pdf + "' -", "rows");
            for (const std::string& name : names)
                EXPECT_EQ(occurrences(text, name), 1U) << name;
            // The parameters broke over a page: a form feed between their first and last row (the
            // last is "Processed on").
            const std::size_t first = text.find(names.front()), last = text.find(names.back());
            if (first != std::string::npos && last != std::string::npos &&
                text.find('\f', first) < last)
                ++broken;
            // The inclinometry's real header does repeat: the sample's table fills two pages.
            EXPECT_GE(occurrences(text, inclinometryHeader.at(lang)), log == kSample ? 2U : 1U);
        }
    }
    EXPECT_GE(broken, 1U) << "no passport broke its parameters over a page: the check bit nothing";
}

}  // namespace
}  // namespace apsida::cli::test
