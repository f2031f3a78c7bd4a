// SPDX-License-Identifier: GPL-3.0-or-later
// The "Similar Motions" panel on real takes: the list fills while the search runs, clicking a
// match asks to open that take at that range, Cancel stops, "Label all matches" and
// "Suggest labels" / "Accept checked" push one undo macro per take; the library of takes
// opened from the feature cache is built by the job, with its progress in the status bar.
#include "cachedprojecthelpers.h"

#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "document/project.h"
#include "library/projectlibrary.h"
#include "io/takereader.h"
#include "similarity/similaritypanel.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QPushButton>
#include <QSemaphore>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QTreeWidget>
#include <QtTest>
#include "timelimits.h"

using namespace mocapcut;

namespace {

std::shared_ptr<const FeatureSignal> features(const char *name)
{
    Take take;
    LoadError error;
    auto fs = std::make_shared<FeatureSignal>();
    const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/%1.bvh").arg(QLatin1String(name));
    if (!readTake(path, take, error) || !computeFeatures(take, detectBoneMap(take.skeleton).map, *fs))
        return nullptr;
    return fs;
}

/** A take cut at the ground-truth cuts; labels given or empty. */
TakeData takeData(const char *name, const std::shared_ptr<const FeatureSignal> &fs, const std::vector<int> &cuts,
                  const QStringList &labels)
{
    TakeData d;
    d.name = QLatin1String(name);
    d.features = fs;
    std::vector<Cut> c;
    for (int f : cuts)
        c.push_back(Cut{f, CutState::Confirmed, {}});
    std::vector<ClipAttributes> attrs;
    for (int i = 0; i <= int(cuts.size()); ++i)
        attrs.push_back({labels.value(i), false, {}});
    d.cuts = CutList::fromCuts(fs->frameCount, c, attrs);
    return d;
}

bool waitIdle(SimilarityPanel &panel)
{
    return QTest::qWaitFor([&] { return !panel.isSearching(); }, 20000);
}

} // namespace

class TestSimilarityPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void searchFillsListAndOpensMatch();
    void cancelStops();
    void labelAllMatches();
    void suggestAndAccept();
    void resultsGoStaleWhenQueryChanges();
    void framesColumnIsNotCut();
    void lazyTakesLibraryIsBuiltByTheJob();

private:
    std::shared_ptr<const FeatureSignal> m1329, m1330, m1414;
};

void TestSimilarityPanel::initTestCase()
{
    m1329 = features("13_29");
    m1330 = features("13_30");
    m1414 = features("14_14");
    QVERIFY(m1329 && m1330 && m1414);
}

