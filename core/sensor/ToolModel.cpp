#include "core/sensor/ToolModel.h"

namespace apsida::core {

ToolModel defaultToolModel() {
    return ToolModel{};
}

ToolModel idealisedToolModel() {
    ToolModel t;
    t.name = "apsida-idealised";
    t.gyro.instabilitySigma = 0.0;
    t.gyro.temperatureCoefficient = 0.0;
    t.gyro.gSensitivitySigma = 0.0;
    t.gyro.misalignmentYSigma = 0.0;
    t.gyro.misalignmentZSigma = 0.0;
    t.frame.indexingSigma = 0.0;
    t.depth.scaleFactorSigma = 0.0;
    t.depth.offsetSigma = 0.0;
    return t;
}

}  // namespace apsida::core
