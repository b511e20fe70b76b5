// apsida-cli plan (shared/spec/cli.md): the programme of a planned well, its predicted accuracy,
// the verdict; programme.csv and predicted-accuracy.csv with the contract's columns; exit 0 when
// the programme meets the tolerance, 3 when none within the tool's limits does, 2 on bad input.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "CliRunner.h"
#include "support/LatinWords.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kPlans = std::string(APSIDA_RESOURCES_DIR) + "/plans/";

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    return dir;
}

TEST(PlanCommand, PaperWellMeetsTheToleranceWithTheContractsColumns) {
    const fs::path dir = freshDir("apsida-plan-paper");
    const CliRun run = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                               "--tolerance-h", "1.1", "--out", dir.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    EXPECT_NE(run.out.find("verdict: meets the tolerance"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("rig time"), std::string::npos);
    EXPECT_NE(run.out.find("binding: the horizontal tolerance"), std::string::npos);
    // The chance within the tolerance: a circle of the 95 % semi-major axis holds at least 95 %.
    const std::string chance = "is within the tolerance: horizontal ";
    const auto at = run.out.find(chance);
    ASSERT_NE(at, std::string::npos) << run.out;
    const double percent = std::stod(run.out.substr(at + chance.size()));
    EXPECT_GE(percent, 95.0);
    EXPECT_LE(percent, 100.0);

    const std::string programme = readText((dir / "programme.csv").string());
    EXPECT_EQ(splitLines(programme).front(), "kind,md_m,positions,dwell_s,formula,note");
    const auto rows = readCsvRows(programme);
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows.front().at("md_m"), "0.0000");
    EXPECT_EQ(rows.back().at("md_m"), "690.0000");
    // The planner's choice of positions (5 to 9, with the dwell), the same at every station.
    const int k = std::stoi(rows.front().at("positions"));
    EXPECT_GE(k, 5);
    EXPECT_LE(k, 9);
    for (const auto& r : rows) {
        EXPECT_EQ(r.at("kind"), "station");
        EXPECT_EQ(r.at("positions"), std::to_string(k));
        const double dwell = std::stod(r.at("dwell_s"));
        EXPECT_GE(dwell, 20.0);
        EXPECT_LE(dwell, 300.0);
        EXPECT_TRUE(r.at("formula") == "sin" || r.at("formula") == "tg") << r.at("formula");
    }

    const std::string accuracy = readText((dir / "predicted-accuracy.csv").string());
    EXPECT_EQ(splitLines(accuracy).front(),
              "md_m,ellipse95_major_m,ellipse95_minor_m,ellipse95_major_azimuth_deg,tvd95_m");
    const auto points = readCsvRows(accuracy);
    ASSERT_EQ(points.size(), rows.size());
    EXPECT_EQ(points.front().at("ellipse95_major_m"), "0.0000");
    EXPECT_EQ(points.front().at("ellipse95_major_azimuth_deg"), "");  // the reference point
    const double major = std::stod(points.back().at("ellipse95_major_m"));
    EXPECT_GT(major, 0.1);
    EXPECT_LE(major, 1.1);
    EXPECT_LE(std::stod(points.back().at("ellipse95_minor_m")), major);
    // The ellipse grows along the hole.
    EXPECT_LT(std::stod(points[1].at("ellipse95_major_m")), major);
}

TEST(PlanCommand, TighterToleranceAsksForMore) {
    const fs::path a = freshDir("apsida-plan-loose"), b = freshDir("apsida-plan-tight");
    const CliRun loose = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                                 "--tolerance-h", "3", "--out", a.string()});
    const CliRun tight = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                                 "--tolerance-h", "1.1", "--out", b.string()});
    ASSERT_EQ(loose.exitCode, 0) << loose.err;
    ASSERT_EQ(tight.exitCode, 0) << tight.err;
    const auto l = readCsvRows(readText((a / "programme.csv").string()));
    const auto t = readCsvRows(readText((b / "programme.csv").string()));
    ASSERT_FALSE(l.empty() || t.empty());
    const double costLoose = static_cast<double>(l.size()) * std::stod(l.front().at("dwell_s"));
    const double costTight = static_cast<double>(t.size()) * std::stod(t.front().at("dwell_s"));
    EXPECT_LT(costLoose, costTight);
}

