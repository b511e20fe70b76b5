#include "Processor.h"

#include <QMetaObject>
#include <exception>

#include "io/InputError.h"

namespace apsida::app {

Processor::Processor(QObject* parent) : QObject(parent) {}

Processor::~Processor() {
    cancel_ = true;
    join();
}

void Processor::join() {
    if (worker_.joinable())
        worker_.join();
}

void Processor::cancel() {
    cancel_ = true;
}

void Processor::reportLogRead(std::shared_ptr<const io::RawLogFile> log) {
    QMetaObject::invokeMethod(
        this,
        [this, log = std::move(log)] {
            if (busy_ && !cancel_.load())
                emit logRead(log);
        },
        Qt::QueuedConnection);
}

bool Processor::start(Job job) {
    if (busy_)
        return false;
    join();
    busy_ = true;
    cancel_ = false;
    // Queued calls with `this` as their context are dropped by Qt once it is destroyed, and the
    // destructor joins the thread: the worker never outlives the processor.
    worker_ = std::thread([this, job = std::move(job)] {
        const core::ProgressCallback report = [this](double done) {
            QMetaObject::invokeMethod(
                this, [this, done] { emit progress(done); }, Qt::QueuedConnection);
            return !cancel_.load();
        };
        std::shared_ptr<RunOutcome> outcome;
        QString message;
        bool badInput = false;
        try {
            outcome = std::make_shared<RunOutcome>(job(report));
        } catch (const io::InputError& e) {
            message = QString::fromStdString(e.what());
            badInput = true;
        } catch (const std::exception& e) {
            message = QString::fromStdString(e.what());
        }
        // Cancel asked for: the outcome is dropped even when the job got to its end first (the
        // user's word stands; the run on screen stays).
        const bool cancelled = cancel_.load();
        if (cancelled)
            outcome.reset();
        QMetaObject::invokeMethod(
            this,
            [this, outcome, message, badInput, cancelled] {
                busy_ = false;
                if (outcome)
                    emit finished(outcome);
                else
                    emit failed(message, badInput, cancelled);
            },
            Qt::QueuedConnection);
    });
    return true;
}

}  // namespace apsida::app
