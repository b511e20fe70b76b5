// `apsida --screenshot` as cli.md gives it: every view name renders the bundled sample into a PNG
// of the size asked, compared with the reviewed baseline in tests/data/screenshots/ within a
// tolerance (on a mismatch the new image is kept beside the test for review); bad input and usage
// exit 2 with one line on standard error. `allan` renders a generated static record instead (and a
// gap in it exits 2 with FILE:LINE). And the Russian translation is the trade's, inside the VTK
// views too.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTranslator>
#include <cmath>

#include "tests/support/StaticRecord.h"

namespace {

const QString kBaselines = QStringLiteral(APSIDA_TEST_DATA_DIR "/screenshots");

struct AppRun {
    int exitCode = -1;
    QString err;
};

AppRun runApp(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(APSIDA_APP), args);
    if (!p.waitForFinished(120000)) {
        p.kill();
        return {};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardError())};
}

/// Share of pixels within `tolerance` levels of the baseline on every channel.
double similarity(const QImage& a, const QImage& b, int tolerance) {
    if (a.size() != b.size())
        return 0.0;
    long close = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            close += std::abs(qRed(p) - qRed(q)) <= tolerance &&
                     std::abs(qGreen(p) - qGreen(q)) <= tolerance &&
                     std::abs(qBlue(p) - qBlue(q)) <= tolerance;
        }
    return static_cast<double>(close) / (a.width() * a.height());
}

int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

/// Renders `view` of `input` (the bundled sample when empty) at 640x400 and compares it with
/// tests/data/screenshots/<view>.png.
void expectMatchesBaseline(const QString& view, const QString& input = {}) {
    const QString out = QDir::temp().filePath(QStringLiteral("apsida-shot-%1.png").arg(view));
    QFile::remove(out);
    QStringList args = {QStringLiteral("--screenshot"), out,
                        QStringLiteral("--view"),       view,
                        QStringLiteral("--size"),       QStringLiteral("640x400"),
                        QStringLiteral("--lang"),       QStringLiteral("en")};
    if (!input.isEmpty())
        args << input;
    const AppRun run = runApp(args);
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QImage image(out);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(640, 400));
    EXPECT_GT(distinctColours(image), 4) << "a blank image";
    const QString baseline = kBaselines + QStringLiteral("/%1.png").arg(view);
    const QImage expected(baseline);
    if (expected.isNull()) {
        ADD_FAILURE() << "no baseline " << baseline.toStdString() << "; the new image is "
                      << out.toStdString();
        return;
    }
    const double same = similarity(image.convertToFormat(QImage::Format_RGB32),
                                   expected.convertToFormat(QImage::Format_RGB32), 48);
    EXPECT_GT(same, 0.97) << view.toStdString() << ": " << same * 100.0
                          << " % of pixels match the baseline; the new image is kept at "
                          << out.toStdString();
}

class Screenshot : public ::testing::TestWithParam<const char*> {};

