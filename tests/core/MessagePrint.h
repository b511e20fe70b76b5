#pragma once
// Core's messages in a test's failure output: the kind's code and its numbers ("formula-auto-tg
// {0.5155, 0.814}"). Core words nothing; this is for the reader of a failed test only.

#include <ostream>

#include "core/base/Message.h"

namespace apsida::core {

inline std::ostream& operator<<(std::ostream& out, const Message& m) {
    out << kindCode(m.kind) << " {";
    for (std::size_t i = 0; i < m.values.size(); ++i)
        out << (i > 0 ? ", " : "") << m.values[i];
    out << '}';
    if (!m.text.empty())
        out << ' ' << m.text;
    return out;
}

inline std::ostream& operator<<(std::ostream& out, const Messages& messages) {
    for (std::size_t i = 0; i < messages.size(); ++i)
        out << (i > 0 ? "; " : "") << messages[i];
    return out;
}

/// Whether messages holds one of kind.
inline bool hasKind(const Messages& messages, MessageKind kind) {
    for (const Message& m : messages)
        if (m.kind == kind)
            return true;
    return false;
}

}  // namespace apsida::core
