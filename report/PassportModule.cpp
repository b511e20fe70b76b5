// The entry point of libapsida_passport.so (report/PassportReport.h): the only symbol the module
// exports (and apsida_paint_passport, the same pages on a printer). A program without a Qt
// application gets a QGuiApplication on the offscreen platform.

#include "GuiEnvironment.h"
#include "PassportReport.h"

extern "C" __attribute__((visibility("default"))) bool apsida_render_passport(
    const apsida::report::PassportInput* input, QByteArray* pdf, QString* error) {
    if (input == nullptr || pdf == nullptr)
        return false;
    apsida::report::ensureGuiApplication();
    return apsida::report::renderPassport(*input, pdf, error);
}

extern "C" __attribute__((visibility("default"))) bool apsida_paint_passport(
    const apsida::report::PassportInput* input, QPagedPaintDevice* device, QString* error) {
    if (input == nullptr || device == nullptr)
        return false;
    apsida::report::ensureGuiApplication();
    return apsida::report::paintPassport(*input, device, error);
}
