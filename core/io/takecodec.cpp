// SPDX-License-Identifier: GPL-3.0-or-later
#include "takecodec.h"

#include <QDataStream>
#include <QIODevice>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace mocapcut {

namespace {
constexpr quint32 kMagic = 0x4D435431; // "MCT1"
}

QByteArray TakeCodec::encode(const Take &take)
{
    QByteArray bytes;
    QDataStream out(&bytes, QIODevice::WriteOnly);
    out.setVersion(QDataStream::Qt_6_4);
    out << kMagic << take.sourcePath << take.formatName << take.warnings << qint32(take.upAxis == UpAxis::Z ? 1 : 0);
    out << qint32(take.skeleton.jointCount());
    for (const Joint &j : take.skeleton.joints()) {
        out << j.name << qint32(j.parent) << j.offset.x() << j.offset.y() << j.offset.z() << j.isEndSite << j.endSiteNamed;
        out << qint32(j.channels.size());
        for (Channel c : j.channels)
            out << quint8(c);
    }
    out << qint32(take.motion.frameCount()) << qint32(take.motion.channelCount()) << take.motion.frameTime();
    // Appended as raw bytes (in chunks: writeRawData takes an int) so a long take costs one copy.
    const char *raw = reinterpret_cast<const char *>(take.motion.data().data());
    qint64 left = qint64(take.motion.data().size() * sizeof(float));
    while (left > 0) {
        const int chunk = int(std::min<qint64>(left, 1 << 30));
        out.writeRawData(raw, chunk);
        raw += chunk;
        left -= chunk;
    }
    return bytes;
}

bool TakeCodec::decode(const QByteArray &bytes, Take &out, const ReadLimits &limits)
{
    QDataStream in(bytes);
    in.setVersion(QDataStream::Qt_6_4);
    quint32 magic = 0;
    Take take;
    qint32 up = 0, joints = 0;
    in >> magic >> take.sourcePath >> take.formatName >> take.warnings >> up >> joints;
    if (in.status() != QDataStream::Ok || magic != kMagic || joints < 1 || joints > limits.maxJoints)
        return false;
    take.upAxis = up == 1 ? UpAxis::Z : UpAxis::Y;
    std::vector<Joint> list(static_cast<size_t>(joints));
    int i = 0; // the joint's index: its parent comes before it
    for (Joint &j : list) {
        qint32 parent = 0, channels = 0;
        in >> j.name >> parent >> j.offset.x() >> j.offset.y() >> j.offset.z() >> j.isEndSite >> j.endSiteNamed >> channels;
        if (in.status() != QDataStream::Ok || parent < -1 || parent >= i || channels < 0 || channels > 6 || !j.offset.allFinite())
            return false;
        j.parent = parent;
        for (int c = 0; c < channels; ++c) {
            quint8 ch = 0;
            in >> ch;
            if (ch > quint8(Channel::Zrotation))
                return false;
            j.channels.push_back(Channel(ch));
        }
        ++i;
    }
    take.skeleton = Skeleton(std::move(list));
    qint32 frames = 0, channels = 0;
    double frameTime = 0;
    in >> frames >> channels >> frameTime;
    if (in.status() != QDataStream::Ok || channels != take.skeleton.channelCount() || frames < 0 || frames > limits.maxFrames
        || qint64(frames) * channels > limits.maxValues || !(frameTime > 0) || !std::isfinite(frameTime))
        return false;
    const size_t values = size_t(frames) * size_t(channels);
    const qint64 at = in.device()->pos();
    if (size_t(bytes.size() - at) != values * sizeof(float))
        return false;
    std::vector<float> data(values);
    std::memcpy(data.data(), bytes.constData() + at, values * sizeof(float));
    for (float v : data)
        if (!std::isfinite(v))
            return false;
    take.motion.assign(std::move(data), frames, channels, frameTime);
    out = std::move(take);
    return true;
}

} // namespace mocapcut
