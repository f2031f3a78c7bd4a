// SPDX-License-Identifier: GPL-3.0-or-later
#include "fbxbinary.h"

#include <QCoreApplication>
#include <QtEndian>

#include <cstring>
#include <limits>
#include <type_traits>

namespace mocapcut {

namespace {

// The fixed header, file id, creation time and footer Blender's exporter writes: the FBX SDK
// checks the footer against the file id and creation time, so these go together.
constexpr char kMagic[] = "Kaydara FBX Binary  \0\x1a\0"; // 23 bytes, without the literal's own terminator
constexpr unsigned char kFooterId[16] = {0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66,
                                         0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e};
constexpr unsigned char kFooterMagic[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e,
                                            0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
constexpr quint32 kVersion = 7400;
constexpr int kSentinelLength = 13; // a null record: end offset, property count and length, name length all 0
constexpr int kCompressAbove = 128;  // bytes; smaller arrays are stored raw, as Autodesk's converter does

template <typename T>
void appendLittle(QByteArray &out, T v)
{
    v = qToLittleEndian(v);
    out.append(reinterpret_cast<const char *>(&v), sizeof v);
}

template <typename T>
QByteArray littleBytes(const std::vector<T> &v)
{
    QByteArray raw(static_cast<qsizetype>(v.size() * sizeof(T)), Qt::Uninitialized);
    char *p = raw.data();
    for (const T &x : v) {
        T le;
        if constexpr (std::is_floating_point_v<T>) {
            using Bits = std::conditional_t<sizeof(T) == 4, quint32, quint64>;
            Bits b;
            std::memcpy(&b, &x, sizeof b);
            b = qToLittleEndian(b);
            std::memcpy(&le, &b, sizeof b);
        } else {
            le = qToLittleEndian(x);
        }
        std::memcpy(p, &le, sizeof le);
        p += sizeof le;
    }
    return raw;
}

/** Some records need a null record even with properties and no children (Blender's exporter notes the same). */
bool alwaysSentinel(const QByteArray &name)
{
    return name == "AnimationStack" || name == "AnimationLayer";
}

void encodeNode(const FbxNode &node, bool isLast, QByteArray &out)
{
    const qsizetype start = out.size();
    appendLittle<quint32>(out, 0); // end offset, patched below
    appendLittle<quint32>(out, quint32(node.propertyCount()));
    appendLittle<quint32>(out, quint32(node.encodedProperties().size()));
    out.append(char(quint8(node.name().size())));
    out.append(node.name());
    out.append(node.encodedProperties());
    if (!node.children().empty()) {
        for (size_t i = 0; i < node.children().size(); ++i)
            encodeNode(node.children()[i], i + 1 == node.children().size(), out);
        out.append(QByteArray(kSentinelLength, '\0'));
    } else if ((node.propertyCount() == 0 || alwaysSentinel(node.name())) && !isLast) {
        out.append(QByteArray(kSentinelLength, '\0'));
    }
    const quint32 end = qToLittleEndian(quint32(std::min<qsizetype>(out.size(), std::numeric_limits<quint32>::max())));
    std::memcpy(out.data() + start, &end, 4);
}

} // namespace

FbxNode &FbxNode::addBool(bool v)
{
    mProperties.append('C');
    mProperties.append(v ? '\1' : '\0');
    ++mPropertyCount;
    return *this;
}

FbxNode &FbxNode::addInt32(std::int32_t v)
{
    mProperties.append('I');
    appendLittle<qint32>(mProperties, v);
    ++mPropertyCount;
    return *this;
}

FbxNode &FbxNode::addInt64(std::int64_t v)
{
    mProperties.append('L');
    appendLittle<qint64>(mProperties, v);
    ++mPropertyCount;
    return *this;
}

FbxNode &FbxNode::addDouble(double v)
{
    mProperties.append(littleBytes(std::vector<double>{v}).prepend('D'));
    ++mPropertyCount;
    return *this;
}

FbxNode &FbxNode::addString(const QByteArray &v)
{
    mProperties.append('S');
    appendLittle<quint32>(mProperties, quint32(v.size()));
    mProperties.append(v);
    ++mPropertyCount;
    return *this;
}

FbxNode &FbxNode::addRaw(const QByteArray &v)
{
    mProperties.append('R');
    appendLittle<quint32>(mProperties, quint32(v.size()));
    mProperties.append(v);
    ++mPropertyCount;
    return *this;
}

void FbxNode::addArrayBytes(char type, quint32 count, const QByteArray &raw)
{
    mProperties.append(type);
    appendLittle<quint32>(mProperties, count);
    if (raw.size() > kCompressAbove) {
        // qCompress() puts the uncompressed length (big-endian) before the zlib stream FBX wants.
        // Level 1, as Blender's exporter: key times and float values barely compress further
        // (level 9: 0.4 % smaller files, twice the export time, on the clips of CMU 13_29).
        const QByteArray zlib = qCompress(raw, 1).mid(4);
        appendLittle<quint32>(mProperties, 1);
        appendLittle<quint32>(mProperties, quint32(zlib.size()));
        mProperties.append(zlib);
    } else {
        appendLittle<quint32>(mProperties, 0);
        appendLittle<quint32>(mProperties, quint32(raw.size()));
        mProperties.append(raw);
    }
    ++mPropertyCount;
}

FbxNode &FbxNode::addArray(const std::vector<std::int32_t> &v)
{
    addArrayBytes('i', quint32(v.size()), littleBytes(v));
    return *this;
}

FbxNode &FbxNode::addArray(const std::vector<std::int64_t> &v)
{
    addArrayBytes('l', quint32(v.size()), littleBytes(v));
    return *this;
}

FbxNode &FbxNode::addArray(const std::vector<float> &v)
{
    addArrayBytes('f', quint32(v.size()), littleBytes(v));
    return *this;
}

FbxNode &FbxNode::addArray(const std::vector<double> &v)
{
    addArrayBytes('d', quint32(v.size()), littleBytes(v));
    return *this;
}

FbxNode &FbxNode::child(const QByteArray &name)
{
    mChildren.emplace_back(name);
    return mChildren.back();
}

QByteArray encodeFbxBinary(const std::deque<FbxNode> &nodes, QString *error)
{
    QByteArray out(kMagic, sizeof kMagic - 1);
    appendLittle<quint32>(out, kVersion);
    for (size_t i = 0; i < nodes.size(); ++i)
        encodeNode(nodes[i], i + 1 == nodes.size(), out);
    out.append(QByteArray(kSentinelLength, '\0'));
    if (out.size() >= qsizetype(std::numeric_limits<quint32>::max())) {
        if (error)
            *error = QCoreApplication::translate("FbxWriter", "the file would be larger than 4 GiB, more than FBX 7.4 can address");
        return {};
    }
    out.append(reinterpret_cast<const char *>(kFooterId), sizeof kFooterId);
    out.append(QByteArray(4, '\0'));
    // Padding to a multiple of 16 (a full 16 when already aligned), then the version and the footer magic.
    const qsizetype pad = ((out.size() + 15) & ~qsizetype(15)) - out.size();
    out.append(QByteArray(pad == 0 ? 16 : pad, '\0'));
    appendLittle<quint32>(out, kVersion);
    out.append(QByteArray(120, '\0'));
    out.append(reinterpret_cast<const char *>(kFooterMagic), sizeof kFooterMagic);
    return out;
}

} // namespace mocapcut
