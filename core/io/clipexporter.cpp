// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipexporter.h"

#include "bvhwriter.h"
#include "fbxwriter.h"
#include "gltfwriter.h"
#include "seamblend.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSet>


namespace mocapcut {

namespace {

struct Job {
    int source;         ///< index into the sources
    QString takeName;
    int clipIndex;
    QString label;
    int first;
    int last;
    bool loop = false;  ///< [first, last] is the clip's loop range
};

QString csvField(const QString &s)
{
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n'))
        && !s.contains(QLatin1Char('\r')))
        return s;
    QString q = s;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

QString noMotionMessage(const QString &takeName)
{
    return QCoreApplication::translate("ClipExporter", "The take %1 has no motion loaded (is its source missing?).").arg(takeName);
}

/** Frames of a source as the plan sees them: its motion's, or its cut list's for a take still to be read. */
int plannedFrames(const ExportSource &s)
{
    if (s.take)
        return s.take->motion.frameCount();
    return s.cuts ? s.cuts->frameCount() : 0;
}

QString rangeMessage(const Job &job, int frames)
{
    return QCoreApplication::translate("ClipExporter", "Frames %1 to %2 are not inside the take %3 (0 to %4).")
        .arg(job.first).arg(job.last).arg(job.takeName).arg(frames - 1);
}

ExportResult run(const std::vector<ExportSource> &sources, const QList<Job> &jobs, const QString &outDir,
                 const ExportOptions &options, const ExportProgress &progress = {})
{
    ExportResult result;
    QDir dir(outDir);
    if (!dir.mkpath(QStringLiteral("."))) {
        result.error = QCoreApplication::translate("ClipExporter", "Cannot create the folder %1.").arg(QDir::toNativeSeparators(outDir));
        return result;
    }
    // glTF and FBX hold named animations, so a file may gather several clips; BVH holds one motion.
    const bool fbx = options.format == ExportFormat::Fbx;
    const bool animations = options.format == ExportFormat::Glb || fbx;
    const bool shared = animations && options.oneFilePerTake;
    const QString suffix = fbx ? QStringLiteral("fbx") : animations ? QStringLiteral("glb") : QStringLiteral("bvh");
    const auto writeAnimations = [fbx](const QString &path, const Take &take, const Motion &motion,
                                       const QList<AnimationClip> &clips, QString *why) {
        return fbx ? FbxWriter::writeFile(path, take.skeleton, motion, clips, why)
                   : GltfWriter::writeFile(path, take.skeleton, motion, clips, why);
    };
    // Plan every file name first, from the frame counts alone (a take not in memory is read only
    // when its turn comes): nothing is written when the export would replace a file the caller
    // has not agreed to replace.
    QSet<QString> used;
    QStringList names;                 // per job
    QHash<int, QString> takeFiles;     // one file per take: its name, by source
    for (const Job &job : jobs) {
        const ExportSource &source = sources[static_cast<size_t>(job.source)];
        if (source.take ? (source.take->motion.frameCount() == 0 || source.take->skeleton.jointCount() == 0) : !source.load) {
            result.error = noMotionMessage(job.takeName);
            return result;
        }
        const int frames = plannedFrames(source);
        if (job.first < 0 || job.last >= frames || job.first > job.last) {
            result.error = rangeMessage(job, frames);
            return result;
        }
        QString name = shared ? takeFiles.value(job.source) : QString();
        if (name.isEmpty()) {
            name = shared ? ClipExporter::fileName(QStringLiteral("{take}"), job.takeName, 1, QString(), 0, 0, suffix)
                          : ClipExporter::fileName(options.nameTemplate, job.takeName, job.clipIndex, job.label, job.first, job.last, suffix);
            const QString stem = name.chopped(suffix.size() + 1);
            for (int n = 2; used.contains(name.toLower()); ++n)
                name = QStringLiteral("%1_%2.%3").arg(stem).arg(n).arg(suffix);
            used.insert(name.toLower());
            if (shared)
                takeFiles.insert(job.source, name);
        }
        names.append(name);
    }
    QList<ExportedClip> kept;  // manifest entries of earlier exports into this folder
    if (options.writeManifest && !ClipExporter::readManifest(outDir, kept))
        result.conflicts.append(QStringLiteral("manifest.json"));
    QSet<QString> checked;
    for (const QString &name : std::as_const(names))
        if (!checked.contains(name) && QFileInfo::exists(dir.absoluteFilePath(name))) {
            result.conflicts.append(name);
            checked.insert(name);
        }
    if (!result.conflicts.isEmpty() && !options.overwrite) {
        result.error = QCoreApplication::translate("ClipExporter", "The folder %1 already holds %n file(s) this export would replace, such as %2.",
                                                   nullptr, int(result.conflicts.size()))
                           .arg(QDir::toNativeSeparators(dir.absolutePath()), result.conflicts.first());
        return result;
    }
    result.conflicts.clear();

    // Take by take: a take not in memory is read, its clips written, and its motion dropped
    // before the next one is read, so a library's export holds one such take at a time.
    const auto writeManifest = [&] {
        if (!options.writeManifest)
            return;
        // Merge: earlier entries stay unless this run rewrote their file or the file is gone.
        QList<ExportedClip> merged;
        for (const ExportedClip &c : std::as_const(kept))
            if (!used.contains(c.file.toLower()) && QFileInfo::exists(dir.absoluteFilePath(c.file)))
                merged.append(c);
        merged.append(result.clips);
        ExportResult written;
        if (!ClipExporter::writeManifest(merged, outDir, written) && result.error.isEmpty())
            result.error = written.error;
        result.manifestJson = written.manifestJson;
        result.manifestCsv = written.manifestCsv;
    };
    const int sourceCount = static_cast<int>(sources.size());
    qsizetype next = 0; // the first job of the current source
    Take loaded;
    for (int si = 0; si < sourceCount; ++si) {
        const qsizetype begin = next;
        while (next < jobs.size() && jobs[next].source == si)
            ++next;
        const ExportSource &source = sources[static_cast<size_t>(si)];
        const Take *take = source.take;
        if (begin < next && !take) {
            loaded = Take(); // the previous take's motion goes before this one's comes in
            QString why;
            if (!source.load(loaded, &why)) {
                result.error = QCoreApplication::translate("ClipExporter", "Cannot read %1: %2").arg(source.name, why);
                writeManifest();
                return result;
            }
            take = &loaded;
            if (take->motion.frameCount() == 0 || take->skeleton.jointCount() == 0) {
                result.error = noMotionMessage(source.name);
                writeManifest();
                return result;
            }
        }
        // One file per take: the clips of the take gathered into one list of animations; a
        // blended loop appends its frames to the take's.
        QList<AnimationClip> takeClips;
        Motion takeMotion;
        bool takeMotionBlended = false;
        for (qsizetype k = begin; k < next; ++k) {
            const Job &job = jobs[k];
            const QString &name = names[k];
            if (job.last >= take->motion.frameCount()) {
                // The source read now is shorter than its cut list says (it changed on disk).
                result.error = rangeMessage(job, take->motion.frameCount());
                writeManifest();
                return result;
            }
            QString why;
            const QString path = dir.absoluteFilePath(name);
            QString animation;
            bool written = true;
            const int blend = job.loop ? options.seamBlendFrames : 0;
            // A blended loop is its own motion; everything else is a range of the take's.
            Motion blended;
            if (blend > 0)
                blended = loopWithSeamBlend(*take, job.first, job.last, blend);
            if (animations) {
                if (!shared)
                    takeClips.clear();
                // FBX names: the label with the characters file names reject replaced, as in the file name.
                const QString label = fbx ? ClipExporter::sanitize(job.label.trimmed()) : job.label.trimmed();
                const QString clipName = label.isEmpty() ? (fbx ? QStringLiteral("clip_%1") : QStringLiteral("clip %1")).arg(job.clipIndex) : label;
                if (blend > 0 && shared) {
                    if (!takeMotionBlended) {
                        takeMotion = take->motion;
                        takeMotionBlended = true;
                    }
                    const int at = takeMotion.frameCount();
                    std::vector<float> data = takeMotion.data();
                    data.insert(data.end(), blended.data().begin(), blended.data().end());
                    takeMotion.assign(std::move(data), at + blended.frameCount(), takeMotion.channelCount(), takeMotion.frameTime());
                    takeClips.append(AnimationClip{clipName, at, at + blended.frameCount() - 1});
                } else {
                    takeClips.append(AnimationClip{clipName, blend > 0 ? 0 : job.first, blend > 0 ? blended.frameCount() - 1 : job.last});
                }
                // The manifest says what the file calls it.
                animation = (fbx ? FbxWriter::animationNames(takeClips) : GltfWriter::animationNames(takeClips)).last();
                if (!shared)
                    written = writeAnimations(path, *take, blend > 0 ? blended : take->motion, takeClips, &why);
            } else if (blend > 0) {
                written = BvhWriter::writeFile(path, take->skeleton, blended, &why);
            } else {
                written = BvhWriter::writeFile(path, take->skeleton, take->motion, job.first, job.last, &why);
            }
            if (!written) {
                result.error = QCoreApplication::translate("ClipExporter", "Cannot write %1: %2").arg(QDir::toNativeSeparators(path), why);
                writeManifest();
                return result;
            }
            ExportedClip c;
            c.take = job.takeName;
            c.clipIndex = job.clipIndex;
            c.label = job.label;
            c.start = job.first;
            c.end = job.last;
            c.frames = job.last - job.first + 1;
            c.seconds = c.frames * take->motion.frameTime();
            c.file = name;
            c.animation = animation;
            c.format = suffix;
            c.loop = job.loop;
            c.seamBlendFrames = blend > 0 ? std::min(blend, (c.frames - 1) / 2) : 0;  // as loopWithSeamBlend() clamps it
            result.clips.append(c);
        }
        if (shared && begin < next) {
            QString why;
            const QString path = dir.absoluteFilePath(takeFiles.value(si));
            if (!writeAnimations(path, *take, takeMotionBlended ? takeMotion : take->motion, takeClips, &why)) {
                result.error = QCoreApplication::translate("ClipExporter", "Cannot write %1: %2").arg(QDir::toNativeSeparators(path), why);
                writeManifest();
                return result;
            }
        }
        if (progress && !progress(si + 1, sourceCount) && si + 1 < sourceCount) {
            result.cancelled = true;
            break;
        }
    }
    loaded = Take();
    writeManifest();
    return result;
}

void addClips(QList<Job> &jobs, int source, const QString &name, const CutList &cuts, const ExportOptions &options)
{
    for (int i = 0; i < cuts.clipCount(); ++i) {
        const ClipAttributes &a = cuts.clipAttributes(i);
        if (a.excluded && !options.includeExcluded)
            continue;
        const Clip clip = cuts.clip(i);
        if (clip.hasLoop())
            jobs.append(Job{source, name, i + 1, a.label, clip.loop.first, clip.loop.last, true});
        else
            jobs.append(Job{source, name, i + 1, a.label, clip.first, clip.last, false});
    }
}

} // namespace

QString ClipExporter::sanitize(const QString &name)
{
    QString out;
    out.reserve(name.size());
    for (const QChar c : name) {
        const bool safe = c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_') || c == QLatin1Char('.');
        out.append(safe ? c : QLatin1Char('_'));
    }
    return out;
}

QString ClipExporter::fileName(const QString &nameTemplate, const QString &takeName, int clipIndex, const QString &label,
                               int start, int end, const QString &suffix)
{
    static const QRegularExpression placeholder(QStringLiteral("\\{(take|index|label|start|end|frames)(?::(\\d{1,2}))?\\}"));
    QString out;
    qsizetype pos = 0;
    auto it = placeholder.globalMatch(nameTemplate);
    while (it.hasNext()) {
        const QRegularExpressionMatch m = it.next();
        out += sanitize(nameTemplate.mid(pos, m.capturedStart() - pos));
        const QString key = m.captured(1);
        const int width = m.captured(2).isEmpty() ? 0 : m.captured(2).toInt();
        auto number = [&](int v) { return QStringLiteral("%1").arg(v, width, 10, QLatin1Char('0')); };
        if (key == QLatin1String("take"))
            out += sanitize(takeName);
        else if (key == QLatin1String("index"))
            out += number(clipIndex);
        else if (key == QLatin1String("label"))
            out += sanitize(label.trimmed());
        else if (key == QLatin1String("start"))
            out += number(start);
        else if (key == QLatin1String("end"))
            out += number(end);
        else
            out += number(end - start + 1);
        pos = m.capturedEnd();
    }
    out += sanitize(nameTemplate.mid(pos));
    // An empty placeholder must not leave "a__b" or a trailing "_".
    static const QRegularExpression repeats(QStringLiteral("([_\\-.])[_\\-.]+"));
    out.replace(repeats, QStringLiteral("\\1"));
    while (!out.isEmpty() && (out.endsWith(QLatin1Char('_')) || out.endsWith(QLatin1Char('-')) || out.endsWith(QLatin1Char('.'))))
        out.chop(1);
    while (!out.isEmpty() && (out.startsWith(QLatin1Char('_')) || out.startsWith(QLatin1Char('.'))))
        out.remove(0, 1);
    if (out.isEmpty())
        out = QStringLiteral("clip_%1").arg(clipIndex, 2, 10, QLatin1Char('0'));
    return out.left(200) + QLatin1Char('.') + suffix;
}

bool ClipExporter::writeManifest(const QList<ExportedClip> &clips, const QString &outDir, ExportResult &result)
{
    const QDir dir(outDir);
    QJsonArray array;
    QString csv = QStringLiteral("take,clipIndex,label,start,end,frames,seconds,file\n");
    for (const ExportedClip &c : clips) {
        QJsonObject o;
        o.insert(QStringLiteral("take"), c.take);
        o.insert(QStringLiteral("clipIndex"), c.clipIndex);
        o.insert(QStringLiteral("label"), c.label);
        o.insert(QStringLiteral("start"), c.start);
        o.insert(QStringLiteral("end"), c.end);
        o.insert(QStringLiteral("frames"), c.frames);
        o.insert(QStringLiteral("seconds"), c.seconds);
        o.insert(QStringLiteral("file"), c.file);
        if (!c.animation.isEmpty())
            o.insert(QStringLiteral("animation"), c.animation);
        o.insert(QStringLiteral("format"), c.format);
        o.insert(QStringLiteral("loop"), c.loop);
        o.insert(QStringLiteral("seamBlendFrames"), c.seamBlendFrames);
        array.append(o);
        csv += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8\n")
                   .arg(csvField(c.take)).arg(c.clipIndex).arg(csvField(c.label)).arg(c.start).arg(c.end).arg(c.frames)
                   .arg(QString::number(c.seconds, 'f', 6), csvField(c.file));
    }
    QJsonObject root;
    root.insert(QStringLiteral("generator"), QStringLiteral("MocapCut " MOCAPCUT_VERSION));
    // The folder's format; "mixed" when BVH and glTF exports share it (each clip names its own).
    QString format = clips.isEmpty() ? QStringLiteral("bvh") : clips.first().format;
    for (const ExportedClip &c : clips)
        if (c.format != format)
            format = QStringLiteral("mixed");
    root.insert(QStringLiteral("format"), format);
    root.insert(QStringLiteral("clips"), array);
    const QList<QPair<QString, QByteArray>> files{
        {dir.absoluteFilePath(QStringLiteral("manifest.json")), QJsonDocument(root).toJson(QJsonDocument::Indented)},
        {dir.absoluteFilePath(QStringLiteral("manifest.csv")), csv.toUtf8()}};
    for (const auto &[path, data] : files) {
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
            result.error = QCoreApplication::translate("ClipExporter", "Cannot write %1: %2").arg(QDir::toNativeSeparators(path), f.errorString());
            return false;
        }
    }
    result.manifestJson = files[0].first;
    result.manifestCsv = files[1].first;
    return true;
}

