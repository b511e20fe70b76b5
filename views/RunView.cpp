#include "RunView.h"

namespace apsida::views {

RunView::RunView(QWidget* parent) : VtkView(parent) {}

RunView::~RunView() = default;

}  // namespace apsida::views