TEST_P(Screenshot, MatchesItsBaseline) {
    expectMatchesBaseline(QString::fromLatin1(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Views, Screenshot,
                         ::testing::Values("trajectory", "plan", "section", "azimuth-error",
                                           "whipstock", "raw-log", "stations"),
                         [](const auto& param) {
                             std::string name = param.param;
                             for (char& c : name)
                                 if (c == '-')
                                     c = '_';
                             return name;
                         });

// `--view allan` takes a static record (the sample is a station log): the one of
// tests/support/StaticRecord.h, deterministic for its seed.
TEST(AllanScreenshot, MatchesItsBaseline) {
    expectMatchesBaseline(
        QStringLiteral("allan"),
        QString::fromStdString(apsida::test::writeStaticRecord("apsida-shot-allan-record.las")));
}

TEST(ScreenshotCommand, BadInputAndUsageExitTwo) {
    const QString out = QDir::temp().filePath(QStringLiteral("apsida-shot-bad.png"));
    QFile::remove(out);
    const QString bad = QStringLiteral(APSIDA_TEST_DATA_DIR "/rawlog/bad/null-gyro.las");
    AppRun r = runApp({QStringLiteral("--screenshot"), out, bad});
    EXPECT_EQ(r.exitCode, 2);
    // The message leads stderr (the X platform may add its own lines under load).
    EXPECT_TRUE(r.err.startsWith(bad + QStringLiteral(":"))) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out));
    // A static record with a gap: the CLI's FILE:LINE message, exit 2.
    apsida::test::StaticRecordShape gap;
    gap.seconds = 300.0;
    gap.gapAtSample = 1000;
    const QString gapped =
        QString::fromStdString(apsida::test::writeStaticRecord("apsida-shot-allan-gap.las", gap));
    r = runApp({QStringLiteral("--screenshot"), out, QStringLiteral("--view"),
                QStringLiteral("allan"), gapped});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.startsWith(gapped + QStringLiteral(":"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("TIME steps by"))) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out));
    // Without an input the bundled station log would stand in: refused, not plotted.
    r = runApp(
        {QStringLiteral("--screenshot"), out, QStringLiteral("--view"), QStringLiteral("allan")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("static record"))) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out));
    r = runApp({QStringLiteral("--screenshot"), out, QStringLiteral("--view"),
                QStringLiteral("no-such-view")});
    EXPECT_EQ(r.exitCode, 2);
    r = runApp(
        {QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("huge")});
    EXPECT_EQ(r.exitCode, 2);
    r = runApp(
        {QStringLiteral("--screenshot"), out, QStringLiteral("--lang"), QStringLiteral("de")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_FALSE(QFileInfo::exists(out));
}

// The text VTK draws inside the views goes through the translator too, in a font with Cyrillic:
// the Russian plan is not the English one, and its axis titles are the trade's.
TEST(Translation, RussianPlanDiffersFromTheEnglish) {
    QImage images[2];
    const char* languages[] = {"en", "ru"};
    for (int k = 0; k < 2; ++k) {
        const QString out = QDir::temp().filePath(
            QStringLiteral("apsida-shot-plan-%1.png").arg(QString::fromLatin1(languages[k])));
        QFile::remove(out);
        const AppRun run =
            runApp({QStringLiteral("--screenshot"), out, QStringLiteral("--view"),
                    QStringLiteral("plan"), QStringLiteral("--size"), QStringLiteral("640x400"),
                    QStringLiteral("--lang"), QString::fromLatin1(languages[k])});
        ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
        images[k] = QImage(out).convertToFormat(QImage::Format_RGB32);
        ASSERT_FALSE(images[k].isNull());
        EXPECT_GT(distinctColours(images[k]), 4) << "a blank image";
    }
    // The same plot, other words: most pixels agree, the titles and the legend do not.
    const double same = similarity(images[0], images[1], 0);
    EXPECT_GT(same, 0.8);
    EXPECT_LT(same, 0.995);
}

TEST(Translation, RussianUsesTheTradesTerms) {
    QTranslator ru;
    ASSERT_TRUE(ru.load(QStringLiteral(":/i18n/apsida_ru.qm")));
    auto tr = [&](const char* context, const char* text) { return ru.translate(context, text); };
    EXPECT_EQ(tr("apsida::views::StationTableModel", "Inclination, °"),
              QString::fromUtf8("Зенитный угол, °"));
    EXPECT_EQ(tr("apsida::views::StationTableModel", "Azimuth, °"), QString::fromUtf8("Азимут, °"));
    EXPECT_EQ(tr("apsida::app::MainWindow", "Whipstock"), QString::fromUtf8("Отклонитель"));
    EXPECT_EQ(tr("apsida::app::SettingsDialog", "Dogleg severity"),
              QString::fromUtf8("Интенсивность искривления"));
    EXPECT_EQ(tr("apsida::app::AllanDialog", "Angle random walk"),
              QString::fromUtf8("Случайное блуждание угла"));
    EXPECT_EQ(tr("apsida::app::MainWindow", "&Allan deviation…"),
              QString::fromUtf8("&Девиация Аллана…"));
    // Inside the views (VTK's text).
    EXPECT_EQ(tr("apsida::views::WellPlotScene", "TVD, m"),
              QString::fromUtf8("Вертикальная глубина, м"));
    EXPECT_EQ(tr("apsida::views::WellPlotScene", "East, m"), QString::fromUtf8("Восток, м"));
    EXPECT_EQ(tr("apsida::views::WellPlotScene", "wellhead"), QString::fromUtf8("устье"));
    EXPECT_EQ(tr("apsida::views::TrajectoryScene", "DLS, deg/10 m"),
              QString::fromUtf8("Интенсивность,\n°/10 м"));
    EXPECT_EQ(tr("apsida::views::AllanScene", "Averaging time τ, s"),
              QString::fromUtf8("Время осреднения τ, с"));
}

}  // namespace
