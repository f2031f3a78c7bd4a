// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Shared by the document/commands/project tests. Header-only.

#include "document/motiondocument.h"
#include "document/project.h"
#include "project/projectio.h"
#include "filebytes.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QObject>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

namespace mocapcut::testing {

/** Writes root to path as JSON (a hand-made project file for the reader's tests); false when it cannot. */
inline bool writeJsonFile(const QString &path, const QJsonObject &root)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(QJsonDocument(root).toJson()) > 0;
}

/** A document over a take of frameCount frames with cuts at the given frames (candidates when asked). */
inline TakeData syntheticTake(int frameCount, const std::vector<int> &cuts = {}, CutState state = CutState::Confirmed)
{
    TakeData d;
    d.name = QStringLiteral("synthetic");
    d.take.motion = Motion(frameCount, 3, 1.0 / 120.0);
    std::vector<Cut> list;
    for (int f : cuts) {
        Cut c;
        c.frame = f;
        c.state = state;
        if (state == CutState::Candidate) {
            c.evidence.frame = f;
            c.evidence.detector = QStringLiteral("swing");
            c.evidence.ratio = 0.25f;
        }
        list.push_back(c);
    }
    d.cuts = CutList::fromCuts(frameCount, list);
    d.source.frameCount = frameCount;
    d.source.absolutePath = QStringLiteral("/nonexistent/mocapcut-test/synthetic.bvh");
    return d;
}

/**
 * A project of one take (by default 3000 synthetic frames without cuts) and the path of its
 * file in a temporary folder: the setup of a round trip through the project file.
 */
struct ProjectFileFixture {
    explicit ProjectFileFixture(const QString &fileName, TakeData take = syntheticTake(3000))
        : path(folder.filePath(fileName))
    {
        project.addTake(std::move(take));
        doc = project.take(0);
    }

    QTemporaryDir folder;
    const QString path;
    Project project;
    MotionDocument *doc = nullptr;
};

/** Absolute path of a file in tests/data (whether or not it exists: callers check). */
inline QString dataPath(const QString &relative)
{
    return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + relative;
}

/** Records every change signal of a document as "name(args)" in order. */
class SignalLog : public QObject {
public:
    QStringList entries;

    explicit SignalLog(MotionDocument *d)
    {
        auto rec1 = [this](const char *name) { return [this, name](int i) { entries << QStringLiteral("%1(%2)").arg(QLatin1String(name)).arg(i); }; };
        auto rec0 = [this](const char *name) { return [this, name]() { entries << QLatin1String(name); }; };
        connect(d, &MotionDocument::cutAboutToBeInserted, this, rec1("cutAboutToBeInserted"));
        connect(d, &MotionDocument::cutInserted, this, rec1("cutInserted"));
        connect(d, &MotionDocument::cutAboutToBeRemoved, this, rec1("cutAboutToBeRemoved"));
        connect(d, &MotionDocument::cutRemoved, this, rec1("cutRemoved"));
        connect(d, &MotionDocument::cutMoved, this, [this](int i, int from, int to) {
            entries << QStringLiteral("cutMoved(%1,%2,%3)").arg(i).arg(from).arg(to);
        });
        connect(d, &MotionDocument::cutStateChanged, this, rec1("cutStateChanged"));
        connect(d, &MotionDocument::clipAboutToBeInserted, this, rec1("clipAboutToBeInserted"));
        connect(d, &MotionDocument::clipInserted, this, rec1("clipInserted"));
        connect(d, &MotionDocument::clipAboutToBeRemoved, this, rec1("clipAboutToBeRemoved"));
        connect(d, &MotionDocument::clipRemoved, this, rec1("clipRemoved"));
        connect(d, &MotionDocument::clipRangeChanged, this, rec1("clipRangeChanged"));
        connect(d, &MotionDocument::clipLabelChanged, this, rec1("clipLabelChanged"));
        connect(d, &MotionDocument::clipExcludedChanged, this, rec1("clipExcludedChanged"));
        connect(d, &MotionDocument::cutsAboutToBeReplaced, this, rec0("cutsAboutToBeReplaced"));
        connect(d, &MotionDocument::cutsReplaced, this, rec0("cutsReplaced"));
        connect(d, &MotionDocument::candidatesReplaced, this, rec0("candidatesReplaced"));
        connect(d, &MotionDocument::detectionParamsChanged, this, rec0("detectionParamsChanged"));
        connect(d, &MotionDocument::aboutToReset, this, rec0("aboutToReset"));
        connect(d, &MotionDocument::reset, this, rec0("reset"));
    }
    QStringList take()
    {
        QStringList out = entries;
        entries.clear();
        return out;
    }
};

} // namespace mocapcut::testing
