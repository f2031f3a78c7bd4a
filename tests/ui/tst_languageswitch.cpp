// SPDX-License-Identifier: GPL-3.0-or-later
// Runtime language switch of the whole editor: build the MainWindow in English, pick
// 中文 (简体) from View ▸ Language, and check that menus, docks, actions, the chart, the
// status bar, Qt's own buttons and a reader error are Chinese; then back to English.
#include "chart/signalchart.h"
#include "document/motiondocument.h"
#include "i18n/translationmanager.h"
#include "io/takereader.h"
#include "languagemenu.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"
#include "window/documentcontroller.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QGuiApplication>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>
#include <QUndoView>
#include <QtTest>

using namespace mocapcut;

namespace {

bool hasCjk(const QString &s)
{
    static const QRegularExpression re(QStringLiteral("\\p{Han}"));
    return re.match(s).hasMatch();
}

/** Latin words (two letters or more) outside of %-placeholders, file names and key names. */
bool hasEnglishWords(QString s)
{
    static const QRegularExpression ignore(QStringLiteral(
        "MocapCut|BVH|ASF|AMC|FBX|glTF|GLB|Collada|Assimp|JSON|CSV|DTW|PPCA|MMD|SHA|Hz|rad|fps|OpenGL|Qt|Shift|Ctrl|Del|Enter|Esc|Home|End|Page ?(Up|Down)|Pg(Up|Down)|Space|"
        "\\\\t.*$|\\(&\\w\\)|&\\w+;|\\S+\\.(bvh|amc|asf|fbx|gltf|glb|dae|mocapcut)|[A-Za-z]:|\\bQ\\b"));
    static const QRegularExpression tags(QStringLiteral("<[^>]*>"));
    s.remove(tags);
    s.remove(ignore);
    s.remove(QGuiApplication::platformName()); // "offscreen", "xcb": a name, quoted in the no-OpenGL note
    static const QRegularExpression word(QStringLiteral("[A-Za-z]{2,}"));
    return word.match(s).hasMatch();
}

QString menuTitle(QMainWindow &w, const QString &objectName)
{
    for (QAction *a : w.menuBar()->actions())
        if (a->menu() && a->menu()->objectName() == objectName)
            return a->menu()->title();
    return {};
}

void settle()
{
    // QApplication posts LanguageChange to every top-level widget; deliver them.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    QCoreApplication::processEvents();
}

QString brokenBvhError()
{
    Take take;
    LoadError error;
    readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken/binary_garbage.bvh"), take, error);
    return error.message;
}

/** Every menu action text reachable from the menu bar, with the menu it is in. */
QStringList menuTexts(QMainWindow &w)
{
    QStringList out;
    std::function<void(QMenu *)> walk = [&](QMenu *m) {
        for (QAction *a : m->actions()) {
            if (a->isSeparator())
                continue;
            if (a->menu())
                walk(a->menu());
            out << m->title() + QStringLiteral(" ▸ ") + a->text();
        }
    };
    for (QAction *a : w.menuBar()->actions())
        if (a->menu())
            walk(a->menu());
    return out;
}

} // namespace

class TstLanguageSwitch : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void switchAtRuntime();
    void qtButtonsFollow();
    void menuRemembersChoice();
    void historyFollowsLanguage();

private:
    void checkEnglish(MainWindow &w);
};

void TstLanguageSwitch::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_languageswitch"));
    QSettings().clear();
}

void TstLanguageSwitch::checkEnglish(MainWindow &w)
{
    QCOMPARE(menuTitle(w, QStringLiteral("viewMenu")), QStringLiteral("&View"));
    const auto docks = w.findChildren<QDockWidget *>();
    QVERIFY(docks.size() >= 4);
    for (QDockWidget *d : docks)
        QVERIFY2(!hasCjk(d->windowTitle()), qPrintable(d->objectName() + QLatin1Char(' ') + d->windowTitle()));
    for (QAction *a : w.menuBar()->actions())
        QVERIFY2(!hasCjk(a->text()), qPrintable(a->text()));
    QVERIFY(!hasCjk(w.chart()->fitAllAction()->text()));
    QVERIFY(!hasCjk(brokenBvhError()));
}

