#include "Wording.h"

#include <QLocale>
#include <QStringList>
#include <QTranslator>
#include <map>
#include <mutex>
#include <string_view>

#include "MessageWords.h"

namespace apsida::text {

namespace {

/// Empty until setUiLanguage names one: the system's language then, asked at each call.
QString& uiLanguageStore() {
    static QString lang;
    return lang;
}

std::mutex& uiLanguageMutex() {
    static std::mutex m;
    return m;
}

/// %1 … %9 of `pattern` replaced by `values` in one pass (a value holding "%2" stays as it is).
QString substitute(const QString& pattern, const QStringList& values) {
    QString out;
    out.reserve(pattern.size() + 16);
    for (qsizetype i = 0; i < pattern.size(); ++i) {
        const QChar c = pattern[i];
        if (c == QLatin1Char('%') && i + 1 < pattern.size() && pattern[i + 1] >= QLatin1Char('1') &&
            pattern[i + 1] <= QLatin1Char('9')) {
            const qsizetype index = pattern[i + 1].unicode() - '1';
            if (index < values.size()) {
                out += values[index];
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

/// The catalogue of a language, loaded on first use; null when it cannot be.
std::shared_ptr<const QTranslator> translatorFor(const QString& lang) {
    static std::mutex mutex;
    static std::map<QString, std::shared_ptr<const QTranslator>> loaded;
    const std::lock_guard lock(mutex);
    if (const auto it = loaded.find(lang); it != loaded.end())
        return it->second;
    auto translator = std::make_shared<QTranslator>();
    std::shared_ptr<const QTranslator> out;
    if (translator->load(QStringLiteral(":/i18n/text/apsida_text_") + lang + QStringLiteral(".qm")))
        out = std::move(translator);
    loaded.emplace(lang, out);
    return out;
}

QString number(double value, char decimals) {
    return QString::number(value, 'f', decimals - '0');
}

}  // namespace

QString normalLanguage(const QString& lang) {
    return lang.trimmed().toLower().startsWith(QStringLiteral("ru")) ? QStringLiteral("ru")
                                                                     : QStringLiteral("en");
}

Wording::Wording(const QString& lang) : lang_(normalLanguage(lang)) {
    if (lang_ != QStringLiteral("en"))  // the sources are English
        translator_ = translatorFor(lang_);
}

Wording::Wording() : Wording(uiLanguage()) {}

QString Wording::translate(const char* context, const char* source) const {
    if (translator_) {
        const QString t = translator_->translate(context, source);
        if (!t.isEmpty())
            return t;
    }
    return QString::fromUtf8(source);
}

QString Wording::message(const core::Message& m) const {
    if (m.kind == core::MessageKind::Unworded)
        return QString::fromStdString(m.text);
    const MessagePattern* p = messagePattern(m.kind);
    if (p == nullptr)
        return {};
    const QString out = translate(kContext, p->source);
    const std::string_view decimals = p->decimals;
    if (decimals == "L") {
        QStringList list;
        for (double v : m.values)
            list << QString::number(v, 'f', 0);
        return substitute(out, {list.join(QStringLiteral(", "))});
    }
    QStringList values;
    for (std::size_t i = 0; i < decimals.size(); ++i)
        values << number(m.value(i), decimals[i]);
    return substitute(out, values);
}

QString Wording::messages(std::span<const core::Message> messages) const {
    QString out;
    for (std::size_t i = 0; i < messages.size(); ++i) {
        if (i > 0)
            out += messages[i - 1].kind == core::MessageKind::UncertaintyNotComputed
                       ? translate(kContext, ": ")
                       : translate(kContext, "; ");
        out += message(messages[i]);
    }
    return out;
}

QString Wording::warning(const io::Warning& w) const {
    const WarningPattern* p = warningPattern(w.kind);
    if (p == nullptr)
        return QString::fromStdString(w.text);
    QStringList values;
    for (const std::string& v : w.values)
        values << QString::fromStdString(v);
    return substitute(translate(kContext, p->source), values);
}

QString Wording::andMore(std::size_t count) const {
    return translate(kContext, "and %1 more").arg(count);
}

QString Wording::formula(core::AzimuthFormula formula) const {
    if (formula == core::AzimuthFormula::Vertical)
        return translate(kContext, "vertical");
    const std::string_view name = core::toString(formula);
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

QString Wording::tieSource(core::TieSource source) const {
    return translate(kContext, tieSourcePattern(source));
}

QString uiLanguage() {
    QString lang;
    {
        const std::lock_guard lock(uiLanguageMutex());
        lang = uiLanguageStore();
    }
    return lang.isEmpty() ? systemLanguage() : lang;
}

void setUiLanguage(const QString& lang) {
    const std::lock_guard lock(uiLanguageMutex());
    uiLanguageStore() = lang.isEmpty() ? QString() : normalLanguage(lang);
}

QString systemLanguage() {
    return QLocale().language() == QLocale::Russian ? QStringLiteral("ru") : QStringLiteral("en");
}

}  // namespace apsida::text
