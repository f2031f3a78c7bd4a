// SPDX-License-Identifier: GPL-3.0-or-later
// Translations: the committed .ts files are what lupdate would produce from today's sources,
// zh_CN is complete and keeps every placeholder, the catalogues are embedded, and a real
// reader error comes out in Chinese once the zh_CN translator is installed.
#include "i18n/translationmanager.h"
#include "io/takereader.h"
#include "clirunner.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#ifndef MOCAPCUT_LUPDATE_PATH
#define MOCAPCUT_LUPDATE_PATH ""
#endif
#ifndef MOCAPCUT_LUPDATE_LST
#define MOCAPCUT_LUPDATE_LST ""
#endif
#ifndef MOCAPCUT_LUPDATE_OPTIONS
#define MOCAPCUT_LUPDATE_OPTIONS "-locations|none|-no-obsolete|-silent"
#endif
#ifndef MOCAPCUT_TS_ZH
#define MOCAPCUT_TS_ZH MOCAPCUT_SOURCE_DIR "/translations/mocapcut_zh_CN.ts"
#endif
#ifndef MOCAPCUT_TS_EN
#define MOCAPCUT_TS_EN MOCAPCUT_SOURCE_DIR "/translations/mocapcut_en.ts"
#endif

using namespace mocapcut;

namespace {

struct TsMessage {
    QString context;
    QString source;
    QString comment;
    bool numerus = false;
    QString type;              ///< translation type attribute: "", "unfinished", "vanished", "obsolete"
    QStringList translations;  ///< one entry, or one per numerus form
    QString key() const { return context + QChar(0x1f) + source + QChar(0x1f) + comment; }
};

QList<TsMessage> readTs(const QString &path, QString *error = nullptr)
{
    QList<TsMessage> out;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = f.errorString();
        return out;
    }
    QXmlStreamReader xml(&f);
    QString context;
    TsMessage m;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) {
            if (xml.isEndElement() && xml.name() == QLatin1String("message"))
                out << m;
            continue;
        }
        const auto name = xml.name();
        if (name == QLatin1String("context")) {
            context.clear();
        } else if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            m = TsMessage();
            m.context = context;
            m.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (name == QLatin1String("source")) {
            m.source = xml.readElementText();
        } else if (name == QLatin1String("comment")) {
            m.comment = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            m.type = xml.attributes().value(QLatin1String("type")).toString();
            if (!m.numerus)
                m.translations << xml.readElementText();
        } else if (name == QLatin1String("numerusform")) {
            m.translations << xml.readElementText();
        }
    }
    if (xml.hasError() && error)
        *error = xml.errorString();
    return out;
}

QSet<QString> keys(const QList<TsMessage> &messages)
{
    QSet<QString> out;
    for (const TsMessage &m : messages)
        out.insert(m.key());
    return out;
}

// Built by concatenation on purpose: the sources contain %1, which arg() would substitute.
QString describe(const QString &key)
{
    const QStringList parts = key.split(QChar(0x1f));
    QString out = QLatin1Char('[') + parts.value(0) + QStringLiteral("] \"") + parts.value(1) + QLatin1Char('"');
    if (!parts.value(2).isEmpty())
        out += QStringLiteral(" (") + parts.value(2) + QLatin1Char(')');
    return out;
}

/** %1…%99, %n and %L1 placeholders, sorted, as a multiset. */
QStringList placeholders(const QString &s)
{
    static const QRegularExpression re(QStringLiteral("%(L?\\d{1,2}|n)"));
    QStringList out;
    for (auto it = re.globalMatch(s); it.hasNext();)
        out << it.next().captured(0);
    out.sort();
    return out;
}

const QRegularExpression &cjk()
{
    static const QRegularExpression re(QStringLiteral("\\p{Han}"));
    return re;
}

