// text::Wording: every kind of core's messages and of the readers' warnings has its English and
// its Russian (a different text with the same values), the values land where the words say, a
// value that holds "%2" stays as it is, and the English of a warning is io's stable text.

#include <gtest/gtest.h>

#include <QRegularExpression>
#include <string>

#include "text/MessageWords.h"
#include "text/Wording.h"

namespace apsida::text {
namespace {

const QRegularExpression kCyrillic(QStringLiteral("[\\x{0400}-\\x{04FF}]"));

core::Message sample(core::MessageKind kind) {
    // Values no wording could invent: 1.25, 2.5, 3.75, … (each shown with its own decimals).
    std::vector<double> values;
    for (int i = 0; i < 4; ++i)
        values.push_back(1.25 * (i + 1));
    return core::Message(kind, values);
}

TEST(Wording, EveryMessageKindIsWordedInEnglishAndRussian) {
    const Wording en(QStringLiteral("en")), ru(QStringLiteral("ru"));
    for (const core::MessageKind kind : core::allMessageKinds()) {
        if (kind == core::MessageKind::Unworded)
            continue;
        SCOPED_TRACE(std::string(core::kindCode(kind)));
        ASSERT_NE(messagePattern(kind), nullptr);
        const QString e = en.message(sample(kind)), r = ru.message(sample(kind));
        EXPECT_FALSE(e.isEmpty());
        EXPECT_NE(e, r);
        EXPECT_TRUE(r.contains(kCyrillic)) << r.toStdString();
        EXPECT_FALSE(r.contains(QLatin1Char('%'))) << r.toStdString();
        // The same numbers in both languages.
        const QRegularExpression number(QStringLiteral("[0-9]+\\.[0-9]+|[0-9]+"));
        QStringList ne, nr;
        for (auto it = number.globalMatch(e); it.hasNext();)
            ne << it.next().captured();
        for (auto it = number.globalMatch(r); it.hasNext();)
            nr << it.next().captured();
        ne.sort();
        nr.sort();
        EXPECT_EQ(ne, nr) << e.toStdString() << " | " << r.toStdString();
    }
}

TEST(Wording, EveryWarningKindIsWordedInEnglishAndRussian) {
    const Wording en(QStringLiteral("en")), ru(QStringLiteral("ru"));
    for (const io::WarningKind kind : io::allWarningKinds()) {
        SCOPED_TRACE(std::string(io::warningCode(kind)));
        const io::Warning w = io::Warning::make("a.las", 7, kind, {"11", "22"});
        // English: io's stable text (result.json's "text"), the same words.
        EXPECT_EQ(en.warning(w).toStdString(), w.text);
        const QString r = ru.warning(w);
        EXPECT_NE(r.toStdString(), w.text);
        EXPECT_TRUE(r.contains(kCyrillic)) << r.toStdString();
        EXPECT_FALSE(r.contains(QLatin1Char('%'))) << r.toStdString();
    }
}

TEST(Wording, TheValuesLandInTheirPlaces) {
    const Wording en(QStringLiteral("en")), ru(QStringLiteral("ru"));
    const core::Message auto_(core::MessageKind::FormulaAutoSin, {0.81401, 0.51549});
    EXPECT_EQ(en.message(auto_), QString::fromUtf8("auto: σ sin 0.8140° < σ tg 0.5155°"));
    EXPECT_EQ(ru.message(auto_), QString::fromUtf8("авто: σ по sin 0.8140° < σ по tg 0.5155°"));
    const core::Message excluded(core::MessageKind::PositionsExcludedByUser, {2, 5});
    EXPECT_EQ(ru.message(excluded), QString::fromUtf8("положения 2, 5 исключены пользователем"));
    const core::Messages note{core::Message(core::MessageKind::UncertaintyNotComputed),
                              core::Message(core::MessageKind::RunNoSurveyPoints)};
    EXPECT_EQ(en.messages(note),
              QStringLiteral("position uncertainty not computed: the run has no survey points"));
    EXPECT_EQ(ru.andMore(6), QString::fromUtf8("и ещё 6"));
    EXPECT_EQ(en.andMore(6), QStringLiteral("and 6 more"));
    // A value holding a placeholder is not expanded again.
    const io::Warning w =
        io::Warning::make("a.las", 3, io::WarningKind::RepeatedMnemonic, {"%2", "OPER:1"});
    EXPECT_EQ(en.warning(w), QStringLiteral("mnemonic '%2' repeated; read as 'OPER:1'"));
}

TEST(Wording, FormulaNamesStayButVerticalIsWorded) {
    const Wording ru(QStringLiteral("ru")), en(QStringLiteral("en"));
    EXPECT_EQ(ru.formula(core::AzimuthFormula::Vertical), QStringLiteral("вертикаль"));
    EXPECT_EQ(en.formula(core::AzimuthFormula::Vertical), QStringLiteral("vertical"));
    EXPECT_EQ(ru.formula(core::AzimuthFormula::Sin), QStringLiteral("sin"));
    EXPECT_EQ(ru.formula(core::AzimuthFormula::Tg), QStringLiteral("tg"));
}

TEST(Wording, AnUnwordedMessageKeepsCoresText) {
    EXPECT_EQ(Wording(QStringLiteral("ru")).message(core::unworded("inner error")),
              QStringLiteral("inner error"));
}

TEST(Wording, TheLanguagesAreEnglishAndRussian) {
    EXPECT_EQ(normalLanguage(QStringLiteral("ru_RU")), QStringLiteral("ru"));
    EXPECT_EQ(normalLanguage(QStringLiteral("de")), QStringLiteral("en"));
    setUiLanguage(QStringLiteral("ru"));
    EXPECT_EQ(Wording().language(), QStringLiteral("ru"));
    setUiLanguage(QString());
    EXPECT_EQ(uiLanguage(), systemLanguage());
}

}  // namespace
}  // namespace apsida::text
