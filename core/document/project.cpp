// SPDX-License-Identifier: GPL-3.0-or-later
#include "project.h"

#include <QFileInfo>
#include <QSet>
#include <algorithm>

namespace mocapcut {

Project::Project(QObject *parent)
    : QObject(parent)
{
}

Project::~Project()
{
    // Documents are children, but delete them while the undo group still exists.
    const QList<MotionDocument *> takes = mTakes;
    mTakes.clear();
    for (MotionDocument *doc : takes)
        doc->mProject = nullptr; // a project being destroyed has nothing to tell
    qDeleteAll(takes);
}

void Project::setPath(const QString &path)
{
    if (path == mPath)
        return;
    mPath = path;
    emit pathChanged(mPath);
}

int Project::indexOf(const MotionDocument *doc) const
{
    for (int i = 0; i < mTakes.size(); ++i)
        if (mTakes[i] == doc)
            return i;
    return -1;
}

int Project::indexOfSource(const QString &absolutePath, int animation) const
{
    for (int i = 0; i < mTakes.size(); ++i)
        if (mTakes[i]->source().absolutePath == absolutePath && mTakes[i]->source().animation == animation)
            return i;
    return -1;
}

QString Project::uniqueTakeName(const QString &name, const QString &sourcePath) const
{
    QSet<QString> used;
    for (const MotionDocument *doc : mTakes)
        used.insert(doc->name());
    if (!used.contains(name))
        return name;
    const QString format = QFileInfo(sourcePath).suffix().toUpper();
    const QString tagged = format.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, format);
    if (!used.contains(tagged))
        return tagged;
    for (int n = 2;; ++n) {
        const QString numbered = format.isEmpty() ? QStringLiteral("%1 (%2)").arg(name).arg(n)
                                                  : QStringLiteral("%1 (%2 %3)").arg(name, format).arg(n);
        if (!used.contains(numbered))
            return numbered;
    }
}

int Project::appendTake(MotionDocument *doc)
{
    const int index = static_cast<int>(mTakes.size());
    emit takeAboutToBeAdded(index);
    doc->setParent(this);
    mTakes.append(doc);
    mUndoGroup.addStack(doc->undoStack());
    // No connection per take: the document tells its project (relayTakeChange()).
    doc->mProject = this;
    mProjectModified = true;
    emit takeAdded(index);
    return index;
}

void Project::relayTakeChange(MotionDocument *take, TakeChange change)
{
    switch (change) {
    case TakeChange::Modified: updateModified(); break;
    case TakeChange::ClipLabel:
    case TakeChange::CutsReplaced:
    case TakeChange::Reset: emit labelVocabularyChanged(); break;
    default: break;
    }
    emit takeChanged(take, change);
}

int Project::addTake(MotionDocument *doc)
{
    const int index = appendTake(doc);
    emit labelVocabularyChanged();
    updateModified();
    return index;
}

void Project::addTakes(std::vector<TakeData> takes)
{
    if (takes.empty())
        return;
    const int first = static_cast<int>(mTakes.size());
    const int last = first + static_cast<int>(takes.size()) - 1;
    mTakes.reserve(last + 1);
    mBatch = true;
    emit takesAboutToBeAdded(first, last);
    for (TakeData &t : takes)
        appendTake(new MotionDocument(std::move(t)));
    mBatch = false;
    emit takesAdded(first, last);
    emit labelVocabularyChanged();
    updateModified();
}

void Project::dropTake(int index)
{
    emit takeAboutToBeRemoved(index);
    MotionDocument *doc = mTakes.takeAt(index);
    mUndoGroup.removeStack(doc->undoStack());
    doc->mProject = nullptr;
    delete doc;
    mProjectModified = true;
    emit takeRemoved(index);
}

void Project::removeTake(int index)
{
    if (index < 0 || index >= mTakes.size())
        return;
    dropTake(index);
    emit labelVocabularyChanged();
    updateModified();
}

void Project::clear()
{
    if (!mTakes.isEmpty()) {
        const int last = static_cast<int>(mTakes.size()) - 1;
        mBatch = true;
        emit takesAboutToBeRemoved(0, last);
        // From the end: each removal is then O(1).
        while (!mTakes.isEmpty())
            dropTake(static_cast<int>(mTakes.size()) - 1);
        mBatch = false;
        emit takesRemoved(0, last);
    }
    mExtraLabels.clear();
    setPath(QString());
    mProjectModified = false;
    emit labelVocabularyChanged();
    updateModified();
}

bool Project::isModified() const
{
    if (mProjectModified)
        return true;
    return std::any_of(mTakes.begin(), mTakes.end(), [](const MotionDocument *d) { return d->isModified(); });
}

void Project::markSaved()
{
    for (MotionDocument *d : std::as_const(mTakes))
        d->markSaved();
    mProjectModified = false;
    updateModified();
}

void Project::setModified()
{
    mProjectModified = true;
    updateModified();
}

QStringList labelVocabularyOf(const std::vector<const CutList *> &cuts, const QStringList &extraLabels)
{
    QSet<QString> seen;
    QStringList out;
    auto add = [&](const QString &l) {
        if (!l.isEmpty() && !seen.contains(l)) {
            seen.insert(l);
            out.append(l);
        }
    };
    for (const CutList *c : cuts)
        for (const ClipAttributes &a : c->allClipAttributes())
            add(a.label);
    for (const QString &l : extraLabels)
        add(l);
    std::sort(out.begin(), out.end(), [](const QString &a, const QString &b) {
        // Case-insensitive so "kick" and "Run" sort as a person expects in any locale.
        const int c = QString::compare(a, b, Qt::CaseInsensitive);
        return c != 0 ? c < 0 : a < b;
    });
    return out;
}

QStringList Project::labelVocabulary() const
{
    std::vector<const CutList *> cuts;
    cuts.reserve(static_cast<size_t>(mTakes.size()));
    for (const MotionDocument *d : mTakes)
        cuts.push_back(&d->cutList());
    return labelVocabularyOf(cuts, mExtraLabels);
}

void Project::setExtraLabels(const QStringList &labels)
{
    if (labels == mExtraLabels)
        return;
    mExtraLabels = labels;
    setModified();
    emit labelVocabularyChanged();
}

void Project::updateModified()
{
    const bool m = isModified();
    if (m != mLastModified) {
        mLastModified = m;
        emit modifiedChanged(m);
    }
}

} // namespace mocapcut
