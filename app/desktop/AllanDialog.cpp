#include "AllanDialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include <exception>

#include "io/InputError.h"
#include "io/RawLogReader.h"
#include "text/Wording.h"
#include "views/AllanView.h"

namespace apsida::app {

namespace {

/// A value label: selectable (the numbers are copied into reports), named for the tests.
QLabel* valueLabel(const char* name) {
    auto* label = new QLabel;
    label->setObjectName(QString::fromLatin1(name));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

/// In the UI language's locale (not the system's: an English UI on a Russian system writes
/// "2550.00", a Russian one "2550,00"), without group separators, as the rest of the UI writes.
QString number(double v, int decimals) {
    QLocale locale(text::uiLanguage());
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(v, 'f', decimals);
}

}  // namespace

AllanDialog::AllanDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Allan deviation"));

    path_ = new QLineEdit;
    path_->setObjectName(QStringLiteral("record"));
    path_->setPlaceholderText(tr("a raw log (LAS) of the probe standing still"));
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, this, &AllanDialog::browse);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_, 1);
    pathRow->addWidget(browse);

    curve_ = new QComboBox;
    curve_->addItem(tr("GYRO (°/h)"), static_cast<int>(io::StaticCurve::Gyro));
    curve_->addItem(tr("ACCX (mg)"), static_cast<int>(io::StaticCurve::AccX));
    curve_->addItem(tr("ACCY (mg)"), static_cast<int>(io::StaticCurve::AccY));
    curve_->addItem(tr("ACCZ (mg)"), static_cast<int>(io::StaticCurve::AccZ));
    const io::StaticRecordOptions defaults;
    minDwell_ = new QDoubleSpinBox;
    maxDwell_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* box : {minDwell_, maxDwell_}) {
        box->setRange(0.1, 86400.0);
        box->setDecimals(1);
        box->setSuffix(tr(" s"));
    }
    minDwell_->setValue(defaults.minDwell);
    maxDwell_->setValue(defaults.maxDwell);

    auto* inputs = new QFormLayout;
    inputs->addRow(tr("Static record"), pathRow);
    inputs->addRow(tr("Curve"), curve_);
    inputs->addRow(tr("Shortest dwell"), minDwell_);
    inputs->addRow(tr("Longest dwell"), maxDwell_);
    auto* run = new QPushButton(tr("&Compute"));
    run->setDefault(true);
    connect(run, &QPushButton::clicked, this, [this] { compute(); });
    inputs->addRow(run);

    randomWalkName_ = new QLabel(tr("Angle random walk"));
    randomWalk_ = valueLabel("randomWalk");
    biasInstability_ = valueLabel("biasInstability");
    dwell_ = valueLabel("dwell");
    positionSigma_ = valueLabel("positionSigma");
    stationTime_ = valueLabel("stationTime");
    notes_ = valueLabel("notes");
    notes_->setWordWrap(true);
    auto* results = new QGroupBox(tr("Read off the curve"));
    auto* form = new QFormLayout(results);
    form->addRow(randomWalkName_, randomWalk_);
    form->addRow(tr("Bias instability"), biasInstability_);
    form->addRow(tr("Advised dwell per position"), dwell_);
    form->addRow(tr("σ of one position mean"), positionSigma_);
    form->addRow(tr("Station time, %1 positions").arg(defaults.positions), stationTime_);
    form->addRow(notes_);

    staticWarning_ = valueLabel("staticWarning");
    staticWarning_->setWordWrap(true);
    staticWarning_->setStyleSheet(QStringLiteral("color: #a02020"));
    staticWarning_->hide();
    useStretch_ = new QPushButton(tr("Use the longest static stretch"));
    useStretch_->setObjectName(QStringLiteral("useStretch"));
    useStretch_->hide();
    connect(useStretch_, &QPushButton::clicked, this, [this] { computeStaticStretch(); });

    auto* left = new QWidget;
    auto* column = new QVBoxLayout(left);
    column->addLayout(inputs);
    column->addWidget(staticWarning_);
    column->addWidget(useStretch_);
    column->addWidget(results);
    column->addStretch(1);
    view_ = new views::AllanView;
    view_->setObjectName(QStringLiteral("allan"));
    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(left);
    splitter->addWidget(view_);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter, 1);
    layout->addWidget(buttons);
    resize(1150, 650);
}

