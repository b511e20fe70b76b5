#include "GuiEnvironment.h"

#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QGuiApplication>

namespace apsida::report {

void ensureRuntimeDir() {
    if (qEnvironmentVariableIsSet("XDG_RUNTIME_DIR"))
        return;
    const QString dir = QDir::tempPath() + QStringLiteral("/runtime-") +
                        QString::number(static_cast<qulonglong>(::getuid()));
    QDir().mkpath(dir);
    QFile::setPermissions(dir,
                          QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    qputenv("XDG_RUNTIME_DIR", dir.toLocal8Bit());
}

void ensureGuiApplication() {
    if (QGuiApplication::instance() != nullptr)
        return;
    ensureRuntimeDir();
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "apsida";
    static char* argv[] = {name, nullptr};
    static QGuiApplication app(argc, argv);
}

}  // namespace apsida::report
