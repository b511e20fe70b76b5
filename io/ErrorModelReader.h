#pragma once
// Error models from their files into core::ErrorModel: the six SPE 90408 example gyro tools of
// shared/reference/iscwsa/spe90408_example_models.csv (Appendix D as encoded by welleng, Excel
// formula syntax, '|'-separated) and OWSG tools in the ISCWSA JSON schema (owsg_gyro/*.json).
// Magnitudes are converted to SI; a term whose weighting function or unit is not known is an
// InputError ("FILE:LINE: what"), never dropped.

#include <string>
#include <vector>

#include "core/uncertainty/ErrorModel.h"

namespace apsida::io {

/// SPE 90408 example model `number` (1…6) from the text of spe90408_example_models.csv.
core::ErrorModel parseSpe90408Model(const std::string& text, const std::string& path, int number);

/// An OWSG / ISCWSA JSON tool model. Parameters the file does not carry (running speed, end of the
/// stationary section, noise-reduction factor) take documented defaults, listed in
/// ErrorModel::assumptions.
core::ErrorModel parseIscwsaJsonModel(const std::string& text, const std::string& path);

/// A model by name: spe90408-1 … spe90408-6, GYRO-NS, GYRO-NS-CT, GYRO-MWD (the copies in
/// resources/error-models, built into the program), or the path of an ISCWSA JSON file.
core::ErrorModel loadErrorModel(const std::string& nameOrPath);

/// The names loadErrorModel knows without a path.
std::vector<std::string> builtinErrorModelNames();

/// The magnitude of `value` in `unit` in SI (m, rad, m/s², rad/s, rad/√s, 1/m, or unitless);
/// throws InputError at path:line for an unknown unit.
double magnitudeInSi(double value, const std::string& unit, const std::string& path,
                     std::size_t line);

}  // namespace apsida::io
