// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipexporter.h"

#include "clipexportsteps.h"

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

#include <cmath>

namespace mocapcut {

namespace {

using clipexport::Job;

QString csvField(const QString &s)
{
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n'))
        && !s.contains(QLatin1Char('\r')))
        return s;
    QString q = s;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

/** The first job of each source and one past its last (jobs are in source order). */
std::vector<std::pair<qsizetype, qsizetype>> jobRanges(const QList<Job> &jobs, int sourceCount)
{
    std::vector<std::pair<qsizetype, qsizetype>> ranges;
    qsizetype next = 0;
    for (int source = 0; source < sourceCount; ++source) {
        const qsizetype begin = next;
        while (next < jobs.size() && jobs[next].source == source)
            ++next;
        ranges.emplace_back(begin, next);
    }
    return ranges;
}

/**
 * The steps of clipexport (clipexportsteps.h): plan every file name, refuse when a file would be
 * replaced without leave, then take by take: a take not in memory is read, its clips written,
 * and its motion dropped before the next one is read, so a library's export holds one such take
 * at a time. The manifest is written last, also when a take fails or progress stops the export.
 */
ExportResult run(const std::vector<ExportSource> &sources, const QList<Job> &jobs, const QString &outDir,
                 const ExportOptions &options, const ExportProgress &progress = {})
{
    ExportResult result;
    QDir dir(outDir);
    if (QFileInfo(outDir).isFile()) {
        result.error = QCoreApplication::translate("ClipExporter", "%1 is a file, not a folder: clips are exported into a folder.")
                           .arg(QDir::toNativeSeparators(outDir));
        return result;
    }
    if (!dir.mkpath(QStringLiteral("."))) {
        result.error = QCoreApplication::translate("ClipExporter", "Cannot create the folder %1.").arg(QDir::toNativeSeparators(outDir));
        return result;
    }
    const clipexport::FileLayout layout = clipexport::fileLayout(options);
    clipexport::FilePlan plan;
    result.error = clipexport::planFiles(sources, jobs, options, layout, plan);
    if (!result.ok())
        return result;
    QList<ExportedClip> kept; // manifest entries of earlier exports into this folder
    const bool manifestReadable = !options.writeManifest || ClipExporter::readManifest(outDir, kept);
    const QStringList conflicts = clipexport::conflictsOf(dir, plan, manifestReadable);
    if (!conflicts.isEmpty() && !options.overwrite) {
        result.conflicts = conflicts;
        result.error = clipexport::conflictMessage(dir, conflicts);
        return result;
    }

    const int sourceCount = static_cast<int>(sources.size());
    const auto ranges = jobRanges(jobs, sourceCount);
    Take loaded;
    for (int source = 0; source < sourceCount; ++source) {
        const auto [begin, end] = ranges[static_cast<size_t>(source)];
        if (begin < end) {
            const Take *take = clipexport::takeOf(sources[static_cast<size_t>(source)], loaded, result.error);
            if (take)
                result.error = clipexport::writeTakeClips(*take, jobs, begin, end, plan, dir, options, layout, result.clips);
            if (!result.ok())
                break;
        }
        if (progress && !progress(source + 1, sourceCount) && source + 1 < sourceCount) {
            result.cancelled = true;
            break;
        }
    }
    loaded = Take();
    if (options.writeManifest) {
        ExportResult written;
        if (!ClipExporter::writeManifest(clipexport::mergedManifest(kept, result.clips, plan.used, dir), outDir, written) && result.ok())
            result.error = written.error;
        result.manifestJson = written.manifestJson;
        result.manifestCsv = written.manifestCsv;
    }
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
        o.insert(QStringLiteral("seconds"), std::round(c.seconds * 1e6) / 1e6); // as the CSV: to the microsecond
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
    // Numbered as the take's clip list and exportTake() number it, so a clip exported on its own
    // gets the same file name and manifest entry as in a whole-take export.
    const int number = clip.index >= 0 ? clip.index + 1 : 1;
    return run({ExportSource{&take, takeName, nullptr, {}}},
               {Job{0, takeName, number, clip.label, loop ? clip.loop.first : clip.first, loop ? clip.loop.last : clip.last, loop}},
               outDir, options);
}

} // namespace mocapcut
