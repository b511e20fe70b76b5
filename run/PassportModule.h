#pragma once
// The well passport is the one output of a run that needs Qt Gui (QPdfWriter, QPainter). It lives
// in a module of its own, libapsida_passport.so (report/PassportModule.cpp), which a program loads
// only when a passport is asked for: apsida-cli without --report never maps Qt Gui.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/planning/SurveyPlanner.h"
#include "run/Run.h"

class QPagedPaintDevice;  // Qt Gui's, only passed through to the module

namespace apsida::run {

/// The passport of the run as PDF bytes, in `language` ("en" or "ru"), stating `processedAt`
/// [s since 1970, UTC]. Loads the module on first use. Throws std::runtime_error when the module
/// cannot be loaded or the passport cannot be drawn.
std::string renderPassport(const Run& run, const std::string& language, std::int64_t processedAt);

/// The same pages painted on a paged device (the desktop's QPrinter), which the module sets to A4
/// landscape. Throws std::runtime_error as renderPassport does.
void paintPassport(const Run& run, const std::string& language, std::int64_t processedAt,
                   QPagedPaintDevice* device);

/// The survey programme's one-page PDF (report/PlanReport.h) from the same module, in `language`;
/// latitude and the azimuth tolerance in radians, the others in metres.
/// Throws std::runtime_error as renderPassport does.
std::string renderPlanReport(const core::SurveyPlan& plan, const std::string& planName,
                             const std::string& toolName, double latitude,
                             std::optional<double> toleranceHorizontal,
                             std::optional<double> toleranceVertical,
                             std::optional<double> toleranceAzimuth, const std::string& language);

/// Where the module is looked for, in order: $APSIDA_PASSPORT_MODULE, beside the installed
/// program (<bindir>/../lib/apsida/libapsida_passport.so), the build tree's.
std::vector<std::string> passportModuleCandidates();

/// Whether this process has loaded the module (a run without a passport never does).
bool passportModuleLoaded();

}  // namespace apsida::run
