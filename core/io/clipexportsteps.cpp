// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipexportsteps.h"

#include "bvhwriter.h"
#include "exportformats.h"
#include "fbxwriter.h"
#include "gltfwriter.h"
#include "seamblend.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>

namespace mocapcut::clipexport {

namespace {

QString noMotionMessage(const QString &takeName)
{
    return QCoreApplication::translate("ClipExporter", "The take %1 has no motion loaded (is its source missing?).").arg(takeName);
}

QString rangeMessage(const Job &job, int frames)
{
    return QCoreApplication::translate("ClipExporter", "Frames %1 to %2 are not inside the take %3 (0 to %4).")
        .arg(job.first).arg(job.last).arg(job.takeName).arg(frames - 1);
}

QString writeMessage(const QString &path, const QString &why)
{
    return QCoreApplication::translate("ClipExporter", "Cannot write %1: %2").arg(QDir::toNativeSeparators(path), why);
}

bool hasMotion(const Take &take)
{
    return take.motion.frameCount() > 0 && take.skeleton.jointCount() > 0;
}

/** Frames of a source as the plan sees them: its motion's, or its cut list's for a take still to be read. */
int plannedFrames(const ExportSource &source)
{
    if (source.take)
        return source.take->motion.frameCount();
    return source.cuts ? source.cuts->frameCount() : 0;
}

/** A new file name for a job: its template's (the take's name for one file per take), numbered when it collides. */
QString uniqueName(const Job &job, const ExportOptions &options, const FileLayout &layout, const QSet<QString> &used)
{
    QString name = layout.onePerTake
                       ? ClipExporter::fileName(QStringLiteral("{take}"), job.takeName, 1, QString(), 0, 0, layout.suffix)
                       : ClipExporter::fileName(options.nameTemplate, job.takeName, job.clipIndex, job.label, job.first, job.last, layout.suffix);
    const QString stem = name.chopped(layout.suffix.size() + 1);
    for (int number = 2; used.contains(name.toLower()); ++number)
        name = QStringLiteral("%1_%2.%3").arg(stem).arg(number).arg(layout.suffix);
    return name;
}

/**
 * Writes the clips of one take: a file per clip, or, one file per take, the clips gathered
 * as the animations of one file written by finish() (a blended loop appends its frames to
 * the take's motion there).
 */
class TakeClipWriter {
public:
    TakeClipWriter(const Take &take, const QDir &dir, const ExportOptions &options, const FileLayout &layout)
        : mTake(take), mDir(dir), mOptions(options), mLayout(layout)
    {
    }

    /** Writes (or gathers) one clip into fileName; its manifest entry in entry. The translated error, or empty. */
    QString add(const Job &job, const QString &fileName, ExportedClip &entry)
    {
        if (job.last >= mTake.motion.frameCount()) // the source read now is shorter than its cut list says (it changed on disk)
            return rangeMessage(job, mTake.motion.frameCount());
        const QString path = mDir.absoluteFilePath(fileName);
        const int blend = job.loop ? mOptions.seamBlendFrames : 0;
        // A blended loop is its own motion; everything else is a range of the take's.
        const Motion blended = blend > 0 ? loopWithSeamBlend(mTake, job.first, job.last, blend) : Motion();
        QString why;
        QString animation;
        bool written = true;
        if (mLayout.animations) {
            animation = gatherAnimation(job, blend, blended);
            if (!mLayout.onePerTake)
                written = writeAnimations(path, blend > 0 ? blended : mTake.motion, &why);
        } else if (blend > 0) {
            written = BvhWriter::writeFile(path, mTake.skeleton, blended, &why);
        } else {
            written = BvhWriter::writeFile(path, mTake.skeleton, mTake.motion, job.first, job.last, &why);
        }
        if (!written)
            return writeMessage(path, why);
        entry = manifestEntry(job, fileName, animation, blend);
        return {};
    }

    /** One file per take: writes the gathered clips into fileName. The translated error, or empty. */
    QString finish(const QString &fileName)
    {
        QString why;
        const QString path = mDir.absoluteFilePath(fileName);
        if (!writeAnimations(path, mMotionBlended ? mMotion : mTake.motion, &why))
            return writeMessage(path, why);
        return {};
    }

private:
    /** Adds the job's animation to the file's list (a file per clip: the only one); the name the file gives it. */
    QString gatherAnimation(const Job &job, int blend, const Motion &blended)
    {
        if (!mLayout.onePerTake)
            mClips.clear();
        // FBX names: the label with the characters file names reject replaced, as in the file name.
        const QString label = mLayout.fbx ? ClipExporter::sanitize(job.label.trimmed()) : job.label.trimmed();
        const QString clipName = label.isEmpty() ? (mLayout.fbx ? QStringLiteral("clip_%1") : QStringLiteral("clip %1")).arg(job.clipIndex) : label;
        if (blend > 0 && mLayout.onePerTake) {
            if (!mMotionBlended) {
                mMotion = mTake.motion;
                mMotionBlended = true;
            }
            const int at = mMotion.frameCount();
            std::vector<float> data = mMotion.data();
            data.insert(data.end(), blended.data().begin(), blended.data().end());
            mMotion.assign(std::move(data), at + blended.frameCount(), mMotion.channelCount(), mMotion.frameTime());
            mClips.append(AnimationClip{clipName, at, at + blended.frameCount() - 1});
        } else {
            mClips.append(AnimationClip{clipName, blend > 0 ? 0 : job.first, blend > 0 ? blended.frameCount() - 1 : job.last});
        }
        // The manifest says what the file calls it.
        return (mLayout.fbx ? FbxWriter::animationNames(mClips) : GltfWriter::animationNames(mClips)).last();
    }

