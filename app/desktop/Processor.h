#pragma once
// Runs one processing job at a time on a worker thread: progress and the outcome come back to the
// GUI thread as signals; cancel() asks the job to stop at its next progress report.

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include "RunDocument.h"

namespace apsida::app {

class Processor : public QObject {
    Q_OBJECT
  public:
    using Job = std::function<RunOutcome(const core::ProgressCallback&)>;

    explicit Processor(QObject* parent = nullptr);
    ~Processor() override;

    /// Starts the job; false when one is running already.
    bool start(Job job);
    void cancel();
    [[nodiscard]] bool busy() const { return busy_; }
    /// Called by a job on the worker once its log is read: logRead is emitted on the GUI thread
    /// (unless the job was cancelled by then), so that the log is shown while it is processed.
    void reportLogRead(std::shared_ptr<const io::RawLogFile> log);

  signals:
    void progress(double done);
    /// The job's log, read and not yet processed (reportLogRead).
    void logRead(std::shared_ptr<const apsida::io::RawLogFile> log);
    void finished(std::shared_ptr<apsida::app::RunOutcome> outcome);
    /// badInput: the file was refused (io::InputError); cancelled: the user stopped it.
    void failed(QString message, bool badInput, bool cancelled);

  private:
    void join();
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool busy_ = false;
};

}  // namespace apsida::app
