// The first screen and everyday interaction (issue 15, items 4 and 5), on the real window under
// Xvfb: at its default size the views take at least 60 % of the height, the splitter handle can be
// grabbed, and no two texts overlap — the labels of the widgets (the run summary, the tabs, the
// toolbar) by their geometries, the text every VTK view drew by its boxes in display coordinates
// (views::VtkView::textBoxes); the same at 1280×800. Geometry, splitter and tabs are remembered.
// The selection is linked both ways; Home and a double-click reset the zoom; tooltips give the
// point's values; context menus; the selected rows copied tab-separated; the passport printed to a
// PDF through QPrinter; the toolbar. Screenshots: <build>/view-images/window-*.png.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QPrinter>
#include <QSplitter>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>
#include <QToolButton>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "AppTestSupport.h"
#include "tests/support/MouseClick.h"
#include "views/AzimuthErrorView.h"
#include "views/PlanView.h"
#include "views/RawLogView.h"
#include "views/RunSummaryPanel.h"
#include "views/TrajectoryView.h"
#include "views/VtkWidget.h"
#include "views/WhipstockView.h"

namespace apsida::app {
namespace {

using test::Opened;
using test::waitProcessed;

void savePng(const QImage& image, const QString& name) {
    const QString dir = QStringLiteral(APSIDA_VIEW_IMAGES_DIR);
    QDir().mkpath(dir);
    image.save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

/// The visible labels' and tab/tool buttons' text rectangles in the window's coordinates.
std::vector<views::TextBox> widgetTextBoxes(QWidget& window) {
    std::vector<views::TextBox> out;
    for (QLabel* l : window.findChildren<QLabel*>()) {
        if (!l->isVisibleTo(&window) || l->text().isEmpty() || l->width() <= 0)
            continue;
        const QRect r = l->contentsRect();
        out.push_back({QRectF(l->mapTo(&window, r.topLeft()), r.size()), l->text()});
    }
    for (QTabBar* bar : window.findChildren<QTabBar*>()) {
        if (!bar->isVisibleTo(&window))
            continue;
        for (int i = 0; i < bar->count(); ++i)
            out.push_back(
                {QRectF(bar->mapTo(&window, bar->tabRect(i).topLeft()), bar->tabRect(i).size()),
                 bar->tabText(i)});
    }
    for (QToolButton* b : window.findChildren<QToolButton*>())
        if (b->isVisibleTo(&window) && qobject_cast<QToolBar*>(b->parentWidget()))
            out.push_back({QRectF(b->mapTo(&window, QPoint(0, 0)), b->size()), b->text()});
    return out;
}

std::string describe(const std::vector<views::TextBox>& boxes,
                     const std::pair<std::size_t, std::size_t>& pair) {
    const auto& a = boxes[pair.first];
    const auto& b = boxes[pair.second];
    const auto rect = [](const QRectF& r) {
        return QStringLiteral("(%1,%2 %3×%4)").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
    };
    return ("'" + a.text + "' " + rect(a.rect) + " over '" + b.text + "' " + rect(b.rect))
        .toStdString();
}

/// Every view shown in turn: none draws two texts over each other.
void expectNoOverlapInAnyView(MainWindow& w, const QString& tag) {
    for (views::RunView* view : w.runViews()) {
        w.viewTabs().setCurrentWidget(view);
        const QImage image = view->renderImage();
        view->renderImage();  // the second frame: the labels laid out for this size
        savePng(image, QStringLiteral("window-%1-%2").arg(tag, view->objectName()));
        const std::vector<views::TextBox> boxes = view->textBoxes();
        EXPECT_FALSE(boxes.empty()) << view->objectName().toStdString() << " drew no text";
        if (const auto pair = views::firstOverlap(boxes))
            ADD_FAILURE() << tag.toStdString() << " " << view->objectName().toStdString() << ": "
                          << describe(boxes, *pair);
    }
}

/// In the window, every raw-log track carries at least three ticks whose labels are drawn beside
/// the track (a text box with the label's text whose centre lies in the track's height, left of
/// its plot area).
void expectRawLogTicks(MainWindow& w, const QString& tag) {
    auto* raw = qobject_cast<views::RawLogView*>(w.viewByName(QStringLiteral("raw-log")));
    ASSERT_NE(raw, nullptr);
    w.viewTabs().setCurrentWidget(raw);
    raw->renderImage();
    raw->renderImage();  // the ticks set for this layout drawn
    const std::vector<views::TextBox> boxes = raw->textBoxes();
    ASSERT_GE(raw->scene().chartCount(), 5U);
    for (std::size_t k = 0; k < raw->scene().chartCount(); ++k) {
        const QRectF track = raw->trackRect(k);
        const std::vector<std::string> labels = raw->scene().valueLabels(k);
        EXPECT_GE(labels.size(), 3U)
            << tag.toStdString() << " track " << k << " (" << track.height() << " px high)";
        for (const std::string& label : labels) {
            const bool drawn = std::any_of(boxes.begin(), boxes.end(), [&](const auto& b) {
                const QPointF c = b.rect.center();
                return b.text == QString::fromStdString(label) && c.x() < track.left() &&
                       c.y() >= track.top() - 2.0 && c.y() <= track.bottom() + 2.0;
            });
            EXPECT_TRUE(drawn) << tag.toStdString() << " track " << k << ": tick " << label
                               << " not labelled";
        }
    }
}

void expectFirstScreen(MainWindow& w, const QString& tag) {
    test::settle(300);
    const QImage shot = views::VtkWidget::grabWithScenes(&w);
    savePng(shot, QStringLiteral("window-%1").arg(tag));
    // The views' share of the window's height.
    const double share = static_cast<double>(w.viewTabs().height()) / w.height();
    EXPECT_GE(share, 0.6) << tag.toStdString() << ": views " << w.viewTabs().height() << " of "
                          << w.height() << " px";
    EXPECT_GE(w.splitter().handleWidth(), 8) << "a splitter handle that can be grabbed";
    const auto boxes = widgetTextBoxes(w);
    ASSERT_GT(boxes.size(), 20U);
    if (const auto pair = views::firstOverlap(boxes))
        ADD_FAILURE() << tag.toStdString() << " widgets: " << describe(boxes, *pair);
    expectNoOverlapInAnyView(w, tag);
    expectRawLogTicks(w, tag);
}

TEST(Interaction, TheFirstScreenGivesTheViewsTheHeightAndNoTextOverlaps) {
    test::freshSettings();
    for (const QString& path : {test::kSample, test::simulatedLog("bystrinskoye")}) {
        Opened o(path);
        EXPECT_EQ(o.window.size(), QSize(1280, 860)) << "the default size";
        expectFirstScreen(o.window, QFileInfo(path).completeBaseName());
        o.window.resize(1280, 800);
        expectFirstScreen(o.window, QFileInfo(path).completeBaseName() + QStringLiteral("-800"));
    }
    test::freshSettings();
}

TEST(Interaction, GeometrySplitterAndTabsAreRemembered) {
    test::freshSettings();
    QList<int> sizes;
    {
        Opened o;
        o.window.resize(1100, 780);
        o.window.splitter().setSizes({400, 250});
        sizes = o.window.splitter().sizes();
        o.window.viewTabs().setCurrentIndex(2);
        o.window.tableTabs().setCurrentIndex(2);
        ASSERT_TRUE(o.window.close());
    }
    MainWindow again;
    again.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&again));
    EXPECT_EQ(again.size(), QSize(1100, 780));
    EXPECT_EQ(again.splitter().sizes(), sizes);
    EXPECT_EQ(again.viewTabs().currentIndex(), 2);
    EXPECT_EQ(again.tableTabs().currentIndex(), 2);
    test::freshSettings();
}

TEST(Interaction, TheSelectionIsLinkedBothWays) {
    Opened o;
    auto* trajectory = qobject_cast<views::TrajectoryView*>(o.window.viewByName("trajectory"));
    auto* plan = qobject_cast<views::PlanView*>(o.window.viewByName("plan"));
    auto* raw = qobject_cast<views::RawLogView*>(o.window.viewByName("raw-log"));
    ASSERT_TRUE(trajectory && plan && raw);
    // The table's row → every view.
    o.window.stationTable().selectRow(5);
    EXPECT_EQ(trajectory->highlight().station, 5);
    EXPECT_TRUE(trajectory->scene().highlightShown());
    EXPECT_TRUE(plan->scene().highlightShown());
    auto* rose = qobject_cast<views::WhipstockView*>(o.window.viewByName("whipstock"));
    ASSERT_NE(rose, nullptr);
    EXPECT_EQ(rose->scene().selected(), 5);
    const auto& st = o.window.document().run().run.point.stations[5].segment;
    const auto range = raw->timeRange();
    EXPECT_LE(range[0], st.startTime);
    EXPECT_GE(range[1], st.endTime);
    EXPECT_LT(range[1] - range[0], 3.0 * (st.endTime - st.startTime) + 20.0) << "zoomed to it";

    // A click on a station in the plan → the table's row.
    o.window.viewTabs().setCurrentWidget(plan);
    plan->renderImage();
    plan->renderImage();
    const QPointF at = plan->widgetPointOf(plan->scene().stationPoints()[9]);
    apsida::test::click(plan->vtkWidget(), at);
    EXPECT_EQ(o.window.stationTable().currentIndex().row(), 9);
    EXPECT_EQ(trajectory->highlight().station, 9);

    // The azimuth-error view: the row shown there, a station clicked there selected in the table.
    auto* azimuth = qobject_cast<views::AzimuthErrorView*>(o.window.viewByName("azimuth-error"));
    ASSERT_NE(azimuth, nullptr);
    EXPECT_EQ(azimuth->highlight().station, 9);
    EXPECT_TRUE(azimuth->highlightShown());
    o.window.viewTabs().setCurrentWidget(azimuth);
    azimuth->renderImage();
    azimuth->renderImage();
    apsida::test::click(azimuth->vtkWidget(), azimuth->stationPosition(3));
    EXPECT_EQ(o.window.stationTable().currentIndex().row(), 3);
    EXPECT_EQ(azimuth->highlight().station, 3);
    EXPECT_EQ(trajectory->highlight().station, 3);

    // The rose: a marker clicked selects its station.
    o.window.viewTabs().setCurrentWidget(rose);
    rose->renderImage();
    rose->renderImage();
    const int marked = rose->scene().markers().back().station;
    apsida::test::click(rose->vtkWidget(), rose->markerPosition(marked));
    EXPECT_EQ(o.window.stationTable().currentIndex().row(), marked);
    EXPECT_EQ(azimuth->highlight().station, marked);
}

TEST(Interaction, HomeAndADoubleClickResetTheZoom) {
    Opened o;
    auto* raw = qobject_cast<views::RawLogView*>(o.window.viewByName("raw-log"));
    o.window.viewTabs().setCurrentWidget(raw);
    raw->renderImage();
    const auto full = raw->scene().fullRange();
    raw->setTimeRange(100.0, 200.0);
    QTest::keyClick(raw->vtkWidget(), Qt::Key_Home);
    EXPECT_DOUBLE_EQ(raw->timeRange()[0], full[0]);
    EXPECT_DOUBLE_EQ(raw->timeRange()[1], full[1]);
    raw->setTimeRange(100.0, 200.0);
    QTest::mouseDClick(raw->vtkWidget(), Qt::LeftButton, Qt::NoModifier, QPoint(300, 200));
    EXPECT_DOUBLE_EQ(raw->timeRange()[1], full[1]);

    // The 3D view: a drag turns the camera, Home puts it back.
    auto* trajectory = qobject_cast<views::TrajectoryView*>(o.window.viewByName("trajectory"));
    o.window.viewTabs().setCurrentWidget(trajectory);
    trajectory->renderImage();
    const QPointF before = trajectory->stationOnScreen(13);
    QWidget* gl = trajectory->vtkWidget();
    const auto mouse = [gl](QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
        QMouseEvent e(type, at, gl->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
        QApplication::sendEvent(gl, &e);
    };
    mouse(QEvent::MouseButtonPress, QPointF(200, 200), Qt::LeftButton);
    for (int k = 1; k <= 10; ++k)
        mouse(QEvent::MouseMove, QPointF(200 + 15 * k, 200 + 5 * k), Qt::LeftButton);
    mouse(QEvent::MouseButtonRelease, QPointF(350, 250), Qt::NoButton);
    trajectory->renderImage();
    EXPECT_GT(QLineF(trajectory->stationOnScreen(13), before).length(), 10.0) << "the drag turned";
    QTest::keyClick(gl, Qt::Key_Home);
    trajectory->renderImage();
    EXPECT_LT(QLineF(trajectory->stationOnScreen(13), before).length(), 1.0);
}

TEST(Interaction, TooltipsGiveThePointsValues) {
    Opened o;
    auto* trajectory = qobject_cast<views::TrajectoryView*>(o.window.viewByName("trajectory"));
    o.window.viewTabs().setCurrentWidget(trajectory);
    trajectory->renderImage();
    const QPoint at = trajectory->stationOnScreen(6).toPoint();
    const QString tip = trajectory->toolTipAt(at);
    EXPECT_TRUE(tip.startsWith(QStringLiteral("Station 7"))) << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("MD 1200.00 m"))) << tip.toStdString();
    EXPECT_TRUE(trajectory->toolTipAt(QPoint(3, 3)).isEmpty()) << "nothing in the corner";
    QHelpEvent help(QEvent::ToolTip, at, trajectory->vtkWidget()->mapToGlobal(at));
    QApplication::sendEvent(trajectory->vtkWidget(), &help);
    EXPECT_EQ(QToolTip::text(), tip);
    QToolTip::hideText();

