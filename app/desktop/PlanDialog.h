#pragma once
// Tools ▸ Plan a survey: a planned path (the survey CSV `apsida-cli plan` reads), the latitude, the
// tolerances, the mode and optionally a tool model in; the programme as a table (stations and
// spans, positions, dwell, formula, predicted σ_A, notes), the predicted accuracy at TD, the rig
// time and the verdict out. The computation is core::planSurvey, the very code of
// `apsida-cli plan`; a refused plan shows the CLI's FILE:LINE message.

#include <QDialog>
#include <optional>

#include "core/planning/SurveyPlanner.h"
#include "core/sensor/ToolModel.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace apsida::app {

class PlanDialog : public QDialog {
    Q_OBJECT
  public:
    explicit PlanDialog(QWidget* parent = nullptr);

    /// Fills the inputs as the user would; a tolerance of 0 is "not bounded".
    void setInputs(const QString& planPath, double latitudeDeg, double toleranceHorizontal,
                   double toleranceVertical, core::SurveyMode mode);
    /// The tool model planned with (the open project's, or the data sheet).
    void setTool(const core::ToolModel& tool) { tool_ = tool; }
    /// Plans with the inputs shown, on the calling thread. False on bad input: the message is
    /// shown in a box (unless the "quiet" property is set) and kept in errorText().
    bool compute();

    [[nodiscard]] const std::optional<core::SurveyPlan>& plan() const { return plan_; }
    [[nodiscard]] QString errorText() const { return error_; }
    [[nodiscard]] QString verdictText() const;
    [[nodiscard]] QTableWidget& table() { return *table_; }

  private:
    void browse();
    void showResult();

    QLineEdit* path_;
    QDoubleSpinBox* latitude_;
    QDoubleSpinBox* toleranceH_;
    QDoubleSpinBox* toleranceV_;
    QComboBox* mode_;
    QTableWidget* table_;
    QLabel* summary_;
    QLabel* verdict_;
    core::ToolModel tool_ = core::defaultToolModel();
    std::optional<core::SurveyPlan> plan_;
    QString error_;
};

}  // namespace apsida::app
