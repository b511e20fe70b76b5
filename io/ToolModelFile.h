#pragma once
// The tool model as a file (`--tool FILE.json`, the project's "tool" field): the sensor data sheet
// of one tool class (core/sensor/ToolModel.h) in the trade's units. Every magnitude is optional
// and defaults to the data sheet's (core::defaultToolModel); a key that is not known, a value that
// is not a number or a magnitude below zero is refused with FILE:LINE, so a typo never falls back
// to a default silently.
//
//   {"format": "apsida-tool-model", "version": 1, "name": "...",
//    "gyro": {"arw_deg_per_sqrt_h": 0.01, "bias_deg_per_h": 0.033, ...},
//    "accelerometers": {...}, "frame": {...}, "depth": {...}, "latitude_sigma_deg": 1e-4,
//    "limits": {...}}

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/sensor/ToolModel.h"

namespace apsida::io {

/// One magnitude of the file: its section ("" at the top), key, the trade's unit and its value in
/// that unit (for the passport, result.json and the settings dialog).
struct ToolModelEntry {
    std::string section;
    std::string key;
    std::string unit;  ///< as the key's suffix says, e.g. "deg/h", "ppm", "s"
    double value = 0.0;
};

/// Every magnitude of the model, in the file's order and units.
std::vector<ToolModelEntry> toolModelEntries(const core::ToolModel& tool);

/// Sets the magnitude section/key (in the file's units); false when there is no such key.
bool setToolModelEntry(core::ToolModel& tool, const std::string& section, const std::string& key,
                       double value);

/// The model as JSON text (every magnitude, so a written file states the whole data sheet).
std::string formatToolModel(const core::ToolModel& tool);

/// The model as a JSON object (result.json and the project file embed it).
nlohmann::json toolModelJson(const core::ToolModel& tool);

/// Reads the model from a JSON object; `file` and `text` for the messages' FILE:LINE.
/// Throws InputError.
core::ToolModel toolModelFromJson(const nlohmann::json& j, const std::string& file,
                                  const std::string& text);

/// Reads a tool model file. Throws InputError (FILE:LINE: what).
core::ToolModel readToolModel(const std::string& path);

/// Writes atomically.
void writeToolModel(const std::string& path, const core::ToolModel& tool);

}  // namespace apsida::io
