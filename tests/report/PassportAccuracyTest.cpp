// The passport of a run without a position covariance says that its accuracy is not stated, with
// the run's reason, and prints no ellipse numbers (never zeros). The shipped sample, processed
// as the CLI does, its covariance then removed; the PDF read back with poppler's pdftotext
// (skipped when poppler-utils is missing).

#include <gtest/gtest.h>
#include <unistd.h>

#include <QString>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/processing/Processing.h"
#include "io/RawLogReader.h"
#include "report/GuiEnvironment.h"
#include "report/PassportReport.h"

namespace apsida::report {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

std::string pdfText(const fs::path& pdf) {
    const fs::path txt = pdf.string() + ".txt";
    const std::string command = "pdftotext '" + pdf.string() + "' '" + txt.string() + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(txt);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(PassportAccuracy, WithoutACovarianceTheAccuracyIsNotStated) {
    if (!have("pdftotext"))
        GTEST_SKIP() << "poppler-utils not installed";
    ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
    ensureRuntimeDir();
    ensureGuiApplication();
    const io::RawLogFile log =
        io::readRawLog(std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las");
    core::Result<core::ProcessedRun> processed = core::processLog(log.log, {});
    ASSERT_TRUE(processed) << processed.error();
    core::ProcessedRun run = std::move(processed).value();
    ASSERT_FALSE(run.positionCovariance.empty());
    run.positionCovariance.clear();
    run.accuracy.clear();
    run.uncertaintyNote = {core::Message(core::MessageKind::UncertaintyNotComputed),
                           core::Message(core::MessageKind::SurveyPointWithoutStation, {1234.5})};

    const fs::path dir =
        fs::temp_directory_path() / ("apsida-passport-accuracy-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    PassportInput in;
    in.run = &run;
    in.log = &log;
    in.site = log.log.site;
    QString error;
    QByteArray pdf;
    ASSERT_TRUE(renderPassport(in, &pdf, &error)) << error.toStdString();
    {
        std::ofstream file(dir / "p.pdf", std::ios::binary);
        file.write(pdf.constData(), pdf.size());
    }
    const std::string text = pdfText(dir / "p.pdf");
    EXPECT_NE(text.find("Accuracy statement"), std::string::npos);
    EXPECT_NE(text.find("Accuracy not stated: position uncertainty not computed: survey point at "
                        "1234.50 m: no solved station."),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("bottom-hole position"), std::string::npos);
    EXPECT_EQ(text.find("Semi-minor"), std::string::npos);
    EXPECT_EQ(text.find("95 % ellipses"), std::string::npos) << "no ellipses on the plan";
    fs::remove_all(dir);
}

}  // namespace
}  // namespace apsida::report
