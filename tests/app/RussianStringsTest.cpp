// The GUI's strings in Russian (issue 14, "one language"): the window opened on a run in Russian
// — its title, menus and actions with their tooltips, labels, buttons, tabs, docks, every table's
// headers and cells (the stations with their reasons and QC flags, the messages with the reader's
// warnings) — holds no Latin word outside the allow-list of tests/support/LatinWords.h and the
// run's own names (the log's header values, its path); Qt's own buttons are Russian
// (qtbase_ru.qm from qt6-translations-l10n). The text drawn inside the VTK views is the views'
// tests' (its words come from the same catalogue, which tests/text checks).

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLibraryInfo>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTranslator>
#include <set>
#include <string>

#include "AppTestSupport.h"
#include "support/LatinWords.h"
#include "text/Wording.h"
#include "views/MessagesModel.h"

namespace apsida::app {
namespace {

/// The program's catalogue, Qt's own and the messages' in Russian, for the test's life.
struct Russian {
    QTranslator ours, qt;
    bool loaded = false;
    Russian() {
        loaded = ours.load(QStringLiteral(":/i18n/apsida_ru.qm")) &&
                 qt.load(QLocale(QLocale::Russian), QStringLiteral("qtbase"), QStringLiteral("_"),
                         QLibraryInfo::path(QLibraryInfo::TranslationsPath));
        QCoreApplication::installTranslator(&ours);
        QCoreApplication::installTranslator(&qt);
        text::setUiLanguage(QStringLiteral("ru"));
    }
    ~Russian() {
        QCoreApplication::removeTranslator(&qt);
        QCoreApplication::removeTranslator(&ours);
        text::setUiLanguage(QString());
    }
};

QString plain(QString s) {
    s.remove(QRegularExpression(QStringLiteral("<[^>]*>")));
    s.remove(QRegularExpression(QStringLiteral("&[a-z]+;")));
    s.remove(QLatin1Char('&'));  // a shortcut's mark
    return s;
}

/// Every string the window shows, outside its VTK views.
QStringList windowStrings(MainWindow& w) {
    QStringList out{w.windowTitle()};
    for (const QAction* a : w.findChildren<QAction*>()) {
        // File ▸ Open recent lists the user's own paths (of the other tests, run in one process)
        if (a->parent() != nullptr && a->parent()->objectName() == QStringLiteral("recentMenu"))
            continue;
        out << a->text() << a->toolTip() << a->statusTip();
    }
    for (const QLabel* l : w.findChildren<QLabel*>())
        out << l->text() << l->toolTip();
    for (const QAbstractButton* b : w.findChildren<QAbstractButton*>())
        out << b->text() << b->toolTip();
    for (const QGroupBox* g : w.findChildren<QGroupBox*>())
        out << g->title();
    for (const QDockWidget* d : w.findChildren<QDockWidget*>())
        out << d->windowTitle();
    for (const QTabWidget* t : w.findChildren<QTabWidget*>())
        for (int i = 0; i < t->count(); ++i)
            out << t->tabText(i) << t->tabToolTip(i);
    for (const QAbstractItemView* v : w.findChildren<QAbstractItemView*>()) {
        const QAbstractItemModel* m = v->model();
        if (!m)
            continue;
        for (int c = 0; c < m->columnCount(); ++c)
            out << m->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString()
                << m->headerData(c, Qt::Horizontal, Qt::ToolTipRole).toString();
        for (int r = 0; r < m->rowCount(); ++r)
            for (int c = 0; c < m->columnCount(); ++c)
                out << m->data(m->index(r, c), Qt::DisplayRole).toString()
                    << m->data(m->index(r, c), Qt::ToolTipRole).toString();
    }
    return out;
}

/// The log's own words: its path and its header's values (all of its header's words).
std::set<std::string> ownWords(const QString& log) {
    std::set<std::string> own = apsida::test::latinWordsOf(log.toStdString());
    QFile f(log);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    const QString header = QString::fromUtf8(f.readAll()).section(QStringLiteral("~A"), 0, 0);
    for (const QString& line : header.split(QLatin1Char('\n'))) {
        const qsizetype dot = line.indexOf(QLatin1Char('.')),
                        colon = line.lastIndexOf(QLatin1Char(':'));
        const qsizetype space = line.indexOf(QLatin1Char(' '), dot);
        if (dot > 0 && colon > space && space > 0)
            for (const std::string& w :
                 apsida::test::latinWordsOf(line.mid(space, colon - space).toStdString()))
                own.insert(w);
    }
    return own;
}

void expectRussian(const QString& log) {
    Russian ru;
    ASSERT_TRUE(ru.loaded) << "apsida_ru.qm or qtbase_ru.qm not found";
    test::Opened o(log);
    const QStringList strings = windowStrings(o.window);
    ASSERT_GT(strings.size(), 100);
    const std::set<std::string> own = ownWords(log);
    std::size_t checked = 0;
    for (const QString& s : strings) {
        if (s.trimmed().isEmpty())
            continue;
        ++checked;
        const std::set<std::string> latin =
            apsida::test::latinWordsOutside(plain(s).toStdString(), own);
        EXPECT_TRUE(latin.empty())
            << "Latin word \"" << *latin.begin() << "\" in \"" << s.toStdString() << '"';
    }
    EXPECT_GT(checked, 100U);
}

TEST(RussianStrings, TheWindowOnTheSampleHasNoLatinWordOutsideTheAllowList) {
    expectRussian(test::kSample);
}

TEST(RussianStrings, TheWarningsOfAnOddLogAreListedInRussian) {
    const QString log = QStringLiteral(APSIDA_TEST_DATA_DIR "/rawlog/warn/time-repeated.las");
    expectRussian(log);
    Russian ru;
    test::Opened o(log);
    bool found = false;
    for (const views::RunMessage& m : o.window.messagesModel().messages())
        found = found || m.text.contains(QString::fromUtf8("повторяет предыдущую строку"));
    EXPECT_TRUE(found);
}

TEST(RussianStrings, QtsOwnButtonsAreRussian) {
    Russian ru;
    ASSERT_TRUE(ru.loaded);
    QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::Close);
    EXPECT_EQ(box.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')),
              QString::fromUtf8("Отмена"));
    EXPECT_EQ(box.button(QDialogButtonBox::Close)->text().remove(QLatin1Char('&')),
              QString::fromUtf8("Закрыть"));
}

}  // namespace
}  // namespace apsida::app
