#pragma once
// The undoable edits of the station review: a station's override (formula, excluded, excluded
// positions) and the run's settings. Each command holds the state before and after; redo and
// undo hand the state to the window, which reprocesses.

#include <QUndoCommand>
#include <functional>

#include "core/processing/PointSurvey.h"
#include "io/ProjectFile.h"

namespace apsida::app {

/// Applies a station's override (the window reprocesses).
using ApplyOverride = std::function<void(std::size_t station, const core::StationOverride&)>;
/// Applies the run's settings.
using ApplySettings = std::function<void(const io::ProjectSettings&)>;

class StationOverrideCommand : public QUndoCommand {
  public:
    StationOverrideCommand(std::size_t station, core::StationOverride before,
                           core::StationOverride after, ApplyOverride apply, const QString& text);
    void undo() override;
    void redo() override;

  private:
    std::size_t station_;
    core::StationOverride before_, after_;
    ApplyOverride apply_;
};

class SettingsCommand : public QUndoCommand {
  public:
    SettingsCommand(io::ProjectSettings before, io::ProjectSettings after, ApplySettings apply,
                    const QString& text);
    void undo() override;
    void redo() override;

  private:
    io::ProjectSettings before_, after_;
    ApplySettings apply_;
};

}  // namespace apsida::app
