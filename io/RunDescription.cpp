#include "RunDescription.h"

namespace apsida::io {

std::string_view tieSourceCode(core::TieSource source) {
    switch (source) {
        case core::TieSource::User:
            return "user";
        case core::TieSource::Log:
            return "log";
        case core::TieSource::VerticalAbove:
            return "vertical-above";
    }
    return "vertical-above";
}

std::string_view tieSourceSentence(core::TieSource source) {
    switch (source) {
        case core::TieSource::User:
            return "tie-on given by the user";
        case core::TieSource::Log:
            return "tie-on from the log's TIE*";
        case core::TieSource::VerticalAbove:
            return "no tie-on: the path is taken as vertical from MD 0 to the first station";
    }
    return "";
}

}  // namespace apsida::io
