#include "Commands.h"

#include <utility>

namespace apsida::app {

StationOverrideCommand::StationOverrideCommand(std::size_t station, core::StationOverride before,
                                               core::StationOverride after, ApplyOverride apply,
                                               const QString& text)
    : QUndoCommand(text),
      station_(station),
      before_(std::move(before)),
      after_(std::move(after)),
      apply_(std::move(apply)) {}

void StationOverrideCommand::undo() {
    apply_(station_, before_);
}

void StationOverrideCommand::redo() {
    apply_(station_, after_);
}

SettingsCommand::SettingsCommand(io::ProjectSettings before, io::ProjectSettings after,
                                 ApplySettings apply, const QString& text)
    : QUndoCommand(text),
      before_(std::move(before)),
      after_(std::move(after)),
      apply_(std::move(apply)) {}

void SettingsCommand::undo() {
    apply_(before_);
}

void SettingsCommand::redo() {
    apply_(after_);
}

}  // namespace apsida::app