void TstLanguageSwitch::switchAtRuntime()
{
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    MainWindow w;
    w.resize(1400, 900);
    settle();
    checkEnglish(w);

    auto *languageMenu = w.findChild<LanguageMenu *>(QStringLiteral("languageMenu"));
    QVERIFY2(languageMenu, "View ▸ Language is missing from the main window");
    QCOMPARE(languageMenu->manager(), &tm);
    QVERIFY(languageMenu->actionForLanguage(QStringLiteral("en"))->isChecked());
    QCOMPARE(languageMenu->title(), QStringLiteral("&Language"));

    // Switch through the menu, as the user does.
    languageMenu->actionForLanguage(QStringLiteral("zh_CN"))->trigger();
    settle();
    QCOMPARE(tm.language(), QStringLiteral("zh_CN"));
    QVERIFY(languageMenu->actionForLanguage(QStringLiteral("zh_CN"))->isChecked());
    QCOMPARE(languageMenu->title(), QStringLiteral("语言(&L)"));

    // Menu titles: exact expected translations.
    QCOMPARE(menuTitle(w, QStringLiteral("viewMenu")), QStringLiteral("视图(&V)"));
    const QStringList expectedMenus{QStringLiteral("文件(&F)"), QStringLiteral("编辑(&E)"), QStringLiteral("视图(&V)"),
                                    QStringLiteral("播放(&P)"), QStringLiteral("帮助(&H)")};
    QStringList titles;
    for (QAction *a : w.menuBar()->actions())
        titles << a->text();
    for (const QString &m : expectedMenus)
        QVERIFY2(titles.contains(m), qPrintable(titles.join(QLatin1String(" | "))));

    // Dock titles.
    const QMap<QString, QString> expectedDocks{{QStringLiteral("signalChartDock"), QStringLiteral("特征信号")},
                                               {QStringLiteral("clipsDock"), QStringLiteral("运动片段")},
                                               {QStringLiteral("takesDock"), QStringLiteral("运动序列")},
                                               {QStringLiteral("historyDock"), QStringLiteral("历史记录")}};
    for (auto it = expectedDocks.cbegin(); it != expectedDocks.cend(); ++it) {
        auto *d = w.findChild<QDockWidget *>(it.key());
        QVERIFY2(d, qPrintable(it.key()));
        QCOMPARE(d->windowTitle(), it.value());
    }
    for (QDockWidget *d : w.findChildren<QDockWidget *>())
        QVERIFY2(hasCjk(d->windowTitle()), qPrintable(d->objectName() + QLatin1Char(' ') + d->windowTitle()));

    // Every menu entry (actions shared with the toolbar and the chart included).
    QStringList english;
    for (const QString &t : menuTexts(w))
        if (hasEnglishWords(t) && !t.contains(QStringLiteral("English")))
            english << t;
    QVERIFY2(english.isEmpty(), qPrintable(QStringLiteral("not retranslated: ") + english.join(QLatin1String(" | "))));

    // Every action anywhere in the window (context menus, view toolbars, panels).
    QStringList actions;
    for (QAction *a : w.findChildren<QAction *>()) {
        if (a->isSeparator() || a->text().isEmpty())
            continue;
        if (a->text().contains(QStringLiteral("English")) || a->text().contains(QStringLiteral(".bvh")))
            continue;
        if (hasEnglishWords(a->text()) || hasEnglishWords(a->toolTip()))
            actions << QString::fromLatin1(a->parent() ? a->parent()->metaObject()->className() : "?")
                           + QStringLiteral(" ") + a->objectName() + QStringLiteral(": ") + a->text() + QStringLiteral(" / ") + a->toolTip();
    }
    QVERIFY2(actions.isEmpty(), qPrintable(QStringLiteral("not retranslated: ") + actions.join(QLatin1String(" | "))));

    // The chart's own actions and labels.
    QVERIFY(hasCjk(w.chart()->fitAllAction()->text()));
    QVERIFY(hasCjk(w.chart()->boneAnglesAction()->text()));

    // The status bar and the window title are set outside retranslateUi in the editor.
    QStringList status;
    for (QLabel *l : w.statusBar()->findChildren<QLabel *>())
        if (hasEnglishWords(l->text()))
            status << l->text();
    QVERIFY2(status.isEmpty(), qPrintable(status.join(QLatin1String(" | "))));
    QVERIFY2(!hasEnglishWords(w.windowTitle()), qPrintable(w.windowTitle()));

    // Labels and buttons inside the docks.
    QStringList widgets;
    for (QWidget *child : w.findChildren<QWidget *>()) {
        QString text;
        if (auto *l = qobject_cast<QLabel *>(child))
            text = l->text();
        else if (auto *b = qobject_cast<QAbstractButton *>(child))
            text = b->text();
        else if (auto *g = qobject_cast<QGroupBox *>(child))
            text = g->title();
        if (hasEnglishWords(text))
            widgets << child->metaObject()->className() + QStringLiteral(" ") + child->objectName() + QStringLiteral(": ") + text;
    }
    QVERIFY2(widgets.isEmpty(), qPrintable(QStringLiteral("not retranslated: ") + widgets.join(QLatin1String(" | "))));

    // A reader error made now is Chinese.
    const QString error = brokenBvhError();
    QVERIFY2(hasCjk(error), qPrintable(error));
    QVERIFY(error.contains(QStringLiteral("HIERARCHY")));

    // And back.
    languageMenu->actionForLanguage(QStringLiteral("en"))->trigger();
    settle();
    QCOMPARE(tm.language(), QStringLiteral("en"));
    QCOMPARE(languageMenu->title(), QStringLiteral("&Language"));
    checkEnglish(w);
    QVERIFY(!hasCjk(w.windowTitle()));
}