TEST(PlanCommand, NoProgrammeMeetsExitsThreeAndNamesTheConstraint) {
    const fs::path dir = freshDir("apsida-plan-impossible");
    const CliRun run = runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "61",
                               "--tolerance-h", "0.05", "--out", dir.string()});
    EXPECT_EQ(run.exitCode, 3) << run.err << run.out;
    EXPECT_NE(run.out.find("no programme within the tool's limits meets"), std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("binding: the horizontal tolerance ("), std::string::npos) << run.out;
    // The best programme tried is still written.
    EXPECT_TRUE(fs::exists(dir / "programme.csv"));
}

TEST(PlanCommand, TvdToleranceCanBind) {
    const fs::path dir = freshDir("apsida-plan-tvd");
    const CliRun run =
        runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1", "--tolerance-h",
                "50", "--tolerance-tvd", "0.9", "--out", dir.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    EXPECT_NE(run.out.find("binding: the TVD tolerance"), std::string::npos) << run.out;
    const auto points = readCsvRows(readText((dir / "predicted-accuracy.csv").string()));
    ASSERT_FALSE(points.empty());
    EXPECT_LE(std::stod(points.back().at("tvd95_m")), 0.9);
}

// --positions K fixes the positions per station (the planner then chooses the dwell alone); fewer
// than 4 or more than 11 (turns under 30° + 5°) is bad input.
TEST(PlanCommand, GivenPositions) {
    const fs::path dir = freshDir("apsida-plan-positions");
    const CliRun run = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                               "--tolerance-h", "1.1", "--positions", "7", "--out", dir.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    EXPECT_NE(run.out.find("7 positions x "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("positions as given"), std::string::npos) << run.out;
    const auto rows = readCsvRows(readText((dir / "programme.csv").string()));
    ASSERT_GE(rows.size(), 2u);
    for (const auto& r : rows)
        EXPECT_EQ(r.at("positions"), "7");
    const CliRun bad = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                               "--positions", "3", "--out", dir.string()});
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
    const CliRun many = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                                "--positions", "12", "--out", dir.string()});
    EXPECT_EQ(many.exitCode, 2) << many.err;
    EXPECT_NE(many.err.find("--positions"), std::string::npos) << many.err;
}

TEST(PlanCommand, GivenSpacing) {
    const fs::path dir = freshDir("apsida-plan-spacing");
    const CliRun run = runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "61",
                               "--spacing", "100", "--out", dir.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    const auto rows = readCsvRows(readText((dir / "programme.csv").string()));
    ASSERT_EQ(rows.size(), 28u);  // 0, 100, …, 2600, 2700
    EXPECT_EQ(rows[1].at("md_m"), "100.0000");
}

TEST(PlanCommand, ContinuousProgrammeHasSpansBetweenStations) {
    const fs::path dir = freshDir("apsida-plan-continuous");
    const CliRun run = runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1",
                               "--tolerance-h", "3", "--mode", "continuous", "--out", dir.string()},
                              300);
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    const auto rows = readCsvRows(readText((dir / "programme.csv").string()));
    ASSERT_GE(rows.size(), 3u);
    EXPECT_EQ(rows.front().at("kind"), "station");
    EXPECT_EQ(rows.back().at("kind"), "station");
    for (std::size_t i = 0; i < rows.size(); ++i)
        EXPECT_EQ(rows[i].at("kind"), i % 2 == 0 ? "station" : "span");
    EXPECT_EQ(rows[1].at("positions"), "");
    EXPECT_NE(rows[1].at("note").find("m/s"), std::string::npos);
    const auto points = readCsvRows(readText((dir / "predicted-accuracy.csv").string()));
    EXPECT_GT(points.size(), 50u);  // every 10 m of the run
}

