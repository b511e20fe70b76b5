#pragma once
// The vertical section: the horizontal displacement along the section azimuth across, TVD
// downward (plotted as −TVD, labelled positive), at true scale, stations marked. The azimuth is
// by default the direction of the bottom point's displacement.

#include <optional>

#include "WellPlotView.h"

namespace apsida::views {

class SectionView : public WellPlotView {
    Q_OBJECT
  public:
    explicit SectionView(QWidget* parent = nullptr);

    /// The section azimuth [degrees from true north]; rebuilds the plot.
    void setSectionAzimuth(double degrees);
    /// Back to the default (the bottom point's displacement direction).
    void useDefaultSectionAzimuth();
    /// The azimuth the next setRun builds with (the project's; none: the default), no rebuild.
    void presetSectionAzimuth(std::optional<double> degrees);
    /// The azimuth the plot was built with [degrees].
    [[nodiscard]] double sectionAzimuth() const;
};

}  // namespace apsida::views