AllanDialog::~AllanDialog() = default;

void AllanDialog::setInputs(const QString& path, io::StaticCurve curve, double minDwell,
                            double maxDwell) {
    path_->setText(path);
    curve_->setCurrentIndex(curve_->findData(static_cast<int>(curve)));
    minDwell_->setValue(minDwell);
    maxDwell_->setValue(maxDwell);
}

void AllanDialog::browse() {
    const QString start = path_->text().isEmpty() ? QString() : QFileInfo(path_->text()).path();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a static record"), start,
                                                      tr("Raw logs (*.las *.LAS);;All files (*)"));
    if (path.isEmpty())
        return;
    path_->setText(path);
    compute();
}

void AllanDialog::setLog(std::shared_ptr<const io::RawLogFile> log) {
    if (!log)
        return;
    path_->setText(QString::fromStdString(log->path));
    log_ = std::move(log);
    fromDocument_ = true;
    onStretch_ = false;
    analyse(*log_);
}

bool AllanDialog::compute() {
    // The record named in the field: the open log when it is the one, else read anew (a static
    // record rarely carries LATI: not needed here).
    onStretch_ = false;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        if (!log_ || !fromDocument_ || QString::fromStdString(log_->path) != path_->text()) {
            io::RawLogReadOptions read;
            read.requireLatitude = false;
            log_ = std::make_shared<const io::RawLogFile>(
                io::readRawLog(path_->text().toStdString(), read));
            fromDocument_ = false;
        }
    } catch (const io::InputError& e) {
        QApplication::restoreOverrideCursor();
        log_.reset();
        showError(QString::fromStdString(e.what()));
        return false;
    }
    QApplication::restoreOverrideCursor();
    return analyse(*log_);
}

bool AllanDialog::computeStaticStretch() {
    if (!log_ || check_.end <= check_.begin)
        return false;
    // The stretch as a log of its own: its samples, their lines (for the messages), its path.
    io::RawLogFile part;
    part.path = log_->path;
    part.log.site = log_->log.site;
    part.log.probe = log_->log.probe;
    const core::RawSamples& s = log_->log.samples;
    const auto slice = [&](const std::vector<double>& v) {
        return v.size() == s.time.size()
                   ? std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(check_.begin),
                                         v.begin() + static_cast<std::ptrdiff_t>(check_.end))
                   : std::vector<double>{};
    };
    core::RawSamples& p = part.log.samples;
    p.time = slice(s.time);
    p.depth = slice(s.depth);
    p.gyroRate = slice(s.gyroRate);
    p.accelX = slice(s.accelX);
    p.accelY = slice(s.accelY);
    p.accelZ = slice(s.accelZ);
    p.frameAngle = slice(s.frameAngle);
    p.temperature = slice(s.temperature);
    for (std::size_t i = check_.begin; i < check_.end; ++i)
        part.rowLines.add(i - check_.begin, log_->lineOf(i));
    const StaticCheck whole = check_;
    const bool ok = analyse(part);
    check_ = whole;  // the warning stays about the record; the numbers are the stretch's
    onStretch_ = ok;
    if (ok)
        notes_->setText(tr("Computed on the longest static stretch, %1–%2 s (%3 s).")
                            .arg(number(s.time[check_.begin], 1), number(s.time[check_.end - 1], 1),
                                 number(check_.seconds(s), 0)) +
                        QLatin1Char('\n') + notes_->text());
    return ok;
}

