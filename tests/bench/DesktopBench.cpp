// apsida_desktop_bench: the desktop's speed as a user feels it, on the real main window under an X
// server (Xvfb: DISPLAY=:77). Not a test: it prints figures for docs/PERFORMANCE.md ("Desktop:
// first view and pan/zoom"); scripts/bench-desktop.sh runs it.
//
//   apsida_desktop_bench first-view LOG [--view NAME]
//       starts as `apsida LOG` does (the window shown, the file opened at once) with the view NAME
//       (default raw-log; trajectory, plan, …) as the current tab, as a user who left it there,
//       and prints the milliseconds from the process's start (the kernel's start time of the
//       process) and from the open call to: the window's first frame, the first frame of the
//       view with the log's data on it, the end of the processing, and the view's first frame
//       after it (the raw log: stations shaded). Exits after that frame.
//   apsida_desktop_bench pan-zoom LOG [--steps N]
//       opens LOG, waits for the processing, shows the raw-log view (the whole log) and scripts N
//       frames each of: a pan of the whole log (a left-button drag, 4 px a frame, there and
//       back), a zoom (the wheel at the centre, in then out), and a pan of a 10-minute range. Each
//       frame is one mouse or wheel event through the widget to VTK's chart and the time until
//       that frame was swapped on screen (VtkWidget::frameSwapped). Prints per phase and in
//       all the frame time's mean, median and 95th percentile and the frames per second.

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QWheelEvent>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numeric>
#include <string>
#include <vector>

#include "MainWindow.h"
#include "core/base/Decimation.h"
#include "views/RawLogView.h"
#include "views/VtkWidget.h"

namespace {

using apsida::app::MainWindow;
using apsida::views::RawLogView;

/// Milliseconds since the process started (the kernel's start time, clock ticks since boot, against
/// CLOCK_BOOTTIME): the dynamic loader's and the static constructors' time included.
double sinceProcessStartMs() {
    char text[1024] = {};
    if (FILE* f = std::fopen("/proc/self/stat", "r")) {
        const std::size_t got = std::fread(text, 1, sizeof text - 1, f);
        text[got] = 0;
        std::fclose(f);
    }
    // Field 22 (starttime) counts from the field after the command's closing parenthesis.
    const char* p = std::strrchr(text, ')');
    for (int field = 2; p && field < 22; ++field)
        p = std::strchr(p + 1, ' ');
    const double start =
        p ? std::strtod(p + 1, nullptr) / static_cast<double>(sysconf(_SC_CLK_TCK)) : 0.0;
    timespec now{};
    clock_gettime(CLOCK_BOOTTIME, &now);
    return (static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec) - start) *
           1000.0;
}

struct Stats {
    double mean = 0, median = 0, p95 = 0, fps = 0;
};

Stats statsOf(std::vector<double> ms) {
    Stats s;
    if (ms.empty())
        return s;
    std::sort(ms.begin(), ms.end());
    s.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    s.median = ms[ms.size() / 2];
    s.p95 = ms[std::min(ms.size() - 1,
                        static_cast<std::size_t>(0.95 * static_cast<double>(ms.size())))];
    s.fps = s.mean > 0 ? 1000.0 / s.mean : 0;
    return s;
}

/// The process's CPU time so far (every thread: the GUI's and the software rasteriser's) [ms].
double cpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return 1e3 * (static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec)) +
           1e-3 * (static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec));
}

void printStats(const char* what, const std::vector<double>& ms, double cpu) {
    const Stats s = statsOf(ms);
    std::printf(
        "%-28s %4zu frames: mean %5.1f ms, median %5.1f ms, p95 %5.1f ms, %5.1f fps; "
        "CPU %5.1f ms/frame\n",
        what, ms.size(), s.mean, s.median, s.p95, s.fps,
        ms.empty() ? 0.0 : cpu / static_cast<double>(ms.size()));
}

RawLogView* rawLogOf(MainWindow& w) {
    return qobject_cast<RawLogView*>(w.viewByName(QStringLiteral("raw-log")));
}

bool hasCurves(RawLogView* raw) {
    return raw->scene().chartCount() > 0 &&
           !raw->scene().displayed(apsida::views::RawCurve::Gyro).value.empty();
}

