#include "PlanDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <filesystem>

#include "core/base/Units.h"
#include "io/InputError.h"
#include "io/ToolModelFile.h"
#include "io/TrajectoryTable.h"
#include "run/Run.h"
#include "text/Wording.h"

namespace apsida::app {

namespace {

QString number(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}

}  // namespace

PlanDialog::PlanDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Plan a survey"));
    path_ = new QLineEdit(this);
    path_->setObjectName(QStringLiteral("planPath"));
    auto* browseButton = new QPushButton(tr("Browse…"), this);
    connect(browseButton, &QPushButton::clicked, this, &PlanDialog::browse);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_);
    pathRow->addWidget(browseButton);

    latitude_ = new QDoubleSpinBox(this);
    latitude_->setRange(-89.999, 89.999);
    latitude_->setDecimals(4);
    latitude_->setValue(60.0);
    latitude_->setSuffix(QStringLiteral(" °"));
    toleranceH_ = new QDoubleSpinBox(this);
    toleranceH_->setRange(0.0, 1000.0);
    toleranceH_->setDecimals(2);
    toleranceH_->setSuffix(tr(" m"));
    toleranceH_->setSpecialValueText(tr("not bounded"));
    toleranceV_ = new QDoubleSpinBox(this);
    toleranceV_->setRange(0.0, 1000.0);
    toleranceV_->setDecimals(2);
    toleranceV_->setSuffix(tr(" m"));
    toleranceV_->setSpecialValueText(tr("not bounded"));
    toleranceA_ = new QDoubleSpinBox(this);
    toleranceA_->setObjectName(QStringLiteral("toleranceAzimuth"));
    toleranceA_->setRange(0.0, 90.0);
    toleranceA_->setDecimals(3);
    toleranceA_->setSingleStep(0.05);
    toleranceA_->setSuffix(QStringLiteral(" °"));
    toleranceA_->setSpecialValueText(tr("not bounded"));
    toleranceA_->setToolTip(
        tr("The predicted 1σ azimuth of every station that has one (stations "
           "solved as vertical have none)."));
    mode_ = new QComboBox(this);
    mode_->addItem(tr("Point survey"));
    mode_->addItem(tr("Continuous survey"));

    // The tool model: a file as `apsida-cli plan --tool` reads it; none: the project's.
    toolPath_ = new QLineEdit(this);
    toolPath_->setObjectName(QStringLiteral("planToolPath"));
    toolPath_->setPlaceholderText(tr("the project's tool model"));
    connect(toolPath_, &QLineEdit::editingFinished, this, [this] {
        if (toolPath_->isModified()) {
            toolPath_->setModified(false);
            setToolPath(toolPath_->text());
        }
    });
    auto* toolButton = new QPushButton(tr("Browse…"), this);
    toolButton->setObjectName(QStringLiteral("planToolBrowse"));
    connect(toolButton, &QPushButton::clicked, this, &PlanDialog::browseTool);
    toolName_ = new QLabel(this);
    toolName_->setObjectName(QStringLiteral("planToolName"));
    auto* toolRow = new QHBoxLayout;
    toolRow->addWidget(toolPath_);
    toolRow->addWidget(toolButton);
    toolRow->addWidget(toolName_);

    auto* form = new QFormLayout;
    form->addRow(tr("Planned path (CSV):"), pathRow);
    form->addRow(tr("Latitude:"), latitude_);
    form->addRow(tr("Tolerance, 95 % horizontal at TD:"), toleranceH_);
    form->addRow(tr("Tolerance, 95 % TVD at TD:"), toleranceV_);
    form->addRow(tr("Tolerance, σ azimuth per station:"), toleranceA_);
    form->addRow(tr("Mode:"), mode_);
    form->addRow(tr("Tool model (JSON):"), toolRow);

    auto* planButton = new QPushButton(tr("Plan"), this);
    planButton->setObjectName(QStringLiteral("planButton"));
    connect(planButton, &QPushButton::clicked, this, [this] { compute(); });

    table_ = new QTableWidget(0, 7, this);
    table_->setHorizontalHeaderLabels({tr("Kind"), tr("MD, m"), tr("Positions"), tr("Dwell, s"),
                                       tr("Formula"), tr("σ azimuth, °"), tr("Note")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    verdict_ = new QLabel(this);
    verdict_->setWordWrap(true);
    verdict_->setObjectName(QStringLiteral("planVerdict"));

    // Predicted against achieved: the run's TD first, then each planned station it reached.
    auto* compare = new QGroupBox(tr("Predicted against achieved (the open run)"), this);
    comparisonTable_ = new QTableWidget(0, 9, compare);
    comparisonTable_->setObjectName(QStringLiteral("planComparison"));
    comparisonTable_->setHorizontalHeaderLabels(
        {tr("MD, m"), tr("Semi-major\n95 %, m\npredicted"), tr("achieved"),
         tr("Semi-minor\n95 %, m\npredicted"), tr("achieved"), tr("TVD\n95 %, m\npredicted"),
         tr("achieved"), tr("σ azimuth,\n°\npredicted"), tr("achieved")});
    comparisonTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    comparisonTable_->verticalHeader()->hide();
    comparisonTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    comparisonVerdict_ = new QLabel(compare);
    comparisonVerdict_->setWordWrap(true);
    comparisonVerdict_->setObjectName(QStringLiteral("planComparisonVerdict"));
    auto* compareLayout = new QVBoxLayout(compare);
    compareLayout->addWidget(comparisonTable_);
    compareLayout->addWidget(comparisonVerdict_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    QPushButton* closePlanButton =
        buttons->addButton(tr("Close the plan"), QDialogButtonBox::ResetRole);
    closePlanButton->setObjectName(QStringLiteral("closePlan"));
    connect(closePlanButton, &QPushButton::clicked, this, &PlanDialog::closePlan);
    save_ = buttons->addButton(tr("Save programme…"), QDialogButtonBox::ActionRole);
    save_->setObjectName(QStringLiteral("savePlan"));
    save_->setToolTip(
        tr("programme.csv, predicted-accuracy.csv and programme.pdf into a folder, "
           "as apsida-cli plan writes them"));
    save_->setEnabled(false);
    connect(save_, &QPushButton::clicked, this, &PlanDialog::saveDialog);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(planButton);
    layout->addWidget(table_, 3);
    layout->addWidget(summary_);
    layout->addWidget(verdict_);
    layout->addWidget(compare, 2);
    layout->addWidget(buttons);
    resize(860, 820);
    setTool(tool_);
    showComparison();
}

void PlanDialog::setTool(const core::ToolModel& tool) {
    tool_ = tool;
    if (!fileTool_)
        toolName_->setText(QString::fromStdString(tool_.name));
}

const core::ToolModel& PlanDialog::tool() const {
    return fileTool_ ? *fileTool_ : tool_;
}

void PlanDialog::fail(const QString& message) {
    error_ = message;
    if (!property("quiet").toBool())
        QMessageBox::warning(this, tr("Plan a survey"), error_);
}

bool PlanDialog::setToolPath(const QString& path) {
    toolPath_->setText(path);
    toolPath_->setModified(false);
    fileTool_.reset();
    error_.clear();
    bool ok = true;
    if (!path.isEmpty()) {
        try {
            fileTool_ = io::readToolModel(path.toStdString());  // the CLI's reader and words
        } catch (const std::exception& e) {
            fail(QString::fromStdString(e.what()));
            ok = false;
        }
    }
    toolName_->setText(ok ? QString::fromStdString(tool().name) : tr("not read"));
    return ok;
}

void PlanDialog::browseTool() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Choose a tool model"), QString(),
                                                      tr("Tool models (*.json);;All files (*)"));
    if (!file.isEmpty())
        setToolPath(file);
}

