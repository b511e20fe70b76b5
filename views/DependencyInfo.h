#pragma once
// The versions of Qt and VTK this layer runs against: shown in the About box and the passport's
// software line, and checked by a test (Debian's VTK Qt module is Qt5-only; we must be on Qt6).

#include <string>

namespace apsida::views {

struct DependencyInfo {
    std::string qtVersion;   ///< of the Qt library loaded at run time
    std::string vtkVersion;  ///< of the VTK library linked
    int qtMajor = 0;
    int vtkMajor = 0;
};

DependencyInfo dependencyInfo();

}  // namespace apsida::views
