// The Russian catalogues of the whole program (resources/translations/apsida_ru.ts: the desktop and
// the views; apsida_text_ru.ts: the messages and warnings), the GUI's strings as a Russian user
// reads them: every message translated (none unfinished or empty), with the source's
// placeholders, and no Latin word outside the allow-list (tests/support/LatinWords.h).

#include <gtest/gtest.h>

#include <QFile>
#include <QRegularExpression>
#include <QXmlStreamReader>
#include <string>
#include <vector>

#include "support/LatinWords.h"

namespace apsida::text {
namespace {

struct Entry {
    QString source, translation, type;
    std::vector<QString> forms;  ///< numerus forms
};

std::vector<Entry> readTs(const QString& path) {
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    std::vector<Entry> out;
    QXmlStreamReader xml(&file);
    Entry e;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QStringLiteral("message")) {
            e = Entry();
        } else if (xml.isStartElement() && xml.name() == QStringLiteral("source")) {
            e.source = xml.readElementText();
        } else if (xml.isStartElement() && xml.name() == QStringLiteral("translation")) {
            e.type = xml.attributes().value(QStringLiteral("type")).toString();
            // Either text or numerusform children.
            while (!(xml.isEndElement() && xml.name() == QStringLiteral("translation"))) {
                xml.readNext();
                if (xml.isCharacters())
                    e.translation += xml.text();
                if (xml.isStartElement() && xml.name() == QStringLiteral("numerusform"))
                    e.forms.push_back(xml.readElementText());
            }
        } else if (xml.isEndElement() && xml.name() == QStringLiteral("message")) {
            out.push_back(e);
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    return out;
}

QStringList placeholders(const QString& s) {
    QStringList out;
    const QRegularExpression p(QStringLiteral("%L?[0-9n]"));
    for (auto it = p.globalMatch(s); it.hasNext();)
        out << it.next().captured();
    out.sort();
    out.removeDuplicates();
    return out;
}

class RussianCatalogue : public ::testing::TestWithParam<const char*> {};

TEST_P(RussianCatalogue, EveryMessageIsTranslatedWithoutLatinWords) {
    const QString path =
        QStringLiteral(APSIDA_RESOURCES_DIR "/translations/") + QString::fromLatin1(GetParam());
    const std::vector<Entry> entries = readTs(path);
    ASSERT_GT(entries.size(), 50U);
    std::size_t checked = 0;
    for (const Entry& e : entries) {
        if (e.type == QStringLiteral("vanished") || e.type == QStringLiteral("obsolete"))
            continue;
        SCOPED_TRACE(e.source.toStdString());
        EXPECT_NE(e.type, QStringLiteral("unfinished"));
        std::vector<QString> texts = e.forms;
        if (texts.empty())
            texts.push_back(e.translation);
        for (const QString& t : texts) {
            EXPECT_FALSE(t.trimmed().isEmpty() && !e.source.trimmed().isEmpty());
            const QStringList want = placeholders(e.source), got = placeholders(t);
            for (const QString& p : want) {
                if (p != QStringLiteral("%n")) {
                    EXPECT_TRUE(got.contains(p)) << p.toStdString() << " in " << t.toStdString();
                }
            }
            // "&" marks a shortcut letter: "&Файл" reads "Файл".
            QString shown = t;
            shown.remove(QLatin1Char('&'));
            const std::set<std::string> latin = test::latinWordsOutside(shown.toStdString());
            EXPECT_TRUE(latin.empty())
                << "Latin words " << *latin.begin() << "… in \"" << t.toStdString() << '"';
            ++checked;
        }
    }
    EXPECT_GT(checked, 50U);
}

INSTANTIATE_TEST_SUITE_P(Catalogues, RussianCatalogue,
                         ::testing::Values("apsida_ru.ts", "apsida_text_ru.ts"));

// The allow-list check itself: a Latin word is found, an allowed one and a digest are not.
TEST(LatinWords, FindsTheWordsOutsideTheList) {
    EXPECT_EQ(test::latinWordsOutside("азимут по sin 12° (EPSG:32643)"), std::set<std::string>{});
    EXPECT_EQ(test::latinWordsOutside("estimator lsq: нет"),
              (std::set<std::string>{"estimator", "lsq"}));
    EXPECT_TRUE(test::latinWordsOutside(std::string(64, 'a')).empty());
    EXPECT_EQ(test::latinWordsOutside("скважина Bystrinskoye", {"Bystrinskoye"}),
              std::set<std::string>{});
    // A file's name is a name; the same word outside one is a word.
    EXPECT_TRUE(test::latinWordsOutside("в predicted-accuracy.csv и programme.pdf").empty());
    EXPECT_TRUE(test::latinWordsOutside("что пишет apsida-cli plan").empty());
    EXPECT_EQ(test::latinWordsOutside("predicted accuracy"),
              (std::set<std::string>{"accuracy", "predicted"}));
}

}  // namespace
}  // namespace apsida::text