void PlanDialog::saveDialog() {
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Save the programme into"), {},
        QFileDialog::ShowDirsOnly | QFileDialog::DontUseNativeDialog);
    if (!folder.isEmpty())
        savePlan(folder);
}

bool PlanDialog::savePlan(const QString& folder, const QString& language) {
    if (!plan_)
        return false;
    run::PlanOutputRequest request;
    request.folder = folder.toStdString();
    request.reportPath = (std::filesystem::path(request.folder) / "programme.pdf").string();
    request.language = (language.isEmpty() ? text::uiLanguage() : language).toStdString();
    request.planName = planName_.toStdString();
    request.toolName = planTool_.name;
    try {
        run::writePlanOutputs(*plan_, inputs_, request);
    } catch (const std::exception& e) {
        fail(tr("Could not save: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    return true;
}

void PlanDialog::setLatitude(double degrees) {
    latitude_->setValue(degrees);
}

void PlanDialog::setInputs(const QString& planPath, double latitudeDeg, double toleranceHorizontal,
                           double toleranceVertical, core::SurveyMode mode,
                           double toleranceAzimuthDeg) {
    path_->setText(planPath);
    latitude_->setValue(latitudeDeg);
    toleranceH_->setValue(toleranceHorizontal);
    toleranceV_->setValue(toleranceVertical);
    toleranceA_->setValue(toleranceAzimuthDeg);
    mode_->setCurrentIndex(mode == core::SurveyMode::Point ? 0 : 1);
}

void PlanDialog::browse() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a planned path"), QString(),
                                                      tr("Survey CSV (*.csv);;All files (*)"));
    if (!file.isEmpty())
        path_->setText(file);
}

bool PlanDialog::compute() {
    const bool had = plan_.has_value();
    plan_.reset();
    rows_.clear();
    error_.clear();
    // The tool model file is read again (it may have changed since it was chosen): a bad one
    // stops the plan with the CLI's words.
    bool toolOk = true;
    if (!toolPath_->text().isEmpty()) {
        const bool quiet = property("quiet").toBool();
        setProperty("quiet", true);
        toolOk = setToolPath(toolPath_->text());
        setProperty("quiet", quiet);
    }
    if (toolOk) {
        try {
            const io::SurveyTable table = io::readSurveyTable(path_->text().toStdString());
            run::PlanInputs in;  // as apsida-cli plan maps its options
            in.latitudeDeg = latitude_->value();
            in.mode =
                mode_->currentIndex() == 0 ? core::SurveyMode::Point : core::SurveyMode::Continuous;
            if (toleranceH_->value() > 0.0)
                in.toleranceHorizontal = toleranceH_->value();
            if (toleranceV_->value() > 0.0)
                in.toleranceVertical = toleranceV_->value();
            if (toleranceA_->value() > 0.0)
                in.toleranceAzimuthDeg = toleranceA_->value();
            core::Result<core::SurveyPlan> result =
                core::planSurvey(table.stations(), tool(), run::planSettings(in));
            if (!result) {
                error_ = text::Wording().message(result.errorMessage());  // in the user's language
            } else {
                plan_ = std::move(result).value();
                rows_ = table.stations();
                inputs_ = in;
                planTool_ = tool();
                planName_ = QString::fromStdString(
                    std::filesystem::path(path_->text().toStdString()).filename().string());
            }
        } catch (const std::exception& e) {
            error_ = QString::fromStdString(e.what());
        }
    }
    save_->setEnabled(plan_.has_value());
    if (!plan_) {
        table_->setRowCount(0);
        summary_->clear();
        verdict_->setText(error_);
        showComparison();
        if (had)
            emit planChanged();
        if (!property("quiet").toBool())
            QMessageBox::warning(this, tr("Plan a survey"), error_);
        return false;
    }
    showResult();
    showComparison();
    emit planChanged();
    return true;
}

void PlanDialog::closePlan() {
    const bool had = plan_.has_value();
    plan_.reset();
    rows_.clear();
    save_->setEnabled(false);
    table_->setRowCount(0);
    summary_->clear();
    verdict_->clear();
    showComparison();
    if (had)
        emit planChanged();
}

void PlanDialog::setRun(std::shared_ptr<const run::Run> run) {
    run_ = std::move(run);
    showComparison();
}

QString PlanDialog::comparisonText() const {
    return comparisonVerdict_->text();
}

void PlanDialog::showComparison() {
    comparison_.reset();
    comparisonTable_->setRowCount(0);
    if (!plan_ || !run_) {
        comparisonVerdict_->setText(plan_ ? tr("Open and process a run to see its achieved "
                                               "accuracy beside the plan's prediction.")
                                          : QString());
        return;
    }
    core::Result<core::PlanComparison> c = core::comparePlanWithRun(
        *plan_, run_->result, inputs_.toleranceHorizontal, inputs_.toleranceVertical);
    if (!c) {
        comparisonVerdict_->setText(
            tr("The run states no accuracy over the plan's depths: nothing to compare."));
        return;
    }
    comparison_ = std::move(c).value();
    const auto add = [this](const QString& md, const core::PlanComparisonPoint& p) {
        const int row = comparisonTable_->rowCount();
        comparisonTable_->insertRow(row);
        QStringList cells{md,
                          number(p.semiMajor.predicted, 3),
                          number(p.semiMajor.achieved, 3),
                          number(p.semiMinor.predicted, 3),
                          number(p.semiMinor.achieved, 3),
                          number(p.vertical95.predicted, 3),
                          number(p.vertical95.achieved, 3)};
        if (p.sigmaAzimuth)
            cells << number(core::units::radToDeg(p.sigmaAzimuth->predicted), 3)
                  << number(core::units::radToDeg(p.sigmaAzimuth->achieved), 3);
        else
            cells << QStringLiteral("—") << QStringLiteral("—");
        for (int col = 0; col < cells.size(); ++col)
            comparisonTable_->setItem(row, col, new QTableWidgetItem(cells[col]));
    };
    const core::PlanComparison& k = *comparison_;
    add(tr("TD %1").arg(number(k.td.measuredDepth, 1)), k.td);
    for (const core::PlanComparisonPoint& p : k.stations)
        add(number(p.measuredDepth, 1), p);
    comparisonTable_->resizeRowsToContents();
    QString text;
    switch (k.verdict) {
        case core::PlanVerdict::NoTolerance:
            text = tr("The plan was made without a tolerance: no verdict.");
            break;
        case core::PlanVerdict::Met:
            text =
                tr("At the run's TD the achieved accuracy is within the plan's tolerance: the "
                   "run met the plan's tolerance.");
            break;
        case core::PlanVerdict::NotMet:
            text = k.binding == core::Binding::Vertical
                       ? tr("At the run's TD the achieved TVD 95 % exceeds the plan's tolerance: "
                            "the run did not meet the plan's tolerance.")
                       : tr("At the run's TD the achieved 95 % semi-major axis exceeds the plan's "
                            "tolerance: the run did not meet the plan's tolerance.");
            break;
    }
    if (!k.reachedPlanTd)
        text +=
            QLatin1Char(' ') + tr("The run stops short of the plan's TD (%1 m).")
                                   .arg(number(plan_->programme.accuracy.back().measuredDepth, 1));
    comparisonVerdict_->setText(text);
}

QString PlanDialog::verdictText() const {
    return verdict_->text();
}

void PlanDialog::showResult() {
    const core::ProgrammeEvaluation& e = plan_->programme;
    table_->setRowCount(0);
    const auto add = [this](const QStringList& cells) {
        const int row = table_->rowCount();
        table_->insertRow(row);
        for (int c = 0; c < cells.size(); ++c)
            table_->setItem(row, c, new QTableWidgetItem(cells[c]));
    };
    for (std::size_t i = 0; i < e.stops.size(); ++i) {
        const core::PlannedStop& s = e.stops[i];
        QString note;
        switch (s.note) {
            case core::StopNote::Initial:
                note = tr("initial station");
                break;
            case core::StopNote::Closing:
                note = tr("closing station at TD");
                break;
            case core::StopNote::QuadrantExtra:
                note = tr("quadrant-weak: add one more position");
                break;
            case core::StopNote::QuadrantNeighbour:
                note = tr("quadrant-weak: survey a firm station nearer");
                break;
            case core::StopNote::Intermediate:
                note = tr("intermediate station: bounds the drift");
                break;
            case core::StopNote::AfterBridge:
                note = tr("after the near-vertical stretch");
                break;
            case core::StopNote::None:
                break;
        }
        add({tr("station"), number(s.measuredDepth, 1), QString::number(s.programme.positions),
             number(s.programme.dwell, 0), text::Wording().formula(s.formula),
             s.formula == core::AzimuthFormula::Vertical
                 ? QStringLiteral("—")
                 : number(core::units::radToDeg(s.sigmaAzimuth), 3),
             note});
        if (i < e.spans.size())
            add({tr("span"), number(e.spans[i].fromDepth, 1), QString(), QString(), QString(),
                 QString(),
                 tr("continuous to %1 m at %2 m/s at most")
                     .arg(number(e.spans[i].toDepth, 1), number(e.spans[i].speed, 2))});
    }
    const core::PredictedPoint& td = e.accuracy.back();
    const long seconds = std::lround(e.rigTime);
    summary_->setText(
        tr("Predicted at TD %1 m (relative to the first station): 95 % ellipse %2 × %3 m, TVD ± "
           "%4 m; minimum curvature's error %5 m. Rig time %6 h %7 min.")
            .arg(number(td.measuredDepth, 1), number(td.accuracy.horizontal.semiMajor, 3),
                 number(td.accuracy.horizontal.semiMinor, 3), number(td.accuracy.vertical95, 3),
                 number(e.methodError.head<2>().norm(), 3))
            .arg(seconds / 3600)
            .arg((seconds % 3600) / 60));
    QString verdict = plan_->meets
                          ? tr("The programme meets the tolerance.")
                          : tr("No programme within the tool's limits meets the tolerance.");
    if (inputs_.toleranceAzimuthDeg)
        verdict +=
            QLatin1Char(' ') + tr("Largest station σ azimuth %1° (at %2 m) against %3°.")
                                   .arg(number(core::units::radToDeg(e.worstSigmaAzimuth), 3),
                                        number(e.worstSigmaAzimuthDepth, 1),
                                        number(*inputs_.toleranceAzimuthDeg, 3));
    switch (e.binding) {
        case core::Binding::Horizontal:
            verdict += QLatin1Char(' ') + tr("Binding: the horizontal tolerance.");
            break;
        case core::Binding::Vertical:
            verdict += QLatin1Char(' ') + tr("Binding: the TVD tolerance.");
            break;
        case core::Binding::Azimuth:
            verdict += QLatin1Char(' ') + tr("Binding: the azimuth tolerance.");
            break;
        case core::Binding::None:
            break;
    }
    // The chance that the true error at TD lies within each tolerance given (SurveyPlanner.h).
    if (toleranceH_->value() > 0.0)
        verdict +=
            QLatin1Char(' ') +
            tr("Chance within the horizontal tolerance: %1 %.")
                .arg(number(100.0 * core::chanceWithinHorizontal(e, toleranceH_->value()), 1));
    if (toleranceV_->value() > 0.0)
        verdict += QLatin1Char(' ') +
                   tr("Chance within the TVD tolerance: %1 %.")
                       .arg(number(100.0 * core::chanceWithinVertical(e, toleranceV_->value()), 1));
    verdict_->setText(verdict);
}

}  // namespace apsida::app
