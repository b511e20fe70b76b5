#pragma once
// What Qt needs to run without a desktop session: XDG_RUNTIME_DIR (Qt warns on stderr without it,
// and our commands promise one line on stderr for bad input) and, for the CLI's passport, a
// QGuiApplication on the offscreen platform unless QT_QPA_PLATFORM says otherwise (cli.md).

namespace apsida::report {

/// Sets XDG_RUNTIME_DIR to a private folder when it is unset. Call before any Qt application.
void ensureRuntimeDir();

/// Makes a QGuiApplication (offscreen unless QT_QPA_PLATFORM is set) if there is none.
void ensureGuiApplication();

}  // namespace apsida::report
