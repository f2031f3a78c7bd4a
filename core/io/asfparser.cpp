// SPDX-License-Identifier: GPL-3.0-or-later
#include "asfparser.h"

#include "asflinescanner.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {

constexpr double kPi = 3.14159265358979323846;

enum class Section { None, Skip, Units, Root, BoneData, Hierarchy };

class Parser {
public:
    Parser(const QByteArray &data, const QString &name, AsfSkeleton &out, QStringList &warnings,
           LoadError &error, const ReadLimits &limits)
        : mScanner(data.constData(), data.constData() + data.size(), limits.maxLineBytes), mName(name), mOut(out),
          mWarnings(warnings), mError(error), mLimits(limits)
    {
    }

    bool run();

private:
    bool fail(int column, const QString &message)
    {
        mError.file = mName;
        mError.line = mScanner.line();
        mError.column = column;
        mError.message = message;
        return false;
    }
    bool failAtToken(size_t i, const QString &message)
    {
        const auto &t = mScanner.tokens();
        return fail(i < t.size() ? t[i].column : mScanner.endColumn(), message);
    }
    void warn(const QString &message)
    {
        mWarnings << QCoreApplication::translate("AsfAmcReader", "%1, line %2: %3").arg(mName).arg(mScanner.line()).arg(message);
    }
    /** Reads tokens[first .. first+n) as finite numbers. */
    bool numbers(size_t first, int n, double *values)
    {
        const auto &t = mScanner.tokens();
        const size_t end = first + static_cast<size_t>(n);
        for (size_t i = first; i < end; ++i) {
            if (i >= t.size())
                return fail(mScanner.endColumn(),
                            QCoreApplication::translate("AsfAmcReader", "'%1' needs %n number(s)", nullptr, n).arg(asfTokenText(t[0].text)));
            if (!asfParseDouble(t[i].text, values[i - first]))
                return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "expected a number, found '%1'").arg(asfTokenText(t[i].text)));
        }
        if (end < t.size())
            return failAtToken(end,
                               QCoreApplication::translate("AsfAmcReader", "'%1' takes %n number(s); unexpected '%2'", nullptr, n)
                                   .arg(asfTokenText(t[0].text), asfTokenText(t[end].text)));
        return true;
    }
    double angle(double v) const { return mOut.anglesInDegrees ? v * kPi / 180.0 : v; }
    bool axisOrder(size_t i, std::array<int, 3> &order);
    bool dofList(size_t first, bool root, std::vector<AsfDof> &dofs);

    bool unitsLine();
    bool rootLine();
    bool boneLine();
    bool hierarchyLine();
    bool finishBone();
    bool finish();

    AsfLineScanner mScanner;
    QString mName;
    AsfSkeleton &mOut;
    QStringList &mWarnings;
    LoadError &mError;
    const ReadLimits &mLimits;

    Section mSection = Section::None;
    bool mSeenRoot = false;
    bool mSeenHierarchy = false;
    bool mInBone = false;
    bool mBoneHasName = false;
    bool mHierarchyBegun = false;
    bool mHierarchyEnded = false;
    bool mRootAxisRaw = false;
    Eigen::Vector3d mRawOrientation = Eigen::Vector3d::Zero(); ///< file units until :units is known
    std::vector<Eigen::Vector3d> mRawAxis;                    ///< per bone, file units
    std::vector<int> mParentLine;                             ///< per bone, the :hierarchy line giving its parent
    AsfBone mBone;
    Eigen::Vector3d mBoneRawAxis = Eigen::Vector3d::Zero();
};

bool Parser::axisOrder(size_t i, std::array<int, 3> &order)
{
    const auto &t = mScanner.tokens();
    if (i >= t.size())
        return fail(mScanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "expected a rotation order such as XYZ"));
    const std::string_view s = t[i].text;
    bool seen[3] = {false, false, false};
    bool ok = s.size() == 3;
    for (size_t k = 0; ok && k < 3; ++k) {
        const char c = s[k];
        const int a = (c == 'x' || c == 'X') ? 0 : (c == 'y' || c == 'Y') ? 1 : (c == 'z' || c == 'Z') ? 2 : -1;
        ok = a >= 0 && !seen[a];
        if (ok) {
            seen[a] = true;
            order[k] = a;
        }
    }
    if (!ok)
        return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "'%1' is not a rotation order; expected a permutation of XYZ").arg(asfTokenText(s)));
    if (i + 1 < t.size())
        return failAtToken(i + 1, QCoreApplication::translate("AsfAmcReader", "unexpected '%1' after the rotation order").arg(asfTokenText(t[i + 1].text)));
    return true;
}

