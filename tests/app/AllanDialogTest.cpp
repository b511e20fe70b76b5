// Tools ▸ Allan deviation under Xvfb: on the static record of tests/support/StaticRecord.h the
// dialog shows the random walk, the bias instability, the advised dwell, the position σ and the
// station time that io::analyseStaticRecord (the CLI's code) computes, with the CLI's decimals, and
// plots one marker per τ; dwell bounds that hold the dwell are noted; a record with a gap in time
// and a missing file give the CLI's FILE:LINE text and leave no result; the menu opens the dialog.

#include <gtest/gtest.h>

#include <QAction>
#include <QLabel>
#include <QLocale>
#include <QTest>
#include <string>

#include "AllanDialog.h"
#include "MainWindow.h"
#include "io/InputError.h"
#include "io/StaticRecordAnalysis.h"
#include "tests/support/StaticRecord.h"
#include "text/Wording.h"
#include "views/AllanView.h"

namespace apsida::app {
namespace {

QString label(const AllanDialog& d, const char* name) {
    const auto* l = d.findChild<QLabel*>(QString::fromLatin1(name));
    return l ? l->text() : QStringLiteral("<no label %1>").arg(QString::fromLatin1(name));
}

/// As the dialog writes its numbers: the UI language's locale, no group separator.
QString number(double v, int decimals) {
    QLocale locale(text::uiLanguage());
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(v, 'f', decimals);
}

struct Shown {
    AllanDialog dialog;
    Shown() {
        dialog.setProperty("quiet", true);  // no message boxes in tests
        dialog.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    }
};

TEST(AllanDialog, ShowsTheNumbersOfTheSharedAnalysis) {
    const std::string path = apsida::test::writeStaticRecord("apsida-gui-allan.las");
    Shown s;
    s.dialog.setInputs(QString::fromStdString(path), io::StaticCurve::Gyro, 10.0, 600.0);
    ASSERT_TRUE(s.dialog.compute()) << s.dialog.errorText().toStdString();
    const io::StaticRecordAnalysis a = io::analyseStaticRecord(path);
    EXPECT_EQ(label(s.dialog, "randomWalk"),
              number(a.randomWalk(), 6) + QString::fromUtf8(" °/√h"));
    EXPECT_EQ(label(s.dialog, "biasInstability"),
              number(a.coefficients.biasInstability, 6) + QString::fromUtf8(" °/h"));
    EXPECT_EQ(label(s.dialog, "dwell"), number(a.advice.dwell, 1) + QStringLiteral(" s"));
    EXPECT_EQ(label(s.dialog, "positionSigma"),
              number(a.advice.positionSigma, 6) + QString::fromUtf8(" °/h"));
    EXPECT_TRUE(label(s.dialog, "stationTime").startsWith(number(a.advice.stationTime, 0) + " s"));
    EXPECT_TRUE(label(s.dialog, "notes").contains(QStringLiteral("40000 samples at")))
        << label(s.dialog, "notes").toStdString();
    EXPECT_FALSE(label(s.dialog, "notes").contains(QStringLiteral("held to")));
    ASSERT_TRUE(s.dialog.analysis().has_value());
    EXPECT_DOUBLE_EQ(s.dialog.analysis()->advice.dwell, a.advice.dwell);
    EXPECT_EQ(s.dialog.view().counts().curvePoints, static_cast<int>(a.allan.points.size()));
    EXPECT_TRUE(s.dialog.view().counts().dwell);
    const QImage image = s.dialog.view().renderImage();
    ASSERT_FALSE(image.isNull());
    const QRgb corner = image.pixel(image.width() / 2, image.height() / 2);
    bool varied = false;
    for (int x = 0; x < image.width() && !varied; x += 7)
        for (int y = 0; y < image.height() && !varied; y += 7)
            varied = image.pixel(x, y) != corner;
    EXPECT_TRUE(varied) << "a blank plot";
}

TEST(AllanDialog, AccelerometerInMilliGAndAHeldDwell) {
    const std::string path = apsida::test::writeStaticRecord("apsida-gui-allan-acc.las");
    Shown s;
    // The gyro's minimum lies near 20 s: bounds of 30…60 s hold the dwell at 30 s.
    s.dialog.setInputs(QString::fromStdString(path), io::StaticCurve::Gyro, 30.0, 60.0);
    ASSERT_TRUE(s.dialog.compute());
    EXPECT_EQ(label(s.dialog, "dwell"), number(30.0, 1) + QStringLiteral(" s"));
    EXPECT_TRUE(label(s.dialog, "notes").contains(QString::fromUtf8("held to 30…60 s")))
        << label(s.dialog, "notes").toStdString();

    s.dialog.setInputs(QString::fromStdString(path), io::StaticCurve::AccY, 10.0, 600.0);
    ASSERT_TRUE(s.dialog.compute());
    io::StaticRecordOptions options;
    options.curve = io::StaticCurve::AccY;
    const io::StaticRecordAnalysis a = io::analyseStaticRecord(path, options);
    EXPECT_EQ(label(s.dialog, "randomWalk"),
              number(a.randomWalk(), 6) + QString::fromUtf8(" mg·√h"));
    EXPECT_EQ(label(s.dialog, "biasInstability"),
              number(a.coefficients.biasInstability, 6) + QStringLiteral(" mg"));
}

TEST(AllanDialog, ABadRecordGivesTheCliMessage) {
    apsida::test::StaticRecordShape gap;
    gap.seconds = 300.0;
    gap.gapAtSample = 1000;
    const std::string path = apsida::test::writeStaticRecord("apsida-gui-allan-gap.las", gap);
    std::string expected;
    try {
        io::analyseStaticRecord(path);
    } catch (const io::InputError& e) {
        expected = e.what();
    }
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(expected.rfind(path + ":", 0), 0U) << expected;

    Shown s;
    s.dialog.setInputs(QString::fromStdString(
                           apsida::test::writeStaticRecord("apsida-gui-allan-good.las", {600.0})),
                       io::StaticCurve::Gyro, 10.0, 600.0);
    ASSERT_TRUE(s.dialog.compute());
    s.dialog.setInputs(QString::fromStdString(path), io::StaticCurve::Gyro, 10.0, 600.0);
    EXPECT_FALSE(s.dialog.compute());
    EXPECT_EQ(s.dialog.errorText().toStdString(), expected);
    EXPECT_EQ(label(s.dialog, "notes").toStdString(), expected);
    EXPECT_FALSE(s.dialog.analysis().has_value());
    EXPECT_EQ(label(s.dialog, "randomWalk"), QString());
    EXPECT_EQ(s.dialog.view().counts().curvePoints, 0);

    s.dialog.setInputs(QStringLiteral("/nonexistent/static.las"), io::StaticCurve::Gyro, 10.0,
                       600.0);
    EXPECT_FALSE(s.dialog.compute());
    EXPECT_TRUE(s.dialog.errorText().startsWith(QStringLiteral("/nonexistent/static.las")))
        << s.dialog.errorText().toStdString();
}

TEST(AllanDialog, TheToolsMenuOpensIt) {
    MainWindow window;
    window.setProperty("quiet", true);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    auto* action = window.findChild<QAction*>(QStringLiteral("allanDeviation"));
    ASSERT_NE(action, nullptr);
    action->trigger();
    auto* dialog = window.findChild<AllanDialog*>();
    ASSERT_NE(dialog, nullptr);
    EXPECT_TRUE(dialog->isVisible());
    EXPECT_TRUE(dialog->property("quiet").toBool());
    dialog->close();
}

// The not-static warning writes its numbers in the UI language's locale, not the system's: on a
// Russian system an English UI says "moved by 2550.00 m" (not "2 550,00"), a Russian UI
// "2550,00" (its decimal comma, no group separator: the rest of the UI groups no digits).
TEST(AllanDialog, TheWarningWritesNumbersInTheUiLanguagesLocale) {
    const QLocale system;
    QLocale::setDefault(QLocale(QLocale::Russian, QLocale::Russia));
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("ru")}) {
        text::setUiLanguage(lang);
        Shown s;
        s.dialog.setInputs(QStringLiteral(APSIDA_RESOURCES_DIR "/samples/sample-stations.las"),
                           io::StaticCurve::Gyro, 10.0, 600.0);
        s.dialog.compute();
        ASSERT_FALSE(s.dialog.staticCheck().isStatic);
        const double moved = s.dialog.staticCheck().depthMove;
        ASSERT_GT(moved, 1000.0) << "a number with thousands";
        QString expected = QString::number(moved, 'f', 2);
        if (lang == QStringLiteral("ru"))
            expected.replace(QLatin1Char('.'), QLatin1Char(','));
        const QString warning = label(s.dialog, "staticWarning");
        EXPECT_TRUE(warning.contains(QLatin1Char(' ') + expected + QLatin1Char(' ')))
            << lang.toStdString() << ": " << warning.toStdString() << " lacks "
            << expected.toStdString();
    }
    text::setUiLanguage(QString());
    QLocale::setDefault(system);
}

}  // namespace
}  // namespace apsida::app
