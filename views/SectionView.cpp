#include "SectionView.h"

#include "core/base/Units.h"

namespace apsida::views {

SectionView::SectionView(QWidget* parent) : WellPlotView(WellProjection::Section, parent) {}

void SectionView::setSectionAzimuth(double degrees) {
    setAzimuthForBuild(core::units::degToRad(degrees), false);
    rebuild();
}

void SectionView::useDefaultSectionAzimuth() {
    setAzimuthForBuild(0.0, true);
    rebuild();
}

void SectionView::presetSectionAzimuth(std::optional<double> degrees) {
    setAzimuthForBuild(core::units::degToRad(degrees.value_or(0.0)), !degrees.has_value());
}

double SectionView::sectionAzimuth() const {
    return core::units::radToDeg(azimuthUsed());
}

}  // namespace apsida::views
