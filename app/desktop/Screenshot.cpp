#include "Screenshot.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QImage>
#include <QRegularExpression>
#include <QSaveFile>
#include <QTabWidget>
#include <QTableView>
#include <QThread>
#include <QWindow>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>

#include "MainWindow.h"
#include "RunDocument.h"
#include "core/base/Units.h"
#include "io/InputError.h"
#include "io/StaticRecordAnalysis.h"
#include "views/AllanView.h"
#include "views/AzimuthErrorView.h"
#include "views/ContinuousTableModel.h"
#include "views/PlanView.h"
#include "views/RawLogView.h"
#include "views/SectionView.h"
#include "views/StationTableModel.h"
#include "views/TrajectoryView.h"
#include "views/VtkWidget.h"
#include "views/WhipstockView.h"

namespace apsida::app {

namespace {

// What QTest::qWaitForWindowExposed did, without linking the test library into the shipped
// program: events are processed until the window system shows the widget, 5 s at most.
bool waitForExposed(QWidget& widget) {
    constexpr qint64 timeoutMs = 5000;
    QElapsedTimer timer;
    timer.start();
    while (true) {
        if (const QWindow* window = widget.windowHandle(); window && window->isExposed())
            return true;
        if (timer.elapsed() >= timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(10);
    }
}

std::unique_ptr<views::RunView> makeView(const QString& name) {
    if (name == QStringLiteral("trajectory"))
        return std::make_unique<views::TrajectoryView>();
    if (name == QStringLiteral("plan"))
        return std::make_unique<views::PlanView>();
    if (name == QStringLiteral("section"))
        return std::make_unique<views::SectionView>();
    if (name == QStringLiteral("azimuth-error"))
        return std::make_unique<views::AzimuthErrorView>();
    if (name == QStringLiteral("whipstock"))
        return std::make_unique<views::WhipstockView>();
    if (name == QStringLiteral("raw-log"))
        return std::make_unique<views::RawLogView>();
    return nullptr;
}

/// Writes the PNG whole or not at all.
bool savePng(const QImage& image, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return false;
    if (!image.save(&file, "PNG"))
        return false;
    return file.commit();
}

/// Runs `load`; a refused input prints its FILE:LINE message and gives 2, any other failure 1
/// (the CLI's exit codes); 0 when it loaded.
template <class Load>
int loadReporting(Load&& load) {
    try {
        load();
    } catch (const io::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "apsida: %s\n", e.what());
        return 1;
    }
    return 0;
}

int writeImage(const QImage& image, const QString& output) {
    if (image.isNull()) {
        std::fprintf(stderr, "apsida: the view could not be rendered (is there a display?)\n");
        return 1;
    }
    if (!savePng(image, output)) {
        std::fprintf(stderr, "apsida: %s: cannot write the image\n", qPrintable(output));
        return 1;
    }
    return 0;
}

/// `allan`: the Allan deviation of the input's gyro (a static record, not processed), as Tools ▸
/// Allan deviation shows it.
int allanScreenshot(const QString& input, QSize size, const QString& output) {
    io::StaticRecordAnalysis analysis;
    if (const int failed =
            loadReporting([&] { analysis = io::analyseStaticRecord(input.toStdString()); }))
        return failed;
    views::AllanView view;
    view.setAnalysis(analysis);
    return writeImage(view.renderImage(size), output);
}

/// `window`: the whole main window at its size, as a user sees it after opening the input (the
/// continuous table shown for a run with continuous points).
int windowScreenshot(const QString& input, QSize size, const QString& output) {
    // A store of its own: the user's remembered layout and defaults do not move the picture.
    QCoreApplication::setOrganizationName(QStringLiteral("ApsidaScreenshot"));
    MainWindow window;
    window.setProperty("quiet", true);
    window.resize(size);
    window.show();
    if (!waitForExposed(window)) {
        std::fprintf(stderr, "apsida: no display to render on\n");
        return 1;
    }
    bool ok = false, done = false;
    QObject::connect(&window, &MainWindow::processed, &window, [&](bool success) {
        ok = success;
        done = true;
    });
    if (!window.openFile(input))
        return 1;
    QElapsedTimer timer;
    timer.start();
    while (!done && timer.elapsed() < 120000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (!ok) {
        std::fprintf(stderr, "apsida: %s: %s\n", qPrintable(input),
                     qPrintable(window.statusText()));
        return 2;
    }
    if (window.continuousModel().rowCount() > 0)
        window.tableTabs().setCurrentIndex(1);
    // A near-vertical run (every station below 5°, the whipstock's case): its rose.
    const auto& stations = window.document().run().run.point.stations;
    const bool nearVertical =
        !stations.empty() && std::all_of(stations.begin(), stations.end(), [](const auto& s) {
            return s.ok && s.result && s.result->inclination.value < 5.0 * core::units::kDegree;
        });
    if (nearVertical)
        window.viewTabs().setCurrentWidget(window.viewByName(QStringLiteral("whipstock")));
    for (int i = 0; i < 20; ++i) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(20);
    }
    return writeImage(views::VtkWidget::grabWithScenes(&window), output);
}

}  // namespace

int takeScreenshot(const ScreenshotRequest& r) {
    const QRegularExpression sizePattern(QStringLiteral("^(\\d{2,5})x(\\d{2,5})$"));
    const auto match = sizePattern.match(r.sizeText);
    if (!match.hasMatch()) {
        std::fprintf(stderr, "apsida: --size must be WxH, got '%s'\n", qPrintable(r.sizeText));
        return 2;
    }
    const QSize size(match.captured(1).toInt(), match.captured(2).toInt());
    const bool table = r.view == QStringLiteral("stations");
    const bool allan = r.view == QStringLiteral("allan");
    const bool window = r.view == QStringLiteral("window");
    std::unique_ptr<views::RunView> view = table || allan || window ? nullptr : makeView(r.view);
    if (!table && !allan && !window && !view) {
        std::fprintf(stderr,
                     "apsida: unknown view '%s' (trajectory, plan, section, azimuth-error, "
                     "whipstock, raw-log, stations, allan, window)\n",
                     qPrintable(r.view));
        return 2;
    }
    if (window)
        return windowScreenshot(r.input, size, r.output);
    if (allan && !r.inputGiven) {
        // The bundled sample is a station log: its frame turns, its Allan deviation means nothing.
        std::fprintf(stderr, "apsida: --view allan needs a static record (LOG.las) as its input\n");
        return 2;
    }
    if (allan)
        return allanScreenshot(r.input, size, r.output);
    RunOutcome outcome;
    if (const int failed = loadReporting([&] { outcome = loadAndProcess(r.input, {}, {}); }))
        return failed;
    if (outcome.needsLatitude) {
        std::fprintf(stderr, "%s: no latitude: ~W LATI is missing; give one in a project\n",
                     qPrintable(r.input));
        return 2;
    }
    QImage image;
    if (table) {
        views::StationTableModel model;
        model.setRun(&outcome.run->result, outcome.run->overrides);
        QTableView tableView;
        tableView.setModel(&model);
        tableView.verticalHeader()->hide();
        tableView.setAlternatingRowColors(true);
        tableView.resize(size);
        tableView.resizeColumnsToContents();
        tableView.horizontalHeader()->setStretchLastSection(true);
        tableView.show();
        if (!waitForExposed(tableView)) {
            std::fprintf(stderr, "apsida: no display to render on\n");
            return 1;
        }
        image = tableView.grab().toImage();
    } else {
        if (auto* azimuth = qobject_cast<views::AzimuthErrorView*>(view.get()))
            azimuth->setTruth(outcome.run->truth);
        view->setRun(outcome.run->result, outcome.run->log->log);
        image = view->renderImage(size);
    }
    return writeImage(image, r.output);
}

}  // namespace apsida::app
