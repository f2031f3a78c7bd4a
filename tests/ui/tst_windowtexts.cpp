// SPDX-License-Identifier: GPL-3.0-or-later
// What a user reads in the main window: every visible text of the window and its docks is
// translated under zh_CN (after a session's worth of dynamic texts), every dock is in
// View ▸ Panels, and the Similar Motions results have room in the default layout.
#include "document/project.h"
#include "i18n/translationmanager.h"
#include "similarity/similaritypanel.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QHash>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTest>
#include <QTreeWidget>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {

/**
 * Latin words (two letters or more) left after removing what is never translated: product and
 * format and method names, cited authors, units, key names, file names, markup, and the labels this test typed.
 */
bool hasEnglishWords(QString s)
{
    static const QRegularExpression ignore(QStringLiteral(
        "MocapCut|BVH|ASF|AMC|JSON|CSV|DTW|PPCA|PCA-SVD|MMD|Xiao|Barbi\\S*|SHA-?256|Hz|rad|fps|ms|OpenGL|Qt|Shift|Ctrl|Alt|Del|Enter|Esc|Home|End|"
        "Page ?(Up|Down)|Space|F1|F1?\\d|\\\\t.*$|\\(&\\w\\)|&\\w+;|\\S+\\.(bvh|amc|asf|mocapcut|json)|\\b[A-Za-z]:|"
        "\\bwalk\\b|\\bjump\\b|\\b\\d+(\\.\\d+)?\\s*(s|x|Hz)\\b"));
    static const QRegularExpression tags(QStringLiteral("<[^>]*>"));
    s.remove(tags);
    s.remove(ignore);
    s.remove(QGuiApplication::platformName());
    static const QRegularExpression word(QStringLiteral("[A-Za-z]{2,}"));
    return word.match(s).hasMatch();
}

void settle()
{
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    QCoreApplication::processEvents();
}

QString where(const QWidget *w)
{
    QStringList path;
    for (const QObject *o = w; o; o = o->parent())
        if (!o->objectName().isEmpty())
            path.prepend(o->objectName());
    return QString::fromLatin1(w->metaObject()->className()) + QLatin1Char(' ') + path.join(QLatin1Char('/'));
}

/** Every text a user sees on a widget (not tooltips): labels, buttons, titles, headers, cells, items. */
QStringList visibleTexts(const QWidget *w)
{
    QStringList out;
    if (auto *l = qobject_cast<const QLabel *>(w))
        out << l->text();
    if (auto *b = qobject_cast<const QAbstractButton *>(w))
        out << b->text();
    if (auto *g = qobject_cast<const QGroupBox *>(w))
        out << g->title();
    if (auto *e = qobject_cast<const QLineEdit *>(w))
        out << e->placeholderText();
    if (auto *c = qobject_cast<const QComboBox *>(w))
        for (int i = 0; i < c->count(); ++i)
            out << c->itemText(i);
    if (auto *sp = qobject_cast<const QAbstractSpinBox *>(w))
        out << sp->specialValueText();
    if (auto *sp = qobject_cast<const QSpinBox *>(w))
        out << sp->prefix() << sp->suffix();
    if (auto *sp = qobject_cast<const QDoubleSpinBox *>(w))
        out << sp->prefix() << sp->suffix();
    if (auto *t = qobject_cast<const QTabBar *>(w))
        for (int i = 0; i < t->count(); ++i)
            out << t->tabText(i);
    if (auto *d = qobject_cast<const QDockWidget *>(w))
        out << d->windowTitle();
    if (auto *v = qobject_cast<const QAbstractItemView *>(w); v && v->model()) {
        const QAbstractItemModel *m = v->model();
        const QModelIndex root = v->rootIndex();
        const int rows = std::min(m->rowCount(root), 30);
        for (int c = 0; c < m->columnCount(root); ++c) {
            out << m->headerData(c, Qt::Horizontal).toString();
            for (int r = 0; r < rows; ++r)
                out << m->index(r, c, root).data().toString();
        }
    }
    out.removeAll(QString());
    return out;
}

} // namespace

