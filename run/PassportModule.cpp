#include "run/PassportModule.h"

#include <dlfcn.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QFile>
#include <QString>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "report/PassportReport.h"
#include "report/PlanReport.h"
#include "run/Version.h"

namespace apsida::run {

namespace {

using Entry = bool (*)(const report::PassportInput*, QByteArray*, QString*);
using PaintEntry = bool (*)(const report::PassportInput*, QPagedPaintDevice*, QString*);
using PlanEntry = bool (*)(const report::PlanReportInput*, QByteArray*, QString*);

struct Module {
    Entry entry = nullptr;
    PaintEntry paint = nullptr;
    PlanEntry plan = nullptr;
    std::string error;
};

std::filesystem::path programDirectory() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe.parent_path();
}

bool& loadedFlag() {
    static bool loaded = false;
    return loaded;
}

Module& module() {
    static Module m;
    static std::once_flag once;
    std::call_once(once, [] {
        std::string tried;
        for (const std::string& path : passportModuleCandidates()) {
            if (!std::filesystem::exists(path))
                continue;
            // Local: the module's own copies of core and io stay its own.
            void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (handle == nullptr) {
                tried += std::string(tried.empty() ? "" : "; ") + ::dlerror();
                continue;
            }
            void* symbol = ::dlsym(handle, report::kPassportEntry);
            if (symbol == nullptr) {
                tried += "; " + path + ": no " + report::kPassportEntry;
                continue;
            }
            m.entry = reinterpret_cast<Entry>(symbol);
            m.paint = reinterpret_cast<PaintEntry>(::dlsym(handle, report::kPassportPaintEntry));
            m.plan = reinterpret_cast<PlanEntry>(::dlsym(handle, report::kPlanEntry));
            loadedFlag() = true;
            return;
        }
        m.error = "the passport module libapsida_passport.so was not found or did not load" +
                  (tried.empty() ? std::string() : " (" + tried + ")");
    });
    return m;
}

}  // namespace

std::vector<std::string> passportModuleCandidates() {
    std::vector<std::string> out;
    if (const char* env = std::getenv("APSIDA_PASSPORT_MODULE"); env != nullptr && *env != '\0')
        out.emplace_back(env);
    const std::filesystem::path dir = programDirectory();
    if (!dir.empty())
        out.push_back((dir / ".." / "lib" / "apsida" / "libapsida_passport.so").lexically_normal());
#ifdef APSIDA_PASSPORT_MODULE_BUILD_PATH
    out.emplace_back(APSIDA_PASSPORT_MODULE_BUILD_PATH);
#endif
    return out;
}

bool passportModuleLoaded() {
    return loadedFlag();
}

namespace {

/// The file's SHA-256 as 64 hex digits (the passport names the log by its name and this); empty
/// when it cannot be read. Only the passport shows it, so it is taken when a passport is made, not
/// with every run (hashing the log cost a third of a whole `apsida-cli process`, issue 17).
std::string sha256OfFile(const std::string& path) {
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&file))
        return {};
    return hash.result().toHex().toStdString();
}

report::PassportInput passportInput(const Run& run, const std::string& language,
                                    std::int64_t processedAt) {
    report::PassportInput in;
    in.run = &run.result;
    in.log = run.log.get();
    in.site = run.site;
    in.language = QString::fromStdString(language);
    in.description = run.description;
    if (in.description.logSha256.empty() && run.log)
        in.description.logSha256 = sha256OfFile(run.log->path);
    in.processedAt = processedAt;
    in.warnings = run.warnings;
    if (run.grid) {
        in.grid = run.grid->values;
        in.gridName = QString::fromStdString(run.grid->crsName);
        in.wellheadGrid = run.grid->wellhead;
        in.convergence = run.grid->convergence;
    }
    return in;
}

}  // namespace

std::string renderPassport(const Run& run, const std::string& language, std::int64_t processedAt) {
    const Module& m = module();
    if (m.entry == nullptr)
        throw std::runtime_error(m.error);
    const report::PassportInput in = passportInput(run, language, processedAt);
    QByteArray pdf;
    QString error;
    if (!m.entry(&in, &pdf, &error))
        throw std::runtime_error(error.toStdString());
    return pdf.toStdString();
}

void paintPassport(const Run& run, const std::string& language, std::int64_t processedAt,
                   QPagedPaintDevice* device) {
    const Module& m = module();
    if (m.entry == nullptr)
        throw std::runtime_error(m.error);
    if (m.paint == nullptr)
        throw std::runtime_error(std::string("the passport module has no ") +
                                 report::kPassportPaintEntry);
    const report::PassportInput in = passportInput(run, language, processedAt);
    QString error;
    if (!m.paint(&in, device, &error))
        throw std::runtime_error(error.toStdString());
}

std::string renderPlanReport(const core::SurveyPlan& plan, const std::string& planName,
                             const std::string& toolName, double latitude,
                             std::optional<double> toleranceHorizontal,
                             std::optional<double> toleranceVertical,
                             std::optional<double> toleranceAzimuth, const std::string& language) {
    const Module& m = module();
    if (m.entry == nullptr)
        throw std::runtime_error(m.error);
    if (m.plan == nullptr)
        throw std::runtime_error(std::string("the passport module has no ") + report::kPlanEntry);
    report::PlanReportInput in;
    in.plan = &plan;
    in.planName = QString::fromStdString(planName);
    in.toolName = QString::fromStdString(toolName);
    in.latitude = latitude;
    in.toleranceHorizontal = toleranceHorizontal;
    in.toleranceVertical = toleranceVertical;
    in.toleranceAzimuth = toleranceAzimuth;
    in.softwareVersion = QString::fromUtf8(apsida::kVersion);
    in.language = QString::fromStdString(language);
    QByteArray pdf;
    QString error;
    if (!m.plan(&in, &pdf, &error))
        throw std::runtime_error(error.toStdString());
    return pdf.toStdString();
}

}  // namespace apsida::run