bool Parser::dofList(size_t first, bool root, std::vector<AsfDof> &dofs)
{
    const auto &t = mScanner.tokens();
    dofs.clear();
    for (size_t i = first; i < t.size(); ++i) {
        const std::string_view s = t[i].text;
        static constexpr std::pair<const char *, AsfDof> kNames[] = {
            {"tx", AsfDof::Tx}, {"ty", AsfDof::Ty}, {"tz", AsfDof::Tz},
            {"rx", AsfDof::Rx}, {"ry", AsfDof::Ry}, {"rz", AsfDof::Rz}};
        int found = -1;
        for (size_t k = 0; k < 6; ++k)
            if (asfEqualsNoCase(s, kNames[k].first))
                found = static_cast<int>(k);
        if (found < 0) {
            if (asfEqualsNoCase(s, "l"))
                return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "the length degree of freedom 'l' is not supported"));
            return failAtToken(i, root ? QCoreApplication::translate("AsfAmcReader", "unknown root channel '%1'; expected TX, TY, TZ, RX, RY or RZ").arg(asfTokenText(s))
                                       : QCoreApplication::translate("AsfAmcReader", "unknown degree of freedom '%1'; expected rx, ry, rz, tx, ty or tz").arg(asfTokenText(s)));
        }
        const AsfDof d = kNames[found].second;
        for (AsfDof e : dofs)
            if (e == d)
                return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "degree of freedom '%1' is listed twice").arg(asfTokenText(s)));
        dofs.push_back(d);
    }
    if (dofs.empty())
        return fail(mScanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "'%1' lists no degrees of freedom").arg(asfTokenText(t[0].text)));
    return true;
}

bool Parser::unitsLine()
{
    const auto &t = mScanner.tokens();
    if (t.size() < 2)
        return fail(mScanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "'%1' needs a value").arg(asfTokenText(t[0].text)));
    if (asfEqualsNoCase(t[0].text, "angle")) {
        if (asfEqualsNoCase(t[1].text, "deg") || asfEqualsNoCase(t[1].text, "degrees"))
            mOut.anglesInDegrees = true;
        else if (asfEqualsNoCase(t[1].text, "rad") || asfEqualsNoCase(t[1].text, "radians"))
            mOut.anglesInDegrees = false;
        else
            return failAtToken(1, QCoreApplication::translate("AsfAmcReader", "unknown angle unit '%1'; expected deg or rad").arg(asfTokenText(t[1].text)));
        return true;
    }
    double v = 0;
    if (asfEqualsNoCase(t[0].text, "length") || asfEqualsNoCase(t[0].text, "mass")) {
        if (!numbers(1, 1, &v))
            return false;
        (asfEqualsNoCase(t[0].text, "length") ? mOut.lengthUnit : mOut.massUnit) = v;
        return true;
    }
    warn(QCoreApplication::translate("AsfAmcReader", "unknown unit '%1' ignored").arg(asfTokenText(t[0].text)));
    return true;
}

bool Parser::rootLine()
{
    const auto &t = mScanner.tokens();
    AsfBone &root = mOut.bones[0];
    const std::string_view key = t[0].text;
    double v[3];
    if (asfEqualsNoCase(key, "order"))
        return dofList(1, true, root.dofs);
    if (asfEqualsNoCase(key, "axis"))
        return axisOrder(1, root.axisOrder);
    if (asfEqualsNoCase(key, "position")) {
        if (!numbers(1, 3, v))
            return false;
        mOut.rootPosition = Eigen::Vector3d(v[0], v[1], v[2]);
        return true;
    }
    if (asfEqualsNoCase(key, "orientation")) {
        if (!numbers(1, 3, v))
            return false;
        mRawOrientation = Eigen::Vector3d(v[0], v[1], v[2]);
        return true;
    }
    warn(QCoreApplication::translate("AsfAmcReader", "unknown root property '%1' ignored").arg(asfTokenText(key)));
    return true;
}