void TstLanguageSwitch::qtButtonsFollow()
{
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
    if (!tm.hasQtTranslations())
        QSKIP("qtbase_zh_CN.qm is not installed (qt6-translations-l10n)");
    QMessageBox box(QMessageBox::Question, QStringLiteral("t"), QStringLiteral("t"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    QVERIFY2(hasCjk(box.button(QMessageBox::Cancel)->text()), qPrintable(box.button(QMessageBox::Cancel)->text()));
    QVERIFY2(hasCjk(box.button(QMessageBox::Save)->text()), qPrintable(box.button(QMessageBox::Save)->text()));
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    QMessageBox english(QMessageBox::Question, QStringLiteral("t"), QStringLiteral("t"), QMessageBox::Cancel);
    QVERIFY(!hasCjk(english.button(QMessageBox::Cancel)->text()));
}

void TstLanguageSwitch::menuRemembersChoice()
{
    QSettings().remove(QStringLiteral("i18n/language"));
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    LanguageMenu menu(&tm);
    menu.actionForLanguage(QStringLiteral("zh_CN"))->trigger();
    QCOMPARE(TranslationManager::savedLanguage(), QStringLiteral("zh_CN"));
    QCOMPARE(TranslationManager::startupLanguage(), QStringLiteral("zh_CN"));
    // The entries keep their native names whatever the UI language.
    settle();
    QCOMPARE(menu.actionForLanguage(QStringLiteral("en"))->text(), QStringLiteral("English"));
    QCOMPARE(menu.actionForLanguage(QStringLiteral("zh_CN"))->text(), QStringLiteral("中文 (简体)"));
    menu.actionForLanguage(QStringLiteral("en"))->trigger();
    QCOMPARE(TranslationManager::savedLanguage(), QStringLiteral("en"));
    QSettings().remove(QStringLiteral("i18n/language"));
}

void TstLanguageSwitch::historyFollowsLanguage()
{
    TranslationManager tm;
    QVERIFY(tm.setLanguage(QStringLiteral("en")));
    MainWindow w;
    QVERIFY(w.openPaths({QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh")}));
    MotionDocument *doc = w.documents()->currentDocument();
    QVERIFY(doc);
    doc->undoStack()->clear();
    int cut = 1234;
    while (!doc->cutList().canInsert(cut).isEmpty())
        ++cut;
    QVERIFY(doc->insertCut(cut).ok());
    QVERIFY(doc->setClipLabel(0, QStringLiteral("Walk")).ok());
    QVERIFY(doc->setClipExcluded(1, true).ok());
    auto *view = w.findChild<QUndoView *>(QStringLiteral("undoView"));
    QVERIFY(view);
    // Row 0 is the empty state ("<opened take>"), then one row per command, oldest first.
    auto entry = [view](int row) { return view->model()->index(row, 0).data().toString(); };
    QCOMPARE(view->model()->rowCount(), 4);
    QCOMPARE(entry(1), QStringLiteral("Insert cut at frame %1").arg(cut));
    QCOMPARE(entry(2), QStringLiteral("Label clip 1 \u201cWalk\u201d"));
    QCOMPARE(entry(3), QStringLiteral("Exclude clip 2 from export"));

    auto *languageMenu = w.findChild<LanguageMenu *>(QStringLiteral("languageMenu"));
    QVERIFY(languageMenu);
    languageMenu->actionForLanguage(QStringLiteral("zh_CN"))->trigger();
    settle();
    QCOMPARE(entry(0), QStringLiteral("<打开的运动序列>"));
    QCOMPARE(entry(1), QStringLiteral("在第 %1 帧插入分割点").arg(cut));
    QCOMPARE(entry(2), QStringLiteral("将运动片段 1 的标签设为\u201cWalk\u201d"));
    QVERIFY2(hasCjk(entry(3)) && !hasEnglishWords(entry(3)), qPrintable(entry(3)));
    // Undo and Redo name the command in the new language too.
    QVERIFY2(w.actions()->undo->text().contains(entry(3)), qPrintable(w.actions()->undo->text()));
    doc->undoStack()->undo();
    QVERIFY2(w.actions()->redo->text().contains(entry(3)), qPrintable(w.actions()->redo->text()));
    QVERIFY2(w.actions()->undo->text().contains(entry(2)), qPrintable(w.actions()->undo->text()));

    languageMenu->actionForLanguage(QStringLiteral("en"))->trigger();
    settle();
    QCOMPARE(entry(2), QStringLiteral("Label clip 1 \u201cWalk\u201d"));
    QCOMPARE(entry(3), QStringLiteral("Exclude clip 2 from export"));
    QCOMPARE(w.actions()->redo->text(), QStringLiteral("&Redo Exclude clip 2 from export"));
}

QTEST_MAIN(TstLanguageSwitch)
#include "tst_languageswitch.moc"