// --report: the one-page programme, English and Russian (its words are checked by eye with
// pdftoppm; here: a one-page PDF, in each language's own words).
TEST(PlanCommand, ReportIsAOnePagePdfInEitherLanguage) {
    for (const std::string lang : {"en", "ru"}) {
        const fs::path dir = freshDir("apsida-plan-report-" + lang);
        const fs::path pdf = dir / "plan.pdf";
        fs::create_directories(dir);
        const CliRun run =
            runCli({"plan", kPlans + "bystrinskoye-690.csv", "--latitude", "61.1", "--tolerance-h",
                    "1.1", "--out", dir.string(), "--report", pdf.string(), "--lang", lang});
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const std::string bytes = readText(pdf.string());
        ASSERT_GT(bytes.size(), 1000u);
        EXPECT_EQ(bytes.rfind("%PDF", 0), 0u);
        std::size_t pages = 0;
        for (std::size_t at = bytes.find("/Type /Page\n"); at != std::string::npos;
             at = bytes.find("/Type /Page\n", at + 1))
            ++pages;
        for (std::size_t at = bytes.find("/Type /Page\r"); at != std::string::npos;
             at = bytes.find("/Type /Page\r", at + 1))
            ++pages;
        EXPECT_EQ(pages, 1u) << lang;
    }
}

TEST(PlanCommand, BadInputExitsTwoWithTheLine) {
    const std::string data = std::string(APSIDA_TEST_DATA_DIR) + "/survey/md-decreasing.csv";
    const fs::path dir = freshDir("apsida-plan-bad");
    const CliRun bad = runCli({"plan", data, "--latitude", "60", "--out", dir.string()});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find(data + ":5:"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "programme.csv"));

    const fs::path one = fs::temp_directory_path() / "apsida-plan-one-row.csv";
    {
        std::ofstream f(one);
        f << "md_m,inclination_deg,azimuth_deg\n0,1,2\n";
    }
    const CliRun short_ = runCli({"plan", one.string(), "--latitude", "60"});
    EXPECT_EQ(short_.exitCode, 2);
    EXPECT_EQ(short_.err.rfind(one.string() + ":", 0), 0u) << short_.err;

    EXPECT_EQ(runCli({"plan", kPlans + "deviated-2700.csv"}).exitCode, 2);  // no --latitude
    EXPECT_EQ(runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "60", "--mode", "both"})
                  .exitCode,
              2);
    EXPECT_EQ(
        runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "60", "--tolerance-h", "-1"})
            .exitCode,
        2);
}

