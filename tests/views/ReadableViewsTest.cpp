// Readable views (issue 15, item 5), under Xvfb: no two texts a view draws overlap — the 3D view's
// labels (SceneLabels) at its default size, at 1280×800 and 640×400 and with the camera turned,
// the 2D charts' strings as their context device recorded them (VtkView::textBoxes); every
// raw-log track carries several value ticks; the station shading keeps its colours on zoom.

#include <gtest/gtest.h>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>

#include <QApplication>
#include <QMouseEvent>
#include <algorithm>
#include <map>

#include "ViewTestSupport.h"
#include "views/PlanView.h"
#include "views/RawLogView.h"
#include "views/SectionView.h"
#include "views/TrajectoryView.h"
#include "views/VtkWidget.h"
#include "views/WhipstockView.h"

namespace apsida::views {
namespace {

std::string overlapText(const std::vector<TextBox>& boxes) {
    const auto pair = firstOverlap(boxes);
    if (!pair)
        return {};
    const TextBox& a = boxes[pair->first];
    const TextBox& b = boxes[pair->second];
    return ("'" + a.text + "' over '" + b.text + "'").toStdString();
}

void drag(QWidget* w, QPointF from, QPointF to) {
    const auto send = [w](QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
        QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
        QApplication::sendEvent(w, &e);
    };
    send(QEvent::MouseButtonPress, from, Qt::LeftButton);
    for (int k = 1; k <= 8; ++k)
        send(QEvent::MouseMove, from + (to - from) * k / 8.0, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, to, Qt::NoButton);
}

TEST(ReadableViews, TheThreeDLabelsNeverCollide) {
    for (const char* scenario : {"stations", "bystrinskoye"}) {
        const auto& sample = test::sampleRun(scenario, 10.0);
        for (const QSize size : {QSize(1280, 800), QSize(640, 400)}) {
            TrajectoryView view;
            view.setRun(sample.processed, sample.simulation.log);
            view.renderImage(size);
            view.renderImage(size);
            auto boxes = view.textBoxes();
            EXPECT_GE(boxes.size(), size.width() > 1000 ? 12U : 6U) << scenario;
            EXPECT_EQ(overlapText(boxes), "") << scenario << " " << size.width();
            // Turned and looked at from above: still none.
            for (int turn = 0; turn < 3; ++turn) {
                drag(view.vtkWidget(), QPointF(size.width() / 2.0, size.height() / 2.0),
                     QPointF(size.width() / 2.0 + 120, size.height() / 2.0 - 60 * turn));
                const QImage image = view.renderImage(size);
                if (turn == 2)
                    test::savePng(image, std::string("readable-3d-") + scenario + "-" +
                                             std::to_string(size.width()));
                boxes = view.textBoxes();
                EXPECT_EQ(overlapText(boxes), "") << scenario << " turn " << turn;
            }
        }
    }
}

TEST(ReadableViews, TheChartsDrawNoTextOverAnother) {
    const auto& sample = test::sampleRun("stations", 10.0);
    PlanView plan;
    SectionView section;
    RawLogView raw;
    WhipstockView whipstock;
    std::vector<std::pair<const char*, RunView*>> views = {
        {"plan", &plan}, {"section", &section}, {"raw-log", &raw}, {"whipstock", &whipstock}};
    for (auto& [name, view] : views) {
        view->setRun(sample.processed, sample.simulation.log);
        for (const QSize size : {QSize(1280, 800), QSize(900, 560)}) {
            view->renderImage(size);
            view->renderImage(size);
            const auto boxes = view->textBoxes();
            EXPECT_GT(boxes.size(), 5U) << name << ": the recorder saw no text";
            EXPECT_EQ(overlapText(boxes), "") << name << " " << size.width();
            // The recorded boxes are where the text is: the time axis's title under the last
            // track, the plan's east title along the bottom, inside the widget, a line high.
            const QString title = view == &raw    ? QStringLiteral("Time, s")
                                  : view == &plan ? QStringLiteral("East, m")
                                                  : QString();
            if (!title.isEmpty()) {
                const auto it = std::find_if(boxes.begin(), boxes.end(),
                                             [&](const TextBox& b) { return b.text == title; });
                ASSERT_NE(it, boxes.end()) << name;
                EXPECT_GT(it->rect.top(), 0.85 * view->height()) << name;
                EXPECT_LE(it->rect.bottom(), view->height() + 1.0) << name;
                EXPECT_GT(it->rect.height(), 8.0);
                EXPECT_LT(it->rect.height(), 30.0);
            }
        }
    }
}

TEST(ReadableViews, EveryRawLogTrackHasSeveralTicksAndTheShadingKeepsItsColours) {
    const auto& sample = test::sampleRun("stations", 10.0);
    RawLogView view;
    view.setRun(sample.processed, sample.simulation.log);
    const QImage full = view.renderImage(QSize(1280, 800));
    const RawLogScene& scene = view.scene();
    ASSERT_GE(scene.chartCount(), 4U);
    for (std::size_t k = 0; k < scene.chartCount(); ++k) {
        vtkDoubleArray* ticks = scene.chart(k)->GetAxis(vtkAxis::LEFT)->GetTickPositions();
        ASSERT_NE(ticks, nullptr);
        EXPECT_GE(ticks->GetNumberOfTuples(), 3) << "track " << k;
    }
    // The shading's colours: the two opaque band colours, the same at any zoom.
    const auto shades = [](const QImage& image) {
        std::map<QRgb, int> counts;
        const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
        for (int y = 0; y < rgb.height(); ++y)
            for (int x = 0; x < rgb.width(); ++x) {
                const QRgb c = rgb.pixel(x, y);
                if (qBlue(c) > qRed(c) + 15 && qBlue(c) > 200 && qRed(c) > 150)
                    ++counts[c & 0xffffffu];
            }
        std::vector<std::pair<int, QRgb>> top;
        for (const auto& [c, n] : counts)
            top.emplace_back(n, c);
        std::sort(top.rbegin(), top.rend());
        return std::vector<QRgb>{top.at(0).second, top.at(1).second};
    };
    const auto before = shades(full);
    const auto& st = sample.processed.run.point.stations[3].segment;
    view.setTimeRange(st.startTime - 20.0, st.endTime + 20.0);
    const QImage zoomed = view.renderImage(QSize(1280, 800));
    test::savePng(zoomed, "readable-raw-log-zoomed");
    auto after = shades(zoomed);
    auto sorted = before;
    std::sort(sorted.begin(), sorted.end());
    std::sort(after.begin(), after.end());
    EXPECT_EQ(after, sorted) << "the shading changed its colour on zoom";
    EXPECT_EQ(sorted, (std::vector<QRgb>{qRgb(200, 216, 243) & 0xffffffu,
                                         qRgb(226, 235, 249) & 0xffffffu}));
}

}  // namespace
}  // namespace apsida::views
