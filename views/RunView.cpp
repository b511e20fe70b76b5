#include "RunView.h"

#include <QCoreApplication>
#include <QVBoxLayout>

#include "VtkWidget.h"

namespace apsida::views {

RunView::RunView(QWidget* parent) : QWidget(parent), vtk_(new VtkWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(vtk_);
}

RunView::~RunView() = default;

QImage RunView::renderImage(QSize size) {
    if (isWindow()) {
        if (size.isValid())
            resize(size);
        if (!isVisible()) {
            // A screenshot of a view that is not on screen: QOpenGLWidget needs a shown window.
            setAttribute(Qt::WA_DontShowOnScreen, true);
            show();
        }
    }
    QCoreApplication::processEvents();
    vtk_->grabScene();  // lays the scene out at this size
    beforeGrab();
    return vtk_->grabScene();
}

}  // namespace apsida::views