    auto* raw = qobject_cast<views::RawLogView*>(o.window.viewByName("raw-log"));
    o.window.viewTabs().setCurrentWidget(raw);
    raw->renderImage();
    const QString rawTip = raw->toolTipAt(QPoint(raw->width() / 2, 60));
    EXPECT_TRUE(rawTip.startsWith(QStringLiteral("t "))) << rawTip.toStdString();
    EXPECT_TRUE(rawTip.contains(QStringLiteral("gyro"))) << rawTip.toStdString();

    // The azimuth-error view: station 7 (MD 1200 m) with its σ; Qt's tooltip event shows it.
    auto* azimuth = qobject_cast<views::AzimuthErrorView*>(o.window.viewByName("azimuth-error"));
    ASSERT_NE(azimuth, nullptr);
    o.window.viewTabs().setCurrentWidget(azimuth);
    azimuth->renderImage();
    const QPoint onStation = azimuth->stationPosition(6).toPoint();
    const QString azimuthTip = azimuth->toolTipAt(onStation);
    EXPECT_TRUE(azimuthTip.startsWith(QStringLiteral("Station 7\nMD 1200.00 m")))
        << azimuthTip.toStdString();
    EXPECT_TRUE(azimuthTip.contains(QStringLiteral("azimuth σ"))) << azimuthTip.toStdString();
    EXPECT_TRUE(azimuth->toolTipAt(QPoint(3, 3)).isEmpty());
    QHelpEvent azimuthHelp(QEvent::ToolTip, onStation,
                           azimuth->vtkWidget()->mapToGlobal(onStation));
    QApplication::sendEvent(azimuth->vtkWidget(), &azimuthHelp);
    EXPECT_EQ(QToolTip::text(), azimuthTip);
    QToolTip::hideText();

