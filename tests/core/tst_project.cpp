// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/bonemap.h"
#include "document/project.h"
#include "project/projectio.h"
#include "documenttesthelpers.h"
#include "io/bvhwriter.h"
#include "io/projectformat.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
#include "io/sha256.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QtConcurrent>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {
QString projectsDir() { return dataPath(QStringLiteral("projects")); }

/** Copies a CMU take into dir and returns its path. */
QString copyTake(const QString &dir, const QString &name, const QString &as = {})
{
    const QString to = dir + QLatin1Char('/') + (as.isEmpty() ? name : as);
    QFile::remove(to);
    if (!QFile::copy(dataPath(QStringLiteral("cmu/bvh/") + name), to))
        return {};
    QFile::setPermissions(to, QFile::ReadOwner | QFile::WriteOwner);
    return to;
}
}

class TestProject : public QObject {
    Q_OBJECT
private slots:
    void brokenFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::addColumn<int>("line");
        QTest::newRow("not json") << "broken_not_json" << "not valid JSON" << 4;
        QTest::newRow("truncated") << "broken_truncated" << "not valid JSON" << 0;
        QTest::newRow("empty") << "broken_empty" << "the file is empty" << 1;
        QTest::newRow("whitespace") << "broken_whitespace" << "the file contains only whitespace" << 1;
        QTest::newRow("root array") << "broken_root_array" << "not a JSON object" << 0;
        QTest::newRow("wrong format") << "broken_wrong_format" << "\"format\" is not \"mocapcut-project\"" << 0;
        QTest::newRow("version missing") << "broken_version_missing" << "root.formatVersion: expected a whole number, found nothing" << 0;
        QTest::newRow("version string") << "broken_version_string" << "root.formatVersion: expected a whole number, found \"2\"" << 0;
        QTest::newRow("version zero") << "broken_version_zero" << "unknown format version 0" << 0;
        QTest::newRow("takes not array") << "broken_takes_not_array" << "root.takes: expected an array" << 0;
        QTest::newRow("take not object") << "broken_take_not_object" << "take 1: expected an object, found \"13_29.bvh\" (takes[0])" << 0;
        QTest::newRow("source missing") << "broken_source_missing" << "13_29: source: expected an object, found nothing (takes[0].source)" << 0;
        QTest::newRow("source no path") << "broken_source_no_path" << "13_29: source: no source path (takes[0].source)" << 0;
        QTest::newRow("frame count negative") << "broken_frame_count_negative" << "13_29.bvh: source frameCount: negative frame count -4 (takes[0].source.frameCount)" << 0;
        QTest::newRow("cuts unsorted") << "broken_cuts_unsorted" << "13_29.bvh: cut 2 frame: frame 420 is not after the previous cut at frame 1310" << 0;
        QTest::newRow("cut duplicate") << "broken_cut_duplicate" << "13_29.bvh: cut 2 frame: frame 420 is not after" << 0;
        QTest::newRow("cut out of range") << "broken_cut_out_of_range" << "13_29.bvh: cut 2 frame: frame 4593 is outside the take (cuts go from frame 1 to 4592) (takes[0].cuts[1].frame)" << 0;
        QTest::newRow("cut zero") << "broken_cut_zero" << "13_29.bvh: cut 1 frame: frame 0 is outside the take" << 0;
        QTest::newRow("cut not integer") << "broken_cut_not_integer" << "13_29.bvh: cut 1 frame: expected a whole number, found 420.5 (takes[0].cuts[0].frame)" << 0;
        QTest::newRow("cut frame string") << "broken_cut_frame_string" << "13_29.bvh: cut 1 frame: expected a whole number, found \"420\" (takes[0].cuts[0].frame)" << 0;
        QTest::newRow("cut bad state") << "broken_cut_bad_state" << "13_29.bvh: cut 1 state: expected \"confirmed\" or \"candidate\", found \"maybe\" (takes[0].cuts[0].state)" << 0;
        QTest::newRow("clips count") << "broken_clips_count" << "13_29.bvh: clips: 2 entries for 3 clip(s) (takes[0].clips)" << 0;
        QTest::newRow("clip excluded type") << "broken_clip_excluded_type" << "13_29.bvh: clip 3 excluded: expected true or false, found \"yes\" (takes[0].clips[2].excluded)" << 0;
        QTest::newRow("param out of range") << "broken_param_out_of_range" << "13_29.bvh: detection param: 1.5 is not between 0 and 1 (takes[0].detection.param)" << 0;
        QTest::newRow("cutoff zero") << "broken_cutoff_zero" << "13_29.bvh: detection cutoffHz: 0 Hz is not above 0 (takes[0].detection.cutoffHz)" << 0;
        QTest::newRow("bone map incomplete") << "broken_bonemap_incomplete" << "13_29.bvh: boneMap leftForearm: expected [\"fromJoint\", \"toJoint\"] (takes[0].boneMap.leftForearm)" << 0;
        QTest::newRow("v1 without take") << "broken_v1_no_take" << "cannot upgrade from format version 1: version 1 file without a \u201ctake\u201d object" << 0;
        QTest::newRow("newer version") << "newer_version" << "saved by a newer MocapCut (MocapCut 9.0.0, format version 99)" << 0;
        QTest::newRow("does not exist") << "no_such_file" << "does not exist" << 0;
    }
    void brokenFiles()
    {
        QFETCH(QString, file);
        QFETCH(QString, message);
        QFETCH(int, line);
        const QString path = projectsDir() + QLatin1Char('/') + file + QStringLiteral(".mocapcut");
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(path, data, error));
        QVERIFY(error.isError());
        QVERIFY2(error.message.contains(message), qPrintable(error.message));
        QCOMPARE(error.file, path);
        if (line > 0) {
            QCOMPARE(error.line, line);
            QVERIFY(error.column > 0);
            QVERIFY(error.toString().startsWith(path + QStringLiteral(":%1:").arg(line)));
        }
        // loadProject reports the same and builds nothing
        LoadedProject loaded;
        LoadError error2;
        QVERIFY(!loadProject(path, loaded, error2));
        QCOMPARE(error2.message, error.message);
    }

    /**
     * A broken take of a project of several is named by its file (and its name, when that is not
     * the file's), then the place in words, what is wrong, and the place in the file.
     */
    void anErrorNamesItsTake()
    {
        QJsonObject root = QJsonDocument::fromJson(fileBytes(projectsDir() + QStringLiteral("/broken_cut_not_integer.mocapcut"))).object();
        QJsonArray takes = root.value(QStringLiteral("takes")).toArray();
        QJsonObject good = takes.at(0).toObject();
        QJsonArray cuts = good.value(QStringLiteral("cuts")).toArray();
        QJsonObject first = cuts.at(0).toObject();
        first.insert(QStringLiteral("frame"), 420);
        cuts.replace(0, first);
        good.insert(QStringLiteral("cuts"), cuts);
        QJsonObject walk = good;
        walk.insert(QStringLiteral("name"), QStringLiteral("walk_2"));
        QJsonObject source = walk.value(QStringLiteral("source")).toObject();
        source.insert(QStringLiteral("relative"), QStringLiteral("takes/walk.bvh"));
        walk.insert(QStringLiteral("source"), source);
        QJsonObject second = cuts.at(1).toObject();
        second.insert(QStringLiteral("frame"), 1.5);
        cuts.replace(1, second);
        walk.insert(QStringLiteral("cuts"), cuts);
        root.insert(QStringLiteral("takes"), QJsonArray{good, walk});
        const QByteArray bytes = QJsonDocument(root).toJson();

        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readData(bytes, QStringLiteral("library.mocapcut"), QStringLiteral("/p"), data, error));
        QCOMPARE(error.toString(),
                 QStringLiteral("library.mocapcut: walk_2 (walk.bvh): cut 2 frame: expected a whole number, found 1.5 (takes[1].cuts[1].frame)"));
        // The same through QJsonDocument alone (the reader's fast path hands broken files to it).
        LoadError slow;
        QVERIFY(!ProjectReader::readDataWithQJsonDocument(bytes, QStringLiteral("library.mocapcut"), QStringLiteral("/p"), data, slow));
        QCOMPARE(slow.message, error.message);

        // Named as its file when the name is the file's; a proposal's cut is a proposed cut.
        walk.insert(QStringLiteral("name"), QStringLiteral("walk"));
        walk.insert(QStringLiteral("cuts"), good.value(QStringLiteral("cuts")));
        walk.insert(QStringLiteral("proposal"), QJsonObject{{"method", "changepoint"}, {"frameTime", 0.01}, {"cuts", QJsonArray{400, 20000}}, {"labels", QJsonArray()}});
        // The current format (an older one's migration sets the proposal to null) has all of its lists.
        for (QJsonObject *t : {&good, &walk})
            for (const char *list : {"rejected", "suggestions"})
                t->insert(QLatin1String(list), QJsonArray());
        root.insert(QStringLiteral("formatVersion"), ProjectFormat::kCurrentVersion);
        root.insert(QStringLiteral("takes"), QJsonArray{good, walk});
        QVERIFY(!ProjectReader::readData(QJsonDocument(root).toJson(), QStringLiteral("library.mocapcut"), QStringLiteral("/p"), data, error));
        QVERIFY2(error.message.startsWith(QStringLiteral("walk.bvh: proposed cut 2: frame 20000 is outside the take")), qPrintable(error.message));
        QVERIFY2(error.message.endsWith(QStringLiteral("(takes[1].proposal.cuts[1])")), qPrintable(error.message));
    }

    void newerVersionIsNeverOverwritten()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("newer.mocapcut"));
        QVERIFY(QFile::copy(projectsDir() + QStringLiteral("/newer_version.mocapcut"), path));
        QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
        const QByteArray before = fileBytes(path);
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(path, data, error));
        QVERIFY(error.message.contains(QStringLiteral("it has not been changed")));
        // saving another project over it is refused too
        Project project;
        project.addTake(syntheticTake(100, {50}));
        QString why;
        QVERIFY(!saveProject(project, path, &why));
        QVERIFY2(why.contains(path) && why.contains(QStringLiteral("newer MocapCut")), qPrintable(why));
        QVERIFY(project.isModified());
        QCOMPARE(fileBytes(path), before);
    }

    void v1Migrates()
    {
        LoadedProject loaded;
        LoadError error;
        QVERIFY2(loadProject(projectsDir() + QStringLiteral("/v1_single_take.mocapcut"), loaded, error), qPrintable(error.toString()));
        QCOMPARE(loaded.data.formatVersion, 1);
        QCOMPARE(loaded.data.generator, QStringLiteral("MocapCut 0.0.3"));
        QCOMPARE(loaded.data.takes.size(), size_t(1));
        const TakeData &t = loaded.data.takes[0];
        QCOMPARE(t.source.state, SourceState::Ok);
        QVERIFY(t.source.absolutePath.endsWith(QStringLiteral("tests/data/cmu/bvh/13_29.bvh")));
        QCOMPARE(t.source.sha256, sha256OfFile(dataPath(QStringLiteral("cmu/bvh/13_29.bvh"))));
        QCOMPARE(t.take.motion.frameCount(), 4593);
        QCOMPARE(t.cuts.cutFrames(), (std::vector<int>{420, 1310, 2205, 3480}));
        for (const Cut &c : t.cuts.cuts())
            QVERIFY(c.isConfirmed());
        QCOMPARE(t.cuts.clipAttributes(1).label, QStringLiteral("jumping jacks"));
        QCOMPARE(t.cuts.clipAttributes(2).label, QString());
        QCOMPARE(t.params, DetectionParams());
        QVERIFY(t.features);
        QCOMPARE(t.name, QStringLiteral("13_29"));

        Project project;
        applyLoadedProject(project, std::move(loaded));
        QVERIFY(!project.isModified());
        QCOMPARE(project.labelVocabulary(), (QStringList{"jumping jacks", "stand", "twist"}));

        // saving writes the current version, which reads back the same
        QTemporaryDir tmp;
        const QString out = tmp.filePath(QStringLiteral("migrated.mocapcut"));
        QString why;
        QVERIFY2(saveProject(project, out, &why), qPrintable(why));
        QCOMPARE(ProjectReader::peekVersion(out), ProjectFormat::kCurrentVersion);
        LoadedProject again;
        QVERIFY(loadProject(out, again, error));
        QCOMPARE(again.data.formatVersion, ProjectFormat::kCurrentVersion);
        QCOMPARE(again.data.takes[0].cuts, project.take(0)->cutList());
    }

    void saveLoadRoundTrip()
    {
        QTemporaryDir tmp;
        const QString takeA = copyTake(tmp.path(), QStringLiteral("13_29.bvh"));
        const QString takeB = copyTake(tmp.path(), QStringLiteral("14_14.bvh"));
        Project project;
        QSignalSpy modified(&project, &Project::modifiedChanged);
        for (const QString &p : {takeA, takeB}) {
            TakeData d;
            LoadError error;
            QVERIFY2(loadNewTake(p, d, error), qPrintable(error.toString()));
            project.addTake(std::move(d));
        }
        QVERIFY(project.isModified());
        MotionDocument *a = project.take(0);
        MotionDocument *b = project.take(1);
        QVERIFY(a->cutCount() > 0);
        QVERIFY(a->confirmCuts({a->cut(0).frame}).ok());
        QVERIFY(a->insertCut(7).ok());
        QVERIFY(a->setClipLabel(1, QStringLiteral("jumping jacks, \"fast\"")).ok());
        QVERIFY(a->setClipLabel(2, QStringLiteral("\u8df3")).ok());
        QVERIFY(a->setClipExcluded(0, true).ok());
        DetectionParams p = b->detectionParams();
        p.param = 0.35;
        p.cutoffHz = 0.8;
        QVERIFY(b->setDetectionParams(p, true).ok());
        BoneMapNames names;
        const BoneMapResult auto_ = detectBoneMap(b->skeleton());
        QVERIFY(auto_.ok());
        for (int i = 0; i < kFeatureBoneCount; ++i) {
            const BoneRef &r = auto_.map.bones[static_cast<size_t>(i)];
            names[static_cast<size_t>(i)] = {b->skeleton().joint(r.from).name, b->skeleton().joint(r.to).name};
        }
        b->setBoneMapOverride(names);
        project.setExtraLabels({QStringLiteral("kick")});

        const QString path = tmp.filePath(QStringLiteral("sub/../library.mocapcut"));
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        QVERIFY(!project.isModified());
        QVERIFY(a->undoStack()->isClean() && b->undoStack()->isClean());
        QCOMPARE(project.path(), tmp.filePath(QStringLiteral("library.mocapcut")));
        QCOMPARE(modified.count(), 2);  // true when the first take came, false after save

        const QJsonObject json = QJsonDocument::fromJson(fileBytes(project.path())).object();
        QCOMPARE(json.value(QStringLiteral("format")).toString(), QStringLiteral("mocapcut-project"));
        QCOMPARE(json.value(QStringLiteral("formatVersion")).toInt(), ProjectFormat::kCurrentVersion);
        QVERIFY(json.value(QStringLiteral("generator")).toString().startsWith(QStringLiteral("MocapCut ")));
        const QJsonObject src = json.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("source")).toObject();
        QCOMPARE(src.value(QStringLiteral("relative")).toString(), QStringLiteral("13_29.bvh"));
        QCOMPARE(src.value(QStringLiteral("absolute")).toString(), takeA);
        QCOMPARE(src.value(QStringLiteral("sha256")).toString().size(), 64);
        QCOMPARE(src.value(QStringLiteral("frameCount")).toInt(), 4593);

        LoadedProject loaded;
        LoadError error;
        QVERIFY2(loadProject(project.path(), loaded, error), qPrintable(error.toString()));
        QVERIFY(loaded.warnings.isEmpty());
        QCOMPARE(loaded.data.extraLabels, QStringList{QStringLiteral("kick")});
        QCOMPARE(loaded.data.takes.size(), size_t(2));
        for (int i = 0; i < 2; ++i) {
            const TakeData &orig = project.take(i)->data();
            const TakeData &back = loaded.data.takes[static_cast<size_t>(i)];
            QCOMPARE(back.name, orig.name);
            QCOMPARE(back.cuts, orig.cuts);  // frames, states, evidence, labels, flags
            QCOMPARE(back.params, orig.params);
            QCOMPARE(back.boneMapOverride, orig.boneMapOverride);
            QCOMPARE(back.source.sha256, orig.source.sha256);
            QCOMPARE(back.source.state, SourceState::Ok);
            QCOMPARE(back.take.motion, orig.take.motion);
        }
        Project reopened;
        applyLoadedProject(reopened, std::move(loaded));
        QVERIFY(!reopened.isModified());
        QCOMPARE(reopened.labelVocabulary(), project.labelVocabulary());
        QVERIFY(reopened.labelVocabulary().contains(QStringLiteral("kick")));
    }

    void failedSaveKeepsModified()
    {
        Project project;
        project.addTake(syntheticTake(100, {50}));
        const QByteArray sha = project.take(0)->source().sha256;
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("no/such/dir/p.mocapcut"));
        QString why;
        QVERIFY(!saveProject(project, path, &why));
        QVERIFY2(why.contains(path), qPrintable(why));
        QVERIFY(project.isModified());
        QVERIFY(project.path().isEmpty());
        QVERIFY(!project.take(0)->undoStack()->isClean() || project.take(0)->isModified() || project.isModified());
        Q_UNUSED(sha);
        // a read-only folder
        QVERIFY(QFile::setPermissions(tmp.path(), QFile::ReadOwner | QFile::ExeOwner));
        const bool root = QFileInfo(tmp.path()).isWritable();
        if (!root) {
            QVERIFY(!saveProject(project, tmp.filePath(QStringLiteral("p.mocapcut")), &why));
            QVERIFY(why.contains(tmp.filePath(QStringLiteral("p.mocapcut"))));
            QVERIFY(project.isModified());
        }
        QFile::setPermissions(tmp.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    }

    void missingSourceOpensAndRelocates()
    {
        QTemporaryDir tmp;
        const QString take = copyTake(tmp.path(), QStringLiteral("13_29.bvh"), QStringLiteral("walk.bvh"));
        Project project;
        TakeData d;
        LoadError error;
        QVERIFY(loadNewTake(take, d, error));
        project.addTake(std::move(d));
        QVERIFY(project.take(0)->setClipLabel(0, QStringLiteral("start")).ok());
        const CutList cuts = project.take(0)->cutList();
        const QString path = tmp.filePath(QStringLiteral("p.mocapcut"));
        QString why;
        QVERIFY(saveProject(project, path, &why));
        const QString moved = tmp.filePath(QStringLiteral("elsewhere.bvh"));
        QVERIFY(QFile::rename(take, moved));

        LoadedProject loaded;
        QVERIFY2(loadProject(path, loaded, error), qPrintable(error.toString()));
        QCOMPARE(loaded.warnings.size(), 1);
        QVERIFY2(loaded.warnings[0].contains(QStringLiteral("walk.bvh was not found")), qPrintable(loaded.warnings[0]));
        Project reopened;
        applyLoadedProject(reopened, std::move(loaded));
        MotionDocument *doc = reopened.take(0);
        QCOMPARE(doc->sourceState(), SourceState::Missing);
        QCOMPARE(doc->cutList(), cuts);
        QCOMPARE(doc->frameCount(), 4593);
        QVERIFY(!doc->features());
        // Without motion, features or a cache, the frame time of the recorded proposal: the
        // clips keep their durations in seconds.
        QVERIFY(std::abs(doc->frameTime() - 1.0 / 120) < 1e-6);
        QVERIFY(doc->applyDetection().reason.size() > 0);  // no features: refused, not crashed
        QVERIFY(doc->insertCut(5).ok());                    // editing cuts still works

        QSignalSpy reset(doc, &MotionDocument::reset);
        QVERIFY(!doc->relocate(tmp.filePath(QStringLiteral("nope.bvh")), &why));
        QVERIFY(why.contains(QStringLiteral("nope.bvh")));
        QCOMPARE(doc->sourceState(), SourceState::Missing);
        QVERIFY2(doc->relocate(moved, &why), qPrintable(why));
        QCOMPARE(reset.count(), 1);
        QCOMPARE(doc->sourceState(), SourceState::Ok);  // same contents: not "changed"
        QCOMPARE(doc->cutList().cutCount(), cuts.cutCount() + 1);
        QVERIFY(doc->features());
        QCOMPARE(doc->source().absolutePath, moved);
        QVERIFY(reopened.isModified());
    }

    void changedSourceIsReported()
    {
        QTemporaryDir tmp;
        const QString take = copyTake(tmp.path(), QStringLiteral("13_29.bvh"));
        Project project;
        TakeData d;
        LoadError error;
        QVERIFY(loadNewTake(take, d, error, false));
        project.addTake(std::move(d));
        MotionDocument *doc = project.take(0);
        for (int f : {1000, 2000, 3000, 4000})
            QVERIFY(doc->insertCut(f).ok());
        QVERIFY(doc->setClipLabel(4, QStringLiteral("last")).ok());
        const QString path = tmp.filePath(QStringLiteral("p.mocapcut"));
        QString why;
        QVERIFY(saveProject(project, path, &why));

        // same length, different contents
        Motion m = doc->motion();
        m.row(10)[3] += 1.0f;
        QVERIFY(BvhWriter::writeFile(take, doc->skeleton(), m, &why));
        LoadedProject loaded;
        QVERIFY(loadProject(path, loaded, error));
        QCOMPARE(loaded.data.takes[0].source.state, SourceState::Changed);
        QVERIFY2(loaded.data.takes[0].source.stateMessage.contains(QStringLiteral("SHA-256")), qPrintable(loaded.data.takes[0].source.stateMessage));
        QCOMPARE(loaded.data.takes[0].cuts, doc->cutList());
        QCOMPARE(loaded.warnings.size(), 1);

        // shorter: cuts past the end are dropped and said so
        QVERIFY(BvhWriter::writeFile(take, doc->skeleton(), doc->motion(), 0, 2499, &why));
        QVERIFY(loadProject(path, loaded, error));
        const TakeData &t = loaded.data.takes[0];
        QCOMPARE(t.source.state, SourceState::Changed);
        QVERIFY2(t.source.stateMessage.contains(QStringLiteral("2500 frames instead of 4593")), qPrintable(t.source.stateMessage));
        QVERIFY(t.source.stateMessage.contains(QStringLiteral("2 cut(s) beyond its last frame were dropped")));
        QCOMPARE(t.cuts.cutFrames(), (std::vector<int>{1000, 2000}));
        QCOMPARE(t.cuts.frameCount(), 2500);
        QVERIFY(t.cuts.isValid());
        Project reopened;
        applyLoadedProject(reopened, std::move(loaded));
        QCOMPARE(reopened.take(0)->sourceState(), SourceState::Changed);
    }

    void relativePathWinsWhenProjectMoves()
    {
        QTemporaryDir tmp;
        QDir(tmp.path()).mkpath(QStringLiteral("a/takes"));
        const QString take = copyTake(tmp.filePath(QStringLiteral("a/takes")), QStringLiteral("13_29.bvh"));
        Project project;
        TakeData d;
        LoadError error;
        QVERIFY(loadNewTake(take, d, error));
        project.addTake(std::move(d));
        QString why;
        QVERIFY(saveProject(project, tmp.filePath(QStringLiteral("a/p.mocapcut")), &why));
        QVERIFY(QDir(tmp.path()).rename(QStringLiteral("a"), QStringLiteral("b")));
        LoadedProject loaded;
        QVERIFY(loadProject(tmp.filePath(QStringLiteral("b/p.mocapcut")), loaded, error));
        QCOMPARE(loaded.data.takes[0].source.state, SourceState::Ok);
        QCOMPARE(loaded.data.takes[0].source.absolutePath, tmp.filePath(QStringLiteral("b/takes/13_29.bvh")));
    }

    void loadsOnWorkerThreadWithProgressAndCancel()
    {
        const QString path = projectsDir() + QStringLiteral("/v1_single_take.mocapcut");
        QList<qint64> seen;
        auto future = QtConcurrent::run([&]() {
            LoadedProject out;
            LoadError error;
            const bool ok = loadProject(path, out, error, [&](qint64 done, qint64 total) {
                seen << done;
                return done <= total;
            });
            return std::make_pair(ok, std::move(out));
        });
        auto result = future.result();
        QVERIFY(result.first);
        QVERIFY(!seen.isEmpty());
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        Project project;  // created on this thread; the value crosses, no QObject does
        applyLoadedProject(project, std::move(result.second));
        QCOMPARE(project.takeCount(), 1);
        QCOMPARE(project.take(0)->thread(), QThread::currentThread());

        LoadedProject out;
        LoadError error;
        QVERIFY(!loadProject(path, out, error, [](qint64, qint64) { return false; }));
        QVERIFY(error.cancelled);
    }
};

QTEST_GUILESS_MAIN(TestProject)
#include "tst_project.moc"
