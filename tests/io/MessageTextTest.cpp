// The machine files' English of core's messages (io/MessageText.h) is the wording they had when
// core wrote sentences: scripts and outside checks read stations.csv's reason column and
// result.json's strings, so these texts are pinned byte for byte (the old snprintf formats).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/base/Message.h"
#include "io/MessageText.h"

namespace apsida::io {
namespace {

using core::Message;
using core::MessageKind;

TEST(MessageText, KeepsTheOldWordingByteForByte) {
    EXPECT_EQ(englishText(Message(MessageKind::FormulaAutoTg, {0.51549, 0.81401})),
              "auto: sigma tg 0.5155 <= sin 0.8140 deg");
    EXPECT_EQ(englishText(Message(MessageKind::FormulaAutoSin, {0.3, 0.4})),
              "auto: sigma sin 0.3000 < tg 0.4000 deg");
    EXPECT_EQ(englishText(Message(MessageKind::FormulaVertical, {0.21, 0.5})),
              "inclination 0.2100 deg below 0.5000 deg: housing-mark heading only");
    EXPECT_EQ(englishText(Message(MessageKind::FormulaRuleTg, {1.5, 1.0038})),
              "rule: |tan A| 1.5000 >= sec inc 1.0038");
    EXPECT_EQ(englishText(Message(MessageKind::FormulaForcedMl)), "forced: ml");
    EXPECT_EQ(englishText(Message(MessageKind::PositionTooShort, {3, 7.25, 10})),
              "position 3 steady for only 7.2 s (at least 10.0 s)");
    EXPECT_EQ(englishText(Message(MessageKind::TooFewPositions, {3, 4})),
              "only 3 frame positions (at least 4)");
    EXPECT_EQ(englishText(Message(MessageKind::PositionsTooClose, {1, 2, 20.0, 30.0})),
              "positions 1 and 2 only 20.0 deg apart (at least 30.0 deg)");
    EXPECT_EQ(englishText(Message(MessageKind::HousingTurned, {0.00123, 0.0006, 8.04})),
              "the housing turned during the station: transverse gravity moved 0.00123 g "
              "(limit 0.00060 g); up to 8.0 deg");
    EXPECT_EQ(englishText(Message(MessageKind::EarthRateCheck, {-0.12345, 4.26})),
              "earth-rate: -0.1235 deg/h off (4.3 sigma)");
    EXPECT_EQ(englishText(Message(MessageKind::GravityCheck, {2.5, 2.0})),
              "gravity: 2.50 mg off the normal gravity (limit 2.00)");
    EXPECT_EQ(englishText(Message(MessageKind::DepthSpikes, {2})),
              "depth: 2 spike(s) (single samples off their neighbours) skipped");
    EXPECT_EQ(englishText(Message(MessageKind::ClosureMisfit, {0.5, 0.1})),
              "closure misfit 0.500 deg is beyond 3 sigma (0.100 deg)");
    EXPECT_EQ(englishText(Message(MessageKind::ClosedFormNot90Apart, {2, 88.5})),
              "the closed form needs positions 90 degrees apart; position 2 is at 88.500000 "
              "degrees");
}

// A station's reason: the user's changes, then the formula's reason, joined as core joined them;
// a note and its cause by ": ".
TEST(MessageText, JoinsAReasonAndANote) {
    const core::Messages reason{Message(MessageKind::PositionsExcludedByUser, {2, 5}),
                                Message(MessageKind::FormulaSetByUser),
                                Message(MessageKind::FormulaForcedMl)};
    EXPECT_EQ(englishText(reason),
              "position 2, 5 excluded by the user; formula set by the user; forced: ml");
    EXPECT_EQ(kindCodes(reason),
              "positions-excluded-by-user;formula-set-by-user;formula-forced-ml");
    const core::Messages note{Message(MessageKind::UncertaintyNotComputed),
                              Message(MessageKind::RunNoSurveyPoints)};
    EXPECT_EQ(englishText(note), "position uncertainty not computed: the run has no survey points");
    EXPECT_EQ(englishText(core::Messages{core::unworded("as core said it")}), "as core said it");
}

// Every kind has an English text (none empty but None), and the numbers ignore the C locale.
TEST(MessageText, EveryKindIsWorded) {
    for (MessageKind kind : core::allMessageKinds()) {
        Message m(kind, {1, 2, 3, 4});
        m.text = "x";
        EXPECT_FALSE(englishText(m).empty()) << core::kindCode(kind);
        EXPECT_EQ(englishText(m).find('{'), std::string::npos) << core::kindCode(kind);
    }
}

}  // namespace
}  // namespace apsida::io