int firstView(const QString& log, const QString& viewName, double mainMs) {
    QElapsedTimer sinceOpen;
    MainWindow w;
    w.setProperty("quiet", true);  // a warning box would wait for a click
    auto* view = qobject_cast<apsida::views::RunView*>(w.viewByName(viewName));
    if (!view) {
        std::fprintf(stderr, "apsida_desktop_bench: no view '%s'\n", qPrintable(viewName));
        return 2;
    }
    w.viewTabs().setCurrentWidget(view);
    auto* raw = rawLogOf(w);
    double windowFrame = -1, dataFrame = -1, processedAt = -1, afterFrame = -1;
    double fromOpenData = -1, fromOpenProcessed = -1, fromOpenAfter = -1;
    bool processed = false, ok = false;
    QObject::connect(&w, &MainWindow::processed, [&](bool success) {
        processed = true;
        ok = success;
        processedAt = sinceProcessStartMs();
        fromOpenProcessed = static_cast<double>(sinceOpen.nsecsElapsed()) * 1e-6;
        if (!success)
            QApplication::exit(1);
    });
    QObject::connect(view->vtkWidget(), &apsida::views::VtkWidget::frameSwapped, [&] {
        const double now = sinceProcessStartMs();
        const double open = static_cast<double>(sinceOpen.nsecsElapsed()) * 1e-6;
        if (windowFrame < 0)
            windowFrame = now;
        const bool data = view == raw ? hasCurves(raw) : processed;
        if (data && dataFrame < 0) {
            dataFrame = now;
            fromOpenData = open;
        }
        if (processed && afterFrame < 0) {
            afterFrame = now;
            fromOpenAfter = open;
            QTimer::singleShot(0, [] { QApplication::exit(0); });
        }
    });
    w.show();
    sinceOpen.start();
    if (!w.openFile(log))
        return 1;
    const double openCalled = sinceProcessStartMs();
    const int rc = QApplication::exec();
    if (rc != 0 || !ok) {
        std::fprintf(stderr, "apsida_desktop_bench: the log was not processed\n");
        return 1;
    }
    std::printf("first view of %s, view %s (ms from the process's start; from the open call)\n",
                qPrintable(log), qPrintable(viewName));
    std::printf("main() entered                       %7.0f\n", mainMs);
    std::printf("open called                          %7.0f\n", openCalled);
    std::printf("the view's first frame               %7.0f\n", windowFrame);
    std::printf("the view's first frame with data     %7.0f  (%.0f from the open)\n", dataFrame,
                fromOpenData);
    std::printf("processing done                      %7.0f  (%.0f)\n", processedAt,
                fromOpenProcessed);
    std::printf("the view's first frame after it      %7.0f  (%.0f)\n", afterFrame, fromOpenAfter);
    std::printf("first_view_ms %.0f\n", dataFrame);
    return 0;
}

/// Sends an event to the widget and waits until the frame it causes is on screen; milliseconds.
template <typename Send>
double frame(apsida::views::VtkWidget* gl, Send&& send) {
    bool swapped = false;
    const auto c =
        QObject::connect(gl, &apsida::views::VtkWidget::frameSwapped, [&] { swapped = true; });
    QElapsedTimer t;
    t.start();
    send();
    gl->requestRender();
    while (!swapped)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 5);
    QObject::disconnect(c);
    return static_cast<double>(t.nsecsElapsed()) * 1e-6;
}

