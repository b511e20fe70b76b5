// The views tests' main: the surface format VTK needs, then a QApplication (on the X display the
// test runner provides; scripts/test.sh starts an Xvfb), then GoogleTest.

#include <gtest/gtest.h>

#include <QApplication>
#include <cstring>
#include <memory>

#include "views/VtkWidget.h"

int main(int argc, char** argv) {
    // Listing the tests (CTest's discovery at build time) needs no display.
    bool listing = false;
    for (int i = 1; i < argc; ++i)
        listing = listing || std::strcmp(argv[i], "--gtest_list_tests") == 0;
    apsida::views::VtkWidget::setDefaultSurfaceFormat();
    std::unique_ptr<QApplication> app;
    if (!listing)
        app = std::make_unique<QApplication>(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
