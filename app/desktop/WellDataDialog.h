#pragma once
// Well ▸ Well and run data: what the passport and the exports need that a log may lack — the
// wellhead's latitude (required when the log has no LATI), the map grid (a validated choice,
// GridChooser), the tie-on (MD, TVD, north, east and optionally the inclination and azimuth
// there), the rotary-table/KB elevation, the vertical section's azimuth, the pad, the crew and the
// calibration date (a date, yyyy-mm-dd, never free text; unticked: the log's CALD). The log's own
// values are shown as placeholders; what is entered here is kept in the project
// (io::ProjectSettings, io::WellData) and wins over them.

#include <QDialog>

#include "io/ProjectFile.h"
#include "io/RawLogFile.h"

class QCheckBox;
class QDateEdit;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLineEdit;

namespace apsida::app {

class GridChooser;

class WellDataDialog : public QDialog {
    Q_OBJECT
  public:
    WellDataDialog(const io::ProjectSettings& settings, const io::RawLogFile& log,
                   QWidget* parent = nullptr);
    [[nodiscard]] io::ProjectSettings settings() const;

  private:
    void revalidate();
    QDoubleSpinBox* number(const char* name, double lo, double hi, int decimals,
                           const QString& suffix);

    io::ProjectSettings initial_;
    double longitudeDeg_ = 0.0;
    bool logHasLatitude_ = true;
    double logLatitudeDeg_ = 0.0;
    QCheckBox* latitudeOn_;
    QDoubleSpinBox* latitude_;
    GridChooser* grid_;
    QCheckBox* tieOn_;
    QDoubleSpinBox *tieMd_, *tieTvd_, *tieNorth_, *tieEast_;
    QCheckBox* tieDirection_;
    QDoubleSpinBox *tieInclination_, *tieAzimuth_;
    QCheckBox* elevationOn_;
    QDoubleSpinBox* elevation_;
    QCheckBox* sectionOn_;
    QDoubleSpinBox* section_;
    QLineEdit *pad_, *crew_;
    QCheckBox* calibrationOn_;
    QDateEdit* calibration_;
    QDialogButtonBox* buttons_;
};

}  // namespace apsida::app
