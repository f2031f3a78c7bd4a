// SPDX-License-Identifier: GPL-3.0-or-later
#include "takecache.h"

#include "analysis/bonedirections.h"
#include "io/bonemapjson.h"
#include "io/filestamp.h"
#include "io/sha256.h"

#include <QDataStream>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSettings>
#include <QStandardPaths>

#include <cmath>

namespace mocapcut {

namespace {

constexpr char kLocationKey[] = "cache/location";

QByteArray streamBytes(const std::function<void(QDataStream &)> &write)
{
    QByteArray bytes;
    QDataStream s(&bytes, QIODevice::WriteOnly);
    s.setVersion(QDataStream::Qt_6_0);
    s.setByteOrder(QDataStream::LittleEndian);
    write(s);
    return bytes;
}

QByteArray boneMapBytes(const BoneMap &map)
{
    return streamBytes([&](QDataStream &s) {
        for (const BoneRef &b : map.bones)
            s << qint32(b.from) << qint32(b.to);
        s << map.style;
    });
}

bool boneMapFromBytes(const QByteArray &bytes, BoneMap &map)
{
    QDataStream s(bytes);
    s.setVersion(QDataStream::Qt_6_0);
    s.setByteOrder(QDataStream::LittleEndian);
    for (BoneRef &b : map.bones) {
        qint32 from = -1, to = -1;
        s >> from >> to;
        b.from = from;
        b.to = to;
    }
    s >> map.style;
    return s.status() == QDataStream::Ok && s.atEnd();
}

/** Small fixed fields first, then the floats: sample rate, dims, length, firstFrame, step, frameCount. */
QByteArray sequenceBytes(const FeatureSequence &seq, double sampleRate)
{
    QByteArray bytes = streamBytes([&](QDataStream &s) {
        s << sampleRate << qint32(seq.dims) << qint32(seq.length) << qint32(seq.firstFrame) << qint32(seq.step)
          << qint32(seq.frameCount);
    });
    return bytes + featurecache::pack(seq.values);
}

constexpr int kSequenceFixedBytes = 8 + 5 * 4;

bool sequenceFromBytes(const QByteArray &bytes, double sampleRate, FeatureSequence &seq, QString *why)
{
    if (bytes.size() < kSequenceFixedBytes) {
        *why = QStringLiteral("short sequence section");
        return false;
    }
    QDataStream s(QByteArray::fromRawData(bytes.constData(), kSequenceFixedBytes));
    s.setByteOrder(QDataStream::LittleEndian);
    double rate = 0.0;
    qint32 dims = 0, length = 0, first = 0, step = 0, frames = 0;
    s >> rate >> dims >> length >> first >> step >> frames;
    if (rate != sampleRate) {
        *why = QStringLiteral("sequence sampled at %1 Hz, not %2 Hz").arg(rate).arg(sampleRate);
        return false;
    }
    if (!featurecache::unpack(bytes.constData() + kSequenceFixedBytes, bytes.size() - kSequenceFixedBytes, seq.values)
        || dims != kLimbBoneCount || length < 0
        || seq.values.size() != static_cast<size_t>(length) * static_cast<size_t>(dims) || step < 1 || first < 0
        || frames < 0) {
        *why = QStringLiteral("inconsistent sequence section");
        return false;
    }
    seq.dims = dims;
    seq.length = length;
    seq.firstFrame = first;
    seq.step = step;
    seq.frameCount = frames;
    return true;
}

/** A frame list as the cache keeps it: a count, then the frames (qint32). */
void writeFrames(QDataStream &s, const std::vector<int> &frames)
{
    s << quint32(frames.size());
    for (int c : frames)
        s << qint32(c);
}

/** What writeFrames() wrote, each frame inside the take; false (why set) otherwise. */
bool readFrames(QDataStream &s, const FeatureCacheHeader &h, std::vector<int> &frames, const char *what, QString *why)
{
    quint32 count = 0;
    s >> count;
    if (s.status() != QDataStream::Ok || count > static_cast<quint32>(std::max(0, h.frameCount))) {
        *why = QStringLiteral("inconsistent %1").arg(QLatin1String(what));
        return false;
    }
    frames.resize(count);
    for (int &c : frames) {
        qint32 v = 0;
        s >> v;
        c = v;
    }
    if (s.status() != QDataStream::Ok) {
        *why = QStringLiteral("inconsistent %1").arg(QLatin1String(what));
        return false;
    }
    for (int c : frames)
        if (c < 0 || c >= h.frameCount) {
            *why = QStringLiteral("%1 out of range").arg(QLatin1String(what));
            return false;
        }
    return true;
}

QByteArray labelSamplesBytes(const LabelSamples &l)
{
    return streamBytes([&](QDataStream &s) {
        s << qint32(l.n) << qint32(l.skip) << qint32(l.step) << qint32(l.m) << l.frameTime;
        writeFrames(s, l.changePoints);
    }) + featurecache::pack(l.means);
}

bool labelSamplesFromBytes(const QByteArray &bytes, const FeatureCacheHeader &h, LabelSamples &l, QString *why)
{
    QDataStream s(bytes);
    s.setByteOrder(QDataStream::LittleEndian);
    qint32 n = 0, skip = 0, step = 0, m = 0;
    s >> n >> skip >> step >> m >> l.frameTime;
    if (!readFrames(s, h, l.changePoints, "library sample change points", why))
        return false;
    const qint64 used = s.device()->pos();
    if (s.status() != QDataStream::Ok || n < 0 || n > h.frameCount || skip < 0 || step < 1 || m < 0 || m > n
        || !featurecache::unpack(bytes.constData() + used, bytes.size() - used, l.means)
        || l.means.size() != static_cast<size_t>(m) * kBoneDirectionDims) {
        *why = QStringLiteral("inconsistent library samples");
        return false;
    }
    l.n = n;
    l.skip = skip;
    l.step = step;
    l.m = m;
    return true;
}

QByteArray framesBytes(const std::vector<int> &frames)
{
    return streamBytes([&](QDataStream &s) { writeFrames(s, frames); });
}

bool framesFromBytes(const QByteArray &bytes, const FeatureCacheHeader &h, std::vector<int> &frames, QString *why)
{
    QDataStream s(bytes);
    s.setByteOrder(QDataStream::LittleEndian);
    if (!readFrames(s, h, frames, "split points", why))
        return false;
    if (!s.atEnd()) {
        *why = QStringLiteral("inconsistent split points");
        return false;
    }
    return true;
}

/** count finite, non-negative floats (bone lengths, change-point ratios); what names them in why. */
bool nonNegativeFromBytes(const QByteArray &bytes, size_t count, const char *what, std::vector<float> &out, QString *why)
{
    if (!featurecache::unpack(bytes, out) || out.size() != count) {
        *why = QStringLiteral("inconsistent %1").arg(QLatin1String(what));
        return false;
    }
    for (float v : out)
        if (!(std::isfinite(v) && v >= 0.0f)) {
            *why = QStringLiteral("%1 out of range").arg(QLatin1String(what));
            return false;
        }
    return true;
}

bool readFrom(FeatureCacheReader &reader, const QByteArray &sha256, const QByteArray &mapKey, int parts, CachedTake &out,
              QString *why)
{
    QString reason;
    const FeatureCacheHeader &h = reader.header();
    if (!sha256.isEmpty() && (h.sourceSha256 != sha256 || h.boneMapKey != mapKey)) {
        if (why)
            *why = QStringLiteral("written for another source or bone map");
        return false;
    }
    CachedTake result;
    result.header = h;
    const bool hasFeatures = h.featureMessage.isEmpty();
    if ((parts & CacheFeatures) && hasFeatures) {
        QByteArray angles, q, map;
        auto f = std::make_shared<FeatureSignal>();
        if (!reader.section(cachesection::kAngles, angles, &reason) || !reader.section(cachesection::kQ, q, &reason)
            || !reader.section(cachesection::kBoneMap, map, &reason)) {
            if (why)
                *why = reason;
            return false;
        }
        if (!featurecache::unpack(angles, f->angles) || !featurecache::unpack(q, f->q) || !boneMapFromBytes(map, f->boneMap)
            || f->q.size() != static_cast<size_t>(h.frameCount) || f->angles.size() != f->q.size() * kLimbBoneCount) {
            if (why)
                *why = QStringLiteral("feature sections do not match %1 frames").arg(h.frameCount);
            return false;
        }
        f->frameCount = h.frameCount;
        f->frameTime = h.frameTime;
        result.features = std::move(f);
    }
    if ((parts & CacheSequence) && hasFeatures) {
        QByteArray bytes;
        if (!reader.section(cachesection::kSequence, bytes, &reason)
            || !sequenceFromBytes(bytes, SequenceOptions().sampleRate, result.sequence, &reason)) {
            if (why)
                *why = reason;
            return false;
        }
    }
    if ((parts & CacheLabelSamples) && hasFeatures) {
        QByteArray bytes;
        auto l = std::make_shared<LabelSamples>();
        if (!reader.section(cachesection::kLabelSamples, bytes, &reason) || !labelSamplesFromBytes(bytes, h, *l, &reason)) {
            if (why)
                *why = reason;
            return false;
        }
        if (reader.hasSection(cachesection::kBoneLengths)) {
            if (!reader.section(cachesection::kBoneLengths, bytes, &reason) || !nonNegativeFromBytes(bytes, size_t(kFeatureBoneCount), "bone lengths", l->boneLengths, &reason)) {
                if (why)
                    *why = reason;
                return false;
            }
        }
        if (reader.hasSection(cachesection::kChangePointRatios)) {
            if (!reader.section(cachesection::kChangePointRatios, bytes, &reason)
                || !nonNegativeFromBytes(bytes, l->changePoints.size(), "change-point ratios", l->changePointRatios, &reason)) {
                if (why)
                    *why = reason;
                return false;
            }
        }
        l->hasSplitPoints = reader.hasSection(cachesection::kSplitPoints);
        if (l->hasSplitPoints
            && (!reader.section(cachesection::kSplitPoints, bytes, &reason) || !framesFromBytes(bytes, h, l->splitPoints, &reason))) {
            if (why)
                *why = reason;
            return false;
        }
        result.labelSamples = std::move(l);
    }
    out = std::move(result);
    return true;
}

} // namespace

QString featureCacheDir(const QString &projectPath, CacheLocation location)
{
    const QFileInfo info(projectPath);
    if (location == CacheLocation::UserCache) {
        const QString base = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
        return QDir(base).filePath(QStringLiteral("features"));
    }
    return info.absoluteDir().filePath(info.fileName() + QStringLiteral("-cache"));
}

CacheLocation cacheLocationSetting()
{
    return QSettings().value(QLatin1String(kLocationKey)).toString() == QLatin1String("user") ? CacheLocation::UserCache
                                                                                              : CacheLocation::BesideProject;
}

void setCacheLocationSetting(CacheLocation location)
{
    QSettings().setValue(QLatin1String(kLocationKey),
                         location == CacheLocation::UserCache ? QStringLiteral("user") : QStringLiteral("project"));
}

QByteArray boneMapKey(const std::optional<BoneMapNames> &boneMapOverride)
{
    if (!boneMapOverride)
        return QByteArrayLiteral("auto");
    Sha256 h;
    h.addData(QJsonDocument(boneMapToJson(*boneMapOverride)).toJson(QJsonDocument::Compact));
    return h.resultHex().left(16);
}

QByteArray cacheKeyOf(const TakeData &take)
{
    const QByteArray key = boneMapKey(take.boneMapOverride);
    return take.source.animation > 0 ? key + "-a" + QByteArray::number(take.source.animation) : key;
}

QString cacheFilePath(const QString &dir, const QByteArray &sha256, const QByteArray &mapKey)
{
    return QDir(dir).filePath(QString::fromLatin1(sha256 + '-' + mapKey) + QStringLiteral(".mcfc"));
}

bool sourceStamp(const QString &path, qint64 &size, qint64 &modifiedMs)
{
    FileStamp stamp;
    if (!regularFileStamp(path, stamp))
        return false;
    size = stamp.size;
    modifiedMs = stamp.modifiedMs;
    return true;
}

bool writeTakeCache(const QString &file, const TakeData &data, QString *why)
{
    FeatureCacheHeader h;
    h.sourceSha256 = data.source.sha256;
    h.boneMapKey = cacheKeyOf(data);
    h.sourcePath = data.source.absolutePath;
    sourceStamp(h.sourcePath, h.sourceSize, h.sourceModifiedMs);
    h.frameCount = data.take.motion.frameCount();
    h.frameTime = data.take.motion.frameTime();
    FeatureCacheWriter writer;
    if (const FeatureSignal *f = data.features.get()) {
        writer.addSection(cachesection::kAngles, featurecache::pack(f->angles));
        writer.addSection(cachesection::kQ, featurecache::pack(f->q));
        writer.addSection(cachesection::kBoneMap, boneMapBytes(f->boneMap));
        const SequencePreparer preparer;
        writer.addSection(cachesection::kSequence, sequenceBytes(preparer.downsample(*f), preparer.options().sampleRate));
        const std::vector<float> directions = computeBoneDirections(data.take, f->boneMap);
        const LabelSamples samples = LabelLibrary::samplesOf(*f, directions, restBoneLengths(data.take, f->boneMap));
        writer.addSection(cachesection::kLabelSamples, labelSamplesBytes(samples));
        writer.addSection(cachesection::kSplitPoints, framesBytes(samples.splitPoints));
        writer.addSection(cachesection::kChangePointRatios, featurecache::pack(samples.changePointRatios));
        if (!samples.boneLengths.empty())
            writer.addSection(cachesection::kBoneLengths, featurecache::pack(samples.boneLengths));
    } else {
        // Never empty for a take without features: that is how a reader tells the two apart.
        h.featureMessage = data.featureMessage.isEmpty() ? QStringLiteral("no features") : data.featureMessage;
    }
    return writer.writeFile(file, h, why);
}

bool readTakeCache(const QString &file, const QByteArray &sha256, const QByteArray &mapKey, int parts, CachedTake &out,
                   QString *why)
{
    FeatureCacheReader reader;
    return reader.open(file, why) && readFrom(reader, sha256, mapKey, parts, out, why);
}

bool readTakeCacheBytes(const QByteArray &bytes, const QByteArray &sha256, const QByteArray &mapKey, int parts,
                        CachedTake &out, QString *why)
{
    FeatureCacheReader reader;
    return reader.openBytes(bytes, why) && readFrom(reader, sha256, mapKey, parts, out, why);
}

bool restampTakeCache(const QString &file, const QString &sourcePath, QString *why)
{
    FeatureCacheReader reader;
    if (!reader.open(file, why))
        return false;
    FeatureCacheHeader h = reader.header();
    h.sourcePath = QFileInfo(sourcePath).absoluteFilePath();
    if (!sourceStamp(h.sourcePath, h.sourceSize, h.sourceModifiedMs)) {
        if (why)
            *why = QStringLiteral("%1 is not there").arg(sourcePath);
        return false;
    }
    FeatureCacheWriter writer;
    for (quint32 id : {cachesection::kAngles, cachesection::kQ, cachesection::kBoneMap, cachesection::kSequence,
                       cachesection::kLabelSamples, cachesection::kSplitPoints, cachesection::kBoneLengths}) {
        QByteArray bytes;
        if (!reader.hasSection(id))
            continue;
        if (!reader.section(id, bytes, why))
            return false;
        writer.addSection(id, std::move(bytes));
    }
    return writer.writeFile(file, h, why);
}

} // namespace mocapcut
