#include "DependencyInfo.h"

#include <vtkVersion.h>
#include <QString>
#include <QtGlobal>

namespace apsida::views {

DependencyInfo dependencyInfo() {
    DependencyInfo info;
    info.qtVersion = qVersion();
    info.vtkVersion = vtkVersion::GetVTKVersion();
    info.qtMajor = QString::fromStdString(info.qtVersion).section('.', 0, 0).toInt();
    info.vtkMajor = vtkVersion::GetVTKMajorVersion();
    return info;
}

}  // namespace apsida::views
