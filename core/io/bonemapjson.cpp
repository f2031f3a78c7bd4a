// SPDX-License-Identifier: GPL-3.0-or-later
#include "bonemapjson.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

namespace mocapcut {

QJsonObject boneMapToJson(const BoneMapNames &names)
{
    QJsonObject bm;
    for (size_t b = 0; b < names.size(); ++b) {
        const auto &pair = names[b];
        bm.insert(featureBoneId(static_cast<FeatureBone>(b)), QJsonArray{pair.first, pair.second});
    }
    return bm;
}

bool boneMapFromJson(const QJsonObject &object, BoneMapNames &names, QString *problem)
{
    // The {"from": ..., "to": ...} objects `mocapcut-cli info` prints are accepted too, so
    // its output can be edited into a bone-map file.
    const QJsonObject bones = object.contains(QStringLiteral("boneMap")) ? object.value(QStringLiteral("boneMap")).toObject()
                                                                          : object;
    const QJsonObject map = bones.contains(QStringLiteral("bones")) ? bones.value(QStringLiteral("bones")).toObject() : bones;
    for (size_t b = 0; b < names.size(); ++b) {
        const QString id = featureBoneId(static_cast<FeatureBone>(b));
        const QJsonValue v = map.value(id);
        QString from, to;
        if (v.isArray() && v.toArray().size() == 2 && v.toArray()[0].isString() && v.toArray()[1].isString()) {
            from = v.toArray()[0].toString();
            to = v.toArray()[1].toString();
        } else if (v.isObject() && v.toObject().value(QStringLiteral("from")).isString()
                   && v.toObject().value(QStringLiteral("to")).isString()) {
            from = v.toObject().value(QStringLiteral("from")).toString();
            to = v.toObject().value(QStringLiteral("to")).toString();
        } else {
            if (problem)
                *problem = QCoreApplication::translate("BoneMap", "%1: expected [\"fromJoint\", \"toJoint\"]").arg(id);
            return false;
        }
        names[b] = {from, to};
    }
    return true;
}

bool readBoneMapFile(const QString &path, BoneMapNames &names, LoadError &error)
{
    error = LoadError();
    error.file = path;
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        error.message = why;
        return false;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        error.message = QCoreApplication::translate("BoneMap", "cannot read the bone map: %1").arg(f.errorString());
        return false;
    }
    const QByteArray data = f.read(qint64(1) << 20);
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(data, &parse);
    if (parse.error != QJsonParseError::NoError) {
        // QJsonParseError gives a byte offset: turn it into the line and column users look for.
        const QByteArray before = data.left(parse.offset);
        error.line = int(before.count('\n')) + 1;
        error.column = int(parse.offset - (before.lastIndexOf('\n') + 1)) + 1;
        error.message = QCoreApplication::translate("BoneMap", "not a JSON bone map: %1").arg(parse.errorString());
        return false;
    }
    if (!doc.isObject()) {
        error.message = QCoreApplication::translate("BoneMap", "expected a JSON object of feature bones");
        return false;
    }
    QString problem;
    if (!boneMapFromJson(doc.object(), names, &problem)) {
        error.message = problem;
        return false;
    }
    return true;
}

} // namespace mocapcut
