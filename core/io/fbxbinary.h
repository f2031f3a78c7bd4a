// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <deque>
#include <vector>

namespace mocapcut {

/**
 * One node record of a binary FBX file: a name, typed properties and child nodes, in
 * the encoding of FBX 7.4 (32-bit offsets). Properties are encoded as they are added;
 * arrays longer than 128 bytes are zlib-compressed, as Autodesk's converter and
 * Blender's exporter do. Children live in a deque, so a reference returned by
 * child() stays valid while siblings are added.
 */
class FbxNode {
public:
    explicit FbxNode(QByteArray name) : mName(std::move(name)) {}

    FbxNode &addBool(bool v);       ///< 'C'
    FbxNode &addInt32(std::int32_t v);  ///< 'I'
    FbxNode &addInt64(std::int64_t v);  ///< 'L'
    FbxNode &addDouble(double v);   ///< 'D'
    FbxNode &addString(const QByteArray &v); ///< 'S' (UTF-8, or a "name\x00\x01Class" pair)
    FbxNode &addString(const QString &v) { return addString(v.toUtf8()); }
    FbxNode &addString(const char *v) { return addString(QByteArray(v)); }
    FbxNode &addRaw(const QByteArray &v); ///< 'R'
    FbxNode &addArray(const std::vector<std::int32_t> &v);  ///< 'i'
    FbxNode &addArray(const std::vector<std::int64_t> &v);  ///< 'l'
    FbxNode &addArray(const std::vector<float> &v);         ///< 'f'
    FbxNode &addArray(const std::vector<double> &v);        ///< 'd'

    /** A new last child. */
    FbxNode &child(const QByteArray &name);

    const QByteArray &name() const { return mName; }
    const std::deque<FbxNode> &children() const { return mChildren; }
    int propertyCount() const { return mPropertyCount; }
    const QByteArray &encodedProperties() const { return mProperties; }

private:
    void addArrayBytes(char type, quint32 count, const QByteArray &raw);

    QByteArray mName;
    QByteArray mProperties;  ///< type codes and payloads, as in the file
    int mPropertyCount = 0;
    std::deque<FbxNode> mChildren;
};

/** The bytes of a binary FBX 7.4 file whose top-level records are nodes; empty (with *error) when it would pass 4 GiB. */
QByteArray encodeFbxBinary(const std::deque<FbxNode> &nodes, QString *error = nullptr);

} // namespace mocapcut
