#pragma once
// The plan of the well: east across, north up, at true scale, stations marked.

#include "WellPlotView.h"

namespace apsida::views {

class PlanView : public WellPlotView {
    Q_OBJECT
  public:
    explicit PlanView(QWidget* parent = nullptr) : WellPlotView(WellProjection::Plan, parent) {}
};

}  // namespace apsida::views
