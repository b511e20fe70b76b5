#include "GridChooser.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QIntValidator>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

#include "core/base/Units.h"
#include "geodesy/GridProjection.h"
#include "geodesy/GridSystem.h"

namespace apsida::app {

namespace {

// The kinds in the combo box, in order.
enum Kind { None, UtmAuto, UtmZone, Sk42Auto, Sk42Zone, Gsk2011Auto, Gsk2011Zone, Epsg };

}  // namespace

GridChooser::GridChooser(QWidget* parent) : QWidget(parent) {
    kind_ = new QComboBox;
    kind_->setObjectName(QStringLiteral("gridKind"));
    kind_->addItem(tr("none (no grid coordinates)"));
    kind_->addItem(tr("UTM, the wellhead's zone"));
    kind_->addItem(tr("UTM, zone…"));
    kind_->addItem(tr("Gauss–Krüger SK-42, the wellhead's zone"));
    kind_->addItem(tr("Gauss–Krüger SK-42, zone…"));
    kind_->addItem(tr("Gauss–Krüger GSK-2011, the wellhead's zone"));
    kind_->addItem(tr("Gauss–Krüger GSK-2011, zone…"));
    kind_->addItem(tr("EPSG code…"));
    zone_ = new QSpinBox;
    zone_->setObjectName(QStringLiteral("gridZone"));
    zone_->setRange(1, 60);
    hemisphere_ = new QComboBox;
    hemisphere_->setObjectName(QStringLiteral("gridHemisphere"));
    hemisphere_->addItem(tr("north"), QStringLiteral("N"));
    hemisphere_->addItem(tr("south"), QStringLiteral("S"));
    epsg_ = new QLineEdit;
    epsg_->setObjectName(QStringLiteral("gridEpsg"));
    epsg_->setPlaceholderText(QStringLiteral("28413"));
    epsg_->setValidator(new QIntValidator(1, 999999, epsg_));
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("gridMessage"));
    message_->setWordWrap(true);
    auto* row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(kind_, 1);
    row->addWidget(zone_);
    row->addWidget(hemisphere_);
    row->addWidget(epsg_);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->addLayout(row);
    column->addWidget(message_);
    connect(kind_, &QComboBox::currentIndexChanged, this, [this] { update(); });
    connect(zone_, &QSpinBox::valueChanged, this, [this] { update(); });
    connect(hemisphere_, &QComboBox::currentIndexChanged, this, [this] { update(); });
    connect(epsg_, &QLineEdit::textChanged, this, [this] { update(); });
    update();
}

void GridChooser::setGrid(const std::string& text) {
    const auto system = geodesy::GridSystem::parse(text);
    if (text == "none" || !system) {
        kind_->setCurrentIndex(None);
        update();
        return;
    }
    const geodesy::GridSystem& g = system.value();
    switch (g.kind()) {
        case geodesy::GridSystem::Kind::Utm:
            kind_->setCurrentIndex(g.zone() ? UtmZone : UtmAuto);
            if (g.zone())
                zone_->setValue(*g.zone());
            hemisphere_->setCurrentIndex(
                g.hemisphere() == geodesy::GridSystem::Hemisphere::South ? 1 : 0);
            break;
        case geodesy::GridSystem::Kind::GaussKrugerSk42:
            kind_->setCurrentIndex(g.zone() ? Sk42Zone : Sk42Auto);
            if (g.zone())
                zone_->setValue(*g.zone());
            break;
        case geodesy::GridSystem::Kind::GaussKrugerGsk2011:
            kind_->setCurrentIndex(g.zone() ? Gsk2011Zone : Gsk2011Auto);
            if (g.zone())
                zone_->setValue(*g.zone());
            break;
        case geodesy::GridSystem::Kind::Epsg:
            kind_->setCurrentIndex(Epsg);
            epsg_->setText(QString::number(g.epsgCode().value_or(0)));
            break;
    }
    update();
}

std::string GridChooser::grid() const {
    const QString zone = QString::number(zone_->value());
    switch (kind_->currentIndex()) {
        case UtmAuto:
            return "utm";
        case UtmZone:
            return ("utm:" + zone + hemisphere_->currentData().toString()).toStdString();
        case Sk42Auto:
            return "gk-sk42";
        case Sk42Zone:
            return ("gk-sk42:" + zone).toStdString();
        case Gsk2011Auto:
            return "gk-gsk2011";
        case Gsk2011Zone:
            return ("gk-gsk2011:" + zone).toStdString();
        case Epsg:
            return ("EPSG:" + epsg_->text().trimmed()).toStdString();
        default:
            return "none";
    }
}

void GridChooser::setWellhead(double latitudeDeg, double longitudeDeg) {
    wellheadKnown_ = std::isfinite(latitudeDeg) && std::isfinite(longitudeDeg);
    latitude_ = latitudeDeg;
    longitude_ = longitudeDeg;
    update();
}

QString GridChooser::error() const {
    const std::string text = grid();
    if (text == "none")
        return {};
    if (kind_->currentIndex() == Epsg && epsg_->text().trimmed().isEmpty())
        return tr("Enter an EPSG code.");
    const auto system = geodesy::GridSystem::parse(text);
    if (!system)
        return QString::fromStdString(system.error());
    if (!wellheadKnown_)
        return {};
    const auto projection = geodesy::GridProjection::create(
        system.value(), core::units::degToRad(latitude_), core::units::degToRad(longitude_));
    if (!projection)
        return QString::fromStdString(projection.error());
    return {};
}

void GridChooser::update() {
    const int k = kind_->currentIndex();
    const bool zoned = k == UtmZone || k == Sk42Zone || k == Gsk2011Zone;
    zone_->setVisible(zoned);
    hemisphere_->setVisible(k == UtmZone);
    epsg_->setVisible(k == Epsg);
    if (k == Sk42Zone)
        zone_->setRange(geodesy::GridSystem::kSk42FirstZone, geodesy::GridSystem::kSk42LastZone);
    else if (k == Gsk2011Zone)
        zone_->setRange(geodesy::GridSystem::kGsk2011FirstZone,
                        geodesy::GridSystem::kGsk2011LastZone);
    else
        zone_->setRange(1, 60);
    const QString why = error();
    message_->setText(why.isEmpty() ? QString() : tr("Not usable here: %1").arg(why));
    message_->setStyleSheet(QStringLiteral("color: #a02020"));
    message_->setVisible(!why.isEmpty());
    emit validityChanged(why.isEmpty());
}

}  // namespace apsida::app
