// SPDX-License-Identifier: GPL-3.0-or-later
#include "gltfwriter.h"

#include "channelpose.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QSaveFile>
#include <QSet>
#include <QtEndian>
#include <cmath>
#include <cstring>

namespace mocapcut {

namespace {

constexpr int kFloat = 5126;       // glTF componentType FLOAT

/** The binary chunk under construction, with one bufferView + accessor per array. */
class BinaryBuilder {
public:
    int addFloats(const std::vector<float> &values, const char *type, int count, QJsonArray *minimum = nullptr,
                  QJsonArray *maximum = nullptr)
    {
        QJsonObject view;
        view.insert(QStringLiteral("buffer"), 0);
        view.insert(QStringLiteral("byteOffset"), mData.size());
        view.insert(QStringLiteral("byteLength"), qint64(values.size() * sizeof(float)));
        for (float v : values) {
            quint32 bits = 0;
            std::memcpy(&bits, &v, 4);
            bits = qToLittleEndian(bits);
            mData.append(reinterpret_cast<const char *>(&bits), 4);
        }
        mViews.append(view);
        QJsonObject accessor;
        accessor.insert(QStringLiteral("bufferView"), mViews.size() - 1);
        accessor.insert(QStringLiteral("componentType"), kFloat);
        accessor.insert(QStringLiteral("count"), count);
        accessor.insert(QStringLiteral("type"), QLatin1String(type));
        if (minimum)
            accessor.insert(QStringLiteral("min"), *minimum);
        if (maximum)
            accessor.insert(QStringLiteral("max"), *maximum);
        mAccessors.append(accessor);
        return static_cast<int>(mAccessors.size()) - 1;
    }
    const QByteArray &data() const { return mData; }
    const QJsonArray &views() const { return mViews; }
    const QJsonArray &accessors() const { return mAccessors; }

private:
    QByteArray mData;
    QJsonArray mViews;
    QJsonArray mAccessors;
};

QJsonArray vec(const Eigen::Vector3d &v) { return {v.x(), v.y(), v.z()}; }

QJsonObject animation(const Skeleton &skeleton, const Motion &motion, const GltfClip &clip, const QString &name,
                      BinaryBuilder &bin)
{
    const int frames = clip.last - clip.first + 1;
    std::vector<float> times(static_cast<size_t>(frames));
    for (size_t f = 0; f < times.size(); ++f)
        times[f] = static_cast<float>(static_cast<double>(f) * motion.frameTime());
    QJsonArray tMin{double(times.front())}, tMax{double(times.back())};
    const int input = bin.addFloats(times, "SCALAR", frames, &tMin, &tMax);

    QJsonArray samplers, channels;
    auto addTrack = [&](int node, const char *path, const std::vector<float> &values, const char *type) {
        QJsonObject sampler;
        sampler.insert(QStringLiteral("input"), input);
        sampler.insert(QStringLiteral("output"), bin.addFloats(values, type, frames));
        sampler.insert(QStringLiteral("interpolation"), QStringLiteral("LINEAR"));
        samplers.append(sampler);
        QJsonObject target;
        target.insert(QStringLiteral("node"), node);
        target.insert(QStringLiteral("path"), QLatin1String(path));
        QJsonObject channel;
        channel.insert(QStringLiteral("sampler"), samplers.size() - 1);
        channel.insert(QStringLiteral("target"), target);
        channels.append(channel);
    };
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint &joint = skeleton.joint(j);
        if (hasRotationChannel(joint)) {
            std::vector<float> q;
            q.reserve(times.size() * 4);
            Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
            for (int f = clip.first; f <= clip.last; ++f) {
                Eigen::Quaterniond r = channelRotation(joint, motion.row(f));
                if (r.dot(previous) < 0) // the same rotation, on the side that interpolates the short way
                    r.coeffs() = -r.coeffs();
                previous = r;
                q.insert(q.end(), {float(r.x()), float(r.y()), float(r.z()), float(r.w())});
            }
            addTrack(j, "rotation", q, "VEC4");
        }
        if (hasPositionChannel(joint)) {
            std::vector<float> t;
            t.reserve(times.size() * 3);
            for (int f = clip.first; f <= clip.last; ++f) {
                const Eigen::Vector3d p = channelTranslation(joint, motion.row(f));
                t.insert(t.end(), {float(p.x()), float(p.y()), float(p.z())});
            }
            addTrack(j, "translation", t, "VEC3");
        }
    }
    QJsonObject a;
    a.insert(QStringLiteral("name"), name);
    a.insert(QStringLiteral("samplers"), samplers);
    a.insert(QStringLiteral("channels"), channels);
    return a;
}

void appendChunk(QByteArray &out, quint32 type, QByteArray data, char pad)
{
    while (data.size() % 4)
        data.append(pad);
    const quint32 header[2] = {qToLittleEndian(quint32(data.size())), qToLittleEndian(type)};
    out.append(reinterpret_cast<const char *>(header), sizeof(header));
    out.append(data);
}

} // namespace

