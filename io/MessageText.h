#pragma once
// The stable English of core's messages (core/base/Message.h) in the machine files: stations.csv's
// reason and flags columns, result.json's reasons, flags and notes. Scripts and outside checks
// read these texts, so they keep their wording byte for byte; a user reads the messages worded in
// their language by text/ instead. Numbers by std::to_chars: no locale.

#include <span>
#include <string>

#include "core/base/Message.h"

namespace apsida::io {

/// One message, e.g. "auto: sigma tg 0.5155 <= sin 0.8140 deg".
std::string englishText(const core::Message& message);

/// Several as one text: joined by "; " ("position 5 excluded by the user; auto: …"), a note and
/// its cause by ": " ("position uncertainty not computed: the run has no survey points").
std::string englishText(std::span<const core::Message> messages);

/// The messages' kind codes joined by ';' (a CSV or JSON field beside the text).
std::string kindCodes(std::span<const core::Message> messages);

}  // namespace apsida::io
