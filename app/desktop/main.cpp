// apsida: the desktop application (shared/spec/cli.md, "The desktop application's command line").
//   apsida [LOG.las | PROJECT.apsida]
//   apsida --screenshot FILE.png [--view VIEW] [--size WxH] [--lang en|ru] [LOG.las|PROJECT.apsida]
// Without an input the bundled sample is opened; --screenshot processes the input, renders one
// view into a PNG and exits with the CLI's codes (0, 2 bad input or usage, 1 other failure).

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <cstdio>

#include "CompanyDefaults.h"
#include "MainWindow.h"
#include "Screenshot.h"
#include "report/GuiEnvironment.h"
#include "run/Version.h"
#include "text/Wording.h"
#include "views/VtkWidget.h"

namespace {

constexpr int kExitBadInput = 2;

/// The bundled sample: installed beside the program (share/apsida/samples) or in the source tree.
QString bundledSample() {
    const QString installed = QCoreApplication::applicationDirPath() +
                              QStringLiteral("/../share/apsida/samples/sample-stations.las");
    if (QFileInfo::exists(installed))
        return QDir::cleanPath(installed);
    return QStringLiteral(APSIDA_SOURCE_RESOURCES "/samples/sample-stations.las");
}

/// The program's words and Qt's own (qtbase: the dialogs' buttons, from qt6-translations-l10n) in
/// `lang`, the system's when empty; the views, the messages and the passport follow it
/// (text::uiLanguage).
void installTranslators(QApplication& app, const QString& lang) {
    static QTranslator ours, qt;
    apsida::text::setUiLanguage(lang);
    const QLocale locale(apsida::text::uiLanguage());
    if (ours.load(locale, QStringLiteral("apsida"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        app.installTranslator(&ours);
    if (qt.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(&qt);
}

}  // namespace

int main(int argc, char** argv) {
    apsida::report::ensureRuntimeDir();
    apsida::views::VtkWidget::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Apsida"));
    QApplication::setOrganizationName(QStringLiteral("Apsida"));
    QApplication::setApplicationVersion(QString::fromUtf8(apsida::kVersion));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Post-processing of one-axis gyroscopic inclinometer logs"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("render one view into FILE.png and exit"),
                                        QStringLiteral("FILE.png"));
    const QCommandLineOption view(
        QStringLiteral("view"),
        QStringLiteral("trajectory, plan, section, azimuth-error, whipstock, raw-log, stations, "
                       "allan (of a static record) or window (the whole main window)"),
        QStringLiteral("VIEW"), QStringLiteral("trajectory"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("image size"),
                                  QStringLiteral("WxH"), QStringLiteral("1280x800"));
    const QCommandLineOption lang(QStringLiteral("lang"), QStringLiteral("en or ru"),
                                  QStringLiteral("LANG"));
    parser.addOptions({screenshot, view, size, lang});
    parser.addPositionalArgument(QStringLiteral("input"),
                                 QStringLiteral("a raw log (.las) or a project (.apsida)"));
    if (!parser.parse(QCoreApplication::arguments())) {
        std::fprintf(stderr, "apsida: %s\n", qPrintable(parser.errorText()));
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return 0;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("apsida %s\n", apsida::kVersion);
        return 0;
    }
    const QStringList inputs = parser.positionalArguments();
    if (inputs.size() > 1) {
        std::fprintf(stderr, "apsida: one input at most, got %lld\n",
                     static_cast<long long>(inputs.size()));
        return kExitBadInput;
    }
    const QString language = parser.value(lang);
    if (!language.isEmpty() && language != QStringLiteral("en") &&
        language != QStringLiteral("ru")) {
        std::fprintf(stderr, "apsida: --lang must be en or ru, got '%s'\n", qPrintable(language));
        return kExitBadInput;
    }
    // The company default's language unless --lang says otherwise (screenshots always say).
    installTranslators(app, language.isEmpty() && !parser.isSet(screenshot)
                                ? apsida::app::CompanyDefaults::load().language
                                : language);
    const QString input = inputs.isEmpty() ? bundledSample() : inputs.front();

    if (parser.isSet(screenshot)) {
        apsida::app::ScreenshotRequest request;
        request.output = parser.value(screenshot);
        request.view = parser.value(view);
        request.sizeText = parser.value(size);
        request.input = input;
        request.inputGiven = !inputs.isEmpty();
        return apsida::app::takeScreenshot(request);
    }

    apsida::app::MainWindow window;
    window.show();
    window.openFile(input);
    return QApplication::exec();
}
