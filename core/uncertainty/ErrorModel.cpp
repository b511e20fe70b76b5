#include "core/uncertainty/ErrorModel.h"

#include <array>
#include <utility>

namespace apsida::core {
namespace {

using F = WeightingFunction;
constexpr std::array<std::pair<F, std::string_view>, 53> kNames{{
    {F::DepthReference, "DREF"},
    {F::DepthScale, "DSF"},
    {F::DepthStretch, "DST"},
    {F::Xym1, "XYM1"},
    {F::Xym2, "XYM2"},
    {F::Xym3, "XYM3"},
    {F::Xym4, "XYM4"},
    {F::Xym3E, "XYM3E"},
    {F::Xym4E, "XYM4E"},
    {F::Sag, "SAG"},
    {F::SagE, "SAGE"},
    {F::XclAzimuth, "XCLA"},
    {F::XclHighside, "XCLH"},
    {F::AxyBias, "AXY-B"},
    {F::AxyScale, "AXY-SF"},
    {F::AxyMisalignment, "AXY-MIS"},
    {F::AxyGravityBias, "AXY-GB"},
    {F::AxyzXyBias, "AXYZ-XYB"},
    {F::AxyzZBias, "AXYZ-ZB"},
    {F::AxyzScale, "AXYZ-SF"},
    {F::AxyzMisalignment, "AXYZ-MIS"},
    {F::GxyB1, "GXY-B1"},
    {F::GxyB2, "GXY-B2"},
    {F::GxyRandomNoise, "GXY-RN"},
    {F::GxyRandomNoiseRaw, "GXY-RN-RAW"},
    {F::GxyG1, "GXY-G1"},
    {F::GxyG2, "GXY-G2"},
    {F::GxyG3, "GXY-G3"},
    {F::GxyG4, "GXY-G4"},
    {F::GxyScale, "GXY-SF"},
    {F::GxyMisalignment, "GXY-MIS"},
    {F::GxyzXyB1, "GXYZ-XYB1"},
    {F::GxyzXyB2, "GXYZ-XYB2"},
    {F::GxyzXyRandomNoise, "GXYZ-XYRN"},
    {F::GxyzXyG1, "GXYZ-XYG1"},
    {F::GxyzXyG2, "GXYZ-XYG2"},
    {F::GxyzXyG3, "GXYZ-XYG3"},
    {F::GxyzXyG4, "GXYZ-XYG4"},
    {F::GxyzZB, "GXYZ-ZB"},
    {F::GxyzZRandomNoise, "GXYZ-ZRN"},
    {F::GxyzZG1, "GXYZ-ZG1"},
    {F::GxyzZG2, "GXYZ-ZG2"},
    {F::GxyzScale, "GXYZ-SF"},
    {F::GxyzMisalignment, "GXYZ-MIS"},
    {F::ExternalReference, "EXT-REF"},
    {F::GxyDrift, "GXY-GD"},
    {F::GxyRandomWalk, "GXY-GRW"},
    {F::GzDrift, "GZ-GD"},
    {F::GzRandomWalk, "GZ-GRW"},
    {F::GxyzDrift, "GXYZ-GD"},
    {F::GxyzRandomWalk, "GXYZ-GRW"},
    {F::DepthReference, "DRE"},  // aliases: the SPE 90408 / Rev 4 labels
    {F::Sag, "VSAG"},
}};

}  // namespace

std::string_view weightingFunctionName(WeightingFunction function) {
    for (const auto& [f, name] : kNames) {
        if (f == function)
            return name;
    }
    return "?";
}

std::optional<WeightingFunction> weightingFunctionFromName(std::string_view name) {
    for (const auto& [f, n] : kNames) {
        if (n == name)
            return f;
    }
    return std::nullopt;
}

bool isRecurrence(WeightingFunction function) {
    switch (function) {
        case F::GxyDrift:
        case F::GxyRandomWalk:
        case F::GzDrift:
        case F::GzRandomWalk:
        case F::GxyzDrift:
        case F::GxyzRandomWalk:
            return true;
        default:
            return false;
    }
}

}  // namespace apsida::core