void TestSimilarityPanel::searchFillsListAndOpensMatch()
{
    Project project;
    project.addTake(takeData("13_29", m1329, {469, 1213, 1921, 2701, 3805}, {}));
    project.addTake(takeData("14_14", m1414, {457, 1045, 1609, 2281, 3577}, {}));
    SimilarityPanel panel;
    panel.setProject(&project);
    auto *find = panel.findChild<QPushButton *>(QStringLiteral("findSimilar"));
    auto *results = panel.findChild<QTreeWidget *>(QStringLiteral("similarityResults"));
    QVERIFY(find && results);
    QVERIFY(!find->isEnabled());  // nothing selected yet
    panel.setQuery(0, 468, 1);  // a range dragged right to left on the chart
    QVERIFY(find->isEnabled());
    // The query label names the take, the range and its length (468 frames at 120 fps).
    auto *query = panel.findChild<QLabel *>(QStringLiteral("similarityQuery"));
    QVERIFY(query);
    QVERIFY2(query->text().contains(QStringLiteral("13_29")) && query->text().contains(QStringLiteral("1–468"))
                 && query->text().contains(QLocale().toString(3.9, 'f', 1)),
             qPrintable(query->text()));
    QSignalSpy busy(&panel, &SimilarityPanel::busyChanged);
    QTest::mouseClick(find, Qt::LeftButton);
    QVERIFY(waitIdle(panel));
    QCOMPARE(busy.count(), 2);
    QVERIFY(!panel.matches().empty());
    QCOMPARE(results->topLevelItemCount(), int(panel.matches().size()));
    // The best match is 14_14's jumping jacks (ground truth frames 1-456).
    const SimilarityMatch best = panel.matches().front();
    QCOMPARE(best.take, 1);
    QVERIFY(best.first < 456 && best.last > 1);
    QCOMPARE(results->topLevelItem(0)->text(1), QStringLiteral("14_14"));
    panel.resize(600, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy open(&panel, &SimilarityPanel::matchActivated);
    const QRect r = results->visualItemRect(results->topLevelItem(0));
    QTest::mouseClick(results->viewport(), Qt::LeftButton, {}, r.center());
    QVERIFY(open.count() >= 1);  // a click, and on some styles activation too
    QCOMPARE(open.first().at(0).toInt(), best.take);
    QCOMPARE(open.first().at(1).toInt(), best.first);
    QCOMPARE(open.first().at(2).toInt(), best.last);
}

void TestSimilarityPanel::cancelStops()
{
    Project project;
    for (int i = 0; i < 60; ++i)  // the subsequence search is fast: enough takes that it is still running when Cancel is clicked
        project.addTake(takeData("14_14", m1414, {}, {}));
    SimilarityPanel panel;
    panel.setProject(&project);
    panel.setQuery(0, 1, 2000);  // a long query: slow enough to cancel
    auto *cancel = panel.findChild<QPushButton *>(QStringLiteral("cancelSearch"));
    QVERIFY(!cancel->isEnabled());
    panel.findSimilar();
    QVERIFY(panel.isSearching());
    QVERIFY(cancel->isEnabled());
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(waitIdle(panel));
    QVERIFY2(t.elapsed() < mocapcut::testing::timeLimitMs(2000), qPrintable(QString::number(t.elapsed())));
    QVERIFY(!cancel->isEnabled());
}

void TestSimilarityPanel::labelAllMatches()
{
    Project project;
    project.addTake(takeData("13_30", m1330, {217, 805, 1417, 1933}, {}));
    project.addTake(takeData("13_29", m1329, {469, 1213, 1921, 2701, 3805}, {}));
    project.addTake(takeData("14_14", m1414, {457, 1045, 1609, 2281, 3577}, {}));
    SimilarityPanel panel;
    panel.setProject(&project);
    panel.setQuery(0, 1, 216);
    auto *spin = panel.findChild<QSpinBox *>();
    QVERIFY(spin);
    spin->setValue(4);
    panel.findSimilar();
    QVERIFY(waitIdle(panel));
    auto *label = panel.findChild<QLineEdit *>(QStringLiteral("matchLabel"));
    auto *apply = panel.findChild<QPushButton *>(QStringLiteral("labelAllMatches"));
    QVERIFY(!apply->isEnabled());  // no label typed
    QTest::keyClicks(label, QStringLiteral("jumping jack"));
    QVERIFY(apply->isEnabled());
    QTest::mouseClick(apply, Qt::LeftButton);
    QCOMPARE(project.take(1)->clip(0).label, QStringLiteral("jumping jack"));
    QCOMPARE(project.take(2)->clip(0).label, QStringLiteral("jumping jack"));
    QCOMPARE(project.take(1)->undoStack()->count(), 1);
    QCOMPARE(project.take(2)->undoStack()->count(), 1);
    QCOMPARE(project.take(0)->undoStack()->count(), 0);  // the query's own clip is not a match
}

void TestSimilarityPanel::suggestAndAccept()
{
    Project project;
    project.addTake(takeData("13_29", m1329, {469, 1213, 1921, 2701, 3805},
                             {QStringLiteral("JumpJack"), QStringLiteral("Twist"), QStringLiteral("ArmCircle"),
                              QStringLiteral("ToeTouchOneHand"), QStringLiteral("KneeRaise"), QStringLiteral("Squat")}));
    project.addTake(takeData("13_30", m1330, {217, 805, 1417, 1933}, {}));
    SimilarityPanel panel;
    panel.setProject(&project);
    QTest::mouseClick(panel.findChild<QPushButton *>(QStringLiteral("suggestLabels")), Qt::LeftButton);
    QVERIFY(waitIdle(panel));
    QVERIFY(!panel.suggestions().empty());
    auto *results = panel.findChild<QTreeWidget *>(QStringLiteral("similarityResults"));
    QCOMPARE(results->topLevelItemCount(), int(panel.suggestions().size()));
    // Uncheck the last suggestion: only the checked ones are applied.
    results->topLevelItem(results->topLevelItemCount() - 1)->setCheckState(0, Qt::Unchecked);
    const auto suggestions = panel.suggestions();
    QTest::mouseClick(panel.findChild<QPushButton *>(QStringLiteral("acceptSuggestions")), Qt::LeftButton);
    for (size_t i = 0; i < suggestions.size(); ++i) {
        const LabelSuggestion &s = suggestions[i];
        QCOMPARE(project.take(s.take)->clip(s.clip).label, i + 1 == suggestions.size() ? QString() : s.label);
    }
    QCOMPARE(project.take(1)->undoStack()->count(), suggestions.size() > 1 ? 1 : 0);
}

void TestSimilarityPanel::resultsGoStaleWhenQueryChanges()
{
    Project project;
    project.addTake(takeData("13_29", m1329, {469, 1213, 1921, 2701, 3805}, {}));
    project.addTake(takeData("14_14", m1414, {457, 1045, 1609, 2281, 3577}, {}));
    SimilarityPanel panel;
    panel.setProject(&project);
    panel.setQuery(0, 1, 468);
    panel.findSimilar();
    QVERIFY(waitIdle(panel));
    QVERIFY(!panel.matches().empty());
    QVERIFY(!panel.resultsStale());
    auto *progress = panel.findChild<QLabel *>(QStringLiteral("similarityProgress"));
    QVERIFY(progress);
    QVERIFY(!progress->text().contains(QStringLiteral("1–468")));
    panel.setQuery(0, 469, 1212);  // another clip selected
    QVERIFY(panel.resultsStale());
    QVERIFY2(progress->text().contains(QStringLiteral("13_29")) && progress->text().contains(QStringLiteral("1–468")),
             qPrintable(progress->text()));
    auto *results = panel.findChild<QTreeWidget *>(QStringLiteral("similarityResults"));
    QCOMPARE(results->topLevelItem(0)->foreground(0).color(), panel.palette().color(QPalette::Disabled, QPalette::Text));
    panel.setQuery(0, 1, 468);  // back to the query the list answers
    QVERIFY(!panel.resultsStale());
    panel.setQuery(1, 1, 456);
    QVERIFY(panel.resultsStale());
    panel.findSimilar();
    QVERIFY(waitIdle(panel));
    QVERIFY(!panel.resultsStale());
    QVERIFY(!progress->text().contains(QStringLiteral("1–468")));
}

void TestSimilarityPanel::framesColumnIsNotCut()
{
    Project project;
    project.addTake(takeData("13_29", m1329, {}, {}));
    project.addTake(takeData("14_14", m1414, {}, {}));
    SimilarityPanel panel;
    panel.setProject(&project);
    panel.resize(380, 420);  // the width of the clips column in the default layout
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.setQuery(0, 1, 120);  // one jumping jack: its matches hold several cycles
    panel.findSimilar();
    QVERIFY(waitIdle(panel));
    auto *results = panel.findChild<QTreeWidget *>(QStringLiteral("similarityResults"));
    QVERIFY(results->topLevelItemCount() > 0);
    QCoreApplication::processEvents();
    for (int c = 0; c < 3; ++c) {
        int widest = 0;
        for (int r = 0; r < results->topLevelItemCount(); ++r)
            widest = std::max(widest, results->fontMetrics().horizontalAdvance(results->topLevelItem(r)->text(c)));
        QVERIFY2(results->columnWidth(c) >= widest, qPrintable(QStringLiteral("column %1: %2 < %3").arg(c).arg(results->columnWidth(c)).arg(widest)));
    }
    QVERIFY(results->height() >= results->fontMetrics().height() * 6);
}

void TestSimilarityPanel::lazyTakesLibraryIsBuiltByTheJob()
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    QStringList sources;
    testing::TakeProjectSetup setup;
    setup.buildCache = true;
    const QString path = testing::makeTakeProject(dir, {"13_29", "14_14", "13_30"}, sources, setup);
    CachedProject cache;
    LoadError e;
    QVERIFY(openCachedProject(path, {}, cache, e));
    Project project;
    applyLoadedProject(project, cache.loaded);
    for (const MotionDocument *d : project.takes())
        QVERIFY(!d->features()); // as the editor opens a library: the sequences are in the cache only
    SimilarityPanel panel;
    panel.setProject(&project);
    QSignalSpy messages(&panel, &SimilarityPanel::message);
    QSignalSpy progress(&panel, &SimilarityPanel::cacheReadProgress);
    panel.setQuery(0, 1, 468);
    panel.findSimilar();
    // Back at once: reading the cache is the job's, not the GUI thread's.
    QVERIFY(panel.isSearching());
    QVERIFY(!panel.library());
    QVERIFY(waitIdle(panel));
    QVERIFY(panel.library());
    QCOMPARE(panel.library()->takeCount(), 3);
    // The panel reported reading every take's cache ("3 of 3"); the status bar is left to other
    // messages (a long build would otherwise keep them off it).
    bool allRead = false;
    for (const QList<QVariant> &p : std::as_const(progress))
        allRead = allRead || (p.at(0).toInt() == 3 && p.at(1).toInt() == 3);
    QVERIFY2(allRead, "the panel heard of the library's progress");
    for (const QList<QVariant> &m : std::as_const(messages))
        QVERIFY2(!m.at(0).toString().contains(QStringLiteral("Reading the feature cache")), qPrintable(m.at(0).toString()));
    // The matches of the library built in one go on this thread.
    SearchOptions options;
    options.topK = panel.findChild<QSpinBox *>()->value();
    const auto expected = SimilaritySearch(similarityLibraryOf(project)).run({0, 1, 468}, options);
    QVERIFY(!expected.empty());
    QCOMPARE(panel.matches().size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) {
        QCOMPARE(panel.matches()[i].take, expected[i].take);
        QCOMPARE(panel.matches()[i].first, expected[i].first);
        QCOMPARE(panel.matches()[i].distance, expected[i].distance);
    }
    // Cancelled before the job could start (the pool's threads held until then): nothing
    // listed, and the panel says so.
    QThreadPool *pool = QThreadPool::globalInstance();
    QSemaphore held;
    const int threads = pool->maxThreadCount();
    for (int i = 0; i < threads; ++i)
        pool->start([&held] { held.acquire(); });
    panel.setQuery(1, 1, 456);
    panel.findSimilar();
    panel.cancel();
    held.release(threads);
    QVERIFY(waitIdle(panel));
    QVERIFY(panel.matches().empty());
    QVERIFY(panel.findChild<QLabel *>(QStringLiteral("similarityProgress"))->text().contains(QStringLiteral("cancelled")));
}

QTEST_MAIN(TestSimilarityPanel)
#include "tst_similaritypanel.moc"
