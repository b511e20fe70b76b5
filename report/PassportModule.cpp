// The entry point of libapsida_passport.so (report/PassportReport.h): the only symbol the module
// exports. A program without a Qt application gets a QGuiApplication on the offscreen platform.

#include "GuiEnvironment.h"
#include "PassportReport.h"

extern "C" __attribute__((visibility("default"))) bool apsida_render_passport(
    const apsida::report::PassportInput* input, QByteArray* pdf, QString* error) {
    if (input == nullptr || pdf == nullptr)
        return false;
    apsida::report::ensureGuiApplication();
    return apsida::report::renderPassport(*input, pdf, error);
}
