#pragma once
// The processing settings of a run: latitude override, estimator, formula policy, dogleg per 10
// or 30 m, output step, map grid, open-ended spans.

#include <QDialog>

#include "io/ProjectFile.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace apsida::app {

class SettingsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit SettingsDialog(const io::ProjectSettings& settings, QWidget* parent = nullptr);
    [[nodiscard]] io::ProjectSettings settings() const;

  private:
    io::ProjectSettings initial_;
    QCheckBox* latitudeOn_;
    QDoubleSpinBox* latitude_;
    QComboBox* estimator_;
    QComboBox* formula_;
    QComboBox* dogleg_;
    QDoubleSpinBox* step_;
    QLineEdit* grid_;
    QCheckBox* openEnded_;
};

}  // namespace apsida::app
