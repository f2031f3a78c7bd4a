// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/projectdata.h"
#include "document/motiondocument.h"

#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoGroup>
#include <memory>
#include <vector>

namespace mocapcut {

/**
 * A segmentation project: a library of takes (one MotionDocument each, each with
 * its own undo stack), the project file path, the modified state and the label
 * vocabulary (labels used anywhere in the project, offered for completion).
 * The project owns its documents (QObject children).
 */
class Project : public QObject {
    Q_OBJECT
public:
    explicit Project(QObject *parent = nullptr);
    ~Project() override;

    /** Absolute path of the project file; empty for an untitled project. */
    const QString &path() const { return mPath; }
    void setPath(const QString &path);

    /**
     * The project file's stamp when this session last read or wrote it; saving over a
     * file that another program changed since is refused (saveProject()).
     */
    using DiskStamp = FileStamp;
    const DiskStamp &diskStamp() const { return mDiskStamp; }
    void setDiskStamp(const DiskStamp &stamp) { mDiskStamp = stamp; }

    int takeCount() const { return static_cast<int>(mTakes.size()); }
    MotionDocument *take(int index) const { return mTakes.value(index); }
    const QList<MotionDocument *> &takes() const { return mTakes; }
    int indexOf(const MotionDocument *doc) const;
    /** The take read from animation of the file at absolutePath, or -1. */
    int indexOfSource(const QString &absolutePath, int animation = 0) const;

    /**
     * name for a new take read from sourcePath, told apart from the takes already here: the
     * FBX and GLB copies of one take are "walk" and "walk (GLB)", a third "walk (GLB 2)".
     */
    QString uniqueTakeName(const QString &name, const QString &sourcePath) const;
    /** Adds a take (the project takes ownership) at the end; returns its index. */
    int addTake(MotionDocument *doc);
    int addTake(TakeData data) { return addTake(new MotionDocument(std::move(data))); }
    /**
     * Adds takes at the end in one batch (opening a project): takesAboutToBeAdded(), then
     * per take takeAboutToBeAdded() and takeAdded() as addTake() does, then takesAdded();
     * the label vocabulary and the modified state are announced once, not per take.
     */
    void addTakes(std::vector<TakeData> takes);
    /** Removes and deletes take index (not undoable; marks the project modified). */
    void removeTake(int index);
    /**
     * Removes everything and resets path and modified state: the takes go as one batch
     * (takesAboutToBeRemoved() ... takesRemoved() around the per-take signals).
     */
    void clear();
    /** Between takesAboutToBeAdded() and takesAdded(), or takesAboutToBeRemoved() and takesRemoved(). */
    bool isChangingTakesInBatch() const { return mBatch; }

    /** All stacks of the project, for the Edit menu (the UI sets the active stack). */
    QUndoGroup *undoGroup() { return &mUndoGroup; }

    /** Any take modified, or a project-level change (take added/removed). */
    bool isModified() const;
    /** After a committed save: every stack clean, project-level changes cleared. */
    void markSaved();
    /** Project-level change that is not on any undo stack. */
    void setModified();

    /** Sorted, unique, non-empty labels used in any clip of the project plus extra ones. */
    QStringList labelVocabulary() const;
    /** Labels remembered without being used (kept in the project file). */
    const QStringList &extraLabels() const { return mExtraLabels; }
    void setExtraLabels(const QStringList &labels);

signals:
    void pathChanged(const QString &path);
    void takeAboutToBeAdded(int index);
    void takeAdded(int index);
    void takeAboutToBeRemoved(int index);
    void takeRemoved(int index);
    /**
     * A batch of takes first..last is about to be added or removed (addTakes(), clear()).
     * The per-take signals still follow, take by take; a listener that handles the batch
     * as a whole (one model reset instead of a row insert per take) ignores them while
     * isChangingTakesInBatch().
     */
    void takesAboutToBeAdded(int first, int last);
    void takesAdded(int first, int last);
    void takesAboutToBeRemoved(int first, int last);
    void takesRemoved(int first, int last);
    void modifiedChanged(bool modified);
    void labelVocabularyChanged();
    /**
     * Something changed in one of the takes (see TakeChange): for views of every take, one
     * connection instead of several per take. Comes before the document's own signal.
     */
    void takeChanged(mocapcut::MotionDocument *take, mocapcut::TakeChange change);

private:
    friend class MotionDocument; // relayTakeChange()
    /** A take's change (MotionDocument::announce()): the project's own bookkeeping, then takeChanged(). */
    void relayTakeChange(MotionDocument *take, TakeChange change);
    void updateModified();
    /** addTake() without the project-wide announcements (label vocabulary, modified state). */
    int appendTake(MotionDocument *doc);
    /** removeTake() without them. */
    void dropTake(int index);

    QString mPath;
    DiskStamp mDiskStamp;
    QList<MotionDocument *> mTakes;
    QUndoGroup mUndoGroup;
    QStringList mExtraLabels;
    bool mProjectModified = false;
    bool mLastModified = false;
    bool mBatch = false;
};

/** Project::labelVocabulary() of cut lists not (yet) in a Project (a listing read from the feature cache). */
QStringList labelVocabularyOf(const std::vector<const CutList *> &cuts, const QStringList &extraLabels);

} // namespace mocapcut