bool Parser::finishBone()
{
    if (!mBoneHasName)
        return fail(mScanner.tokens()[0].column, QCoreApplication::translate("AsfAmcReader", "the bone that starts on line %1 has no name").arg(mBone.line));
    if (mOut.indexOf(mBone.name) >= 0)
        return fail(mScanner.tokens()[0].column,
                    QCoreApplication::translate("AsfAmcReader", "bone '%1' is defined twice").arg(QString::fromStdString(mBone.name)));
    if (static_cast<int>(mOut.bones.size()) >= mLimits.maxJoints)
        return fail(mScanner.tokens()[0].column, QCoreApplication::translate("AsfAmcReader", "more than %n bones", nullptr, mLimits.maxJoints));
    const double n = mBone.direction.norm();
    if (n > 0)
        mBone.direction /= n;
    else if (mBone.length != 0.0)
        return fail(mScanner.tokens()[0].column,
                    QCoreApplication::translate("AsfAmcReader", "bone '%1' has a length but no direction").arg(QString::fromStdString(mBone.name)));
    mOut.bones.push_back(mBone);
    mRawAxis.push_back(mBoneRawAxis);
    mInBone = false;
    return true;
}

bool Parser::boneLine()
{
    const auto &t = mScanner.tokens();
    const std::string_view key = t[0].text;
    if (!mInBone) {
        if (!asfEqualsNoCase(key, "begin"))
            return failAtToken(0, QCoreApplication::translate("AsfAmcReader", "expected 'begin' to start a bone, found '%1'").arg(asfTokenText(key)));
        mInBone = true;
        mBoneHasName = false;
        mBone = AsfBone();
        mBone.line = mScanner.line();
        mBoneRawAxis = Eigen::Vector3d::Zero();
        return true;
    }
    double v[3];
    if (asfEqualsNoCase(key, "end"))
        return finishBone();
    if (asfEqualsNoCase(key, "begin"))
        return failAtToken(0, QCoreApplication::translate("AsfAmcReader", "the bone that starts on line %1 has no 'end'").arg(mBone.line));
    if (asfEqualsNoCase(key, "name")) {
        if (t.size() != 2)
            return failAtToken(t.size() < 2 ? 1 : 2, QCoreApplication::translate("AsfAmcReader", "'name' takes exactly one word"));
        mBone.name = std::string(t[1].text);
        if (asfEqualsNoCase(t[1].text, "root"))
            return failAtToken(1, QCoreApplication::translate("AsfAmcReader", "a bone cannot be called 'root'"));
        mBoneHasName = true;
        return true;
    }
    if (asfEqualsNoCase(key, "id")) {
        int id = 0;
        if (t.size() < 2 || !asfParseInt(t[1].text, id))
            return failAtToken(1, QCoreApplication::translate("AsfAmcReader", "'id' needs a whole number"));
        return true;
    }
    if (asfEqualsNoCase(key, "direction")) {
        if (!numbers(1, 3, v))
            return false;
        mBone.direction = Eigen::Vector3d(v[0], v[1], v[2]);
        return true;
    }
    if (asfEqualsNoCase(key, "length")) {
        if (!numbers(1, 1, v))
            return false;
        if (v[0] < 0)
            return failAtToken(1, QCoreApplication::translate("AsfAmcReader", "a bone length cannot be negative"));
        mBone.length = v[0];
        return true;
    }
    if (asfEqualsNoCase(key, "axis")) {
        for (size_t i = 1; i <= 3; ++i) { // the three angles after the keyword
            if (i >= t.size())
                return fail(mScanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "'axis' needs three angles and a rotation order"));
            if (!asfParseDouble(t[i].text, v[i - 1]))
                return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "expected a number, found '%1'").arg(asfTokenText(t[i].text)));
        }
        mBoneRawAxis = Eigen::Vector3d(v[0], v[1], v[2]);
        return axisOrder(4, mBone.axisOrder);
    }
    if (asfEqualsNoCase(key, "dof"))
        return dofList(1, false, mBone.dofs);
    // Joint limits, body mass and centre of mass do not affect the pose. Limits
    // may continue on following lines that start with '('; they can hold "inf".
    if (asfEqualsNoCase(key, "limits") || key.front() == '(' || asfEqualsNoCase(key, "bodymass")
        || asfEqualsNoCase(key, "cofmass"))
        return true;
    warn(QCoreApplication::translate("AsfAmcReader", "unknown bone property '%1' ignored").arg(asfTokenText(key)));
    return true;
}

