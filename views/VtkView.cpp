#include "VtkView.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QVBoxLayout>

#include <vtkAbstractContextItem.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "VtkWidget.h"

namespace apsida::views {

VtkView::VtkView(QWidget* parent) : QWidget(parent), vtk_(new VtkWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(vtk_);
}

VtkView::~VtkView() = default;

void VtkView::hostChart(vtkContextView* view, vtkAbstractContextItem* item,
                        vtkContextInteractorStyle* style) {
    view->SetRenderWindow(vtk_->renderWindow());
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    view->GetScene()->AddItem(item);
    style->SetScene(view->GetScene());
    vtk_->setInteractorStyle(style);
}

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
