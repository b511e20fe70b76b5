#pragma once
// The tool model in the settings dialog: its name and every magnitude of the data sheet in the
// trade's units (io/ToolModelFile's), loaded from and saved to a tool model file, or reset to the
// data sheet's defaults.

#include <QGroupBox>
#include <vector>

#include "core/sensor/ToolModel.h"

class QDoubleSpinBox;
class QLineEdit;

namespace apsida::app {

class ToolModelEditor : public QGroupBox {
    Q_OBJECT
  public:
    explicit ToolModelEditor(const core::ToolModel& tool, QWidget* parent = nullptr);
    [[nodiscard]] core::ToolModel tool() const;
    void setTool(const core::ToolModel& tool);

    /// The label of a magnitude (section, key of io::toolModelEntries) in the user's language.
    static QString labelOf(const std::string& section, const std::string& key);

  private:
    void load();
    void save();

    QLineEdit* name_;
    std::vector<QDoubleSpinBox*> values_;  ///< in io::toolModelEntries' order
};

}  // namespace apsida::app
