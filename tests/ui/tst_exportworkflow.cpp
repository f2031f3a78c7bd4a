// SPDX-License-Identifier: GPL-3.0-or-later
// Exporting from the editor: all takes of a project, asking before replacing files, a new folder typed by name,
// the export dialog's seam blend of loops.
#include "document/project.h"
#include "project/projectio.h"
#include "io/clipexporter.h"
#include "library/takesummary.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/exportfolderdialog.h"
#include "window/exportformatdialog.h"
#include "window/preferences.h"
#include "io/takereader.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"

#include <QCheckBox>
#include <QDir>
#include <QFileInfo>
#include <QLineEdit>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include <algorithm>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {

/** The sample take opened in w (no questions asked) with every cut removed, so the test's cuts are the only ones; null when it did not open. */
MotionDocument *openSampleWithoutCuts(MainWindow &w)
{
    w.documents()->setInteractive(false);
    if (!w.openPaths({sampleTakePath()}))
        return nullptr;
    MotionDocument *doc = w.documents()->currentDocument();
    if (doc)
        doc->removeCutsInRange(1, doc->frameCount() - 1);
    return doc;
}

} // namespace

class TestExportWorkflow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_exportworkflow"));
        QSettings().clear();
    }

    /** "Export All Takes…" is in the File menu and in the toolbar's export menu, enabled once a take is open. */
    void exportAllTakesIsOffered()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QAction *all = w.actions()->exportAllTakes;
        QVERIFY(all);
        QVERIFY(!all->isEnabled());
        auto *fileMenu = w.menuBar()->findChild<QMenu *>(QStringLiteral("fileMenu"));
        QVERIFY(fileMenu);
        QVERIFY(fileMenu->actions().contains(all));
        auto *button = w.findChild<QToolButton *>(QStringLiteral("exportToolButton"));
        QVERIFY(button);
        QCOMPARE(button->defaultAction(), w.actions()->exportClips);
        QVERIFY(button->menu());
        QVERIFY(button->menu()->actions().contains(all));
        QVERIFY(button->menu()->actions().contains(w.actions()->exportSelectedClip));
        QVERIFY(w.openPaths({sampleTakePath()}));
        QVERIFY(all->isEnabled());
    }

    /**
     * Export Selected Clip writes the clip under its number in the take (file name and manifest), so
     * clips 8 and 9 exported one after the other into one folder are two files, nothing to replace.
     */
    void selectedClipKeepsItsNumber()
    {
        MainWindow w;
        MotionDocument *doc = openSampleWithoutCuts(w);
        QVERIFY(doc);
        for (int f = 300; f < 3000; f += 300)
            QVERIFY(doc->insertCut(f).ok());
        QVERIFY(doc->setClipLabel(6, QStringLiteral("wave hand")).ok());
        QStringList asked;
        w.documents()->setOverwriteQuestion([&](const QString &, const QStringList &files) {
            asked += files;
            return false;
        });
        QTemporaryDir dir;
        QVERIFY(w.documents()->exportClip(6, dir.path()));
        QVERIFY(w.documents()->exportClip(7, dir.path()));
        QVERIFY(w.documents()->exportClip(8, dir.path()));
        QVERIFY(asked.isEmpty());
        QList<ExportedClip> manifest;
        QVERIFY(ClipExporter::readManifest(dir.path(), manifest));
        QCOMPARE(manifest.size(), 3);
        std::sort(manifest.begin(), manifest.end(), [](const ExportedClip &a, const ExportedClip &b) { return a.clipIndex < b.clipIndex; });
        QCOMPARE(manifest[0].clipIndex, 7);
        QCOMPARE(QFileInfo(manifest[0].file).completeBaseName(), QStringLiteral("13_29_07_wave_hand"));
        QCOMPARE(manifest[1].clipIndex, 8);
        QCOMPARE(QFileInfo(manifest[1].file).completeBaseName(), QStringLiteral("13_29_08"));
        QCOMPARE(manifest[2].clipIndex, 9);
        QCOMPARE(QFileInfo(manifest[2].file).completeBaseName(), QStringLiteral("13_29_09"));
        for (const ExportedClip &c : manifest)
            QVERIFY(QFileInfo::exists(dir.filePath(c.file)));
    }

    /** Every take into one folder; a second export asks before replacing anything. */
    void exportAllAsksBeforeReplacing()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath(), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh")}));
        Project *project = w.documents()->project();
        QCOMPARE(project->takeCount(), 2);
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("all"));
        QStringList asked;
        bool answer = false;
        w.documents()->setOverwriteQuestion([&](const QString &, const QStringList &files) {
            asked = files;
            return answer;
        });
        QVERIFY(w.documents()->exportProject(out));
        QVERIFY(asked.isEmpty());
        int expected = 0;
        for (const MotionDocument *d : project->takes())
            expected += d->clipCount();
        const QStringList written = QDir(out).entryList({QStringLiteral("*.bvh")});
        QCOMPARE(written.size(), expected);
        QVERIFY(written.first().startsWith(QStringLiteral("13_29")));
        QVERIFY(written.last().startsWith(QStringLiteral("14_14")));

        const QString first = QDir(out).filePath(written.first());
        QFile::resize(first, 3);
        QVERIFY(!w.documents()->exportProject(out));  // the user says no
        QCOMPARE(asked.size(), expected);
        QCOMPARE(QFileInfo(first).size(), 3);
        answer = true;
        asked.clear();
        QVERIFY(w.documents()->exportProject(out));
        QCOMPARE(asked.size(), expected);
        QVERIFY(QFileInfo(first).size() > 3);
        QList<ExportedClip> manifest;
        QVERIFY(ClipExporter::readManifest(out, manifest));
        QCOMPARE(manifest.size(), expected);

        // Without a question to ask (no interaction), nothing is replaced.
        w.documents()->setOverwriteQuestion({});
        QFile::resize(first, 3);
        QVERIFY(!w.documents()->exportClips(out));
        QCOMPARE(QFileInfo(first).size(), 3);
    }

    /**
     * Export All Takes says what it exports, and with curated and other takes offers only the
     * curated ones; ticked, the others' clips stay out.
     */
    void exportAllSaysWhatAndCanTakeOnlyTheCurated()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath(), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh")}));
        Project *project = w.documents()->project();
        MotionDocument *curated = project->take(0);
        QVERIFY(curated->setClipLabel(0, QStringLiteral("JumpJack")).ok());
        QVERIFY(curated->setClipLabel(1, QStringLiteral("Twist")).ok());
        QList<int> frames;
        for (const Cut &c : curated->cutList().cuts())
            frames << c.frame;
        QVERIFY(curated->confirmCuts(frames).ok());
        QCOMPARE(curationStateOf(curated->data()), CurationState::Curated);

        // The dialog as the menu opens it: the sentence and the choice, then Cancel.
        bool seen = false;
        QTimer::singleShot(200, this, [&] {
            auto *dialog = qobject_cast<ExportFormatDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            const auto *subject = dialog->findChild<QLabel *>(QStringLiteral("exportSubject"));
            const auto *only = dialog->findChild<QCheckBox *>(QStringLiteral("exportCuratedOnly"));
            QVERIFY(subject && only);
            QVERIFY2(subject->text().contains(QStringLiteral("2 take")) && subject->text().contains(QStringLiteral("not curated yet")),
                     qPrintable(subject->text()));
            QVERIFY(only->isVisible() && !only->isChecked());
            QVERIFY2(only->text().contains(QStringLiteral("1 curated take")), qPrintable(only->text()));
            seen = true;
            dialog->reject();
        });
        QVERIFY(!w.documents()->exportProjectDialog());
        QVERIFY(seen);

        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("curated"));
        QVERIFY(w.documents()->exportProject(out, true));
        QFile manifest(QDir(out).filePath(QStringLiteral("manifest.json")));
        QVERIFY(manifest.open(QIODevice::ReadOnly));
        const QJsonArray clips = QJsonDocument::fromJson(manifest.readAll()).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.size(), curated->clipCount());
        for (const QJsonValue &c : clips)
            QCOMPARE(c.toObject().value(QStringLiteral("take")).toString(), curated->name());
    }

    /**
     * Export All Takes with one take's file missing: the others are written, and one message
     * names the take left out (the status bar counts the takes exported).
     */
    void exportAllLeavesOutATakeWhoseSourceIsMissing()
    {
        QTemporaryDir dir;
        const QString walk = dir.filePath(QStringLiteral("walk.bvh"));
        QVERIFY(QFile::copy(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh"), walk));
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        {
            Project project;
            for (const QString &file : {sampleTakePath(), walk}) {
                TakeData data;
                LoadError error;
                QVERIFY2(loadNewTake(file, data, error, true), qPrintable(error.toString()));
                project.addTake(std::move(data));
            }
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        }
        QVERIFY(QFile::remove(walk));
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({path}));
        QSignalSpy errors(w.documents(), &DocumentController::errorOccurred);
        const QString out = dir.filePath(QStringLiteral("all"));
        QVERIFY(w.documents()->exportProject(out));
        const QStringList written = QDir(out).entryList({QStringLiteral("*.bvh")});
        QCOMPARE(written.size(), w.documents()->project()->take(0)->clipCount());
        for (const QString &f : written)
            QVERIFY2(f.startsWith(QStringLiteral("13_29")), qPrintable(f));
        QCOMPARE(errors.count(), 1);
        const QString message = errors.first().at(0).toString();
        QVERIFY2(message.contains(QStringLiteral("walk (")) && message.contains(QStringLiteral("missing")), qPrintable(message));
    }

    /**
     * The export dialog's seam blend: off by default (12 frames when turned on), remembered, and
     * given to the same export as `export --seam-blend N`: the loop's last frames differ from a
     * raw export, the rest does not, and the manifest names the blend.
     */
    void seamBlendOptionReachesTheFiles()
    {
        {
            ExportFormatDialog dialog(true);
            auto *blend = dialog.findChild<QCheckBox *>(QStringLiteral("exportSeamBlend"));
            auto *frames = dialog.findChild<QSpinBox *>(QStringLiteral("exportSeamBlendFrames"));
            QVERIFY(blend && frames);
            QVERIFY(!blend->isChecked());
            QCOMPARE(frames->value(), 12);
            QVERIFY(!frames->isEnabled());
            QVERIFY(frames->suffix().contains(QStringLiteral("frame")));
            dialog.accept();
        }
        QCOMPARE(Preferences::instance().exportOptions().seamBlendFrames, 0);

        MainWindow w;
        MotionDocument *doc = openSampleWithoutCuts(w);
        QVERIFY(doc);
        QVERIFY(doc->insertCut(469).ok());
        QVERIFY(doc->setClipLoop(0, {272, 404, 1}).ok());  // the jumping jacks' loop
        QTemporaryDir dir;
        const QString raw = dir.filePath(QStringLiteral("raw")), blended = dir.filePath(QStringLiteral("blended"));
        QVERIFY(w.documents()->exportClips(raw));

        {
            ExportFormatDialog dialog(true);
            auto *blend = dialog.findChild<QCheckBox *>(QStringLiteral("exportSeamBlend"));
            auto *frames = dialog.findChild<QSpinBox *>(QStringLiteral("exportSeamBlendFrames"));
            blend->setChecked(true);
            QVERIFY(frames->isEnabled());
            dialog.accept();
        }
        QCOMPARE(Preferences::instance().exportOptions().seamBlendFrames, 12);
        {
            ExportFormatDialog again(true);  // remembered
            QVERIFY(again.findChild<QCheckBox *>(QStringLiteral("exportSeamBlend"))->isChecked());
            QCOMPARE(again.findChild<QSpinBox *>(QStringLiteral("exportSeamBlendFrames"))->value(), 12);
        }
        QVERIFY(w.documents()->exportClips(blended));

        QList<ExportedClip> rawClips, blendedClips;
        QVERIFY(ClipExporter::readManifest(raw, rawClips));
        QVERIFY(ClipExporter::readManifest(blended, blendedClips));
        QCOMPARE(rawClips.size(), 2);
        QCOMPARE(blendedClips.size(), 2);
        QVERIFY(blendedClips[0].loop);
        QCOMPARE(blendedClips[0].seamBlendFrames, 12);
        QCOMPARE(rawClips[0].seamBlendFrames, 0);
        QCOMPARE(blendedClips[1].seamBlendFrames, 0);  // no loop range: written as it is
        QFile manifest(QDir(blended).filePath(QStringLiteral("manifest.json")));
        QVERIFY(manifest.open(QIODevice::ReadOnly));
        QVERIFY(manifest.readAll().contains("\"seamBlendFrames\": 12"));

        Take a, b;
        LoadError error;
        QVERIFY2(readTake(QDir(raw).filePath(rawClips[0].file), a, error), qPrintable(error.toString()));
        QVERIFY2(readTake(QDir(blended).filePath(blendedClips[0].file), b, error), qPrintable(error.toString()));
        QCOMPARE(a.motion.frameCount(), 133);
        QCOMPARE(b.motion.frameCount(), 133);
        auto differs = [&](int frame) {
            for (int c = 0; c < a.motion.channelCount(); ++c)
                if (std::abs(a.motion.value(frame, c) - b.motion.value(frame, c)) > 1e-3f)
                    return true;
            return false;
        };
        QVERIFY(differs(132));   // the last frame is eased into the one before the first
        QVERIFY(differs(125));
        QVERIFY(!differs(120));  // before the 12 blended frames nothing changed
        QVERIFY(!differs(0));
        Preferences::instance().setExportSeamBlend(false, 12);
    }

    /** The folder dialog takes the name of a folder that does not exist yet and creates it. */
    void folderDialogCreatesTypedFolder()
    {
        QTemporaryDir dir;
        ExportFolderDialog dialog(nullptr, QStringLiteral("Export"), dir.path());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto *name = dialog.findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
        QVERIFY(name);
        QTest::keyClicks(name, QStringLiteral("fresh clips"));
        QPushButton *button = dialog.acceptButton();
        QVERIFY(button);
        QVERIFY2(button->isEnabled(), "a new folder's name must be accepted");
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        const QString expected = QDir(dir.path()).filePath(QStringLiteral("fresh clips"));
        QVERIFY(QFileInfo(expected).isDir());
        QCOMPARE(dialog.folder(), QDir::cleanPath(expected));
    }
};

QTEST_MAIN(TestExportWorkflow)
#include "tst_exportworkflow.moc"
