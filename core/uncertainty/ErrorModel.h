#pragma once
// An ISCWSA error model as plain data (ISCWSA MWD Rev 4/5; SPE 67616 Williamson; SPE 90408
// Torkildsen et al. for the gyro terms): error terms with a magnitude in SI units, a weighting
// function (the "vector" of the model tables) and a propagation mode, plus the tool parameters that
// the gyro weighting functions need. The files that hold models are parsed in io/.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/Units.h"

namespace apsida::core {

/// How the errors of one term correlate from station to station (SPE 67616 §"Propagation"):
/// random = independent at every station; systematic = one value for the survey leg; per well =
/// one value for the well; global = one value for all wells. Within one survey the last three
/// propagate alike.
enum class PropagationMode : std::uint8_t { Random, Systematic, PerWell, Global };

/// The weighting functions (∂(MD, inclination, azimuth)/∂ε), named as in the ISCWSA / OWSG tables.
/// XY* gyros measure in the tool's cross-axis plane (SPE 90408 Table 2), XYZ* with a third, axial
/// gyro (Table 3); *Gd / *Grw are the continuous-mode drift and random-walk recurrences (Tables
/// 6–8).
enum class WeightingFunction : std::uint8_t {
    // depth
    DepthReference,  ///< DREF: dD = 1
    DepthScale,      ///< DSF: dD = MD
    DepthStretch,    ///< DST: dD = MD·TVD
    // misalignment, sag
    Xym1,   ///< XYM1 (MIS1): dI = |sin I|
    Xym2,   ///< XYM2 (MIS2): dA = −1
    Xym3,   ///< XYM3 (MIS3): dI = |cos I| cos A, dA = −|cos I| sin A / sin I
    Xym4,   ///< XYM4 (MIS4): dI = |cos I| sin A, dA = |cos I| cos A / sin I
    Xym3E,  ///< XYM3E: XYM3 · max(1, √(10 m / ΔMD))
    Xym4E,  ///< XYM4E: XYM4 · max(1, √(10 m / ΔMD))
    Sag,    ///< SAG (VSAG): dI = sin I
    SagE,   ///< SAGE: dI = sin^¼ I
    // extended course length (SPE 187249), defined per course in north/east/vertical
    XclAzimuth,   ///< XCLA
    XclHighside,  ///< XCLH
    // accelerometers (the cant angle of ToolParameters applies to the XY ones)
    AxyBias,           ///< AXY-B: dI = 1 / (G cos(I − kγ))
    AxyScale,          ///< AXY-SF: dI = tan(I − kγ)
    AxyMisalignment,   ///< AXY-MIS: dI = 1
    AxyGravityBias,    ///< AXY-GB: dI = tan(I − kγ) / G
    AxyzXyBias,        ///< AXYZ-XYB: dI = cos I / G
    AxyzZBias,         ///< AXYZ-ZB: dI = sin I / G
    AxyzScale,         ///< AXYZ-SF: dI = 1.3 sin I cos I
    AxyzMisalignment,  ///< AXYZ-MIS: dI = 1
    // XY gyros, stationary (gyrocompassing); Ωh = Ω cos φ
    GxyB1,              ///< GXY-B1: dA = sin A / (Ωh cos I)
    GxyB2,              ///< GXY-B2: dA = cos A / Ωh
    GxyRandomNoise,     ///< GXY-RN: dA = NRF √(1 − cos²A sin²I) / (Ωh cos I)
    GxyRandomNoiseRaw,  ///< the same without the noise-reduction factor (SPE 90408 model 3 GRN)
    GxyG1,              ///< GXY-G1: dA = cos A sin I / Ωh
    GxyG2,              ///< GXY-G2: dA = cos A cos I / Ωh
    GxyG3,              ///< GXY-G3: dA = sin A / Ωh
    GxyG4,              ///< GXY-G4: dA = sin A tan I / Ωh
    GxyScale,           ///< GXY-SF: dA = tan φ sin A tan I
    GxyMisalignment,    ///< GXY-MIS: dA = 1 / (cos φ cos I)
    // XYZ gyros, stationary
    GxyzXyB1,           ///< GXYZ-XYB1: dA = sin A cos I / Ωh
    GxyzXyB2,           ///< GXYZ-XYB2: dA = cos A / Ωh
    GxyzXyRandomNoise,  ///< GXYZ-XYRN: dA = √(1 − sin²A sin²I) / Ωh
    GxyzXyG1,           ///< GXYZ-XYG1: dA = cos A sin I / Ωh
    GxyzXyG2,           ///< GXYZ-XYG2: dA = cos A cos I / Ωh
    GxyzXyG3,           ///< GXYZ-XYG3: dA = sin A cos²I / Ωh
    GxyzXyG4,           ///< GXYZ-XYG4: dA = sin A sin I cos I / Ωh
    GxyzZB,             ///< GXYZ-ZB: dA = sin A sin I / Ωh
    GxyzZRandomNoise,   ///< GXYZ-ZRN: dA = sin A sin I / Ωh
    GxyzZG1,            ///< GXYZ-ZG1: dA = sin A sin²I / Ωh
    GxyzZG2,            ///< GXYZ-ZG2: dA = sin A sin I cos I / Ωh
    GxyzScale,          ///< GXYZ-SF: dA = tan φ sin A sin I cos I
    GxyzMisalignment,   ///< GXYZ-MIS: dA = 1 / cos φ
    // external reference of a continuous survey started without gyrocompassing
    ExternalReference,  ///< EXT-REF: dA = 1
    // continuous mode (recurrences over the course ΔMD at running speed c; Ī the mean inclination)
    GxyDrift,        ///< GXY-GD: h += ΔMD / (c sin Ī)
    GxyRandomWalk,   ///< GXY-GRW: h = √(h² + ΔMD / (c sin²Ī))
    GzDrift,         ///< GZ-GD: h += ΔMD / (c cos Ī)
    GzRandomWalk,    ///< GZ-GRW: h = √(h² + ΔMD / (c cos²Ī))
    GxyzDrift,       ///< GXYZ-GD: h += ΔMD / c
    GxyzRandomWalk,  ///< GXYZ-GRW: h = √(h² + ΔMD / c)
};

/// The ISCWSA / OWSG name of a weighting function ("GXY-B1"), and the reverse.
std::string_view weightingFunctionName(WeightingFunction function);
std::optional<WeightingFunction> weightingFunctionFromName(std::string_view name);

/// Whether the function is a continuous-mode recurrence (its weight accumulates along the survey).
bool isRecurrence(WeightingFunction function);

/// Where along the survey a term is active, and what it carries where it is not (SPE 90408 App. C:
/// the stationary initialisation carried into the continuous section).
struct InclinationGate {
    enum class Carry : std::uint8_t {
        None,          ///< active for minimum ≤ I ≤ maximum, zero elsewhere
        AboveMaximum,  ///< as None, but above maximum the weight is frozen at I = maximum
        OnlyCarried,   ///< zero up to minimum; above it only the value at I = minimum (the init)
    };
    double minimum = -std::numeric_limits<double>::infinity();  ///< [rad]
    double maximum = std::numeric_limits<double>::infinity();   ///< [rad]
    Carry carry = Carry::None;
};

struct ErrorTerm {
    std::string name;  ///< the model's label ("GXY-B1S")
    WeightingFunction function = WeightingFunction::DepthReference;
    PropagationMode mode = PropagationMode::Systematic;
    /// 1σ in SI: m, rad, m/s², rad/s (gyro biases, drifts), rad/√s (random walks), 1/m, or none.
    double magnitude = 0.0;
    std::string unit;  ///< the unit it was given in, for messages
    InclinationGate gate;
};

/// Tool constants the weighting functions refer to.
struct ToolParameters {
    double gravity = units::kStandardGravity;  ///< G [m/s²]
    double noiseReductionFactor = 1.0;         ///< NRF of the stationary random noise
    /// Running speed of a continuous survey [m/s]; required by the drift / random-walk terms.
    std::optional<double> runningSpeed;
    double accelerometerCant = 0.0;  ///< γ of canted XY accelerometers [rad] (SPE 90408 model 4)
    /// XCL tortuosity [rad/m]; ISCWSA default 1°/100 ft.
    double xclTortuosity = units::degToRad(1.0) / 30.48;
    /// Inclination of the end of the stationary (gyrocompass) section [rad], when the tool
    /// re-initialises on every return to it; the carried initialisation and the XY random walk are
    /// then independent from one continuous section to the next (ISCWSA Rev 5 eqs 44–46).
    std::optional<double> staticEndInclination;
    double maximumInclination = units::kPi;  ///< the model's range of validity [rad]
};

struct ErrorModel {
    std::string name;
    ToolParameters parameters;
    std::vector<ErrorTerm> terms;
    /// What the model's source left open and was assumed (shown to the user).
    std::vector<std::string> assumptions;
};

}  // namespace apsida::core