/** A BVH that breaks in the MOTION section: a real take cut in the middle of a frame. */
QByteArray truncatedRealTake()
{
    QFile f(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/bvh/biovision_spec_example__bvhio.bvh"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray all = f.readAll();
    const qsizetype motion = all.indexOf("MOTION");
    if (motion < 0)
        return {};
    const qsizetype firstRow = all.indexOf("Frame Time:", motion);
    const qsizetype rowStart = all.indexOf('\n', firstRow) + 1;
    // Stop after a few values of the first frame: "the file ends in the middle of frame 1".
    qsizetype cut = rowStart;
    for (int values = 0; values < 5 && cut < all.size(); ++values) {
        while (cut < all.size() && std::isspace(static_cast<unsigned char>(all[cut])))
            ++cut;
        while (cut < all.size() && !std::isspace(static_cast<unsigned char>(all[cut])))
            ++cut;
    }
    return all.left(cut);
}

class EnvGuard {
public:
    EnvGuard()
    {
        for (const char *v : kVars)
            mSaved.insert(QByteArray(v), qgetenv(v));
    }
    ~EnvGuard()
    {
        for (auto it = mSaved.cbegin(); it != mSaved.cend(); ++it) {
            if (it.value().isNull())
                qunsetenv(it.key().constData());
            else
                qputenv(it.key().constData(), it.value());
        }
    }
    static constexpr const char *kVars[] = {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"};

private:
    QMap<QByteArray, QByteArray> mSaved;
};

} // namespace

class TstTranslations : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void tsFilesAreUpToDate_data();
    void tsFilesAreUpToDate();
    void chineseIsComplete();
    void chineseKeepsPlaceholdersAndAccelerators();
    void chinesePunctuation();
    void chineseCountedPhrasesJoinWithoutSpaces();
    void englishPlurals();
    void cataloguesAreEmbedded();
    void matchLanguage_data();
    void matchLanguage();
    void environmentLanguage_data();
    void environmentLanguage();
    void readerErrorIsTranslated_data();
    void readerErrorIsTranslated();
    void qtDialogsAreTranslated();
    void languageFromArguments_data();
    void languageFromArguments();
    void cliSpeaksChinese_data();
    void cliSpeaksChinese();
    void switchingEmitsAndRestores();
    void savedLanguageIsRemembered();

private:
    QList<TsMessage> mZh;
};

void TstTranslations::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_translations"));
    QString error;
    mZh = readTs(QStringLiteral(MOCAPCUT_TS_ZH), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY2(mZh.size() > 50, "mocapcut_zh_CN.ts has hardly any messages");
}

void TstTranslations::tsFilesAreUpToDate_data()
{
    QTest::addColumn<QString>("ts");
    QTest::addColumn<bool>("pluralOnly");
    QTest::newRow("zh_CN") << QStringLiteral(MOCAPCUT_TS_ZH) << false;
    QTest::newRow("en (plural forms only)") << QStringLiteral(MOCAPCUT_TS_EN) << true;
}

void TstTranslations::tsFilesAreUpToDate()
{
    QFETCH(QString, ts);
    QFETCH(bool, pluralOnly);
    QString lupdate = QStringLiteral(MOCAPCUT_LUPDATE_PATH);
    if (lupdate.isEmpty() || !QFileInfo::exists(lupdate))
        lupdate = QLibraryInfo::path(QLibraryInfo::BinariesPath) + QStringLiteral("/lupdate");
    if (!QFileInfo::exists(lupdate))
        QSKIP("lupdate is not installed (qt6-l10n-tools)");
    const QString lst = QStringLiteral(MOCAPCUT_LUPDATE_LST);
    QVERIFY2(QFileInfo::exists(lst), "the lupdate source list is generated by translations/CMakeLists.txt");

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString copy = dir.filePath(QFileInfo(ts).fileName());
    QVERIFY(QFile::copy(ts, copy));
    QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);

    QStringList args = QStringLiteral(MOCAPCUT_LUPDATE_OPTIONS).split(QLatin1Char('|'), Qt::SkipEmptyParts);
    if (pluralOnly)
        args << QStringLiteral("-pluralonly");
    args << QLatin1Char('@') + lst << QStringLiteral("-ts") << copy;
    QProcess p;
    p.start(lupdate, args);
    QVERIFY2(p.waitForFinished(60000), "lupdate did not finish");
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());

    const QSet<QString> committed = keys(readTs(ts));
    const QSet<QString> fresh = keys(readTs(copy));
    QStringList added;
    for (const QString &k : fresh - committed)
        added << describe(k);
    QStringList removed;
    for (const QString &k : committed - fresh)
        removed << describe(k);
    added.sort();
    removed.sort();
    const QString why = QFileInfo(ts).fileName()
        + QStringLiteral(" is out of date; run the update_translations target and translate.\nNew in the sources (")
        + QString::number(added.size()) + QStringLiteral("):\n  ") + added.join(QStringLiteral("\n  "))
        + QStringLiteral("\nGone from the sources (") + QString::number(removed.size()) + QStringLiteral("):\n  ")
        + removed.join(QStringLiteral("\n  "));
    QVERIFY2(added.isEmpty() && removed.isEmpty(), qPrintable(why));
}