bool ClipExporter::readManifest(const QString &outDir, QList<ExportedClip> &clips)
{
    clips.clear();
    QFile f(QDir(outDir).absoluteFilePath(QStringLiteral("manifest.json")));
    if (!f.exists())
        return true;
    if (!isRegularFile(f.fileName()) || !f.open(QIODevice::ReadOnly))
        return false;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    const QJsonObject root = doc.object();
    if (!root.value(QStringLiteral("generator")).toString().startsWith(QLatin1String("MocapCut")) || !root.value(QStringLiteral("clips")).isArray())
        return false;
    for (const QJsonValue &v : root.value(QStringLiteral("clips")).toArray()) {
        const QJsonObject o = v.toObject();
        ExportedClip c;
        c.take = o.value(QStringLiteral("take")).toString();
        c.clipIndex = o.value(QStringLiteral("clipIndex")).toInt();
        c.label = o.value(QStringLiteral("label")).toString();
        c.start = o.value(QStringLiteral("start")).toInt();
        c.end = o.value(QStringLiteral("end")).toInt();
        c.frames = o.value(QStringLiteral("frames")).toInt();
        c.seconds = o.value(QStringLiteral("seconds")).toDouble();
        c.file = o.value(QStringLiteral("file")).toString();
        c.animation = o.value(QStringLiteral("animation")).toString();
        c.loop = o.value(QStringLiteral("loop")).toBool();
        c.seamBlendFrames = o.value(QStringLiteral("seamBlendFrames")).toInt();
        c.format = o.value(QStringLiteral("format")).toString(root.value(QStringLiteral("format")).toString(QStringLiteral("bvh")));
        // A file name from the manifest must stay inside the folder.
        if (c.file.isEmpty() || c.file.contains(QLatin1Char('/')) || c.file.contains(QLatin1Char('\\')))
            continue;
        clips.append(c);
    }
    return true;
}

