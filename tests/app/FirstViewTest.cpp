// The first view of a log (issue 17, item 5). The raw-log view shows the log's curves as soon as
// it is read, before it is processed — here while the window asks for the latitude of a log
// without LATI, the processing waiting on the answer — and its stations once processed; a job that
// ends without a run puts back the log the document holds (none, or the one open before). The
// views not on show get the run when their tab is shown, and in the background when left alone:
// what they then draw is what the run given to them again draws.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QInputDialog>
#include <QTabWidget>

#include "AppTestSupport.h"
#include "CompanyDefaults.h"
#include "core/base/Decimation.h"
#include "views/RawLogView.h"
#include "views/RunView.h"
#include "views/VtkWidget.h"

namespace apsida::app {
namespace {

using test::kSample;
using test::waitProcessed;

/// The bundled sample (stations) without its ~W LATI line, written once per test program.
QString sampleWithoutLatitude() {
    static const QString path = [] {
        QFile in(kSample);
        EXPECT_TRUE(in.open(QIODevice::ReadOnly));
        QByteArray text;
        for (const QByteArray& line : in.readAll().split('\n'))
            if (!line.trimmed().startsWith("LATI"))
                text += line + '\n';
        const QString out = QDir::temp().filePath(QStringLiteral("apsida-gui-no-lati.las"));
        QFile file(out);
        EXPECT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(text.chopped(1));
        return out;
    }();
    return path;
}

views::RawLogView* rawLogOf(MainWindow& w) {
    return qobject_cast<views::RawLogView*>(w.viewTabs().widget(w.viewTabs().count() - 1));
}

std::size_t curvePoints(const views::RawLogView& raw) {
    return raw.scene().chartCount() == 0
               ? 0
               : raw.scene().displayed(views::RawCurve::Gyro).value.size();
}

TEST(FirstView, TheRawLogShowsTheCurvesReadBeforeTheyAreProcessed) {
    test::freshSettings();
    CompanyDefaults::rememberLatitude(58.25);
    MainWindow w;
    w.setProperty("quiet", true);
    auto* raw = rawLogOf(w);
    ASSERT_TRUE(raw);
    w.viewTabs().setCurrentWidget(raw);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    std::size_t pointsWhileAsked = 0, stationsWhileAsked = 99;
    bool openWhileAsked = true;
    test::ModalAnswer<QInputDialog> answer(
        [&](QInputDialog* d) {
            pointsWhileAsked = curvePoints(*raw);
            stationsWhileAsked = raw->stationSpans().size();
            openWhileAsked = w.document().isOpen();
            d->setDoubleValue(61.5);
            d->accept();
        },
        QStringLiteral("latitudeDialog"));
    ASSERT_TRUE(w.openFile(sampleWithoutLatitude()));
    ASSERT_TRUE(waitProcessed(w));
    ASSERT_TRUE(answer.seen());
    EXPECT_FALSE(openWhileAsked) << "the log was processed before it was shown";
    EXPECT_GT(pointsWhileAsked, 10U) << "no curves on show while the log waited for its processing";
    EXPECT_EQ(stationsWhileAsked, 0U) << "stations before the processing found them";
    // Processed: the same log's curves, now with the run's stations.
    const auto& log = w.document().log().log.samples;
    EXPECT_EQ(raw->scene().fullRange()[0], log.time.front());
    EXPECT_EQ(raw->scene().fullRange()[1], log.time.back());
    EXPECT_EQ(raw->stationSpans().size(), w.document().run().run.point.stations.size());
    EXPECT_FALSE(raw->stationSpans().empty());
    EXPECT_GT(curvePoints(*raw), 10U);
}

TEST(FirstView, ALogNotOpenedAfterAllIsTakenOffTheRawLog) {
    test::freshSettings();
    MainWindow w;
    w.setProperty("quiet", true);
    auto* raw = rawLogOf(w);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    const auto decline = [] {
        return std::make_unique<test::ModalAnswer<QInputDialog>>(
            [](QInputDialog* d) { d->reject(); }, QStringLiteral("latitudeDialog"));
    };
    {
        // Nothing open before: the curves shown while asked go again.
        auto answer = decline();
        ASSERT_TRUE(w.openFile(sampleWithoutLatitude()));
        EXPECT_FALSE(waitProcessed(w));
        EXPECT_TRUE(answer->seen());
        EXPECT_FALSE(w.document().isOpen());
        EXPECT_EQ(curvePoints(*raw), 0U);
    }
    // The sample open, then the log without a latitude declined: the sample's curves and
    // stations come back.
    ASSERT_TRUE(w.openFile(kSample));
    ASSERT_TRUE(waitProcessed(w));
    const auto sampleRange = raw->scene().fullRange();
    const std::size_t sampleStations = raw->stationSpans().size();
    ASSERT_GT(sampleStations, 0U);
    auto answer = decline();
    ASSERT_TRUE(w.openFile(sampleWithoutLatitude()));
    EXPECT_FALSE(waitProcessed(w));
    EXPECT_TRUE(answer->seen());
    ASSERT_TRUE(w.document().isOpen());
    EXPECT_EQ(raw->scene().fullRange(), sampleRange);
    EXPECT_EQ(raw->stationSpans().size(), sampleStations);
    const auto& log = w.document().log().log.samples;
    EXPECT_EQ(raw->scene().fullRange()[1], log.time.back());
}

/// The view's frame now (no event handled first: no background build can come in between), and
/// the frame of the same view given the document's run again. Two frames each: a layout, then
/// the frame of it.
std::pair<QImage, QImage> drawnAndRedrawn(MainWindow& w, views::RunView* view) {
    view->vtkWidget()->grabScene();
    const QImage drawn = view->vtkWidget()->grabScene();
    view->setRun(w.document().run(), w.document().log().log);
    view->vtkWidget()->grabScene();
    const QImage again = view->vtkWidget()->grabScene();
    return {drawn, again};
}

TEST(FirstView, TheViewsNotOnShowGetTheRunWhenShownOrInTheBackground) {
    test::freshSettings();
    {
        // The raw log on show as the window opens (the tab remembered from the last time).
        MainWindow w;
        w.setProperty("quiet", true);
        w.viewTabs().setCurrentWidget(rawLogOf(w));
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
        ASSERT_TRUE(w.openFile(test::simulatedLog("bystrinskoye")));
        ASSERT_TRUE(waitProcessed(w));
        // Shown at once, before the event loop runs: the plan (tab 1) draws the run.
        w.viewTabs().setCurrentIndex(1);
        auto* plan = qobject_cast<views::RunView*>(w.viewTabs().currentWidget());
        ASSERT_TRUE(plan);
        const auto [drawn, again] = drawnAndRedrawn(w, plan);
        ASSERT_FALSE(drawn.isNull());
        EXPECT_TRUE(drawn == again) << "the plan shown did not draw the run";
        // Left alone, the others get it in the background (not asked for by name).
        test::settle(500);
        for (int i = 0; i + 1 < w.viewTabs().count(); ++i) {
            auto* view = qobject_cast<views::RunView*>(w.viewTabs().widget(i));
            ASSERT_TRUE(view);
            w.viewTabs().setCurrentWidget(view);
            const auto [a, b] = drawnAndRedrawn(w, view);
            EXPECT_TRUE(a == b) << "view " << view->objectName().toStdString()
                                << " did not get the run in the background";
        }
    }
}

}  // namespace
}  // namespace apsida::app
