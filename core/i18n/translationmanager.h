// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

class QTranslator;

namespace mocapcut {

/**
 * Loads and installs the translations of one UI language: MocapCut's own catalogue
 * (embedded as :/i18n/mocapcut_<code>.qm) and Qt's qtbase_<code>.qm from
 * QLibraryInfo::TranslationsPath (file dialogs, message box buttons, QCommandLineParser).
 *
 * Switching replaces the installed translators at once; QCoreApplication then sends
 * QEvent::LanguageChange and the widgets retranslate themselves, so no restart is needed.
 * Strings produced before the switch (an error message already shown) keep their language.
 *
 * Language codes are the catalogue names: "en" and "zh_CN".
 */
class TranslationManager : public QObject {
    Q_OBJECT
public:
    explicit TranslationManager(QObject *parent = nullptr);
    ~TranslationManager() override;

    /** The most recently created manager, or nullptr (the app creates one at start). */
    static TranslationManager *instance();

    /** Codes of the languages MocapCut ships, English first. */
    static QStringList availableLanguages();
    /** The language's own name for a menu ("English", "中文 (简体)"); never translated. */
    static QString nativeName(const QString &code);

    /**
     * Maps a locale or language name ("zh_CN.UTF-8", "zh-Hans-CN", "zh", "en_GB", "C") onto
     * one of availableLanguages(); empty when MocapCut has no matching translation.
     * Traditional Chinese (zh_TW, zh_HK, zh_Hant) does not match zh_CN.
     */
    static QString matchLanguage(const QString &localeName);
    /**
     * The language the POSIX environment asks for, as gettext reads it: LANGUAGE (a
     * colon-separated priority list, ignored when the locale is C/POSIX), then LC_ALL,
     * LC_MESSAGES, LANG. Empty when none is set or none matches.
     */
    static QString environmentLanguage();
    /** environmentLanguage(), else QLocale::system()'s UI languages, else "en". */
    static QString systemLanguage();

    /**
     * The value of a --lang option in a command line ("--lang zh_CN", "--lang=zh_CN", "-lang zh_CN"),
     * looked for before the real option parser runs because option descriptions and help texts are
     * translated while the parser is set up. Empty when absent.
     */
    static QString languageFromArguments(const QStringList &arguments);
    /** The CLI's language: --lang from arguments, else systemLanguage() (never the editor's saved choice). */
    static QString commandLineLanguage(const QStringList &arguments);

    /** The choice remembered in QSettings ("i18n/language"), empty before the first choice. */
    static QString savedLanguage();
    static void saveLanguage(const QString &code);
    /** What to start with: the explicit request (e.g. --lang), else the saved choice, else the system's. */
    static QString startupLanguage(const QString &requested = QString());

    /**
     * Installs the translators of code (any name matchLanguage() accepts). Returns false, and
     * leaves the current language installed, when code is unknown or its catalogue fails to load.
     * Qt's own catalogue is optional: without qt6-translations-l10n only Qt's dialogs stay English.
     * Also sets QLocale's default to the language (dates in messages), or to the system locale
     * when that already speaks it.
     */
    bool setLanguage(const QString &code);
    /** The installed language code; empty before the first setLanguage(). */
    QString language() const { return mLanguage; }
    /** Whether Qt's qtbase catalogue for the current language was found and installed. */
    bool hasQtTranslations() const { return mQtTranslator != nullptr; }

signals:
    /** Emitted after the translators of code were installed. */
    void languageChanged(const QString &code);

private:
    void removeTranslators();

    QString mLanguage;
    std::unique_ptr<QTranslator> mAppTranslator;
    std::unique_ptr<QTranslator> mQtTranslator;
};

} // namespace mocapcut
