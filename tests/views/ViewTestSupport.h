#pragma once
// What the view tests share: simulated runs (the simulator's scenarios at a low rate, processed
// once per test program), pixel counting, and the PNGs kept under the build tree for review.

#include <QImage>
#include <functional>
#include <string>

#include "core/processing/Processing.h"
#include "core/simulation/ProbeSimulator.h"

namespace apsida::views::test {

struct SampleRun {
    core::Simulation simulation;
    core::ProcessedRun processed;
};

/// A named scenario ("stations", "whipstock", "bystrinskoye") simulated at `rate` Hz and processed
/// with the default settings; cached per name and rate.
const SampleRun& sampleRun(const std::string& scenario, double rate);

/// Pixels for which the predicate holds.
int countPixels(const QImage& image, const std::function<bool(QRgb)>& predicate);

/// Saves the image as <build>/view-images/<name>.png for the lead to look at; returns the path.
std::string savePng(const QImage& image, const std::string& name);

}  // namespace apsida::views::test
