#include "gui/i18n/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace ts::gui {

namespace {

const QString kSettingKey = QStringLiteral("window/language");

} // namespace

Language::Language(QObject* parent) : QObject(parent) {}

Language::~Language()
{
    if (m_own)
        QCoreApplication::removeTranslator(m_own.get());
    if (m_qt)
        QCoreApplication::removeTranslator(m_qt.get());
}

QList<LanguageInfo> Language::available()
{
    // Names in their own language: a person who cannot read the current one still finds theirs.
    return {{QStringLiteral("en"), QStringLiteral("English")},
            {QStringLiteral("fr"), QStringLiteral("Français")},
            {QStringLiteral("nl"), QStringLiteral("Nederlands")},
            {QStringLiteral("de"), QStringLiteral("Deutsch")},
            {QStringLiteral("es"), QStringLiteral("Español")},
            {QStringLiteral("it"), QStringLiteral("Italiano")},
            {QStringLiteral("nb"), QStringLiteral("Norsk bokmål")}};
}

QString Language::bestMatch(const QStringList& preferences)
{
    for (QString p : preferences) {
        p = p.toLower().replace(QLatin1Char('_'), QLatin1Char('-'));
        QString lang = p.section(QLatin1Char('-'), 0, 0);
        if (lang == QLatin1String("no") || lang == QLatin1String("nn"))
            lang =
                QStringLiteral("nb"); // Norwegian without a written standard, or nynorsk: bokmål is closest
        for (const LanguageInfo& l : available())
            if (l.code == lang)
                return l.code;
    }
    return QStringLiteral("en");
}

QString Language::startChoice()
{
    const QString saved = QSettings().value(kSettingKey).toString();
    for (const LanguageInfo& l : available())
        if (l.code == saved)
            return saved;
    return bestMatch(QLocale::system().uiLanguages());
}

Status Language::set(const QString& code, bool remember)
{
    bool known = false;
    for (const LanguageInfo& l : available())
        known = known || l.code == code;
    if (!known)
        return fail(tr("There is no translation into “%1”.").arg(code));

    std::unique_ptr<QTranslator> own, qt;
    if (code != QLatin1String("en")) {
        own = std::make_unique<QTranslator>();
        if (!own->load(QStringLiteral(":/i18n/teachshow_%1.qm").arg(code)))
            return fail(tr("The translation into “%1” is missing from this program.").arg(code));
        // Qt's own words (the text-field menu, standard buttons); not every language has them.
        qt = std::make_unique<QTranslator>();
        if (!qt->load(QStringLiteral("qtbase_%1").arg(code),
                      QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            qt.reset();
    }
    if (m_own)
        QCoreApplication::removeTranslator(m_own.get());
    if (m_qt)
        QCoreApplication::removeTranslator(m_qt.get());
    m_own = std::move(own);
    m_qt = std::move(qt);
    if (m_qt)
        QCoreApplication::installTranslator(m_qt.get());
    if (m_own)
        QCoreApplication::installTranslator(m_own.get());
    m_current = code;
    QLocale::setDefault(QLocale(code == QLatin1String("nb") ? QStringLiteral("nb_NO") : code));
    if (remember)
        QSettings().setValue(kSettingKey, code);
    emit changed(code);
    return {};
}

} // namespace ts::gui