    // The rose: the marker's station, its MD and its angle.
    auto* rose = qobject_cast<views::WhipstockView*>(o.window.viewByName("whipstock"));
    ASSERT_NE(rose, nullptr);
    o.window.viewTabs().setCurrentWidget(rose);
    rose->renderImage();
    const views::RoseMarker& m = rose->scene().markers().front();
    const QPoint onMarker = rose->markerPosition(m.station).toPoint();
    const QString roseTip = rose->toolTipAt(onMarker);
    EXPECT_TRUE(roseTip.startsWith(QStringLiteral("Station %1\nMD ").arg(m.station + 1)))
        << roseTip.toStdString();
    EXPECT_TRUE(roseTip.contains(QStringLiteral("° ± "))) << roseTip.toStdString();
    QHelpEvent roseHelp(QEvent::ToolTip, onMarker, rose->vtkWidget()->mapToGlobal(onMarker));
    QApplication::sendEvent(rose->vtkWidget(), &roseHelp);
    EXPECT_EQ(QToolTip::text(), roseTip);
    QToolTip::hideText();
}

TEST(Interaction, ContextMenusAndTheCopyOfRows) {
    Opened o;
    QTableView& table = o.window.stationTable();
    table.selectRow(1);
    table.selectionModel()->select(o.window.stationModel().index(2, 0),
                                   QItemSelectionModel::Select | QItemSelectionModel::Rows);
    QMenu* menu = o.window.contextMenuFor(
        &table, table.visualRect(o.window.stationModel().index(2, 1)).center());
    QStringList texts;
    for (QAction* a : menu->actions())
        texts << a->text();
    EXPECT_TRUE(texts.contains(QStringLiteral("&Copy the selected rows")))
        << texts.join('|').toStdString();
    EXPECT_TRUE(texts.contains(QStringLiteral("Station 3"))) << texts.join('|').toStdString();
    menu->actions().front()->trigger();
    menu->close();
    const QStringList lines = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 3) << QApplication::clipboard()->text().toStdString();
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("#\tStatus\tMD, m")));
    EXPECT_TRUE(lines[1].startsWith(QStringLiteral("2\tok\t200.00\t")));
    EXPECT_TRUE(lines[2].startsWith(QStringLiteral("3\tok\t400.00\t")));
    EXPECT_EQ(lines[1].count('\t'), o.window.stationModel().columnCount() - 1);

    // Ctrl+C does the same from the table.
    QApplication::clipboard()->clear();
    table.setFocus();
    o.window.findChild<QAction*>(QStringLiteral("copyRows"))->trigger();
    EXPECT_EQ(QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts).size(), 3);

    auto* plan = qobject_cast<views::RunView*>(o.window.viewByName("plan"));
    QMenu* viewMenu = o.window.contextMenuFor(plan);
    auto* reset = viewMenu->findChild<QAction*>(QStringLiteral("resetZoom"));
    ASSERT_NE(reset, nullptr);
    viewMenu->close();
    // A right click without a drag opens it.
    o.window.viewTabs().setCurrentWidget(plan);
    plan->renderImage();
    QTest::mouseClick(plan->vtkWidget(), Qt::RightButton, Qt::NoModifier, QPoint(200, 150));
    test::settle(100);
    auto* popup = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    ASSERT_NE(popup, nullptr) << "no context menu";
    EXPECT_EQ(popup->objectName(), QStringLiteral("viewMenu"));
    popup->close();
}