bool AllanDialog::analyse(const io::RawLogFile& file) {
    io::StaticRecordOptions options;
    options.curve = static_cast<io::StaticCurve>(curve_->currentData().toInt());
    options.minDwell = minDwell_->value();
    options.maxDwell = maxDwell_->value();
    check_ = checkStatic(file.log.samples);
    if (check_.isStatic) {
        staticWarning_->hide();
        useStretch_->hide();
    } else {
        const core::RawSamples& s = file.log.samples;
        staticWarning_->setText(
            tr("This record is not static: the frame turned %1 time(s) and the depth moved by "
               "%2 m. A bias instability read from it means nothing; the longest static stretch "
               "is %3–%4 s (%5 s).")
                .arg(check_.frameTurns)
                .arg(number(check_.depthMove, 2))
                .arg(number(s.time[check_.begin], 1),
                     number(s.time[std::max(check_.end, check_.begin + 1) - 1], 1),
                     number(check_.seconds(s), 0)));
        staticWarning_->show();
        useStretch_->show();
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        analysis_ = io::analyseStaticRecord(file, options);
        error_.clear();
    } catch (const io::InputError& e) {
        QApplication::restoreOverrideCursor();
        showError(QString::fromStdString(e.what()));
        return false;
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        showError(tr("The Allan deviation failed: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    QApplication::restoreOverrideCursor();
    showResult();
    return true;
}

void AllanDialog::showError(const QString& message) {
    analysis_.reset();
    error_ = message;
    view_->clear();
    for (QLabel* l : {randomWalk_, biasInstability_, dwell_, positionSigma_, stationTime_})
        l->clear();
    notes_->setText(message);
    if (!property("quiet").toBool())
        QMessageBox::warning(this, tr("Allan deviation"),
                             tr("The record was refused:\n\n%1").arg(message));
}

void AllanDialog::showResult() {
    const io::StaticRecordAnalysis& a = *analysis_;
    const core::AllanCurve& curve = a.allan;
    const core::NoiseCoefficients& c = a.coefficients;
    const QString unit = a.gyro() ? tr("°/h") : tr("mg");
    // The CLI's decimals (app/cli/AllanCommand.h), in the user's locale.
    randomWalkName_->setText(a.gyro() ? tr("Angle random walk") : tr("Velocity random walk"));
    randomWalk_->setText(number(a.randomWalk(), 6) + QLatin1Char(' ') +
                         (a.gyro() ? tr("°/√h") : tr("mg·√h")));
    biasInstability_->setText(number(c.biasInstability, 6) + QLatin1Char(' ') + unit);
    dwell_->setText(number(a.advice.dwell, 1) + tr(" s"));
    positionSigma_->setText(number(a.advice.positionSigma, 6) + QLatin1Char(' ') + unit);
    stationTime_->setText(tr("%1 s plus the turns").arg(number(a.advice.stationTime, 0)));

    QStringList notes;
    const QString curveName = QString::fromUtf8(io::toString(a.curve).data());
    if (curve.interpolated > 0)
        notes << tr("%1 missing %2 samples interpolated linearly.")
                     .arg(curve.interpolated)
                     .arg(curveName);
    if (c.whitePoints == 0)
        notes << tr("No −1/2 slope region: the random walk is read at the first point.");
    if (c.minimumAtEnd)
        notes << tr("The deviation still falls at the longest trusted τ (%1 s): the bias "
                    "instability is an upper bound; record longer.")
                     .arg(number(c.tauAtMinimum, 1));
    if (a.advice.clamped)
        notes << tr("The minimum lies at %1 s; the dwell is held to %2…%3 s.")
                     .arg(number(c.tauAtMinimum, 1), number(a.minDwell, 0), number(a.maxDwell, 0));
    notes << tr("%1 samples at %2 Hz.").arg(curve.samples).arg(number(1.0 / curve.samplePeriod, 3));
    notes_->setText(notes.join(QLatin1Char('\n')));
    view_->setAnalysis(a);
}

}  // namespace apsida::app
