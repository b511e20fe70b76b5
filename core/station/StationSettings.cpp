#include "core/station/StationSettings.h"

#include <cmath>

#include <string>

namespace apsida::core {

ErrorBudget ErrorBudget::fromToolModel(const ToolModel& t) {
    ErrorBudget b;
    b.gyroScaleSigma = t.gyro.scaleFactorSigma;
    b.accelBiasSigma = t.accelerometers.biasSigma;
    b.accelScaleSigma = t.accelerometers.scaleFactorSigma;
    b.latitudeSigma = t.latitudeSigma;
    b.frameAngleSigma = t.frame.quantum / std::sqrt(12.0);
    b.frameAngleCorrelation = std::nullopt;
    b.misalignmentYSigma = t.gyro.misalignmentYSigma;
    b.gSensitivitySigma = t.gyro.gSensitivitySigma;
    b.instabilitySigma = t.gyro.instabilitySigma;
    b.instabilityTime = t.gyro.instabilityTime;
    return b;
}

std::string_view toString(FormulaPolicy policy) {
    switch (policy) {
        case FormulaPolicy::Auto:
            return "auto";
        case FormulaPolicy::Rule:
            return "rule";
        case FormulaPolicy::Sin:
            return "sin";
        case FormulaPolicy::Tg:
            return "tg";
        case FormulaPolicy::Ml:
            return "ml";
    }
    return "auto";
}

std::string_view toString(AzimuthFormula formula) {
    switch (formula) {
        case AzimuthFormula::Sin:
            return "sin";
        case AzimuthFormula::Tg:
            return "tg";
        case AzimuthFormula::Ml:
            return "ml";
        case AzimuthFormula::Vertical:
            return "vertical";
    }
    return "vertical";
}

Result<FormulaPolicy> formulaPolicyFromString(std::string_view name) {
    for (FormulaPolicy p : {FormulaPolicy::Auto, FormulaPolicy::Rule, FormulaPolicy::Sin,
                            FormulaPolicy::Tg, FormulaPolicy::Ml}) {
        if (name == toString(p))
            return p;
    }
    return Error{"unknown formula policy '" + std::string(name) + "' (auto, rule, sin, tg or ml)"};
}

}  // namespace apsida::core
