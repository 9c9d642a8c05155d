#pragma once
// Language: which of the seven languages the program speaks. English is the source text; French,
// Dutch, German, Spanish, Italian and Norwegian (bokmål) are Qt Linguist translations built into the
// program (resources ":/i18n/teachshow_<code>.qm", from translations/*.ts), with Qt's own translations
// of its standard words when the system has them. The first choice follows the system's languages;
// a choice made in the Language menu is remembered (QSettings) and wins from then on.
//
// set() swaps the installed translators at once; Qt then sends every widget a LanguageChange event,
// and WindowHost rebuilds the window in the new language (the house, the robot and a recording
// carry on). What the person typed for the robot to say is data and is never translated.

#include "core/util/result.h"

#include <QList>
#include <QObject>
#include <QString>
#include <memory>

class QTranslator;

namespace ts::gui {

struct LanguageInfo
{
    QString code;       ///< "en", "fr", "nl", "de", "es", "it", "nb"
    QString nativeName; ///< the language's name in itself: "Français"
};

class Language : public QObject
{
    Q_OBJECT
public:
    explicit Language(QObject* parent = nullptr);
    ~Language() override;

    /// The seven languages, English first.
    static QList<LanguageInfo> available();
    /// The best of the seven for these preferences (QLocale::uiLanguages() order; "nb-NO", "no", "de-CH"
    /// match their language); "en" when none match.
    static QString bestMatch(const QStringList& preferences);
    /// The language to start in: the one remembered from the menu, else the system's best match.
    static QString startChoice();

    /// Installs `code`'s translation (English: none) and, with `remember`, keeps the choice for next
    /// time. Fails, changing nothing, for a code that is not one of the seven or whose translation is
    /// missing from the program.
    Status set(const QString& code, bool remember = false);
    QString current() const { return m_current; }

signals:
    void changed(const QString& code);

private:
    QString m_current = QStringLiteral("en");
    std::unique_ptr<QTranslator> m_own;
    std::unique_ptr<QTranslator> m_qt;
};

} // namespace ts::gui
