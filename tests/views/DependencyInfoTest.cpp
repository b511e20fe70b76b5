// DependencyInfo (views/DependencyInfo.h). The expected majors come from shared/design.md and the
// top-level CMakeLists.txt: the views layer is Qt 6 (find_package(Qt6 6.4)) and VTK 9
// (find_package(VTK 9.1)); Debian 12's VTK Qt module is built against Qt 5, so a Qt 5 here would
// mean that module slipped into the link.

#include "views/DependencyInfo.h"

#include <gtest/gtest.h>

#include <string>

namespace apsida::views {
namespace {

TEST(DependencyInfo, QtIsSix) {
    const DependencyInfo info = dependencyInfo();
    EXPECT_EQ(info.qtMajor, 6) << "Qt " << info.qtVersion;
    EXPECT_NE(info.qtMajor, 5);
}

TEST(DependencyInfo, VtkIsNine) {
    const DependencyInfo info = dependencyInfo();
    EXPECT_EQ(info.vtkMajor, 9) << "VTK " << info.vtkVersion;
}

TEST(DependencyInfo, VersionStringsAgreeWithMajors) {
    const DependencyInfo info = dependencyInfo();
    ASSERT_FALSE(info.qtVersion.empty());
    ASSERT_FALSE(info.vtkVersion.empty());
    EXPECT_EQ(info.qtVersion.rfind(std::to_string(info.qtMajor) + ".", 0), 0u) << info.qtVersion;
    EXPECT_EQ(info.vtkVersion.rfind(std::to_string(info.vtkMajor) + ".", 0), 0u) << info.vtkVersion;
}

}  // namespace
}  // namespace apsida::views
