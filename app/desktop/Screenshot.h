#pragma once
// `apsida --screenshot`: processes the input, renders one view at a size into a PNG, and returns
// the process's exit code (cli.md: 0, 2 bad input or usage with one line on stderr, 1 other).

#include <QString>

namespace apsida::app {

struct ScreenshotRequest {
    QString output;    ///< FILE.png
    QString view;      ///< cli.md's view names
    QString sizeText;  ///< WxH
    QString input;     ///< a raw log or a project
    /// The user named the input (false: the bundled sample stands in; `allan` then refuses).
    bool inputGiven = true;
};

int takeScreenshot(const ScreenshotRequest& request);

}  // namespace apsida::app