QStringList GltfWriter::animationNames(const QList<GltfClip> &clips)
{
    QStringList out;
    QSet<QString> used;
    for (int i = 0; i < clips.size(); ++i) {
        QString name = clips[i].name.trimmed();
        if (name.isEmpty())
            name = QStringLiteral("clip %1").arg(i + 1);
        const QString base = name;
        for (int n = 2; used.contains(name); ++n)
            name = QStringLiteral("%1_%2").arg(base).arg(n);
        used.insert(name);
        out << name;
    }
    return out;
}

QByteArray GltfWriter::toGlb(const Skeleton &skeleton, const Motion &motion, const QList<GltfClip> &clips)
{
    BinaryBuilder bin;
    QJsonArray nodes, roots, jointList;
    Eigen::Matrix3Xd restWorld(3, skeleton.jointCount()); // column j: joint j's rest position
    QList<QJsonArray> children(skeleton.jointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int p = skeleton.joint(j).parent;
        if (p >= 0)
            children[p].append(j);
        else
            roots.append(j);
        restWorld.col(j) = skeleton.joint(j).offset + (p >= 0 ? Eigen::Vector3d(restWorld.col(p)) : Eigen::Vector3d::Zero());
    }
    std::vector<float> inverseBind;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        QJsonObject node;
        node.insert(QStringLiteral("name"), skeleton.joint(j).name);
        node.insert(QStringLiteral("translation"), vec(skeleton.joint(j).offset));
        if (!children.at(j).isEmpty())
            node.insert(QStringLiteral("children"), children.at(j));
        nodes.append(node);
        jointList.append(j);
        // Rest rotations are the identity, so the inverse bind matrix is a translation (column-major).
        const Eigen::Vector3d w = restWorld.col(j);
        inverseBind.insert(inverseBind.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-w.x()), float(-w.y()), float(-w.z()), 1});
    }
    QJsonObject skin;
    skin.insert(QStringLiteral("joints"), jointList);
    if (!roots.isEmpty())
        skin.insert(QStringLiteral("skeleton"), roots.first());
    skin.insert(QStringLiteral("inverseBindMatrices"), bin.addFloats(inverseBind, "MAT4", skeleton.jointCount()));

    QJsonArray animations;
    const QStringList names = animationNames(clips);
    for (int i = 0; i < clips.size(); ++i)
        animations.append(animation(skeleton, motion, clips[i], names[i], bin));

    QJsonObject asset;
    asset.insert(QStringLiteral("version"), QStringLiteral("2.0"));
    asset.insert(QStringLiteral("generator"), QStringLiteral("MocapCut " MOCAPCUT_VERSION));
    QJsonObject scene;
    scene.insert(QStringLiteral("nodes"), roots);
    QJsonObject buffer;
    buffer.insert(QStringLiteral("byteLength"), bin.data().size());
    QJsonObject root;
    root.insert(QStringLiteral("asset"), asset);
    root.insert(QStringLiteral("scene"), 0);
    root.insert(QStringLiteral("scenes"), QJsonArray{scene});
    root.insert(QStringLiteral("nodes"), nodes);
    root.insert(QStringLiteral("skins"), QJsonArray{skin});
    if (!animations.isEmpty())
        root.insert(QStringLiteral("animations"), animations);
    root.insert(QStringLiteral("buffers"), QJsonArray{buffer});
    root.insert(QStringLiteral("bufferViews"), bin.views());
    root.insert(QStringLiteral("accessors"), bin.accessors());

    QByteArray body;
    appendChunk(body, 0x4E4F534Au, QJsonDocument(root).toJson(QJsonDocument::Compact), ' ');
    appendChunk(body, 0x004E4942u, bin.data(), '\0');
    const quint32 header[3] = {qToLittleEndian(0x46546C67u), qToLittleEndian(2u), qToLittleEndian(quint32(12 + body.size()))};
    QByteArray out(reinterpret_cast<const char *>(header), sizeof(header));
    out.append(body);
    return out;
}

bool GltfWriter::writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion,
                           const QList<GltfClip> &clips, QString *error)
{
    for (const GltfClip &c : clips) {
        if (c.first < 0 || c.last >= motion.frameCount() || c.first > c.last) {
            if (error)
                *error = QCoreApplication::translate("GltfWriter", "frames %1 to %2 are outside the take (0 to %3)")
                             .arg(c.first).arg(c.last).arg(motion.frameCount() - 1);
            return false;
        }
    }
    const QByteArray data = toGlb(skeleton, motion, clips);
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
        if (error)
            *error = f.errorString();
        return false;
    }
    return true;
}

} // namespace mocapcut
