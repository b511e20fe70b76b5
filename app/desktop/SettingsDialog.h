#pragma once
// The processing settings of a run: estimator, formula policy, dogleg per 10 or 30 m, output step,
// open-ended spans, the tool model (ToolModelEditor). The latitude and the map grid are the well's
// (WellDataDialog).

#include <QDialog>

#include "io/ProjectFile.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace apsida::app {
class ToolModelEditor;
}

namespace apsida::app {

class SettingsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit SettingsDialog(const io::ProjectSettings& settings, QWidget* parent = nullptr);
    [[nodiscard]] io::ProjectSettings settings() const;

  private:
    io::ProjectSettings initial_;
    QComboBox* estimator_;
    QComboBox* formula_;
    QComboBox* dogleg_;
    QDoubleSpinBox* step_;
    QCheckBox* openEnded_;
    ToolModelEditor* tool_;
};

}  // namespace apsida::app
