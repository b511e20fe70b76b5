// The views tests' main: the surface format VTK needs, then a QApplication (on the X display the
// test runner provides; scripts/test.sh starts an Xvfb), then GoogleTest.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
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
    // Each test program its own application settings (remembered layout, defaults, recent
    // files): CTest runs them in parallel, and the user's own stay untouched.
    QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