bool Parser::hierarchyLine()
{
    const auto &t = mScanner.tokens();
    if (mHierarchyEnded) {
        return failAtToken(0, QCoreApplication::translate("AsfAmcReader", "unexpected '%1' after the end of :hierarchy").arg(asfTokenText(t[0].text)));
    }
    if (!mHierarchyBegun) {
        if (!asfEqualsNoCase(t[0].text, "begin"))
            return failAtToken(0, QCoreApplication::translate("AsfAmcReader", "expected 'begin' in :hierarchy, found '%1'").arg(asfTokenText(t[0].text)));
        mHierarchyBegun = true;
        return true;
    }
    if (asfEqualsNoCase(t[0].text, "end")) {
        mHierarchyEnded = true;
        return true;
    }
    auto lookup = [&](size_t i, int &index) {
        index = mOut.indexOf(t[i].text);
        if (index < 0)
            return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "the hierarchy refers to bone '%1', which :bonedata does not define")
                                      .arg(asfTokenText(t[i].text)));
        return true;
    };
    int parent = -1;
    if (!lookup(0, parent))
        return false;
    if (t.size() < 2)
        return fail(mScanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "'%1' lists no child bones").arg(asfTokenText(t[0].text)));
    for (size_t i = 1; i < t.size(); ++i) {
        int child = -1;
        if (!lookup(i, child))
            return false;
        if (child == 0)
            return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "the root cannot be the child of another bone"));
        const size_t childIndex = static_cast<size_t>(child);
        AsfBone &c = mOut.bones[childIndex];
        if (c.parent >= 0)
            return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "bone '%1' already has the parent '%2'")
                                      .arg(asfTokenText(t[i].text),
                                           QString::fromStdString(mOut.bones[static_cast<size_t>(c.parent)].name)));
        if (child == parent)
            return failAtToken(i, QCoreApplication::translate("AsfAmcReader", "bone '%1' cannot be its own child").arg(asfTokenText(t[i].text)));
        c.parent = parent;
        mOut.bones[static_cast<size_t>(parent)].children.push_back(child);
        mParentLine.resize(mOut.bones.size(), 0);
        mParentLine[childIndex] = mScanner.line();
    }
    return true;
}

bool Parser::run()
{
    mOut = AsfSkeleton();
    AsfBone root;
    root.name = "root";
    mOut.bones.push_back(root);
    mRawAxis.push_back(Eigen::Vector3d::Zero());

    while (mScanner.nextNonEmpty()) {
        const auto &t = mScanner.tokens();
        const std::string_view first = t[0].text;
        if (first.front() == ':') {
            if (mInBone)
                return failAtToken(0, QCoreApplication::translate("AsfAmcReader", "the bone that starts on line %1 has no 'end'").arg(mBone.line));
            if (mSection == Section::Hierarchy && !mHierarchyEnded)
                return failAtToken(0, QCoreApplication::translate("AsfAmcReader", ":hierarchy has no 'end'"));
            const std::string_view name = first.substr(1);
            if (asfEqualsNoCase(name, "units"))
                mSection = Section::Units;
            else if (asfEqualsNoCase(name, "root")) {
                mSection = Section::Root;
                mSeenRoot = true;
            } else if (asfEqualsNoCase(name, "bonedata"))
                mSection = Section::BoneData;
            else if (asfEqualsNoCase(name, "hierarchy")) {
                mSection = Section::Hierarchy;
                mSeenHierarchy = true;
            } else if (asfEqualsNoCase(name, "version") || asfEqualsNoCase(name, "name")
                       || asfEqualsNoCase(name, "documentation"))
                mSection = Section::Skip;
            else {
                warn(QCoreApplication::translate("AsfAmcReader", "unknown section '%1' ignored").arg(asfTokenText(first)));
                mSection = Section::Skip;
            }
            if (t.size() > 1 && mSection != Section::Skip)
                return failAtToken(1, QCoreApplication::translate("AsfAmcReader", "unexpected '%1' after '%2'").arg(asfTokenText(t[1].text), asfTokenText(first)));
            continue;
        }
        bool ok = true;
        switch (mSection) {
        case Section::None:
            return failAtToken(0, QCoreApplication::translate("AsfAmcReader", "expected a section such as ':root' or ':bonedata', found '%1'")
                                      .arg(asfTokenText(first)));
        case Section::Skip:
            break;
        case Section::Units:
            ok = unitsLine();
            break;
        case Section::Root:
            ok = rootLine();
            break;
        case Section::BoneData:
            ok = boneLine();
            break;
        case Section::Hierarchy:
            ok = hierarchyLine();
            break;
        }
        if (!ok)
            return false;
    }
    if (mScanner.problem() != AsfLineScanner::Problem::None)
        return fail(mScanner.problem() == AsfLineScanner::Problem::NulByte ? mScanner.problemColumn() : 0,
                    asfProblemMessage(mScanner, true));
    return finish();
}

