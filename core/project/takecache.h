// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/featurecachefile.h"
#include "model/takedata.h"
#include "retrieval/featuresequence.h"
#include "retrieval/labellibrary.h"

#include <QByteArray>
#include <QString>

#include <memory>
#include <optional>

namespace mocapcut {

/**
 * The feature cache of a take: what the library-wide work needs of it (bone angles, the
 * similarity search's down-sampled sequence, the library detector's samples) so that a
 * project of a thousand takes opens, lists, searches and detects without parsing BVH.
 * One file per take and bone map, named by the source's SHA-256 and a key of the bone map,
 * in a folder next to the project or in the user's cache folder.
 */
enum class CacheLocation {
    BesideProject, ///< PROJECT.mocapcut-cache/ next to the project file (travels with it)
    UserCache      ///< QStandardPaths::CacheLocation/features (shared by every project)
};

/** Sections of the cache file (their meaning; featurecachefile.h is the container). */
namespace cachesection {
constexpr quint32 kAngles = 1;       ///< float frameCount x 8
constexpr quint32 kQ = 2;            ///< float frameCount
constexpr quint32 kBoneMap = 3;      ///< the resolved BoneMap (joint indices, style)
constexpr quint32 kSequence = 4;     ///< SequencePreparer::downsample() at the default options
constexpr quint32 kLabelSamples = 5; ///< LabelLibrary::samplesOf()
constexpr quint32 kSplitPoints = 6;  ///< LabelSamples::splitPoints (absent in older caches)
constexpr quint32 kBoneLengths = 7;  ///< LabelSamples::boneLengths, float x 9 (absent in older caches)
constexpr quint32 kChangePointRatios = 8; ///< LabelSamples::changePointRatios (absent in older caches)
}

/** Which parts of a cache file to read besides the header. */
enum CachePart { CacheHeaderOnly = 0, CacheFeatures = 1, CacheSequence = 2, CacheLabelSamples = 4 };

/** What a cache file gave. */
struct CachedTake {
    FeatureCacheHeader header;
    std::shared_ptr<const FeatureSignal> features; ///< with CacheFeatures; null when the take has none
    FeatureSequence sequence;                      ///< with CacheSequence; length 0 when none
    std::shared_ptr<const LabelSamples> labelSamples; ///< with CacheLabelSamples; null when none
};

/** The folder of the caches of the project at projectPath. */
QString featureCacheDir(const QString &projectPath, CacheLocation location);
/** The location the editor's setting chose (BesideProject when not set). */
CacheLocation cacheLocationSetting();
void setCacheLocationSetting(CacheLocation location);

/** Hex key of a bone map: "auto" for the automatic one, else a digest of the override's joint names. */
QByteArray boneMapKey(const std::optional<BoneMapNames> &boneMapOverride);
/**
 * The key of a take's cache besides its source's SHA-256: boneMapKey() of its override, and
 * the animation when the file holds several (each is a take of its own, same SHA-256).
 */
QByteArray cacheKeyOf(const TakeData &take);
/** dir/SHA-KEY.mcfc */
QString cacheFilePath(const QString &dir, const QByteArray &sha256, const QByteArray &mapKey);

/**
 * Size and modification time of the source now, to compare with a header's; false when the
 * file is not there.
 */
bool sourceStamp(const QString &path, qint64 &size, qint64 &modifiedMs);

/**
 * The cache content of a loaded take (data.take and data.features set, data.source.sha256
 * the hash of the file): computes the bone directions, the down-sampled sequence and the
 * library samples, then writes file through QSaveFile. On a worker thread; false with *why.
 */
bool writeTakeCache(const QString &file, const TakeData &data, QString *why);

/**
 * Reads file: checks the container, that the header's key is (sha256, mapKey), and reads
 * the parts asked for. false with *why (untranslated, for the log) when the file is missing,
 * broken, stale or foreign: the caller rebuilds it.
 */
bool readTakeCache(const QString &file, const QByteArray &sha256, const QByteArray &mapKey, int parts, CachedTake &out,
                   QString *why);

/** Same, from the bytes of a file (the fuzz target); no key check when sha256 is empty. */
bool readTakeCacheBytes(const QByteArray &bytes, const QByteArray &sha256, const QByteArray &mapKey, int parts,
                        CachedTake &out, QString *why);

/** Rewrites file with a new source stamp (the source was touched or copied but its bytes are the same). */
bool restampTakeCache(const QString &file, const QString &sourcePath, QString *why);

} // namespace mocapcut