void TstTranslations::chineseIsComplete()
{
    QStringList problems;
    for (const TsMessage &m : std::as_const(mZh)) {
        if (!m.type.isEmpty())
            problems << describe(m.key()) + QStringLiteral(" is ") + m.type;
        else if (m.translations.isEmpty() || std::any_of(m.translations.cbegin(), m.translations.cend(),
                                                         [](const QString &t) { return t.isEmpty(); }))
            problems << describe(m.key()) + QStringLiteral(" has an empty translation");
        else if (m.numerus && m.translations.size() != 1)
            problems << describe(m.key()) + QStringLiteral(": Chinese has one plural form, found ")
                            + QString::number(m.translations.size());
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

void TstTranslations::chineseKeepsPlaceholdersAndAccelerators()
{
    static const QRegularExpression accel(QStringLiteral("&([^&\\s])"));
    QStringList problems;
    for (const TsMessage &m : std::as_const(mZh)) {
        for (const QString &t : m.translations) {
            QStringList want = placeholders(m.source);
            QStringList got = placeholders(t);
            if (m.numerus) {
                // A numerus translation may drop %n when the number is spelled by the context,
                // but never an argument.
                want.removeAll(QStringLiteral("%n"));
                got.removeAll(QStringLiteral("%n"));
            }
            if (want != got)
                problems << describe(m.key()) + QStringLiteral(" → \"") + t + QStringLiteral("\": placeholders ")
                                + want.join(QLatin1Char(',')) + QStringLiteral(" vs ") + got.join(QLatin1Char(','));
            // "&&" is a literal ampersand and "&amp;"/"&nbsp;" are HTML entities, not accelerators.
            static const QRegularExpression notAccel(QStringLiteral("&&|&#?\\w+;"));
            const auto a = accel.match(QString(m.source).remove(notAccel));
            const auto b = accel.match(QString(t).remove(notAccel));
            if (a.hasMatch() != b.hasMatch()
                || (a.hasMatch() && a.captured(1).toUpper() != b.captured(1).toUpper()))
                problems << describe(m.key()) + QStringLiteral(" → \"") + t + QStringLiteral("\": the keyboard accelerator differs");
        }
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

void TstTranslations::chinesePunctuation()
{
    // Chinese prose takes full-width ，：；！？（）; ASCII punctuation touching a Han character is
    // a slip. Accelerators "文件(&F)" and code-like text (file:line, %1:%2) are fine.
    static const QRegularExpression bad(QStringLiteral("\\p{Han}[,;!?]|[,;!?]\\p{Han}|\\p{Han}:|\\p{Han}\\((?!&)"));
    QStringList problems;
    for (const TsMessage &m : std::as_const(mZh))
        for (const QString &t : m.translations)
            if (bad.match(QString(t).replace(QStringLiteral(";;"), QStringLiteral(" "))).hasMatch()) // ";;" separates file filters
                problems << describe(m.key()) + QStringLiteral(" → \"") + t + QLatin1Char('"');
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

void TstTranslations::chineseCountedPhrasesJoinWithoutSpaces()
{
    // A message built from counted phrases ("N clips", "M takes"): in Chinese each phrase ends in
    // a Han noun, so a space the translator left around its placeholder (right before Latin text
    // or a number) falls between two Han characters once it is filled in: "299 个运动序列 中的".
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
    const char *context = "mocapcut::DocumentController";
    const QString status = QCoreApplication::translate(context, "Exported %1 of %2 to %3")
                               .arg(QCoreApplication::translate(context, "%n clip(s)", nullptr, 1385),
                                    QCoreApplication::translate(context, "%n take(s)", nullptr, 299), QStringLiteral("/takes/out"));
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    QVERIFY2(cjk().match(status).hasMatch(), qPrintable(status));
    static const QRegularExpression spaceBetweenHan(QStringLiteral("\\p{Han} +\\p{Han}"));
    QVERIFY2(!spaceBetweenHan.match(status).hasMatch(), qPrintable(status));
    QCOMPARE(status, QStringLiteral("已将 299 个运动序列中的 1385 个运动片段导出到 /takes/out"));
}

void TstTranslations::englishPlurals()
{
    const QList<TsMessage> en = readTs(QStringLiteral(MOCAPCUT_TS_EN));
    QVERIFY(!en.isEmpty());
    // Only the word counted by %n can be declined; "%2 value(s)" elsewhere has no plural form.
    // (an adjective may sit between: "%n true cut(s)", "%n suggested label(s)")
    static const QRegularExpression nWord(QStringLiteral("%n (?:[\\w-]+ )?[\\w-]+\\((s|es)\\)"));
    QStringList problems;
    for (const TsMessage &m : en) {
        if (!m.numerus)
            problems << describe(m.key()) + QStringLiteral(" is not a plural form");
        else if (m.type == QLatin1String("unfinished") || m.translations.size() != 2
                 || m.translations.contains(QString()))
            problems << describe(m.key()) + QStringLiteral(" needs its singular and plural");
        else if (nWord.match(m.translations.at(0)).hasMatch() || nWord.match(m.translations.at(1)).hasMatch()
                 || (nWord.match(m.source).hasMatch() && m.translations.at(0) == m.translations.at(1)))
            problems << describe(m.key()) + QStringLiteral(" still says \"%n thing(s)\"");
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));

    // And at run time: pick the first numerus message and check both forms come out.
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    const TsMessage &m = en.first();
    const QByteArray ctx = m.context.toUtf8();
    const QByteArray src = m.source.toUtf8();
    const QByteArray cmt = m.comment.toUtf8();
    const QString one = QCoreApplication::translate(ctx.constData(), src.constData(),
                                                    cmt.isEmpty() ? nullptr : cmt.constData(), 1);
    const QString many = QCoreApplication::translate(ctx.constData(), src.constData(),
                                                     cmt.isEmpty() ? nullptr : cmt.constData(), 3);
    QCOMPARE(one, QString(m.translations.at(0)).replace(QStringLiteral("%n"), QStringLiteral("1")));
    QCOMPARE(many, QString(m.translations.at(1)).replace(QStringLiteral("%n"), QStringLiteral("3")));
}

void TstTranslations::cataloguesAreEmbedded()
{
    for (const QString &code : TranslationManager::availableLanguages()) {
        QTranslator t;
        QVERIFY2(t.load(QStringLiteral(":/i18n/mocapcut_%1.qm").arg(code)), qPrintable(code));
        QVERIFY(!t.isEmpty());
    }
}

void TstTranslations::matchLanguage_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("code");
    QTest::newRow("zh_CN.UTF-8") << "zh_CN.UTF-8" << "zh_CN";
    QTest::newRow("zh_CN") << "zh_CN" << "zh_CN";
    QTest::newRow("zh-Hans-CN") << "zh-Hans-CN" << "zh_CN";
    QTest::newRow("zh") << "zh" << "zh_CN";
    QTest::newRow("zh_SG") << "zh_SG" << "zh_CN";
    QTest::newRow("zh_TW") << "zh_TW.UTF-8" << "";
    QTest::newRow("zh-Hant-HK") << "zh-Hant-HK" << "";
    QTest::newRow("en_GB.UTF-8") << "en_GB.UTF-8" << "en";
    QTest::newRow("en") << "en" << "en";
    QTest::newRow("C.UTF-8") << "C.UTF-8" << "en";
    QTest::newRow("POSIX") << "POSIX" << "en";
    QTest::newRow("de_DE") << "de_DE.UTF-8" << "";
    QTest::newRow("empty") << "" << "";
}

void TstTranslations::matchLanguage()
{
    QFETCH(QString, name);
    QFETCH(QString, code);
    QCOMPARE(TranslationManager::matchLanguage(name), code);
}

void TstTranslations::environmentLanguage_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("lcAll");
    QTest::addColumn<QString>("lang");
    QTest::addColumn<QString>("code");
    QTest::newRow("LANG=zh_CN.UTF-8") << "" << "" << "zh_CN.UTF-8" << "zh_CN";
    QTest::newRow("LANG=en_US") << "" << "" << "en_US.UTF-8" << "en";
    QTest::newRow("LC_ALL beats LANG") << "" << "zh_CN.UTF-8" << "en_US.UTF-8" << "zh_CN";
    QTest::newRow("LANGUAGE list first") << "de:zh_CN:en" << "" << "en_US.UTF-8" << "zh_CN";
    QTest::newRow("LC_ALL=C ignores LANGUAGE") << "zh_CN" << "C" << "zh_CN.UTF-8" << "en";
    QTest::newRow("unsupported") << "" << "" << "fr_FR.UTF-8" << "";
}

void TstTranslations::environmentLanguage()
{
    QFETCH(QString, language);
    QFETCH(QString, lcAll);
    QFETCH(QString, lang);
    QFETCH(QString, code);
    EnvGuard guard;
    const auto set = [](const char *var, const QString &value) {
        if (value.isEmpty())
            qunsetenv(var);
        else
            qputenv(var, value.toUtf8());
    };
    set("LANGUAGE", language);
    set("LC_ALL", lcAll);
    set("LC_MESSAGES", QString());
    set("LANG", lang);
    QCOMPARE(TranslationManager::environmentLanguage(), code);
}

void TstTranslations::readerErrorIsTranslated_data()
{
    QTest::addColumn<QString>("path");
    const QString broken = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken");
    const QStringList files = QDir(broken).entryList({QStringLiteral("*.bvh")}, QDir::Files, QDir::Name);
    for (const QString &f : files.mid(0, 3))
        QTest::newRow(qPrintable(f)) << QDir(broken).filePath(f);
    QTest::newRow("truncated real take") << QString();
    QTest::newRow("ASF motion without its skeleton") << QStringLiteral("asf");
}

void TstTranslations::readerErrorIsTranslated()
{
    QFETCH(QString, path);
    QTemporaryDir dir;
    if (path == QLatin1String("asf")) {
        // A real AMC copied alone: its 02.asf is not beside it.
        path = dir.filePath(QStringLiteral("02_01.amc"));
        QVERIFY(QFile::copy(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/asf_amc/02_01.amc"), path));
    } else if (path.isEmpty()) {
        const QByteArray data = truncatedRealTake();
        QVERIFY(!data.isEmpty());
        path = dir.filePath(QStringLiteral("truncated.bvh"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(data);
    }
    const auto load = [&] {
        Take take;
        LoadError error;
        const bool ok = readTake(path, take, error);
        return ok ? QString() : error.message;
    };

    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    const QString english = load();
    QVERIFY2(!english.isEmpty(), "the broken file loaded");
    QVERIFY2(!cjk().match(english).hasMatch(), qPrintable(english));

    QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
    const QString chinese = load();
    QVERIFY2(cjk().match(chinese).hasMatch(), qPrintable(QStringLiteral("not Chinese: ") + chinese));
    QVERIFY(chinese != english);

    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    QCOMPARE(load(), english);
}

void TstTranslations::qtDialogsAreTranslated()
{
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
    if (!tm.hasQtTranslations())
        QSKIP("qtbase_zh_CN.qm is not installed (qt6-translations-l10n)");
    // QCommandLineParser's help option, used by mocapcut-cli --help.
    const QString help = QCoreApplication::translate("QCommandLineParser", "Displays help on commandline options.");
    QVERIFY2(cjk().match(help).hasMatch(), qPrintable(help));
}

void TstTranslations::languageFromArguments_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("lang");
    QTest::newRow("--lang X") << QStringList{"cli", "--lang", "zh_CN", "info", "a.bvh"} << "zh_CN";
    QTest::newRow("--lang=X") << QStringList{"cli", "info", "--lang=en", "a.bvh"} << "en";
    QTest::newRow("-lang X") << QStringList{"cli", "-lang", "zh_CN"} << "zh_CN";
    QTest::newRow("none") << QStringList{"cli", "info", "a.bvh"} << "";
    QTest::newRow("after --") << QStringList{"cli", "info", "--", "--lang", "zh_CN"} << "";
    QTest::newRow("file named like the option") << QStringList{"--lang"} << "";
}

void TstTranslations::languageFromArguments()
{
    QFETCH(QStringList, args);
    QFETCH(QString, lang);
    QCOMPARE(TranslationManager::languageFromArguments(args), lang);
}

void TstTranslations::cliSpeaksChinese_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("lang");     // LANG for the child; LC_ALL/LANGUAGE are cleared
    QTest::addColumn<bool>("chinese");
    const QStringList info{QStringLiteral("info"), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken/binary_garbage.bvh")};
    QTest::newRow("--lang zh_CN") << (QStringList{"--lang", "zh_CN"} + info) << "C.UTF-8" << true;
    QTest::newRow("LANG=zh_CN.UTF-8") << info << "zh_CN.UTF-8" << true;
    QTest::newRow("LANG=C.UTF-8") << info << "C.UTF-8" << false;
    QTest::newRow("--lang en beats LANG") << (QStringList{"--lang=en"} + info) << "zh_CN.UTF-8" << false;
}

void TstTranslations::cliSpeaksChinese()
{
    REQUIRE_CLI();
    QFETCH(QStringList, args);
    QFETCH(QString, lang);
    QFETCH(bool, chinese);
    if (!QFileInfo::exists(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken/binary_garbage.bvh")))
        QSKIP("the broken corpus has no binary_garbage.bvh");
    testing::CliOptions options;
    options.env = {{QStringLiteral("LANG"), lang}};  // and no LANGUAGE, LC_ALL or LC_MESSAGES
    const testing::CliRun run = testing::runCli(args, options);
    QCOMPARE(run.exitCode, 2);
    const QString err = QString::fromUtf8(run.err);
    QVERIFY2(err.contains(QStringLiteral("binary_garbage.bvh:1:1: ")), qPrintable(err)); // file:line:col stays ASCII
    QVERIFY2(cjk().match(err).hasMatch() == chinese, qPrintable(err));
    if (chinese)
        QVERIFY2(err.contains(QStringLiteral("HIERARCHY")), qPrintable(err));   // the keyword is not translated
}

void TstTranslations::switchingEmitsAndRestores()
{
    TranslationManager tm;
    QCOMPARE(TranslationManager::instance(), &tm);
    QSignalSpy spy(&tm, &TranslationManager::languageChanged);
    QVERIFY(tm.setLanguage(QStringLiteral("zh_CN.UTF-8")));
    QCOMPARE(tm.language(), QStringLiteral("zh_CN"));
    QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));   // no change, no signal
    QVERIFY(!tm.setLanguage(QStringLiteral("fr")));     // unknown: keeps Chinese
    QCOMPARE(tm.language(), QStringLiteral("zh_CN"));
    QCOMPARE(QLocale().language(), QLocale::Chinese); // dates in messages follow the UI
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    QVERIFY(QLocale().language() != QLocale::Chinese);
    QCOMPARE(spy.count(), 2);
    QCOMPARE(spy.at(0).at(0).toString(), QStringLiteral("zh_CN"));
    QCOMPARE(spy.at(1).at(0).toString(), QStringLiteral("en"));
    QCOMPARE(TranslationManager::nativeName(QStringLiteral("zh_CN")), QStringLiteral("中文 (简体)"));
    QCOMPARE(TranslationManager::nativeName(QStringLiteral("en")), QStringLiteral("English"));
}

void TstTranslations::savedLanguageIsRemembered()
{
    EnvGuard guard;
    qunsetenv("LANGUAGE");
    qunsetenv("LC_ALL");
    qunsetenv("LC_MESSAGES");
    qputenv("LANG", "en_US.UTF-8");
    QSettings().remove(QStringLiteral("i18n/language"));
    QCOMPARE(TranslationManager::savedLanguage(), QString());
    QCOMPARE(TranslationManager::startupLanguage(), QStringLiteral("en"));
    TranslationManager::saveLanguage(QStringLiteral("zh_CN"));
    QCOMPARE(TranslationManager::savedLanguage(), QStringLiteral("zh_CN"));
    QCOMPARE(TranslationManager::startupLanguage(), QStringLiteral("zh_CN"));
    QCOMPARE(TranslationManager::startupLanguage(QStringLiteral("en")), QStringLiteral("en")); // --lang wins
    QSettings().remove(QStringLiteral("i18n/language"));
}

QTEST_GUILESS_MAIN(TstTranslations)
#include "tst_translations.moc"
