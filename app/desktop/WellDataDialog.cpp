#include "WellDataDialog.h"

#include <QCheckBox>
#include <QDate>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "GridChooser.h"
#include "core/base/Units.h"

namespace apsida::app {

namespace {

QString parameterOf(const io::RawLogFile& log, const char* mnemonic) {
    for (const auto& p : log.parameters)
        if (QString::fromStdString(p.mnemonic)
                .compare(QLatin1String(mnemonic), Qt::CaseInsensitive) == 0)
            return QString::fromStdString(p.value);
    return {};
}

}  // namespace

QDoubleSpinBox* WellDataDialog::number(const char* name, double lo, double hi, int decimals,
                                       const QString& suffix) {
    auto* box = new QDoubleSpinBox;
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    return box;
}

WellDataDialog::WellDataDialog(const io::ProjectSettings& s, const io::RawLogFile& log,
                               QWidget* parent)
    : QDialog(parent), initial_(s) {
    setWindowTitle(tr("Well and run data"));
    const QString metre = tr(" m"), degree = QStringLiteral(" °");
    logHasLatitude_ = log.hasLatitude();
    logLatitudeDeg_ = logHasLatitude_ ? core::units::radToDeg(log.log.site.latitude) : 0.0;
    longitudeDeg_ = core::units::radToDeg(log.log.site.longitude);

    // The wellhead and the grid.
    auto* site = new QGroupBox(tr("Wellhead and map grid"));
    auto* siteForm = new QFormLayout(site);
    latitudeOn_ = new QCheckBox(
        logHasLatitude_ ? tr("instead of the log's LATI (%1°)").arg(logLatitudeDeg_, 0, 'f', 6)
                        : tr("the log has no LATI: required"));
    latitudeOn_->setObjectName(QStringLiteral("latitudeOn"));
    latitude_ = number("latitude", -90.0, 90.0, 6, degree);
    latitudeOn_->setChecked(s.latitudeDeg.has_value() || !logHasLatitude_);
    latitudeOn_->setEnabled(logHasLatitude_);
    latitude_->setValue(s.latitudeDeg.value_or(logLatitudeDeg_));
    latitude_->setEnabled(latitudeOn_->isChecked());
    auto* latitudeRow = new QHBoxLayout;
    latitudeRow->addWidget(latitude_);
    latitudeRow->addWidget(latitudeOn_, 1);
    siteForm->addRow(tr("Latitude"), latitudeRow);
    siteForm->addRow(tr("Longitude"),
                     new QLabel(QStringLiteral("%1°").arg(longitudeDeg_, 0, 'f', 6)));
    grid_ = new GridChooser;
    grid_->setObjectName(QStringLiteral("grid"));
    grid_->setGrid(s.grid);
    siteForm->addRow(tr("Map grid"), grid_);

    // The tie-on.
    auto* tie = new QGroupBox(tr("Tie-on (where the survey joins a known path)"));
    auto* tieGrid = new QGridLayout(tie);
    tieOn_ = new QCheckBox(tr("tie the first station on to"));
    tieOn_->setObjectName(QStringLiteral("tieOn"));
    tieMd_ = number("tieMd", 0.0, 20000.0, 2, metre);
    tieTvd_ = number("tieTvd", -1000.0, 20000.0, 2, metre);
    tieNorth_ = number("tieNorth", -20000.0, 20000.0, 2, metre);
    tieEast_ = number("tieEast", -20000.0, 20000.0, 2, metre);
    tieDirection_ = new QCheckBox(tr("with its direction"));
    tieDirection_->setObjectName(QStringLiteral("tieDirection"));
    tieInclination_ = number("tieInclination", 0.0, 180.0, 2, degree);
    tieAzimuth_ = number("tieAzimuth", 0.0, 360.0, 2, degree);
    tieGrid->addWidget(tieOn_, 0, 0, 1, 4);
    tieGrid->addWidget(new QLabel(tr("MD")), 1, 0);
    tieGrid->addWidget(tieMd_, 1, 1);
    tieGrid->addWidget(new QLabel(tr("TVD")), 1, 2);
    tieGrid->addWidget(tieTvd_, 1, 3);
    tieGrid->addWidget(new QLabel(tr("North")), 2, 0);
    tieGrid->addWidget(tieNorth_, 2, 1);
    tieGrid->addWidget(new QLabel(tr("East")), 2, 2);
    tieGrid->addWidget(tieEast_, 2, 3);
    tieGrid->addWidget(tieDirection_, 3, 0, 1, 4);
    tieGrid->addWidget(new QLabel(tr("Inclination")), 4, 0);
    tieGrid->addWidget(tieInclination_, 4, 1);
    tieGrid->addWidget(new QLabel(tr("Azimuth")), 4, 2);
    tieGrid->addWidget(tieAzimuth_, 4, 3);
    const core::TieOn t = s.tieOn.value_or(log.log.probe.tieOn.value_or(core::TieOn{}));
    tieOn_->setChecked(s.tieOn.has_value());
    tieMd_->setValue(t.measuredDepth);
    tieTvd_->setValue(t.verticalDepth);
    tieNorth_->setValue(t.north);
    tieEast_->setValue(t.east);
    tieDirection_->setChecked(t.inclination.has_value() && t.azimuth.has_value());
    tieInclination_->setValue(core::units::radToDeg(t.inclination.value_or(0.0)));
    tieAzimuth_->setValue(core::units::radToDeg(t.azimuth.value_or(0.0)));

    // What the passport states of the well.
    auto* passport = new QGroupBox(tr("For the passport"));
    auto* passportForm = new QFormLayout(passport);
    elevationOn_ = new QCheckBox(log.log.site.rotaryTableElevation
                                     ? tr("instead of the log's EKB (%1 m)")
                                           .arg(*log.log.site.rotaryTableElevation, 0, 'f', 2)
                                     : tr("the log has none"));
    elevationOn_->setObjectName(QStringLiteral("elevationOn"));
    elevation_ = number("elevation", -12000.0, 9000.0, 2, metre);
    elevationOn_->setChecked(s.well.rotaryTableElevation.has_value());
    elevation_->setValue(
        s.well.rotaryTableElevation.value_or(log.log.site.rotaryTableElevation.value_or(0.0)));
    auto* elevationRow = new QHBoxLayout;
    elevationRow->addWidget(elevation_);
    elevationRow->addWidget(elevationOn_, 1);
    passportForm->addRow(tr("Rotary table / KB elevation"), elevationRow);
    sectionOn_ = new QCheckBox(tr("instead of the bottom's direction"));
    sectionOn_->setObjectName(QStringLiteral("sectionOn"));
    section_ = number("sectionAzimuth", 0.0, 360.0, 2, degree);
    sectionOn_->setChecked(s.well.sectionAzimuthDeg.has_value());
    section_->setValue(s.well.sectionAzimuthDeg.value_or(0.0));
    auto* sectionRow = new QHBoxLayout;
    sectionRow->addWidget(section_);
    sectionRow->addWidget(sectionOn_, 1);
    passportForm->addRow(tr("Vertical section azimuth"), sectionRow);
    pad_ = new QLineEdit(QString::fromStdString(s.well.pad));
    pad_->setObjectName(QStringLiteral("pad"));
    pad_->setPlaceholderText(QString::fromStdString(log.header.strings.location));
    passportForm->addRow(tr("Pad"), pad_);
    crew_ = new QLineEdit(QString::fromStdString(s.well.crew));
    crew_->setObjectName(QStringLiteral("crew"));
    crew_->setPlaceholderText(parameterOf(log, "CREW"));
    passportForm->addRow(tr("Crew"), crew_);
    // The calibration date: a date edit (yyyy-mm-dd, nothing else can be typed) and whether it is
    // set at all; unset, the passport states the log's CALD as the log writes it.
    const QString logDate = parameterOf(log, "CALD");
    calibrationOn_ =
        new QCheckBox(logDate.isEmpty() ? tr("the log has none")
                                        : tr("instead of the log's CALD (%1)").arg(logDate));
    calibrationOn_->setObjectName(QStringLiteral("calibrationOn"));
    calibration_ = new QDateEdit;
    calibration_->setObjectName(QStringLiteral("calibrationDate"));
    calibration_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    calibration_->setCalendarPopup(true);
    calibration_->setDateRange(QDate(1900, 1, 1), QDate(2199, 12, 31));
    const QDate projectDate =
        QDate::fromString(QString::fromStdString(s.well.calibrationDate), Qt::ISODate);
    const QDate logIso = QDate::fromString(logDate.trimmed(), Qt::ISODate);
    calibrationOn_->setChecked(projectDate.isValid());
    calibration_->setDate(projectDate.isValid() ? projectDate
                          : logIso.isValid()    ? logIso
                                                : QDate::currentDate());
    auto* calibrationRow = new QHBoxLayout;
    calibrationRow->addWidget(calibration_);
    calibrationRow->addWidget(calibrationOn_, 1);
    passportForm->addRow(tr("Calibration date"), calibrationRow);
    auto* note = new QLabel(tr("Empty fields keep the log's values (shown greyed)."));
    note->setWordWrap(true);
    passportForm->addRow(note);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(site);
    layout->addWidget(tie);
    layout->addWidget(passport);
    layout->addWidget(buttons_);

    const auto enable = [this] {
        latitude_->setEnabled(latitudeOn_->isChecked());
        for (QWidget* w : {static_cast<QWidget*>(tieMd_), static_cast<QWidget*>(tieTvd_),
                           static_cast<QWidget*>(tieNorth_), static_cast<QWidget*>(tieEast_),
                           static_cast<QWidget*>(tieDirection_)})
            w->setEnabled(tieOn_->isChecked());
        tieInclination_->setEnabled(tieOn_->isChecked() && tieDirection_->isChecked());
        tieAzimuth_->setEnabled(tieOn_->isChecked() && tieDirection_->isChecked());
        elevation_->setEnabled(elevationOn_->isChecked());
        section_->setEnabled(sectionOn_->isChecked());
        calibration_->setEnabled(calibrationOn_->isChecked());
    };
    for (QCheckBox* c :
         {latitudeOn_, tieOn_, tieDirection_, elevationOn_, sectionOn_, calibrationOn_})
        connect(c, &QCheckBox::toggled, this, enable);
    enable();
    connect(latitude_, &QDoubleSpinBox::valueChanged, this, [this] { revalidate(); });
    connect(latitudeOn_, &QCheckBox::toggled, this, [this] { revalidate(); });
    connect(grid_, &GridChooser::validityChanged, this, [this] { revalidate(); });
    revalidate();
}

void WellDataDialog::revalidate() {
    const double latitude = latitudeOn_->isChecked() ? latitude_->value() : logLatitudeDeg_;
    grid_->blockSignals(true);
    grid_->setWellhead(latitude, longitudeDeg_);
    grid_->blockSignals(false);
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(grid_->valid());
}

io::ProjectSettings WellDataDialog::settings() const {
    io::ProjectSettings s = initial_;
    s.latitudeDeg =
        latitudeOn_->isChecked() ? std::optional<double>(latitude_->value()) : std::nullopt;
    s.grid = grid_->grid();
    if (tieOn_->isChecked()) {
        core::TieOn t{tieMd_->value(),   tieTvd_->value(), tieNorth_->value(),
                      tieEast_->value(), std::nullopt,     std::nullopt};
        if (tieDirection_->isChecked()) {
            t.inclination = core::units::degToRad(tieInclination_->value());
            t.azimuth = core::units::degToRad(tieAzimuth_->value());
        }
        s.tieOn = t;
    } else {
        s.tieOn.reset();
    }
    s.well.rotaryTableElevation =
        elevationOn_->isChecked() ? std::optional<double>(elevation_->value()) : std::nullopt;
    s.well.sectionAzimuthDeg =
        sectionOn_->isChecked() ? std::optional<double>(section_->value()) : std::nullopt;
    s.well.pad = pad_->text().trimmed().toStdString();
    s.well.crew = crew_->text().trimmed().toStdString();
    s.well.calibrationDate = calibrationOn_->isChecked() && calibration_->date().isValid()
                                 ? calibration_->date().toString(Qt::ISODate).toStdString()
                                 : std::string();
    return s;
}

}  // namespace apsida::app
