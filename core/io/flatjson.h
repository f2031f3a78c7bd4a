// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QJsonValue>
#include <QLatin1String>
#include <QString>
#include <cstdint>
#include <vector>

namespace mocapcut {

class FlatJsonTree;

/**
 * A value of a FlatJsonTree, with the reading part of QJsonValue's, QJsonObject's and
 * QJsonArray's interface (so a reader can be written once for both): a missing member is
 * undefined, toString() of a non-string is empty, toArray() of a non-array has no elements.
 * Valid while its tree is not reset.
 */
class FlatJsonValue {
public:
    FlatJsonValue() = default;

    QJsonValue::Type type() const;
    bool isUndefined() const { return type() == QJsonValue::Undefined; }
    bool isNull() const { return type() == QJsonValue::Null; }
    bool isBool() const { return type() == QJsonValue::Bool; }
    bool isDouble() const { return type() == QJsonValue::Double; }
    bool isString() const { return type() == QJsonValue::String; }
    bool isArray() const { return type() == QJsonValue::Array; }
    bool isObject() const { return type() == QJsonValue::Object; }

    bool toBool() const;
    double toDouble() const;
    /** The string decoded (escapes, UTF-8); empty for any other type. */
    QString toString() const;
    /** The value itself when it is an array or object, else an undefined value (no elements, no members). */
    FlatJsonValue toArray() const { return isArray() ? *this : FlatJsonValue(); }
    FlatJsonValue toObject() const { return isObject() ? *this : FlatJsonValue(); }

    /** Elements of an array, members of an object; 0 otherwise. */
    int size() const;
    bool isEmpty() const { return size() == 0; }
    /** Element i of an array (undefined when out of range or not an array). */
    FlatJsonValue operator[](int i) const;
    FlatJsonValue at(int i) const { return (*this)[i]; }
    /** Member key of an object (undefined when absent or not an object). */
    FlatJsonValue value(QLatin1String key) const;
    FlatJsonValue value(const QString &key) const;
    bool contains(QLatin1String key) const { return !value(key).isUndefined(); }
    bool contains(const QString &key) const { return !value(key).isUndefined(); }

private:
    friend class FlatJsonTree;
    FlatJsonValue(const FlatJsonTree *tree, std::uint32_t node) : mTree(tree), mNode(node) {}
    FlatJsonValue valueOfUtf8(const char *key, qsizetype size) const;

    const FlatJsonTree *mTree = nullptr;
    std::uint32_t mNode = 0;
};

/**
 * A JSON value parsed into one flat array of nodes that refer to the bytes it was parsed
 * from (strings are decoded only when read): the whole parse allocates a few vectors, where
 * QJsonDocument allocates per value and copies every string. Strict: it accepts only what
 * QJsonDocument accepts and reads the same way, and refuses anything it is not sure of
 * (duplicate keys, a byte-order mark, lone surrogates, nesting deeper than 64); the caller
 * then reads the text with QJsonDocument, which gives the exact message. The bytes must
 * outlive the tree's values.
 */
class FlatJsonTree {
public:
    /**
     * Parses one value at the start of [*pos, end) (after white space), leaves *pos after it
     * and returns whether it is well formed. The previous value's nodes are dropped: the
     * buffers are reused, so parsing a sequence of values one by one costs no allocation.
     */
    bool parse(const char *&pos, const char *end);
    /** The value parsed last. */
    FlatJsonValue root() const { return FlatJsonValue(this, 0); }

    /** Skips white space (the JSON kind) at pos. */
    static const char *skipSpace(const char *pos, const char *end);
    /** Parses a string at pos ('"'), leaves pos after it; out gets its decoded text. */
    static bool parseString(const char *&pos, const char *end, QString &out);

private:
    friend class FlatJsonValue;
    struct Node {
        QJsonValue::Type type = QJsonValue::Undefined;
        bool escaped = false;      ///< a string with backslash escapes (decoded when read)
        std::uint32_t first = 0;   ///< string: byte offset; array/object: index into mChildren
        std::uint32_t count = 0;   ///< string: bytes; array: elements; object: members (key, value pairs)
        double number = 0.0;       ///< a number's value; a bool's as 0 or 1
    };

    bool parseValue(const char *&pos, const char *end, int depth, std::uint32_t &node);
    bool scanString(const char *&pos, const char *end, std::uint32_t &node);
    bool parseNumber(const char *&pos, const char *end, std::uint32_t &node);
    static bool decode(const char *text, qsizetype size, bool escaped, QString &out);

    const char *mBase = nullptr;
    std::vector<Node> mNodes;
    std::vector<std::uint32_t> mChildren;  ///< per container, its children in order (objects: key, value, ...)
    std::vector<std::uint32_t> mStack;     ///< children of the containers being parsed
};

} // namespace mocapcut
