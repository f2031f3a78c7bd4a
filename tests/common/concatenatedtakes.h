// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Long takes made of the annotated CMU takes, at the feature level, exactly as
// scripts/make-concatenated.sh builds them as BVH: whole takes in a rotating order
// (13_29 13_30 14_14, 13_30 14_14 13_29, 14_14 13_29 13_30, ...), as many as bring the
// length nearest to the target; one T-pose row on top, the others' dropped; segments with the
// same label meeting at a join merged, cuts where the label changes.

#include "analysis/bonedirections.h"
#include "analysis/evaluation.h"
#include "detectortesthelpers.h"

#include <QString>
#include <QStringList>
#include <cmath>
#include <map>
#include <vector>

namespace mocapcut::testing {

/** An annotated take: its features and its ground truth (with segments). */
struct AnnotatedTake {
    FeatureSignal features;
    std::vector<float> directions; ///< computeBoneDirections()
    std::vector<float> boneLengths; ///< restBoneLengths()
    GroundTruth truth;
};

/** The three annotated CMU takes of tests/data, loaded once; empty names on failure. */
inline const std::map<QString, AnnotatedTake> &annotatedTakes(const QString &dataDir)
{
    static const std::map<QString, AnnotatedTake> takes = [&] {
        std::map<QString, AnnotatedTake> m;
        for (const char *t : {"13_29", "13_30", "14_14"}) {
            AnnotatedTake a;
            QString error;
            const auto gt = GroundTruth::readFile(dataDir + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"), &error);
            Take take;
            LoadError loadError;
            if (!gt || !readTake(dataDir + QStringLiteral("/cmu/bvh/") + QLatin1String(t) + QStringLiteral(".bvh"), take, loadError)) {
                qWarning("%s %s", qPrintable(error), qPrintable(loadError.toString()));
                continue;
            }
            const BoneMapResult map = detectBoneMap(take.skeleton);
            if (!map.ok() || !computeFeatures(take, map.map, a.features, &error)) {
                qWarning("%s", qPrintable(error));
                continue;
            }
            a.directions = computeBoneDirections(take, map.map);
            a.boneLengths = restBoneLengths(take, map.map);
            a.truth = *gt;
            m[QLatin1String(t)] = std::move(a);
        }
        return m;
    }();
    return takes;
}

/** The rotating order of make-concatenated.sh (cyclic shifts of `names`) for a length of `minutes`. */
inline QStringList concatenationParts(const std::map<QString, AnnotatedTake> &takes, double minutes,
                                      const QStringList &names = {QStringLiteral("13_29"), QStringLiteral("13_30"), QStringLiteral("14_14")})
{
    const double ft = takes.at(names[0]).features.frameTime;
    auto length = [&](const QString &t) { return takes.at(t).features.frameCount - 1; };
    QStringList seq;
    double total = 0;
    const int count = static_cast<int>(names.size());
    for (int r = 0; total * ft < minutes * 60 + 60; ++r)
        for (int k = 0; k < count; ++k) {
            seq << names[(r + k) % count];
            total += length(seq.back());
        }
    int best = 1;
    double sum = 0, bestSum = length(seq[0]);
    for (int k = 1; k <= seq.size(); ++k) {
        sum += length(seq[k - 1]);
        if (std::abs(sum * ft - minutes * 60) < std::abs(bestSum * ft - minutes * 60)) {
            best = k;
            bestSum = sum;
        }
    }
    return seq.mid(0, best);
}

/** The concatenated take (features) and its ground truth. */
inline AnnotatedTake concatenate(const std::map<QString, AnnotatedTake> &takes, const QStringList &parts)
{
    AnnotatedTake out;
    const FeatureSignal &first = takes.at(parts[0]).features;
    out.features.frameTime = first.frameTime;
    out.features.boneMap = first.boneMap;
    out.boneLengths = takes.at(parts[0]).boneLengths; // the performer of the first part
    out.features.angles.assign(first.angles.begin(), first.angles.begin() + kLimbBoneCount);
    out.features.q.assign(first.q.begin(), first.q.begin() + 1);
    const bool directions = !takes.at(parts[0]).directions.empty();
    if (directions)
        out.directions.assign(takes.at(parts[0]).directions.begin(), takes.at(parts[0]).directions.begin() + kBoneDirectionDims);
    int pos = 1;
    for (const QString &p : parts) {
        const AnnotatedTake &t = takes.at(p);
        out.features.angles.insert(out.features.angles.end(), t.features.angles.begin() + kLimbBoneCount, t.features.angles.end());
        out.features.q.insert(out.features.q.end(), t.features.q.begin() + 1, t.features.q.end());
        if (directions)
            out.directions.insert(out.directions.end(), t.directions.begin() + kBoneDirectionDims, t.directions.end());
        for (const GroundTruth::Segment &s : t.truth.segments) {
            const int a = pos + s.start - 1, b = pos + s.end - 1;
            auto &segs = out.truth.segments;
            if (!segs.empty() && segs.back().label == s.label && segs.back().end == a - 1)
                segs.back().end = b;
            else
                segs.push_back({a, b, s.label});
        }
        pos += t.features.frameCount - 1;
    }
    out.features.frameCount = pos;
    out.truth.take = parts.join(QLatin1Char('+'));
    out.truth.fps = std::round(1.0 / first.frameTime);
    out.truth.frames = pos;
    for (size_t i = 1; i < out.truth.segments.size(); ++i)
        out.truth.cuts.push_back(out.truth.segments[i].start);
    return out;
}

} // namespace mocapcut::testing