class TestWindowTexts : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_windowtexts"));
        QSettings().clear();
    }

    void everyDockIsInPanelsMenu()
    {
        MainWindow w;
        auto *view = w.menuBar()->findChild<QMenu *>(QStringLiteral("viewMenu"));
        QVERIFY(view);
        auto *panels = view->findChild<QMenu *>(QStringLiteral("panelsMenu"));
        QVERIFY2(panels, "View ▸ Panels is missing");
        QVERIFY(view->actions().contains(panels->menuAction()));
        const auto docks = w.findChildren<QDockWidget *>();
        QVERIFY(docks.size() >= 8);
        for (QDockWidget *d : docks)
            QVERIFY2(panels->actions().contains(d->toggleViewAction()), qPrintable(d->objectName()));
        auto *similar = w.findChild<QDockWidget *>(QStringLiteral("similarityDock"));
        QVERIFY(similar);
        similar->close();
        similar->toggleViewAction()->trigger();
        QVERIFY(!similar->isHidden());
    }

    /**
     * In English and in Chinese no two entries of a menu (the menu bar's titles included) share
     * an Alt letter: a shared one only selects, and the second entry is never reached by it.
     */
    void menusHaveNoSharedMnemonic()
    {
        TranslationManager tm;
        for (const QString &language : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            QVERIFY(tm.setLanguage(language));
            MainWindow w;
            QStringList clashes;
            auto mnemonic = [](const QString &text) {
                for (qsizetype i = text.indexOf(QLatin1Char('&')); i >= 0 && i + 1 < text.size(); i = text.indexOf(QLatin1Char('&'), i + 2))
                    if (text.at(i + 1) != QLatin1Char('&'))
                        return text.at(i + 1).toLower();
                return QChar();
            };
            auto checkActions = [&](const QString &where, const QList<QAction *> &actions) {
                QHash<QChar, QString> seen;
                for (const QAction *a : actions) {
                    const QChar key = a->isSeparator() ? QChar() : mnemonic(a->text());
                    if (key.isNull())
                        continue;
                    if (seen.contains(key))
                        clashes << QStringLiteral("%1 %2: \"%3\" and \"%4\"").arg(language, where, seen.value(key), a->text());
                    seen.insert(key, a->text());
                }
            };
            checkActions(QStringLiteral("menu bar"), w.menuBar()->actions());
            for (const QMenu *menu : w.menuBar()->findChildren<QMenu *>())
                checkActions(menu->title(), menu->actions());
            QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QLatin1Char('\n'))));
        }
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
    }

    /** In the default layout at 1600×1000 the results list shows several rows. */
    void similarityResultsHaveRoom()
    {
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *dock = w.findChild<QDockWidget *>(QStringLiteral("similarityDock"));
        dock->raise();
        QCoreApplication::processEvents();
        auto *results = dock->findChild<QTreeWidget *>(QStringLiteral("similarityResults"));
        QVERIFY(results && results->isVisible());
        const int row = results->fontMetrics().height() + 4;
        QVERIFY2(results->viewport()->height() >= 6 * row,
                 qPrintable(QStringLiteral("%1 px for rows of %2 px").arg(results->viewport()->height()).arg(row)));
    }

    /** A session in English, then 中文: no visible text of the window or a dock stays English. */
    void everyVisibleTextIsTranslated()
    {
        TranslationManager tm;
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        MainWindow w;
        w.documents()->setInteractive(false);
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openPaths({sampleTakePath(), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh")}));
        Project *project = w.documents()->project();
        QVERIFY(project->take(0)->clipCount() > 2);
        QVERIFY(project->take(0)->setClipLabel(0, QStringLiteral("walk")).ok());
        QVERIFY(project->take(0)->setClipLabel(1, QStringLiteral("jump")).ok());
        // Dynamic texts: a search, then label suggestions (the progress line says how many).
        auto *panel = w.findChild<SimilarityPanel *>();
        QVERIFY(panel);
        const Clip clip = project->take(0)->clip(0);
        panel->setQuery(0, clip.first, clip.last);
        panel->findSimilar();
        QVERIFY(QTest::qWaitFor([&] { return !panel->isSearching(); }, 20000));
        panel->suggestLabels();
        QVERIFY(QTest::qWaitFor([&] { return !panel->isSearching(); }, 20000));

        QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
        settle();
        QStringList english;
        auto check = [&english](const QWidget *widget) {
            for (const QString &t : visibleTexts(widget))
                if (hasEnglishWords(t))
                    english << where(widget) + QStringLiteral(": ") + t;
        };
        // Each dock in front once, so tabbed docks are walked too.
        for (QDockWidget *d : w.findChildren<QDockWidget *>()) {
            d->show();
            d->raise();
            QCoreApplication::processEvents();
            check(d);
            for (const QWidget *child : d->findChildren<QWidget *>())
                if (child->isVisibleTo(&w))
                    check(child);
        }
        for (const QWidget *child : w.findChildren<QWidget *>())
            if (child->isVisibleTo(&w) && !qobject_cast<const QDockWidget *>(child))
                check(child);
        english.removeDuplicates();
        QVERIFY2(english.isEmpty(), qPrintable(QStringLiteral("\nnot translated:\n  ") + english.join(QStringLiteral("\n  "))));
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        settle();
    }
};

QTEST_MAIN(TestWindowTexts)
#include "tst_windowtexts.moc"
