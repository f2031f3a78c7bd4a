// SPDX-License-Identifier: GPL-3.0-or-later
#include "translationmanager.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace mocapcut {

namespace {

TranslationManager *gInstance = nullptr;

const char kSettingsKey[] = "i18n/language";

/** "zh_CN.UTF-8@latin" -> "zh_CN"; "zh-Hans-CN" -> "zh_Hans_CN". */
QString stripLocaleName(QString name)
{
    for (const QChar c : {QLatin1Char('.'), QLatin1Char('@')}) {
        const qsizetype at = name.indexOf(c);
        if (at >= 0)
            name.truncate(at);
    }
    name.replace(QLatin1Char('-'), QLatin1Char('_'));
    return name.trimmed();
}

bool isPosixLocale(const QString &name)
{
    const QString n = stripLocaleName(name);
    return n == QLatin1String("C") || n == QLatin1String("POSIX");
}

} // namespace

TranslationManager::TranslationManager(QObject *parent) : QObject(parent)
{
    gInstance = this;
}

TranslationManager::~TranslationManager()
{
    removeTranslators();
    if (gInstance == this)
        gInstance = nullptr;
}

TranslationManager *TranslationManager::instance()
{
    return gInstance;
}

QStringList TranslationManager::availableLanguages()
{
    return {QStringLiteral("en"), QStringLiteral("zh_CN")};
}

QString TranslationManager::nativeName(const QString &code)
{
    // Each language is listed in its own script so a user who cannot read the current UI
    // language still finds theirs; these names are deliberately not translated.
    const QString c = matchLanguage(code);
    if (c == QLatin1String("zh_CN"))
        return QStringLiteral("中文 (简体)");
    if (c == QLatin1String("en"))
        return QStringLiteral("English");
    return code;
}

QString TranslationManager::matchLanguage(const QString &localeName)
{
    const QString name = stripLocaleName(localeName);
    if (name.isEmpty())
        return {};
    if (isPosixLocale(name))
        return QStringLiteral("en");
    const QStringList parts = name.split(QLatin1Char('_'), Qt::SkipEmptyParts);
    const QString lang = parts.value(0).toLower();
    if (lang == QLatin1String("en"))
        return QStringLiteral("en");
    if (lang == QLatin1String("zh")) {
        for (const QString &p : parts.mid(1)) {
            const QString q = p.toUpper();
            if (q == QLatin1String("HANT") || q == QLatin1String("TW") || q == QLatin1String("HK")
                || q == QLatin1String("MO"))
                return {};
        }
        return QStringLiteral("zh_CN");
    }
    return {};
}

QString TranslationManager::environmentLanguage()
{
    QString locale;
    for (const char *var : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        locale = qEnvironmentVariable(var);
        if (!locale.isEmpty())
            break;
    }
    // gettext ignores LANGUAGE when the locale is "C" (an explicit request for untranslated
    // output, e.g. LC_ALL=C in scripts); an unset locale is treated the same way by gettext,
    // but here LANGUAGE alone still counts because users set it on purpose.
    if (!isPosixLocale(locale)) {
        const QStringList priorities = qEnvironmentVariable("LANGUAGE").split(QLatin1Char(':'), Qt::SkipEmptyParts);
        for (const QString &entry : priorities) {
            const QString code = matchLanguage(entry);
            if (!code.isEmpty())
                return code;
        }
    }
    return matchLanguage(locale);
}

QString TranslationManager::systemLanguage()
{
    const QString env = environmentLanguage();
    if (!env.isEmpty())
        return env;
    const QStringList uiLanguages = QLocale::system().uiLanguages();
    for (const QString &name : uiLanguages) {
        const QString code = matchLanguage(name);
        if (!code.isEmpty())
            return code;
    }
    return QStringLiteral("en");
}

QString TranslationManager::languageFromArguments(const QStringList &arguments)
{
    for (qsizetype i = 1; i < arguments.size(); ++i) {
        const QString &a = arguments.at(i);
        if (a == QLatin1String("--"))
            break;
        if (a == QLatin1String("--lang") || a == QLatin1String("-lang"))
            return arguments.value(i + 1);
        for (const QLatin1String prefix : {QLatin1String("--lang="), QLatin1String("-lang=")})
            if (a.startsWith(prefix))
                return a.mid(prefix.size());
    }
    return {};
}

QString TranslationManager::commandLineLanguage(const QStringList &arguments)
{
    const QString requested = matchLanguage(languageFromArguments(arguments));
    return requested.isEmpty() ? systemLanguage() : requested;
}

QString TranslationManager::savedLanguage()
{
    return matchLanguage(QSettings().value(QLatin1String(kSettingsKey)).toString());
}

void TranslationManager::saveLanguage(const QString &code)
{
    const QString c = matchLanguage(code);
    if (!c.isEmpty())
        QSettings().setValue(QLatin1String(kSettingsKey), c);
}

QString TranslationManager::startupLanguage(const QString &requested)
{
    const QString explicitChoice = matchLanguage(requested);
    if (!explicitChoice.isEmpty())
        return explicitChoice;
    const QString saved = savedLanguage();
    if (!saved.isEmpty())
        return saved;
    return systemLanguage();
}

bool TranslationManager::setLanguage(const QString &requested)
{
    const QString code = matchLanguage(requested);
    if (code.isEmpty())
        return false;
    if (code == mLanguage && mAppTranslator)
        return true;

    auto app = std::make_unique<QTranslator>();
    if (!app->load(QStringLiteral(":/i18n/mocapcut_%1.qm").arg(code)))
        return false;
    // English needs no Qt catalogue (Qt's sources are English); qtbase_<code>.qm is absent
    // on machines without qt6-translations-l10n, which only leaves Qt's dialogs in English.
    std::unique_ptr<QTranslator> qt;
    if (code != QLatin1String("en")) {
        qt = std::make_unique<QTranslator>();
        if (!qt->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            qt.reset();
    }

    removeTranslators();
    // The translator installed last is searched first: ours before Qt's.
    if (qt)
        QCoreApplication::installTranslator(qt.get());
    QCoreApplication::installTranslator(app.get());
    mQtTranslator = std::move(qt);
    mAppTranslator = std::move(app);
    mLanguage = code;
    // Dates and numbers shown through QLocale() follow the UI language, except that a user
    // whose system already speaks it keeps the system's regional formats (en_GB stays en_GB).
    QLocale::setDefault(matchLanguage(QLocale::system().name()) == code ? QLocale::system() : QLocale(code));
    emit languageChanged(code);
    return true;
}

void TranslationManager::removeTranslators()
{
    // A manager may outlive the application object (a local in main() declared before it).
    if (!QCoreApplication::instance()) {
        mAppTranslator.reset();
        mQtTranslator.reset();
        return;
    }
    if (mAppTranslator)
        QCoreApplication::removeTranslator(mAppTranslator.get());
    if (mQtTranslator)
        QCoreApplication::removeTranslator(mQtTranslator.get());
    mAppTranslator.reset();
    mQtTranslator.reset();
}

} // namespace mocapcut
