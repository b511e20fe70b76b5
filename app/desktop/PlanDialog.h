#pragma once
// Tools ▸ Plan a survey: a planned path (the survey CSV `apsida-cli plan` reads), the latitude, the
// tolerances (horizontal and TVD at TD, each station's σ azimuth), the mode and the tool model (a
// file, as `plan --tool` reads it; none: the project's) in; the programme as a table (stations and
// spans, positions, dwell, formula, predicted σ_A, notes), the predicted accuracy at TD, the rig
// time and the verdict out. The computation is core::planSurvey with run::planSettings, the very
// code of `apsida-cli plan`; a refused plan or tool model shows the CLI's FILE:LINE message. Save
// programme… writes programme.csv, predicted-accuracy.csv and programme.pdf (in the interface's
// language) into a folder through run::writePlanOutputs, the CLI's writer: the same files, all or
// none.
//
// The plan stays after the dialog is closed (the main window shows it in the 3D, plan and section
// views) until "Close the plan" or a new plan replaces it; planChanged says when. With a processed
// run given (setRun), the dialog shows the plan's predicted accuracy beside the run's achieved one
// (core::comparePlanWithRun) and whether the run met the plan's tolerance.

#include <QDialog>
#include <memory>
#include <optional>
#include <vector>

#include "core/planning/PlanComparison.h"
#include "core/planning/SurveyPlanner.h"
#include "core/sensor/ToolModel.h"
#include "core/trajectory/SurveyStation.h"
#include "run/PlanOutputs.h"

namespace apsida::run {
struct Run;
}

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace apsida::app {

class PlanDialog : public QDialog {
    Q_OBJECT
  public:
    explicit PlanDialog(QWidget* parent = nullptr);

    /// Fills the inputs as the user would; a tolerance of 0 is "not bounded".
    void setInputs(const QString& planPath, double latitudeDeg, double toleranceHorizontal,
                   double toleranceVertical, core::SurveyMode mode,
                   double toleranceAzimuthDeg = 0.0);
    /// The tool model planned with when no file is chosen (the open project's, or the data sheet).
    void setTool(const core::ToolModel& tool);
    /// Chooses a tool model file (empty: the project's) and reads it as `plan --tool` does. False
    /// when it cannot be read: the message (the CLI's FILE:LINE words) is shown in a box unless
    /// "quiet" is set, kept in errorText(), and the project's model stays in use.
    bool setToolPath(const QString& path);
    /// The tool model the next plan uses.
    [[nodiscard]] const core::ToolModel& tool() const;
    void setLatitude(double degrees);
    /// Plans with the inputs shown, on the calling thread. False on bad input: the message is
    /// shown in a box (unless the "quiet" property is set) and kept in errorText().
    bool compute();

    [[nodiscard]] const std::optional<core::SurveyPlan>& plan() const { return plan_; }
    /// The planned path's rows the plan was made from (empty without a plan).
    [[nodiscard]] const std::vector<core::SurveyStation>& rows() const { return rows_; }
    [[nodiscard]] QString errorText() const { return error_; }
    [[nodiscard]] QString verdictText() const;
    [[nodiscard]] QTableWidget& table() { return *table_; }

    /// Forgets the plan (the views drop it); emits planChanged.
    void closePlan();
    /// The processed run to compare the plan with, or null (no run open).
    void setRun(std::shared_ptr<const run::Run> run);
    /// The comparison shown: none without a plan, a run, or the run's accuracy.
    [[nodiscard]] const std::optional<core::PlanComparison>& comparison() const {
        return comparison_;
    }
    [[nodiscard]] QTableWidget& comparisonTable() { return *comparisonTable_; }
    [[nodiscard]] QString comparisonText() const;

    /// Writes the plan's programme.csv, predicted-accuracy.csv and programme.pdf (in `language`,
    /// "en" or "ru"; empty: the interface's) into `folder`, together. False without a plan or when
    /// a file cannot be written (the message in a box unless "quiet", and in errorText()).
    bool savePlan(const QString& folder, const QString& language = QString());

  signals:
    /// A plan was computed, replaced or closed.
    void planChanged();

  private:
    void browse();
    void browseTool();
    void saveDialog();
    void showResult();
    void fail(const QString& message);
    void showComparison();

    QLineEdit* path_;
    QDoubleSpinBox* latitude_;
    QDoubleSpinBox* toleranceH_;
    QDoubleSpinBox* toleranceV_;
    QDoubleSpinBox* toleranceA_;
    QComboBox* mode_;
    QLineEdit* toolPath_;
    QLabel* toolName_;
    QPushButton* save_;
    QTableWidget* table_;
    QLabel* summary_;
    QLabel* verdict_;
    QTableWidget* comparisonTable_;
    QLabel* comparisonVerdict_;
    core::ToolModel tool_ = core::defaultToolModel();  ///< the project's
    std::optional<core::ToolModel> fileTool_;          ///< read from toolPath_
    std::optional<core::SurveyPlan> plan_;
    run::PlanInputs inputs_;    ///< the plan's
    core::ToolModel planTool_;  ///< the plan's
    QString planName_;          ///< the plan file's name
    std::vector<core::SurveyStation> rows_;
    std::shared_ptr<const run::Run> run_;
    std::optional<core::PlanComparison> comparison_;
    QString error_;
};

}  // namespace apsida::app