int panZoom(const QString& log, int steps) {
    MainWindow w;
    w.setProperty("quiet", true);
    auto* raw = rawLogOf(w);
    w.viewTabs().setCurrentWidget(raw);
    w.show();
    bool done = false, ok = false;
    QObject::connect(&w, &MainWindow::processed, [&](bool success) {
        done = true;
        ok = success;
    });
    if (!w.openFile(log))
        return 1;
    while (!done)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
    if (!ok) {
        std::fprintf(stderr, "apsida_desktop_bench: the log was not processed\n");
        return 1;
    }
    auto* gl = raw->vtkWidget();
    raw->resetView();
    frame(gl, [] {});
    frame(gl, [] {});
    // Left alone, a view draws nothing (no frame asks for the next one).
    int idle = 0;
    const auto counting =
        QObject::connect(gl, &apsida::views::VtkWidget::frameSwapped, [&idle] { ++idle; });
    QElapsedTimer rest;
    rest.start();
    while (rest.elapsed() < 1000)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
    QObject::disconnect(counting);
    std::printf("frames drawn in 1 s left alone: %d\n", idle);
    // Inside the gyro track (the top one): 20 px below its top edge, half-way across.
    QPointF centre(0.5 * gl->width(), 0.0);
    for (int y = 0; y < gl->height(); ++y)
        if (raw->timeAt(QPoint(gl->width() / 2, y))) {
            centre.setY(y + 20.0);
            break;
        }
    std::printf("raw-log view %dx%d px, %.0f s of log shown\n", gl->width(), gl->height(),
                raw->timeRange()[1] - raw->timeRange()[0]);
    const auto mouse = [gl](QEvent::Type type, QPointF at, Qt::MouseButtons buttons,
                            Qt::MouseButton button) {
        QMouseEvent e(type, at, gl->mapToGlobal(at), button, buttons, Qt::NoModifier);
        QApplication::sendEvent(gl, &e);
    };
    const auto pan = [&](int n, std::vector<double>& out) {
        QPointF at = centre;
        mouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        for (int k = 0; k < n; ++k) {
            at += QPointF(k < n / 2 ? 4.0 : -4.0, 0.0);
            out.push_back(
                frame(gl, [&] { mouse(QEvent::MouseMove, at, Qt::LeftButton, Qt::NoButton); }));
        }
        mouse(QEvent::MouseButtonRelease, at, Qt::NoButton, Qt::LeftButton);
        frame(gl, [] {});
    };
    std::vector<double> redraw, panWhole, zoom, panZoomed;
    double cpu[4] = {};
    double c0 = cpuMs();
    for (int k = 0; k < steps; ++k)
        redraw.push_back(frame(gl, [] {}));
    cpu[0] = cpuMs() - c0;
    c0 = cpuMs();
    pan(steps, panWhole);
    cpu[1] = cpuMs() - c0;
    c0 = cpuMs();
    for (int k = 0; k < steps; ++k)
        zoom.push_back(frame(gl, [&] {
            const int delta = k < steps / 2 ? 120 : -120;
            QWheelEvent e(centre, gl->mapToGlobal(centre), QPoint(), QPoint(0, delta), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(gl, &e);
        }));
    cpu[2] = cpuMs() - c0;
    const double mid = 0.5 * (raw->scene().fullRange()[0] + raw->scene().fullRange()[1]);
    raw->setTimeRange(mid - 300.0, mid + 300.0);
    frame(gl, [] {});
    c0 = cpuMs();
    pan(steps, panZoomed);
    cpu[3] = cpuMs() - c0;
    std::vector<double> all = panWhole;
    all.insert(all.end(), zoom.begin(), zoom.end());
    all.insert(all.end(), panZoomed.begin(), panZoomed.end());
    printStats("redraw, nothing changed", redraw, cpu[0]);
    printStats("pan, the whole log", panWhole, cpu[1]);
    printStats("zoom (wheel in, then out)", zoom, cpu[2]);
    printStats("pan, 10 minutes shown", panZoomed, cpu[3]);
    printStats("pan and zoom", all, cpu[1] + cpu[2] + cpu[3]);
    std::printf("pan_zoom_fps %.1f\n", statsOf(all).fps);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const double mainMs = sinceProcessStartMs();
    apsida::views::VtkWidget::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Apsida"));
    QApplication::setOrganizationName(QStringLiteral("Apsida"));
    // A settings store of its own: the user's layout neither moves the window nor is changed.
    QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
    const QStringList args = QApplication::arguments();
    const auto option = [&](const QString& name, const QString& fallback) {
        const qsizetype i = args.indexOf(name);
        return i >= 0 && i + 1 < args.size() ? args[i + 1] : fallback;
    };
    if (args.size() < 3) {
        std::fprintf(stderr,
                     "usage: apsida_desktop_bench first-view LOG [--view NAME]\n"
                     "       apsida_desktop_bench pan-zoom LOG [--steps N]\n");
        return 2;
    }
    if (args[1] == QStringLiteral("first-view"))
        return firstView(args[2], option(QStringLiteral("--view"), QStringLiteral("raw-log")),
                         mainMs);
    if (args[1] == QStringLiteral("pan-zoom"))
        return panZoom(args[2], option(QStringLiteral("--steps"), QStringLiteral("100")).toInt());
    std::fprintf(stderr, "apsida_desktop_bench: unknown mode %s\n", argv[1]);
    return 2;
}
