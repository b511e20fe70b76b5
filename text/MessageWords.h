#pragma once
// The English source of every message and warning kind (text/MessageWords.cpp), for Wording and
// for the tests that check each has its Russian.

#include <span>

#include "core/base/Message.h"
#include "core/processing/Processing.h"
#include "io/Warning.h"

namespace apsida::text {

inline constexpr const char* kContext = "apsida::text";

struct MessagePattern {
    core::MessageKind kind;  ///< None: a joining word, not a kind
    const char* source;      ///< %1, %2, … the values
    /// The decimals of each value in order ('0'…'9'); "L": the values as a list of integers.
    const char* decimals;
};

struct WarningPattern {
    io::WarningKind kind;
    const char* source;  ///< %1, %2, … the warning's values as written
};

std::span<const MessagePattern> messagePatterns();
std::span<const WarningPattern> warningPatterns();
/// The pattern of a kind; null for None and Unworded.
const MessagePattern* messagePattern(core::MessageKind kind);
const WarningPattern* warningPattern(io::WarningKind kind);
/// The English source of where the trajectory starts (io::tieSourceSentence's words).
const char* tieSourcePattern(core::TieSource source);

}  // namespace apsida::text
