#pragma once
// The survey programme (`apsida-cli plan --report`) as one A4 page a field engineer takes to the
// rig, in English or Russian: the well, the tool and the tolerance; the programme (stations,
// spans, positions, dwell, formula, notes); the predicted accuracy at TD and along the path; the
// rig time and the verdict. Built into libapsida_passport.so beside the passport (its second entry
// point, apsida_render_plan) and loaded by run/PassportModule in the same way; it needs no
// display. This header is the module's interface: plain, core and QtCore types only.

#include <QByteArray>
#include <QString>
#include <optional>

#include "core/planning/SurveyPlanner.h"

namespace apsida::report {

struct PlanReportInput {
    const core::SurveyPlan* plan = nullptr;
    QString planName;                                              ///< the plan file's name
    QString toolName;                                              ///< the tool model's name
    double latitude = 0.0;                                         ///< [rad]
    std::optional<double> toleranceHorizontal, toleranceVertical;  ///< [m]
    std::optional<double> toleranceAzimuth;  ///< every station's predicted 1σ azimuth [rad]
    QString softwareVersion;
    QString language = QStringLiteral("en");  ///< "en" or "ru"
};

/// The one-page PDF as bytes; false with the reason in `error`.
bool renderPlanReport(const PlanReportInput& input, QByteArray* pdf, QString* error);

/// The module's entry point: bool apsida_render_plan(const PlanReportInput*, QByteArray*,
/// QString*).
inline constexpr const char* kPlanEntry = "apsida_render_plan";

}  // namespace apsida::report
