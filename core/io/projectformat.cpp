// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectformat.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <functional>
#include <vector>

namespace mocapcut {
namespace ProjectFormat {

namespace {

/** v1 -> v2: the single "take" becomes the first entry of "takes"; cut frames become confirmed cuts. */
bool migrate1to2(QJsonObject &root, QString *error)
{
    const QJsonValue takeValue = root.value(QStringLiteral("take"));
    if (!takeValue.isObject()) {
        *error = QCoreApplication::translate("ProjectFormat", "version 1 file without a \u201ctake\u201d object");
        return false;
    }
    const QJsonObject v1 = takeValue.toObject();
    QJsonObject take;
    const QString source = v1.value(QStringLiteral("source")).toString();
    take.insert(QStringLiteral("name"), v1.value(QStringLiteral("name")).toString());
    QJsonObject src;
    src.insert(QStringLiteral("relative"), source);
    src.insert(QStringLiteral("absolute"), QString());
    src.insert(QStringLiteral("sha256"), QString());
    src.insert(QStringLiteral("frameCount"), v1.value(QStringLiteral("frames")));
    take.insert(QStringLiteral("source"), src);
    take.insert(QStringLiteral("boneMap"), QJsonValue::Null);
    // Version 1 stored no detection settings; leaving "detection" out gives the reader's defaults.
    QJsonArray cuts;
    for (const QJsonValue &f : v1.value(QStringLiteral("cuts")).toArray()) {
        QJsonObject cut;
        cut.insert(QStringLiteral("frame"), f);
        cut.insert(QStringLiteral("state"), QStringLiteral("confirmed"));
        cuts.append(cut);
    }
    take.insert(QStringLiteral("cuts"), cuts);
    if (v1.contains(QStringLiteral("labels"))) {
        QJsonArray clips;
        for (const QJsonValue &l : v1.value(QStringLiteral("labels")).toArray()) {
            QJsonObject clip;
            clip.insert(QStringLiteral("label"), l);
            clip.insert(QStringLiteral("excluded"), false);
            clips.append(clip);
        }
        take.insert(QStringLiteral("clips"), clips);
    }
    root.remove(QStringLiteral("take"));
    root.insert(QStringLiteral("takes"), QJsonArray{take});
    root.insert(QStringLiteral("labels"), QJsonArray());
    root.insert(QStringLiteral("formatVersion"), 2);
    return true;
}

/**
 * Sets formatVersion to version and applies upgrade to every take object of root (the steps
 * from version 2 on add per-take fields). Entries that are not objects, or takes that are not
 * an array, are left for the reader, which reports them with their position.
 */
bool upgradeTakes(QJsonObject &root, int version, const std::function<void(QJsonObject &)> &upgrade)
{
    const QJsonValue takesValue = root.value(QStringLiteral("takes"));
    root.insert(QStringLiteral("formatVersion"), version);
    if (!takesValue.isArray())
        return true;
    QJsonArray takes = takesValue.toArray();
    for (int i = 0; i < takes.size(); ++i) {
        if (!takes[i].isObject())
            continue;
        QJsonObject take = takes[i].toObject();
        upgrade(take);
        takes[i] = take;
    }
    root.insert(QStringLiteral("takes"), takes);
    return true;
}

/** v2 -> v3: takes remember rejected candidates; a version 2 file rejected none. */
bool migrate2to3(QJsonObject &root, QString *)
{
    return upgradeTakes(root, 3, [](QJsonObject &take) { take.insert(QStringLiteral("rejected"), QJsonArray()); });
}

/** v3 -> v4: takes keep the label suggestions of the library detector; a version 3 file had none. */
bool migrate3to4(QJsonObject &root, QString *)
{
    return upgradeTakes(root, 4, [](QJsonObject &take) { take.insert(QStringLiteral("suggestions"), QJsonArray()); });
}

/** v4 -> v5: clips may have a loop range; a version 4 file has none. */
bool migrate4to5(QJsonObject &root, QString *)
{
    return upgradeTakes(root, 5, [](QJsonObject &take) {
        const QJsonValue clipsValue = take.value(QStringLiteral("clips"));
        if (!clipsValue.isArray())
            return; // optional; a wrong type is reported by the reader
        QJsonArray clips = clipsValue.toArray();
        for (int c = 0; c < clips.size(); ++c) {
            if (!clips[c].isObject())
                continue;
            QJsonObject clip = clips[c].toObject();
            clip.insert(QStringLiteral("loop"), QJsonValue::Null);
            clips[c] = clip;
        }
        take.insert(QStringLiteral("clips"), clips);
    });
}

/** v5 -> v6: takes keep what was proposed for them; a version 5 file kept no record. */
bool migrate5to6(QJsonObject &root, QString *)
{
    return upgradeTakes(root, 6, [](QJsonObject &take) { take.insert(QStringLiteral("proposal"), QJsonValue::Null); });
}

} // namespace

bool migrate(QJsonObject &root, int fromVersion, QString *error)
{
    // steps[i] upgrades version i + 1 to i + 2. Append new steps; never edit old ones.
    static const std::vector<std::function<bool(QJsonObject &, QString *)>> steps{migrate1to2, migrate2to3, migrate3to4, migrate4to5, migrate5to6};
    for (int v = fromVersion; v < kCurrentVersion; ++v) {
        if (!steps[static_cast<size_t>(v - 1)](root, error))
            return false;
    }
    return true;
}

} // namespace ProjectFormat
} // namespace mocapcut