bool Parser::finish()
{
    mError.file = mName;
    mError.line = std::max(1, mScanner.line()); // an empty file fails on its (empty) line 1
    mError.column = mScanner.endColumn();
    if (mInBone) {
        mError.message = QCoreApplication::translate("AsfAmcReader", "unexpected end of file: the bone that starts on line %1 has no 'end'").arg(mBone.line);
        return false;
    }
    if (mSection == Section::Hierarchy && !mHierarchyEnded) {
        mError.message = QCoreApplication::translate("AsfAmcReader", "unexpected end of file: :hierarchy has no 'end'");
        return false;
    }
    if (!mSeenRoot) {
        mError.message = QCoreApplication::translate("AsfAmcReader", "the file has no :root section; is it an ASF skeleton?");
        return false;
    }
    if (!mSeenHierarchy) {
        mError.message = QCoreApplication::translate("AsfAmcReader", "the file has no :hierarchy section");
        return false;
    }
    if (mOut.bones[0].dofs.empty()) {
        mError.message = QCoreApplication::translate("AsfAmcReader", "the :root section has no 'order'");
        return false;
    }
    mError = LoadError();

    // Angles are stored in radians; convert now that the unit is known.
    mOut.bones[0].axisAngles = mRawOrientation.unaryExpr([this](double a) { return angle(a); });
    for (size_t i = 1; i < mOut.bones.size(); ++i)
        mOut.bones[i].axisAngles = mRawAxis[i].unaryExpr([this](double a) { return angle(a); });

    // Reachability from the root, with the depth bounded; iterative so a deep file cannot overflow the stack.
    std::vector<std::pair<size_t, int>> stack{{0, 0}}; // (bone, depth)
    while (!stack.empty()) {
        const auto [b, depth] = stack.back();
        stack.pop_back();
        if (depth > mLimits.maxDepth) {
            mError.file = mName;
            mError.line = b < mParentLine.size() ? mParentLine[b] : 0;
            mError.message = QCoreApplication::translate("AsfAmcReader", "the hierarchy is nested more than %n levels deep", nullptr, mLimits.maxDepth);
            return false;
        }
        mOut.bones[b].connected = true;
        for (int c : mOut.bones[b].children)
            stack.push_back({static_cast<size_t>(c), depth + 1});
    }
    int value = 0;
    for (AsfBone &b : mOut.bones) {
        b.firstValue = value;
        value += static_cast<int>(b.dofs.size());
        if (!b.connected)
            mWarnings << QCoreApplication::translate("AsfAmcReader", "%1: bone '%2' is not connected to the root in :hierarchy; it is ignored")
                             .arg(mName, QString::fromStdString(b.name));
    }
    mOut.valueCount = value;
    return true;
}

} // namespace

bool AsfParser::parse(const QByteArray &data, const QString &displayName, AsfSkeleton &out,
                      QStringList &warnings, LoadError &error, const ReadLimits &limits)
{
    error = LoadError();
    Parser parser(data, displayName, out, warnings, error, limits);
    return parser.run();
}

} // namespace mocapcut