// The Russian programme (PDF) holds no Latin word outside the allow-list and the plan's file name:
// units, depths and the chance within the tolerance are worded in Russian too; the English one of
// the same plan fails the same check (the check can fail).
TEST(PlanCommand, TheRussianProgrammeHasNoLatinWordOutsideTheAllowList) {
    if (std::system("command -v pdftotext >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "poppler-utils not installed";
    // The build's programme has vertical stations at its top (0.3-0.5 deg: their formula is
    // worded, not coded).
    const auto words = [](const std::string& lang, const std::string& plan = "bystrinskoye-690") {
        const fs::path dir = freshDir("apsida-plan-lang-" + lang + "-" + plan);
        const std::string pdf = (dir / "plan.pdf").string();
        const CliRun run =
            plan == "bystrinskoye-690"
                ? runCli({"plan", kPlans + plan + ".csv", "--latitude", "61.1", "--tolerance-h",
                          "1.1", "--tolerance-tvd", "1", "--out", dir.string(), "--report", pdf,
                          "--lang", lang})
                : runCli({"plan", kPlans + plan + ".csv", "--latitude", "58", "--tolerance-h", "5",
                          "--out", dir.string(), "--report", pdf, "--lang", lang});
        EXPECT_EQ(run.exitCode, 0) << run.err;
        const std::string txt = (dir / "plan.txt").string();
        EXPECT_EQ(std::system(("pdftotext -layout '" + pdf + "' '" + txt + "'").c_str()), 0);
        const std::string text = readText(txt);
        if (lang == "ru") {
            EXPECT_NE(text.find("в пределах допуска: по горизонтали"), std::string::npos) << text;
        }
        if (lang == "ru" && plan != "bystrinskoye-690") {
            EXPECT_NE(text.find("вертикаль"), std::string::npos) << text;
        }
        // The plan's file name and the contract's programme.csv (cli.md) are names, not words.
        return apsida::test::latinWordsOutside(
            text, apsida::test::latinWordsOf(plan + ".csv programme.csv"));
    };
    for (const std::string plan : {"bystrinskoye-690", "vertical-top-build-60"}) {
        const std::set<std::string> ru = words("ru", plan);
        std::string list;
        for (const std::string& w : ru)
            list += w + " ";
        EXPECT_TRUE(ru.empty()) << "Latin words in the Russian programme of " << plan << ": "
                                << list;
    }
    EXPECT_GT(words("en").size(), 10U);
}

// --tolerance-azimuth: every station's predicted 1σ azimuth bounded; the largest is printed against
// it, a tighter one asks for a longer dwell and binds, one beyond any dwell exits 3 naming it; the
// PDF states it (Russian too).
TEST(PlanCommand, TheAzimuthToleranceBindsAndIsStated) {
    const auto plan = [](const std::string& tolerance, const std::string& name) {
        const fs::path dir = freshDir("apsida-plan-azimuth-" + name);
        return std::pair(
            dir, runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "61", "--tolerance-h",
                         "100", "--tolerance-azimuth", tolerance, "--out", dir.string()}));
    };
    const auto [looseDir, loose] = plan("90", "loose");
    ASSERT_EQ(loose.exitCode, 0) << loose.err << loose.out;
    const std::string said = "station sigma A ";
    const auto at = loose.out.find(said);
    ASSERT_NE(at, std::string::npos) << loose.out;
    const double worst = std::stod(loose.out.substr(at + said.size()));
    EXPECT_GT(worst, 0.0);
    EXPECT_NE(loose.out.find(" <= 90.000 deg (the largest, at "), std::string::npos) << loose.out;
    EXPECT_NE(loose.out.find("binding: the horizontal tolerance"), std::string::npos) << loose.out;

    const auto [tightDir, tight] = plan(std::to_string(0.8 * worst), "tight");
    ASSERT_EQ(tight.exitCode, 0) << tight.err << tight.out;
    EXPECT_NE(tight.out.find("binding: the azimuth tolerance"), std::string::npos) << tight.out;
    const auto l = readCsvRows(readText((looseDir / "programme.csv").string()));
    const auto t = readCsvRows(readText((tightDir / "programme.csv").string()));
    ASSERT_FALSE(l.empty() || t.empty());
    // A dearer station programme: a longer dwell or more positions.
    const auto standing = [](const std::map<std::string, std::string>& r) {
        return std::stod(r.at("positions")) * std::stod(r.at("dwell_s"));
    };
    EXPECT_GT(standing(t.front()), standing(l.front()));

    const auto [noneDir, none] = plan("0.0001", "none");
    EXPECT_EQ(none.exitCode, 3) << none.err << none.out;
    EXPECT_NE(none.out.find("binding: the azimuth tolerance (the longest useful dwell"),
              std::string::npos)
        << none.out;

    EXPECT_EQ(runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "60",
                      "--tolerance-azimuth", "-0.1"})
                  .exitCode,
              2);
    EXPECT_EQ(runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "60",
                      "--tolerance-azimuth", "abc"})
                  .exitCode,
              2);

    if (std::system("command -v pdftotext >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "poppler-utils not installed";
    for (const std::string lang : {"en", "ru"}) {
        const fs::path dir = freshDir("apsida-plan-azimuth-pdf-" + lang);
        const std::string pdf = (dir / "plan.pdf").string();
        const CliRun run = runCli({"plan", kPlans + "deviated-2700.csv", "--latitude", "61",
                                   "--tolerance-h", "100", "--tolerance-azimuth", "0.5", "--out",
                                   dir.string(), "--report", pdf, "--lang", lang});
        ASSERT_TRUE(run.exitCode == 0 || run.exitCode == 3) << run.err;
        const std::string txt = (dir / "plan.txt").string();
        ASSERT_EQ(std::system(("pdftotext '" + pdf + "' '" + txt + "'").c_str()), 0);
        std::string text;  // one space between words: a line may break anywhere
        for (const char c : readText(txt))
            if (!(std::isspace(static_cast<unsigned char>(c)) && !text.empty() &&
                  text.back() == ' '))
                text += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
        EXPECT_NE(text.find(lang == "ru" ? "σ азимута каждой точки 0.500°"
                                         : "σ azimuth of every station 0.500°"),
                  std::string::npos)
            << text;
        EXPECT_NE(text.find(lang == "ru" ? "наибольшая σ азимута точки" : "largest station σ"),
                  std::string::npos)
            << text;
    }
}

}  // namespace
}  // namespace apsida::cli::test
