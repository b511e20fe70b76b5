#include "RunView.h"

namespace apsida::views {

RunView::RunView(QWidget* parent) : VtkView(parent) {}

RunView::~RunView() = default;

void RunView::setPlan(std::shared_ptr<const PlannedPath>) {}

void RunView::setHighlight(const Highlight& highlight) {
    highlight_ = highlight;
}

}  // namespace apsida::views
