#pragma once
// The map grid chosen from what geodesy knows, not typed as free text: none, UTM (the wellhead's
// zone or a given zone and hemisphere), Gauss–Krüger on SK-42 or GSK-2011 (the wellhead's zone or
// a given one), or an EPSG code. Every choice is checked as it is made with
// geodesy::GridSystem::parse and GridProjection::create at the wellhead, so a grid that cannot
// hold the well is refused on entry with geodesy's reason (and the dialog's OK is disabled).

#include <QWidget>
#include <string>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace apsida::app {

class GridChooser : public QWidget {
    Q_OBJECT
  public:
    explicit GridChooser(QWidget* parent = nullptr);

    /// Shows the grid a setting names ("utm", "utm:43N", "gk-sk42:13", "EPSG:28413", "none").
    void setGrid(const std::string& text);
    /// The setting's text of the choice shown.
    [[nodiscard]] std::string grid() const;
    /// The wellhead the choice is checked at [degrees]; NaN: not known (then only parsed).
    void setWellhead(double latitudeDeg, double longitudeDeg);
    /// Empty when the choice is valid at the wellhead, else why not.
    [[nodiscard]] QString error() const;
    [[nodiscard]] bool valid() const { return error().isEmpty(); }

  signals:
    void validityChanged(bool valid);

  private:
    void update();

    QComboBox* kind_;
    QSpinBox* zone_;
    QComboBox* hemisphere_;
    QLineEdit* epsg_;
    QLabel* message_;
    double latitude_ = 0.0, longitude_ = 0.0;
    bool wellheadKnown_ = false;
};

}  // namespace apsida::app