TEST(Interaction, ThePassportPrintsToAPdfPrinter) {
    Opened o;
    const QString pdf = QDir::temp().filePath(QStringLiteral("apsida-gui-print.pdf"));
    QFile::remove(pdf);
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setOutputFileName(pdf);
    ASSERT_TRUE(o.window.printPassport(printer)) << o.window.statusText().toStdString();
    QFile f(pdf);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF-"));
    EXPECT_GT(bytes.size(), 20000);
    EXPECT_GE(bytes.count("/Type /Page\n") + bytes.count("/Type /Page "), 2) << "pages";
    EXPECT_EQ(printer.pageLayout().orientation(), QPageLayout::Landscape);
}

TEST(Interaction, TheToolbarHoldsTheEverydayActions) {
    Opened o;
    auto* bar = o.window.findChild<QToolBar*>(QStringLiteral("mainToolBar"));
    ASSERT_NE(bar, nullptr);
    QStringList names;
    for (QAction* a : bar->actions())
        names << a->objectName();
    for (const char* n : {"open", "reprocess", "exportAll", "passport", "print", "wellData"})
        EXPECT_TRUE(names.contains(QString::fromLatin1(n))) << n;
    EXPECT_EQ(o.window.findChild<QAction*>(QStringLiteral("reprocess"))->shortcut(),
              QKeySequence(Qt::Key_F5));
    const auto log = o.window.document().logPointer();
    o.window.findChild<QAction*>(QStringLiteral("reprocess"))->trigger();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_NE(o.window.document().logPointer(), log) << "the log was read again";
    EXPECT_EQ(o.window.stationModel().rowCount(), 14);
}

}  // namespace
}  // namespace apsida::app
