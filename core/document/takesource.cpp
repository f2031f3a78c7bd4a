// SPDX-License-Identifier: GPL-3.0-or-later
#include "takesource.h"

#include "analysis/detector.h"
#include "analysis/featureextractor.h"
#include "io/sha256.h"
#include "io/takereader.h"
#include "document/libraryoutput.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace mocapcut {

std::shared_ptr<const FeatureSignal> featuresForTake(const Take &take, const std::optional<BoneMapNames> &boneMapOverride,
                                                     QString *message, const ProgressCallback &progress)
{
    const BoneMapResult map = boneMapOverride ? boneMapFromNames(take.skeleton, *boneMapOverride)
                                              : detectBoneMap(take.skeleton);
    if (!map.ok()) {
        if (message)
            *message = map.message;
        return nullptr;
    }
    auto features = std::make_shared<FeatureSignal>();
    QString why;
    if (!computeFeatures(take, map.map, *features, &why, progress)) {
        if (message)
            *message = why;
        return nullptr;
    }
    return features;
}

namespace {
std::shared_ptr<const DetectionOutput> detectOn(const FeatureSignal *features, const DetectionParams &params, const CutList &cuts)
{
    if (!features)
        return nullptr;
    // The library's proposals were saved with the take; the chart shows them as they are.
    if (params.method == QLatin1String(kLibraryMethodId))
        return libraryOutputOf(*features, params.cutoffHz, cuts);
    const Detector *detector = Detector::find(params.method);
    if (!detector)
        return nullptr;
    return std::make_shared<const DetectionOutput>(detector->detect(*features, params));
}
}

TakeData takeWithSource(const TakeData &recorded, const QString &path, const QByteArray &sha, int frames)
{
    TakeData d;
    d.name = recorded.name.isEmpty() ? QFileInfo(path).completeBaseName() : recorded.name;
    d.params = recorded.params;
    d.boneMapOverride = recorded.boneMapOverride;
    d.cuts = recorded.cuts;
    d.proposal = recorded.proposal; // what was proposed then, even for a changed source
    d.editedMs = recorded.editedMs;
    QStringList changes;
    if (!recorded.source.sha256.isEmpty() && recorded.source.sha256 != sha)
        changes << QCoreApplication::translate("ProjectLoader", "its contents differ from when the project was saved (SHA-256)");
    if (recorded.source.frameCount > 0 && recorded.source.frameCount != frames)
        changes << QCoreApplication::translate("ProjectLoader", "it has %1 frames instead of %2")
                       .arg(frames).arg(recorded.source.frameCount);
    if (d.cuts.frameCount() == 0 && recorded.source.frameCount == 0)
        d.cuts = CutList(frames);
    const int dropped = d.cuts.setFrameCount(frames);
    // Suggestions beyond a shorter source go; one reaching past its end is clipped to it.
    for (const SuggestedLabel &g : recorded.suggestions)
        if (g.first <= frames - 1)
            d.suggestions.push_back({g.first, std::min(g.last, frames - 1), g.label, g.confidence});
    // Dismissals by clip frames: one past a shorter source's end no longer names its clip.
    for (const DismissedSuggestion &g : recorded.dismissed)
        if (g.last <= frames - 1)
            d.dismissed.push_back(g);
    if (dropped > 0)
        changes << QCoreApplication::translate("ProjectLoader", "%n cut(s) beyond its last frame were dropped", nullptr, dropped);
    d.source.absolutePath = QFileInfo(path).absoluteFilePath();
    d.source.relativePath = recorded.source.relativePath;
    d.source.animation = recorded.source.animation;
    d.source.sha256 = sha;
    d.source.frameCount = frames;
    if (!changes.isEmpty()) {
        d.source.state = SourceState::Changed;
        d.source.stateMessage = QCoreApplication::translate("ProjectLoader", "%1 has changed: %2")
                                    .arg(QDir::toNativeSeparators(d.source.absolutePath),
                                         changes.join(QCoreApplication::translate("ProjectLoader", "; ")));
    }
    return d;
}

bool loadSource(const QString &path, const TakeData &recorded, TakeData &out, LoadError &error,
                const ProgressCallback &progress)
{
    Take take;
    // Reading dominates; leave the last 10 % of the progress range to the features.
    ProgressCallback readProgress;
    if (progress)
        readProgress = [&](qint64 done, qint64 total) { return progress(total > 0 ? done * 900 / total : 0, 1000); };
    // The reader hashes the bytes it parses on a second thread, overlapped with the parse.
    QByteArray sha;
    if (!readTake(path, take, error, readProgress, {}, &sha, recorded.source.animation))
        return false;
    QString hashError;
    if (sha.isEmpty())
        sha = sha256OfFile(path, &hashError);
    if (sha.isEmpty()) {
        error.file = path;
        error.message = QCoreApplication::translate("ProjectLoader", "Cannot read %1: %2").arg(path, hashError);
        return false;
    }
    const int frames = take.motion.frameCount();
    TakeData d = takeWithSource(recorded, path, sha, frames);
    QString featureMessage;
    ProgressCallback featureProgress;
    if (progress)
        featureProgress = [&](qint64 done, qint64 total) { return progress(900 + (total > 0 ? done * 100 / total : 0), 1000); };
    d.features = featuresForTake(take, d.boneMapOverride, &featureMessage, featureProgress);
    if (!d.features && featureMessage.isEmpty()) {
        error.file = path;
        error.cancelled = true;
        return false;
    }
    d.featureMessage = featureMessage;
    d.detection = detectOn(d.features.get(), d.params, d.cuts);
    d.frameTime = take.motion.frameTime();
    d.take = std::move(take);
    out = std::move(d);
    return true;
}

bool loadNewTake(const QString &path, TakeData &out, LoadError &error, bool detect, const ProgressCallback &progress,
                 const DetectionParams &params, const std::optional<BoneMapNames> &boneMapOverride, int animation)
{
    TakeData recorded;
    recorded.params = params;
    recorded.boneMapOverride = boneMapOverride;
    recorded.source.animation = animation;
    if (!loadSource(path, recorded, out, error, progress))
        return false;
    if (detect && out.detection) {
        out.cuts = out.cuts.withCandidates(out.detection->candidates);
        // The library's proposal needs the project: it is recorded when it is applied.
        if (Detector::find(out.params.method))
            out.proposal = ProposalRecord::ofCandidates(out.params.method, out.cuts, {}, out.frameTime);
    }
    return true;
}

bool loadNewTakes(const QString &path, std::vector<TakeData> &out, LoadError &error, bool detect,
                  const ProgressCallback &progress, const DetectionParams &params,
                  const std::optional<BoneMapNames> &boneMapOverride, const std::function<bool(int)> &wanted)
{
    out.clear();
    QStringList names;
    if (!takeAnimations(path, names, error))
        return false;
    const qint64 total = qint64(names.size()) * 1000;
    for (int a = 0; a < names.size(); ++a) {
        if (wanted && !wanted(a))
            continue;
        ProgressCallback animationProgress;
        if (progress)
            animationProgress = [&, a](qint64 done, qint64 all) { return progress(a * 1000 + (all > 0 ? done * 1000 / all : 0), total); };
        TakeData data;
        if (!loadNewTake(path, data, error, detect, animationProgress, params, boneMapOverride, a))
            return false;
        data.name = takeDisplayName(path, names, a);
        out.push_back(std::move(data));
    }
    return true;
}

} // namespace mocapcut