ExportResult ClipExporter::exportTake(const Take &take, const QString &takeName, const CutList &cuts,
                                      const QString &outDir, const ExportOptions &options)
{
    return exportTakes({ExportSource{&take, takeName, &cuts, {}}}, outDir, options);
}

ExportResult ClipExporter::exportTakes(const std::vector<ExportSource> &takes, const QString &outDir,
                                       const ExportOptions &options, const ExportProgress &progress)
{
    QList<Job> jobs;
    for (size_t i = 0; i < takes.size(); ++i)
        addClips(jobs, static_cast<int>(i), takes[i].name, *takes[i].cuts, options);
    return run(takes, jobs, outDir, options, progress);
}

ExportResult ClipExporter::exportRange(const Take &take, const QString &takeName, int first, int last, const QString &label,
                                       const QString &outDir, const ExportOptions &options)
{
    return run({ExportSource{&take, takeName, nullptr, {}}}, {Job{0, takeName, 1, label, first, last, false}}, outDir, options);
}

ExportResult ClipExporter::exportClip(const Take &take, const QString &takeName, const Clip &clip, const QString &outDir,
                                      const ExportOptions &options)
{
    const bool loop = clip.hasLoop();
    return run({ExportSource{&take, takeName, nullptr, {}}},
               {Job{0, takeName, 1, clip.label, loop ? clip.loop.first : clip.first, loop ? clip.loop.last : clip.last, loop}},
               outDir, options);
}

} // namespace mocapcut
