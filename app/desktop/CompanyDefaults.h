#pragma once
// What a company sets once and every new log starts from, kept in the application's settings
// (QSettings, group "defaults") across files: the dogleg severity's course length, the map grid
// and the language of the interface and the passport; and the last latitude typed for a log
// without LATI, offered again the next time. A project keeps its own settings; these are only
// where a bare log starts.

#include <QDialog>
#include <QString>
#include <optional>
#include <string>

#include "io/ProjectFile.h"

class QComboBox;

namespace apsida::app {

class GridChooser;

struct CompanyDefaults {
    int doglegPer = 10;        ///< 10 or 30 m
    std::string grid = "utm";  ///< geodesy::GridSystem text or "none"
    QString language;          ///< "en", "ru" or empty: the system's

    static CompanyDefaults load();
    void save() const;
    /// The settings a log opened without a project starts with.
    [[nodiscard]] io::ProjectSettings settings() const;

    /// The latitude last given to a log without LATI [°], if any.
    static std::optional<double> rememberedLatitude();
    static void rememberLatitude(double degrees);
};

/// Settings ▸ Company defaults…
class CompanyDefaultsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit CompanyDefaultsDialog(const CompanyDefaults& defaults, QWidget* parent = nullptr);
    [[nodiscard]] CompanyDefaults defaults() const;

  private:
    QComboBox* dogleg_;
    GridChooser* grid_;
    QComboBox* language_;
};

}  // namespace apsida::app
