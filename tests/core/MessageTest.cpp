// core's messages are kinds and numbers: every kind has its own stable code (result.json's `kind`
// fields and scripts read them), and the station's reason keeps the user's changes before the
// formula's reason (the order the machine files and the front ends word them in).

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "MessagePrint.h"
#include "core/base/Message.h"
#include "core/base/Result.h"

namespace apsida::core {
namespace {

TEST(Message, EveryKindHasItsOwnCode) {
    std::set<std::string> codes;
    for (MessageKind kind : allMessageKinds()) {
        const std::string code(kindCode(kind));
        EXPECT_NE(code, "unknown");
        EXPECT_NE(code, "none");
        EXPECT_EQ(code.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-"),
                  std::string::npos)
            << code;
        EXPECT_TRUE(codes.insert(code).second) << code << " twice";
    }
    EXPECT_EQ(codes.size(), allMessageKinds().size());
    EXPECT_EQ(kindCode(MessageKind::None), "none");
    // A few codes scripts already read: they never change.
    EXPECT_EQ(kindCode(MessageKind::FormulaAutoTg), "formula-auto-tg");
    EXPECT_EQ(kindCode(MessageKind::EarthRateCheck), "earth-rate-check");
    EXPECT_EQ(kindCode(MessageKind::ExcludedByUser), "excluded-by-user");
}

TEST(Message, ValuesAndEquality) {
    const Message m(MessageKind::DepthJump, {1.5, 200.0, 100.0});
    EXPECT_EQ(m.value(0), 1.5);
    EXPECT_EQ(m.value(2), 100.0);
    EXPECT_EQ(m.value(7), 0.0);  // beyond its values
    EXPECT_EQ(m, Message(MessageKind::DepthJump, {1.5, 200.0, 100.0}));
    EXPECT_NE(m, Message(MessageKind::DepthJump, {1.5, 200.0, 101.0}));
    EXPECT_TRUE(Message().empty());
}

// An error without a kind reaches a user as Unworded with core's English; one with a kind as it.
TEST(Message, AnErrorAsAMessage) {
    const Result<int> plain = Error{"the run has no survey points"};
    EXPECT_EQ(plain.errorMessage().kind, MessageKind::Unworded);
    EXPECT_EQ(plain.errorMessage().text, "the run has no survey points");
    const Result<int> kinded = Error{"too short", {MessageKind::SpanTooShort}};
    EXPECT_EQ(kinded.errorMessage(), Message(MessageKind::SpanTooShort));
    EXPECT_EQ(kinded.error(), "too short");
}

}  // namespace
}  // namespace apsida::core
