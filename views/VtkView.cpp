#include "VtkView.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QVBoxLayout>

#include "VtkWidget.h"

namespace apsida::views {

VtkView::VtkView(QWidget* parent) : QWidget(parent), vtk_(new VtkWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(vtk_);
}

VtkView::~VtkView() = default;

QImage VtkView::renderImage(QSize size) {
    if (isWindow()) {
        if (size.isValid())
            resize(size);
        if (!isVisible()) {
            // A screenshot of a view that is not on screen: QOpenGLWidget needs a shown window.
            setAttribute(Qt::WA_DontShowOnScreen, true);
            show();
        }
    }
    // Let the resize and the layout settle (under load the first events can lag behind).
    QElapsedTimer settle;
    settle.start();
    QSize last;
    int stable = 0;
    while (settle.elapsed() < 2000 && stable < 3) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        stable = vtk_->size() == last ? stable + 1 : 0;
        last = vtk_->size();
    }
    vtk_->grabScene();  // lays the scene out at this size
    beforeGrab();
    return vtk_->grabScene();
}

}  // namespace apsida::views