    bool writeAnimations(const QString &path, const Motion &motion, QString *why) const
    {
        return mLayout.fbx ? FbxWriter::writeFile(path, mTake.skeleton, motion, mClips, why)
                           : GltfWriter::writeFile(path, mTake.skeleton, motion, mClips, why);
    }

    ExportedClip manifestEntry(const Job &job, const QString &fileName, const QString &animation, int blend) const
    {
        ExportedClip c;
        c.take = job.takeName;
        c.clipIndex = job.clipIndex;
        c.label = job.label;
        c.start = job.first;
        c.end = job.last;
        c.frames = job.last - job.first + 1;
        c.seconds = c.frames * mTake.motion.frameTime();
        c.file = fileName;
        c.animation = animation;
        c.format = mLayout.suffix;
        c.loop = job.loop;
        c.seamBlendFrames = blend > 0 ? std::min(blend, (c.frames - 1) / 2) : 0; // as loopWithSeamBlend() clamps it
        return c;
    }

    const Take &mTake;
    const QDir &mDir;
    const ExportOptions &mOptions;
    const FileLayout &mLayout;
    QList<AnimationClip> mClips;  ///< the animations of the file being gathered
    Motion mMotion;               ///< one file per take with blended loops: the take's frames, then the loops'
    bool mMotionBlended = false;
};

} // namespace

FileLayout fileLayout(const ExportOptions &options)
{
    const ExportFormatInfo format = exportFormatInfo(options.format);
    FileLayout layout;
    layout.fbx = options.format == ExportFormat::Fbx;
    layout.animations = format.severalAnimations;
    layout.onePerTake = layout.animations && options.oneFilePerTake;
    layout.suffix = format.id;
    return layout;
}

QString planFiles(const std::vector<ExportSource> &sources, const QList<Job> &jobs, const ExportOptions &options,
                  const FileLayout &layout, FilePlan &plan)
{
    plan = FilePlan();
    for (const Job &job : jobs) {
        const ExportSource &source = sources[static_cast<size_t>(job.source)];
        if (source.take ? !hasMotion(*source.take) : !source.load)
            return noMotionMessage(job.takeName);
        const int frames = plannedFrames(source);
        if (job.first < 0 || job.last >= frames || job.first > job.last)
            return rangeMessage(job, frames);
        QString name = layout.onePerTake ? plan.takeFiles.value(job.source) : QString();
        if (name.isEmpty()) {
            name = uniqueName(job, options, layout, plan.used);
            plan.used.insert(name.toLower());
            if (layout.onePerTake)
                plan.takeFiles.insert(job.source, name);
        }
        plan.names.append(name);
    }
    return {};
}

QStringList conflictsOf(const QDir &dir, const FilePlan &plan, bool manifestReadable)
{
    QStringList conflicts;
    if (!manifestReadable)
        conflicts.append(QStringLiteral("manifest.json"));
    QSet<QString> checked;
    for (const QString &name : plan.names)
        if (!checked.contains(name) && QFileInfo::exists(dir.absoluteFilePath(name))) {
            conflicts.append(name);
            checked.insert(name);
        }
    return conflicts;
}

QString conflictMessage(const QDir &dir, const QStringList &conflicts)
{
    return QCoreApplication::translate("ClipExporter", "The folder %1 already holds %n file(s) this export would replace, such as %2.",
                                       nullptr, int(conflicts.size()))
        .arg(QDir::toNativeSeparators(dir.absolutePath()), conflicts.first());
}

const Take *takeOf(const ExportSource &source, Take &loaded, QString &error)
{
    if (source.take)
        return source.take;
    loaded = Take(); // the previous take's motion goes before this one's comes in
    QString why;
    if (!source.load(loaded, &why)) {
        error = QCoreApplication::translate("ClipExporter", "Cannot read %1: %2").arg(source.name, why);
        return nullptr;
    }
    if (!hasMotion(loaded)) {
        error = noMotionMessage(source.name);
        return nullptr;
    }
    return &loaded;
}

QString writeTakeClips(const Take &take, const QList<Job> &jobs, qsizetype begin, qsizetype end, const FilePlan &plan,
                       const QDir &dir, const ExportOptions &options, const FileLayout &layout, QList<ExportedClip> &written)
{
    TakeClipWriter writer(take, dir, options, layout);
    for (qsizetype job = begin; job < end; ++job) {
        ExportedClip entry;
        if (const QString error = writer.add(jobs[job], plan.names[job], entry); !error.isEmpty())
            return error;
        written.append(entry);
    }
    if (layout.onePerTake && begin < end)
        return writer.finish(plan.takeFiles.value(jobs[begin].source));
    return {};
}

QList<ExportedClip> mergedManifest(const QList<ExportedClip> &kept, const QList<ExportedClip> &written,
                                   const QSet<QString> &rewritten, const QDir &dir)
{
    QList<ExportedClip> merged;
    for (const ExportedClip &c : kept)
        if (!rewritten.contains(c.file.toLower()) && QFileInfo::exists(dir.absoluteFilePath(c.file)))
            merged.append(c);
    merged.append(written);
    return merged;
}

} // namespace mocapcut::clipexport
