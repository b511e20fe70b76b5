#pragma once
// What the desktop's GUI tests share: waiting for the window's jobs, a window with the bundled
// sample open, driving the modal dialogs the window opens (found as the active modal widget,
// answered from a timer while their event loop runs), and a clean application settings store.

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <functional>
#include <memory>

#include <filesystem>
#include <map>
#include <string>

#include "MainWindow.h"
#include "core/simulation/SimulationScenarios.h"
#include "io/RawLogWriter.h"
#include "views/StationTableModel.h"

namespace apsida::app::test {

inline const QString kSample = QStringLiteral(APSIDA_RESOURCES_DIR "/samples/sample-stations.las");

/// A scenario of the simulator ("bystrinskoye": a continuous run; "whipstock") written as a raw
/// log once per test program, as `apsida-cli simulate` writes it; its path.
inline QString simulatedLog(const std::string& scenario) {
    static std::map<std::string, QString> written;
    if (const auto it = written.find(scenario); it != written.end())
        return it->second;
    const auto settings = core::scenarioSettings(scenario).value();
    const auto simulation = core::makeScenario(scenario, settings).value().simulate().value();
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("apsida-gui-" + scenario + ".las");
    io::writeRawLog(path.string(), simulation.log);
    return written[scenario] = QString::fromStdString(path.string());
}

/// Waits for the job the window runs to end; true when it succeeded.
inline bool waitProcessed(MainWindow& w, int timeoutMs = 60000) {
    QSignalSpy spy(&w, &MainWindow::processed);
    if (!w.busy())
        return false;
    if (!spy.wait(timeoutMs))
        return false;
    return spy.takeFirst().at(0).toBool();
}

inline QString cell(MainWindow& w, int row, int column, int role = Qt::DisplayRole) {
    auto& model = w.stationModel();
    return model.data(model.index(row, column), role).toString();
}

/// The application's settings emptied (the remembered layout, defaults, recent files), so each
/// test starts as a first start.
inline void freshSettings() {
    QSettings().clear();
    QSettings().sync();
}

struct Opened {
    MainWindow window;
    explicit Opened(const QString& path = kSample) {
        window.setProperty("quiet", true);  // no warning boxes (the prompts still ask)
        window.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&window));
        EXPECT_TRUE(window.openFile(path));
        EXPECT_TRUE(waitProcessed(window));
    }
};

/// Answers the next modal widget of type T (and, if given, with this object name) from a timer,
/// while the caller's code runs its exec(): `answer` gets it. `seen()` says whether one came.
template <class T>
class ModalAnswer {
  public:
    ModalAnswer(std::function<void(T*)> answer, QString name = {})
        : answer_(std::move(answer)), name_(std::move(name)), seen_(std::make_shared<bool>(false)) {
        timer_ = std::make_unique<QTimer>();
        timer_->setInterval(20);
        QObject::connect(timer_.get(), &QTimer::timeout, [this] {
            auto* w = qobject_cast<T*>(QApplication::activeModalWidget());
            if (!w || (!name_.isEmpty() && w->objectName() != name_))
                return;
            timer_->stop();
            *seen_ = true;
            answer_(w);
        });
        timer_->start();
    }
    ModalAnswer(const ModalAnswer&) = delete;
    ModalAnswer& operator=(const ModalAnswer&) = delete;
    [[nodiscard]] bool seen() const { return *seen_; }

  private:
    std::function<void(T*)> answer_;
    QString name_;
    std::shared_ptr<bool> seen_;
    std::unique_ptr<QTimer> timer_;
};

/// The unsaved-changes prompt answered with one of its buttons.
inline ModalAnswer<QMessageBox> answerUnsaved(QMessageBox::StandardButton button) {
    return ModalAnswer<QMessageBox>([button](QMessageBox* box) { box->button(button)->click(); },
                                    QStringLiteral("unsavedChanges"));
}

/// Lets queued events run for a while.
inline void settle(int ms = 200) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

}  // namespace apsida::app::test
