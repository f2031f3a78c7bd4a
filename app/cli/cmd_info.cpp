// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli info FILE: the structure of a take as JSON.
#include "clicommand.h"
#include "clitake.h"

#include "analysis/bonemap.h"
#include "io/takeformat.h"
#include "io/takereader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace mocapcut::cli {
namespace {

QString channelName(Channel c)
{
    switch (c) {
    case Channel::Xposition: return QStringLiteral("Xposition");
    case Channel::Yposition: return QStringLiteral("Yposition");
    case Channel::Zposition: return QStringLiteral("Zposition");
    case Channel::Xrotation: return QStringLiteral("Xrotation");
    case Channel::Yrotation: return QStringLiteral("Yrotation");
    case Channel::Zrotation: return QStringLiteral("Zrotation");
    }
    return {};
}

QJsonObject boneMapJson(const Skeleton &skeleton, const std::optional<BoneMapNames> &names)
{
    const BoneMapResult result = names ? boneMapFromNames(skeleton, *names) : detectBoneMap(skeleton);
    QJsonObject bones;
    for (int b = 0; b < kFeatureBoneCount; ++b) {
        const FeatureBone bone = static_cast<FeatureBone>(b);
        const BoneRef &ref = result.map.bone(bone);
        QJsonObject entry;
        if (ref.isValid()) {
            entry[QStringLiteral("from")] = skeleton.joint(ref.from).name;
            entry[QStringLiteral("to")] = skeleton.joint(ref.to).name;
        } else {
            entry[QStringLiteral("error")] = QCoreApplication::translate("Cli", "no joints found for the %1").arg(featureBoneName(bone));
        }
        bones[featureBoneId(bone)] = entry;
    }
    QJsonObject map;
    map[QStringLiteral("ok")] = result.ok();
    map[QStringLiteral("style")] = result.map.style;
    if (!result.ok())
        map[QStringLiteral("message")] = result.message;
    map[QStringLiteral("bones")] = bones;
    return map;
}

class InfoCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("info"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Print a take's joints, frames, frame time, channels, warnings and bone map as JSON.");
    }
    QString synopsis() const override { return QStringLiteral("FILE"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("FILE"), QCoreApplication::translate("Cli", "A take: %1 (the .asf of an .amc is found beside it).").arg(takeSuffixList()));
        addBoneMapOption(parser);
        addAnimationOption(parser);
    }
    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.size() != 1)
            return usageError(QCoreApplication::translate("Cli", "info needs exactly one FILE"));
        std::optional<BoneMapNames> boneMap;
        if (const int code = boneMapFromOptions(parser, boneMap))
            return code;
        int animation = 0;
        if (const int code = animationFromOptions(parser, animation))
            return code;
        const QString path = context.files.first();
        QStringList animations;
        LoadError listError;
        if (!takeAnimations(path, animations, listError)) {
            writeErr(listError.toString() + QLatin1Char('\n'));
            return ExitBadInput;
        }
        if (animation >= animations.size())
            return usageError(QCoreApplication::translate("Cli", "%1 has %n animation(s); --animation %2 is not one of them", nullptr,
                                                          int(animations.size()))
                                  .arg(path).arg(animation));
        Take take;
        if (!loadTake(path, take, animation))
            return ExitBadInput;

        QJsonArray joints;
        for (const Joint &j : take.skeleton.joints()) {
            QJsonObject o;
            o[QStringLiteral("name")] = j.name;
            o[QStringLiteral("parent")] = j.parent >= 0 ? QJsonValue(take.skeleton.joint(j.parent).name) : QJsonValue();
            QJsonArray channels;
            for (Channel c : j.channels)
                channels.append(channelName(c));
            o[QStringLiteral("channels")] = channels;
            o[QStringLiteral("offset")] = QJsonArray{tidy(j.offset.x()), tidy(j.offset.y()), tidy(j.offset.z())};
            o[QStringLiteral("endSite")] = j.isEndSite;
            joints.append(o);
        }
        QJsonObject out;
        out[QStringLiteral("file")] = path;
        out[QStringLiteral("format")] = take.formatName;
        out[QStringLiteral("frames")] = take.motion.frameCount();
        out[QStringLiteral("frameTime")] = take.motion.frameTime();
        out[QStringLiteral("channels")] = take.skeleton.channelCount();
        out[QStringLiteral("upAxis")] = take.upAxis == UpAxis::Z ? QStringLiteral("Z") : QStringLiteral("Y");
        out[QStringLiteral("joints")] = joints;
        out[QStringLiteral("warnings")] = QJsonArray::fromStringList(take.warnings);
        out[QStringLiteral("boneMap")] = boneMapJson(take.skeleton, boneMap);
        // Every animation of the file is a take of its own (in a project and with --animation).
        QJsonArray animationList;
        for (int a = 0; a < animations.size(); ++a)
            animationList.append(QJsonObject{{QStringLiteral("index"), a}, {QStringLiteral("name"), animations[a]},
                                             {QStringLiteral("take"), takeDisplayName(path, animations, a)}});
        out[QStringLiteral("animation")] = animation;
        out[QStringLiteral("animations")] = animationList;
        writeOut(QJsonDocument(out).toJson(QJsonDocument::Indented));
        return ExitOk;
    }
};

const CliRegistration<InfoCommand> registration;

} // namespace
} // namespace mocapcut::cli
