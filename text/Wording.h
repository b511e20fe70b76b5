#pragma once
// core's messages (core/base/Message.h) and the readers' warnings (io/Warning.h) worded for a
// user, in English or Russian, through Qt's translation (the embedded apsida_text_<lang>.qm,
// resources/translations/). The machine files keep io's stable English (io/MessageText.h); every
// text a user reads — the CLI's summary and warnings, the views, the passport — comes from here.
// Qt Core only: the CLI links it without Qt Gui. Numbers are written with a point, as everywhere
// else in the program's tables.

#include <QString>
#include <memory>
#include <span>

#include "core/base/Message.h"
#include "core/processing/Processing.h"
#include "core/station/StationSettings.h"
#include "io/Warning.h"

class QTranslator;

namespace apsida::text {

/// The languages a user may ask for ("en", "ru"); anything else is English.
[[nodiscard]] QString normalLanguage(const QString& lang);

class Wording {
  public:
    /// The wording in `lang` ("en" or "ru"), with its own translator (loaded once per language
    /// and process): it needs no application object and leaves the application's translators
    /// alone (a passport in another language than the window's).
    explicit Wording(const QString& lang);
    /// The wording of the user's interface (uiLanguage()).
    Wording();

    [[nodiscard]] QString language() const { return lang_; }

    /// One message ("авто: σ sin 0.8140° < σ tg 0.9155°").
    [[nodiscard]] QString message(const core::Message& message) const;
    /// Several as one text: "; " between them, ": " after a note whose cause follows.
    [[nodiscard]] QString messages(std::span<const core::Message> messages) const;
    /// The same two, by the argument's type.
    [[nodiscard]] QString say(const core::Message& m) const { return message(m); }
    [[nodiscard]] QString say(const core::Messages& m) const { return messages(m); }
    /// A warning's text (after the "warning:" token, which is never translated).
    [[nodiscard]] QString warning(const io::Warning& warning) const;
    /// "and N more" (the CLI's last warning line).
    [[nodiscard]] QString andMore(std::size_t count) const;
    /// A station's azimuth formula as a table prints it: sin, tg and ml stay as they are (the
    /// trade's symbols, in every language); a vertical station's "vertical" is translated.
    [[nodiscard]] QString formula(core::AzimuthFormula formula) const;
    /// Where the trajectory starts ("no tie-on: the path is taken as vertical from MD 0 to the
    /// first station"): the one wording of the CLI's summary and the passport's parameters.
    [[nodiscard]] QString tieSource(core::TieSource source) const;

    /// A source string of the context "apsida::text" in this language (the source itself when
    /// the catalogue has none).
    [[nodiscard]] QString translate(const char* context, const char* source) const;

  private:
    QString lang_;
    std::shared_ptr<const QTranslator> translator_;
};

/// The language of the user's interface: the one setUiLanguage named, else the system's
/// (systemLanguage(), asked at each call).
[[nodiscard]] QString uiLanguage();
/// Sets it (the desktop, from --lang or the company default); empty: the system's again.
void setUiLanguage(const QString& lang);

/// The language the system asks for (LANG, LC_MESSAGES through QLocale): "ru" or "en".
[[nodiscard]] QString systemLanguage();

}  // namespace apsida::text
