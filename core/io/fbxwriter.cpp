// SPDX-License-Identifier: GPL-3.0-or-later
#include "fbxwriter.h"

#include "channelpose.h"
#include "curvekeyreduction.h"
#include "eulerxyz.h"
#include "fbxbinary.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QHash>
#include <QSaveFile>
#include <QSet>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <vector>

namespace mocapcut {

namespace {

constexpr std::int64_t kTicksPerSecond = 46186158000; // FBX time ("KTime") units per second
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr int kCustomTimeMode = 14;
// Linear interpolation with the tangent flags Blender's exporter writes (auto, generic clamp progressive).
constexpr std::int32_t kKeyFlags = (1 << 2) | (1 << 8) | (1 << 13) | (1 << 14);
// See keyToleranceFor().
constexpr double kKeyToleranceDegrees = 0.002;
constexpr double kKeyToleranceOfSize = 1e-5;
constexpr double kDegreeStep = 1.0 / 512.0;
const char *const kCreator = "MocapCut " MOCAPCUT_VERSION;

/** A name with its FBX class, as binary FBX stores object names: "name\x00\x01Class". */
QByteArray nameClass(const QString &name, const char *cls)
{
    QByteArray out = name.toUtf8();
    out.append('\0');
    out.append('\1');
    out.append(cls);
    return out;
}

/** One Properties70 entry: P: name, type, label, flags, then the caller's values. */
FbxNode &property(FbxNode &props, const char *name, const char *type, const char *label, const char *flags = "")
{
    return props.child("P").addString(name).addString(type).addString(label).addString(flags);
}

FbxNode &vector3(FbxNode &p, const Eigen::Vector3d &v)
{
    return p.addDouble(v.x()).addDouble(v.y()).addDouble(v.z());
}

/** FBX's time mode for a frame rate, and the rate it stands for (the file's own when custom). */
struct TimeMode {
    int mode = kCustomTimeMode;
    double fps = 0;
};

TimeMode timeModeFor(double fps)
{
    // The non-drop-frame modes of FbxTime::EMode; a BVH's "0.008333" is 120 within 1e-4.
    static const struct {
        double fps;
        int mode;
    } modes[] = {{120, 1}, {100, 2}, {60, 3}, {50, 4}, {48, 5}, {30, 6}, {30 / 1.001, 9}, {25, 10}, {24, 11},
                 {24 / 1.001, 13}, {96, 15}, {72, 16}, {60 / 1.001, 17}, {120 / 1.001, 18}};
    for (const auto &m : modes)
        if (std::abs(fps - m.fps) <= 1e-4 * m.fps)
            return {m.mode, m.fps};
    return {kCustomTimeMode, fps};
}

std::int64_t ticksAt(int frame, const TimeMode &time)
{
    return std::llround(double(frame) * double(kTicksPerSecond) / time.fps);
}

/** The document under construction: the Objects and Connections records and the object ids. */
class FbxScene {
public:
    FbxScene(FbxNode &objects, FbxNode &connections) : mObjects(objects), mConnections(connections) {}

    std::int64_t newId() { return mNextId++; }
    FbxNode &object(const char *type, std::int64_t id, const QByteArray &name, const char *subclass)
    {
        ++mCounts[type];
        return mObjects.child(type).addInt64(id).addString(name).addString(subclass);
    }
    void connect(std::int64_t child, std::int64_t parent) { mConnections.child("C").addString("OO").addInt64(child).addInt64(parent); }
    void connect(std::int64_t child, std::int64_t parent, const char *property)
    {
        mConnections.child("C").addString("OP").addInt64(child).addInt64(parent).addString(property);
    }
    int count(const char *type) const { return mCounts.value(type); }

private:
    FbxNode &mObjects;
    FbxNode &mConnections;
    std::int64_t mNextId = 1000000; // 0 is the scene's root node
    QHash<QByteArray, int> mCounts;
};

/** The times of a clip's frames in FBX ticks, from 0 at its first frame. */
struct ClipTimes {
    std::vector<std::int64_t> ticks; ///< per frame
    std::int64_t stop = 0;           ///< the stack's end: the last frame, or one frame on for a single-frame clip
};

/** An animation curve of one component over a clip, keyed at the given frames. */
void addCurve(FbxScene &scene, std::int64_t curveNode, const char *channel, const ClipTimes &times,
              const std::vector<int> &keyFrames, const std::vector<Eigen::Vector3f> &values, Eigen::Index component)
{
    const std::int64_t id = scene.newId();
    FbxNode &curve = scene.object("AnimationCurve", id, nameClass(QString(), "AnimCurve"), "");
    std::vector<std::int64_t> keyTimes;
    std::vector<float> keyValues;
    keyTimes.reserve(keyFrames.size());
    keyValues.reserve(keyFrames.size());
    for (int f : keyFrames) {
        keyTimes.push_back(times.ticks[static_cast<size_t>(f)]);
        keyValues.push_back(values[static_cast<size_t>(f)][component]);
    }
    curve.child("Default").addDouble(keyValues.front());
    curve.child("KeyVer").addInt32(4008);
    curve.child("KeyTime").addArray(keyTimes);
    curve.child("KeyValueFloat").addArray(keyValues);
    curve.child("KeyAttrFlags").addArray(std::vector<std::int32_t>{kKeyFlags});
    curve.child("KeyAttrDataFloat").addArray(std::vector<float>{0.0f, 0.0f, 9.419963346924634e-30f, 0.0f});
    curve.child("KeyAttrRefCount").addArray(std::vector<std::int32_t>{static_cast<std::int32_t>(keyTimes.size())});
    scene.connect(id, curveNode, channel);
}

/** Per component of a curve node: whether it stays at the model's own value in every clip of the file. */
using StillComponents = std::array<bool, 3>;

/**
 * A "T" or "R" curve node on a model, with a curve per component (keyed at its own frames,
 * see rotationKeyFramesPerCurve()) but those that stay at 0, the model's own value, in every
 * clip of the file: importers take the model's value for a missing curve (Blender takes the
 * one it last set, from another stack, hence every clip). A node keeps at least one curve
 * (Blender's exporter notes that Unreal mishandles unkeyed bones under keyed ones, and
 * MocapCut's reader warns about joints without keys), so importers see the joint as keyed.
 */
void addCurveNode(FbxScene &scene, std::int64_t layer, std::int64_t model, const char *name, const char *modelProperty,
                  const StillComponents &still, const ClipTimes &times, const std::vector<Eigen::Vector3f> &values,
                  const CurveKeyFrames &keyFrames)
{
    const std::int64_t id = scene.newId();
    FbxNode &node = scene.object("AnimationCurveNode", id, nameClass(QString::fromLatin1(name), "AnimCurveNode"), "");
    FbxNode &props = node.child("Properties70");
    static const char *const channels[] = {"d|X", "d|Y", "d|Z"};
    for (int a = 0; a < 3; ++a)
        property(props, channels[a], "Number", "", "A").addDouble(values.front()[a]);
    scene.connect(id, layer);
    scene.connect(id, model, modelProperty);
    int written = 0;
    for (size_t a = 0; a < still.size(); ++a) {
        if (still[a] && (written > 0 || a < 2))
            continue;
        addCurve(scene, id, channels[a], times, keyFrames[a], values, a);
        ++written;
    }
}

void addHeader(std::deque<FbxNode> &top)
{
    FbxNode &header = top.emplace_back("FBXHeaderExtension");
    header.child("FBXHeaderVersion").addInt32(1003);
    header.child("FBXVersion").addInt32(7400);
    header.child("EncryptionType").addInt32(0);
    // A fixed creation time: the FBX SDK checks the footer against it and the file id (see fbxbinary).
    FbxNode &stamp = header.child("CreationTimeStamp");
    for (const auto &[field, value] : std::initializer_list<std::pair<const char *, int>>{
             {"Version", 1000}, {"Year", 1970}, {"Month", 1}, {"Day", 1}, {"Hour", 10}, {"Minute", 0}, {"Second", 0}, {"Millisecond", 0}})
        stamp.child(field).addInt32(value);
    header.child("Creator").addString(kCreator);
    FbxNode &info = header.child("SceneInfo").addString(nameClass(QStringLiteral("GlobalInfo"), "SceneInfo")).addString("UserData");
    info.child("Type").addString("UserData");
    info.child("Version").addInt32(100);
    FbxNode &meta = info.child("MetaData");
    meta.child("Version").addInt32(100);
    for (const char *field : {"Title", "Subject", "Author", "Keywords", "Revision", "Comment"})
        meta.child(field).addString("");
    FbxNode &props = info.child("Properties70");
    property(props, "Original", "Compound", "");
    property(props, "Original|ApplicationVendor", "KString", "").addString("MocapCut");
    property(props, "Original|ApplicationName", "KString", "").addString("MocapCut");
    property(props, "Original|ApplicationVersion", "KString", "").addString(MOCAPCUT_VERSION);
    property(props, "Original|DateTime_GMT", "DateTime", "").addString("01/01/1970 10:00:00.000");
    property(props, "LastSaved", "Compound", "");
    property(props, "LastSaved|ApplicationVendor", "KString", "").addString("MocapCut");
    property(props, "LastSaved|ApplicationName", "KString", "").addString("MocapCut");
    property(props, "LastSaved|ApplicationVersion", "KString", "").addString(MOCAPCUT_VERSION);
    property(props, "LastSaved|DateTime_GMT", "DateTime", "").addString("01/01/1970 10:00:00.000");

    static const unsigned char fileId[16] = {0x28, 0xb3, 0x2a, 0xeb, 0xb6, 0x24, 0xcc, 0xc2,
                                             0xbf, 0xc8, 0xb0, 0x2a, 0xa9, 0x2b, 0xfc, 0xf1};
    top.emplace_back("FileId").addRaw(QByteArray(reinterpret_cast<const char *>(fileId), sizeof fileId));
    top.emplace_back("CreationTime").addString("1970-01-01 10:00:00:000");
    top.emplace_back("Creator").addString(kCreator);
}

void addGlobalSettings(std::deque<FbxNode> &top, const TimeMode &time, std::int64_t longest)
{
    FbxNode &settings = top.emplace_back("GlobalSettings");
    settings.child("Version").addInt32(1000);
    FbxNode &props = settings.child("Properties70");
    // Y up, Z front, X right: MocapCut's own axes, and the FBX SDK's default.
    for (const auto &[name, value] : std::initializer_list<std::pair<const char *, int>>{
             {"UpAxis", 1}, {"UpAxisSign", 1}, {"FrontAxis", 2}, {"FrontAxisSign", 1}, {"CoordAxis", 0}, {"CoordAxisSign", 1},
             {"OriginalUpAxis", 1}, {"OriginalUpAxisSign", 1}})
        property(props, name, "int", "Integer").addInt32(value);
    // One unit is 100 cm: the take's lengths are written as they are, in metres as glTF has them.
    property(props, "UnitScaleFactor", "double", "Number").addDouble(100.0);
    property(props, "OriginalUnitScaleFactor", "double", "Number").addDouble(100.0);
    property(props, "AmbientColor", "ColorRGB", "Color").addDouble(0).addDouble(0).addDouble(0);
    property(props, "DefaultCamera", "KString", "").addString("Producer Perspective");
    property(props, "TimeMode", "enum", "").addInt32(time.mode);
    property(props, "TimeSpanStart", "KTime", "Time").addInt64(0);
    property(props, "TimeSpanStop", "KTime", "Time").addInt64(longest);
    property(props, "CustomFrameRate", "double", "Number").addDouble(time.fps);
}

void addDocuments(std::deque<FbxNode> &top, const QString &activeStack)
{
    FbxNode &documents = top.emplace_back("Documents");
    documents.child("Count").addInt32(1);
    FbxNode &document = documents.child("Document").addInt64(999999).addString("Scene").addString("Scene");
    FbxNode &props = document.child("Properties70");
    property(props, "SourceObject", "object", "");
    property(props, "ActiveAnimStackName", "KString", "").addString(activeStack);
    document.child("RootNode").addInt64(0);
    top.emplace_back("References");
}

/**
 * The object counts, and the Model template: the property values of every joint's model but
 * its translation. Rotation and scaling are the FBX SDK's own defaults; the default attribute
 * index (the model's one node attribute) is the value Blender's exporter writes into every
 * model, noting that the FBX SDK's own default (-1) is invalid; the inherit type (RSrs, as
 * Blender's exporter writes for bones) makes no difference to a skeleton without scaling.
 */
void addDefinitions(FbxNode &definitions, const FbxScene &scene)
{
    static const char *const types[] = {"Model", "NodeAttribute", "AnimationStack", "AnimationLayer", "AnimationCurveNode", "AnimationCurve"};
    int total = 1;
    for (const char *t : types)
        total += scene.count(t);
    definitions.child("Version").addInt32(100);
    definitions.child("Count").addInt32(total);
    definitions.child("ObjectType").addString("GlobalSettings").child("Count").addInt32(1);
    for (const char *t : types) {
        if (scene.count(t) == 0)
            continue;
        FbxNode &type = definitions.child("ObjectType").addString(t);
        type.child("Count").addInt32(scene.count(t));
        if (std::strcmp(t, "Model") != 0)
            continue;
        FbxNode &props = type.child("PropertyTemplate").addString("FbxNode").child("Properties70");
        vector3(property(props, "Lcl Translation", "Lcl Translation", "", "A"), Eigen::Vector3d::Zero());
        vector3(property(props, "Lcl Rotation", "Lcl Rotation", "", "A"), Eigen::Vector3d::Zero());
        vector3(property(props, "Lcl Scaling", "Lcl Scaling", "", "A"), Eigen::Vector3d::Ones());
        property(props, "DefaultAttributeIndex", "int", "Integer").addInt32(0);
        property(props, "InheritType", "enum", "").addInt32(1);
    }
}

QString outsideMessage(const AnimationClip &clip, const Motion &motion)
{
    return QCoreApplication::translate("FbxWriter", "frames %1 to %2 are outside the take (0 to %3)")
        .arg(clip.first).arg(clip.last).arg(motion.frameCount() - 1);
}

/** Why the clips cannot be written from this take, or an empty string. */
QString unwritableReason(const Skeleton &skeleton, const Motion &motion, const QList<AnimationClip> &clips)
{
    for (const AnimationClip &c : clips)
        if (c.first < 0 || c.last >= motion.frameCount() || c.first > c.last)
            return outsideMessage(c, motion);
    if (skeleton.jointCount() == 0 || !(motion.frameTime() > 0))
        return QCoreApplication::translate("FbxWriter", "the take has no skeleton or no frame rate");
    return {};
}

/** How far the reduction lets a dropped key's value be from the frame's own. */
struct KeyTolerance {
    double degrees = 0;
    double length = 0;     ///< in the take's units
    double degreeStep = 0; ///< key values are rounded to multiples of these (powers of two)
    double lengthStep = 0;
};

/**
 * Rotations within 0.002° per joint (key values rounded to 1/512°, at most 0.001° off, the
 * rest of the budget for dropped keys). Each curve keeps its own keys, so the frames it drops
 * come close to the tolerance, where keys shared by the three curves of a node left most of
 * them far below it: at 0.002° the bone angles read back are within 0.005° and the joints
 * within 8·10⁻⁵ of the skeleton's size over tests/data (the errors of a chain of joints add
 * up; MocapCut holds its round trips to 0.01° and 10⁻⁴), about 28 % of the keys go (CMU
 * 13_29) and the files are 1-7 % smaller than with shared keys at 0.004° (which left the
 * bone angles within 0.007°). The rounding saves a third of the value bytes. Translations
 * within a hundred-thousandth of the skeleton's size.
 */
KeyTolerance keyToleranceFor(const Skeleton &skeleton)
{
    const std::vector<Joint> &joints = skeleton.joints();
    std::vector<Eigen::Vector3d> world(joints.size());
    double size = 0;
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint &joint = joints[j];
        world[j] = joint.offset + (joint.parent >= 0 ? world[static_cast<size_t>(joint.parent)] : Eigen::Vector3d::Zero());
        size = std::max(size, (world[j] - world.front()).norm());
    }
    KeyTolerance t;
    t.degrees = kKeyToleranceDegrees;
    t.length = (size > 0 ? size : 1.0) * kKeyToleranceOfSize;
    t.degreeStep = kDegreeStep;
    // The largest power of two that is at most the tolerance: values move by at most half of it.
    t.lengthStep = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(t.length))));
    return t;
}

/**
 * One LimbNode model (with its skeleton node attribute) per joint, at its offset and unrotated; their ids.
 * A model lists only the properties that differ from the Model template addDefinitions() writes
 * (as Blender's exporter does): its translation. The node attribute is unnamed (its model carries the
 * joint's name), and the records Blender's exporter adds with fixed values (MultiLayer,
 * MultiTake, Shading, Culling) are left out: every importer reads them as optional.
 */
std::vector<std::int64_t> addSkeleton(FbxScene &scene, const Skeleton &skeleton, bool animated)
{
    const std::vector<Joint> &joints = skeleton.joints();
    std::vector<std::int64_t> models(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint &joint = joints[j];
        const std::int64_t attribute = scene.newId();
        const std::int64_t model = scene.newId();
        models[j] = model;
        FbxNode &limb = scene.object("NodeAttribute", attribute, nameClass(QString(), "NodeAttribute"), "LimbNode");
        limb.child("TypeFlags").addString("Skeleton");
        FbxNode &node = scene.object("Model", model, nameClass(joint.name, "Model"), "LimbNode");
        node.child("Version").addInt32(232);
        FbxNode &props = node.child("Properties70");
        const bool translated = animated && !joint.isEndSite && hasPositionChannel(joint);
        // The rest pose: the joint at its offset, unrotated (the template's rotation), as in BVH.
        if (translated || !joint.offset.isZero())
            vector3(property(props, "Lcl Translation", "Lcl Translation", "", translated ? "A+" : "A"), joint.offset);
        scene.connect(model, joint.parent >= 0 ? models[static_cast<size_t>(joint.parent)] : 0);
        scene.connect(attribute, model);
    }
    return models;
}

ClipTimes clipTimes(const AnimationClip &clip, const TimeMode &time)
{
    ClipTimes out;
    const int frames = clip.last - clip.first + 1;
    out.ticks.resize(static_cast<size_t>(frames));
    int frame = 0;
    for (std::int64_t &tick : out.ticks)
        tick = ticksAt(frame++, time);
    // A one-frame clip still lasts a frame: importers drop a stack that starts where it stops.
    out.stop = frames > 1 ? out.ticks.back() : ticksAt(1, time);
    return out;
}

/** An animation stack from 0 to stop with its one layer, both named name; the layer's id. */
std::int64_t addStack(FbxScene &scene, const QString &name, std::int64_t stop)
{
    const std::int64_t stack = scene.newId();
    FbxNode &stackProps = scene.object("AnimationStack", stack, nameClass(name, "AnimStack"), "").child("Properties70");
    for (const char *p : {"LocalStart", "ReferenceStart"})
        property(stackProps, p, "KTime", "Time").addInt64(0);
    for (const char *p : {"LocalStop", "ReferenceStop"})
        property(stackProps, p, "KTime", "Time").addInt64(stop);
    // The layer is named as its stack, so Blender calls the action "<armature>|<clip>".
    const std::int64_t layer = scene.newId();
    scene.object("AnimationLayer", layer, nameClass(name, "AnimLayer"), "");
    scene.connect(layer, stack);
    return layer;
}

/** A joint's values over a clip, per frame: as the take has them, and as the file holds them (rounded). */
struct Track {
    std::vector<Eigen::Vector3f> exact;
    std::vector<Eigen::Vector3f> written;
};

/** A joint's translation (empty without position channels) and XYZ Euler angles in degrees over a clip. */
struct JointTracks {
    Track translation;
    Track rotation;
};

JointTracks jointTracks(const Joint &joint, const Motion &motion, const AnimationClip &clip, const KeyTolerance &tolerance)
{
    const size_t frames = static_cast<size_t>(clip.last - clip.first + 1);
    JointTracks out;
    if (hasPositionChannel(joint)) {
        out.translation.exact.resize(frames);
        for (size_t f = 0; f < frames; ++f)
            out.translation.exact[f] = channelTranslation(joint, motion.row(clip.first + static_cast<int>(f))).cast<float>();
        out.translation.written = quantized(out.translation.exact, tolerance.lengthStep);
    }
    // Joints without rotation channels get a rotation curve too, so importers see a keyed
    // skeleton rather than joints left at their rest pose.
    EulerXyzTracker tracker;
    out.rotation.exact.resize(frames);
    for (size_t f = 0; f < frames; ++f)
        out.rotation.exact[f] = (tracker.next(channelRotation(joint, motion.row(clip.first + static_cast<int>(f))).toRotationMatrix())
                                 * kRadToDeg).cast<float>();
    out.rotation.written = quantized(out.rotation.exact, tolerance.degreeStep);
    return out;
}

/** Clears the components of still that the track moves away from rest (a component rest gives 0 for). */
void keepStill(StillComponents &still, const Track &track, const Eigen::Vector3d &rest)
{
    for (size_t a = 0; a < still.size(); ++a)
        for (const Eigen::Vector3f &v : track.written)
            if (v[a] != 0.0f || rest[a] != 0.0)
                still[a] = false;
}

/** A joint's curves over a clip: "T" for position channels, "R" always. */
void addJointCurves(FbxScene &scene, std::int64_t layer, std::int64_t model, const JointTracks &tracks,
                    const StillComponents &stillTranslation, const StillComponents &stillRotation, const ClipTimes &times,
                    const KeyTolerance &tolerance)
{
    const Track &t = tracks.translation;
    if (!t.exact.empty())
        addCurveNode(scene, layer, model, "T", "Lcl Translation", stillTranslation, times, t.written,
                     translationKeyFramesPerCurve(t.exact, tolerance.length, &t.written));
    const Track &r = tracks.rotation;
    addCurveNode(scene, layer, model, "R", "Lcl Rotation", stillRotation, times, r.written,
                 rotationKeyFramesPerCurve(r.exact, tolerance.degrees, &r.written));
}

void addTake(FbxNode &takes, const QString &name, std::int64_t stop)
{
    FbxNode &take = takes.child("Take").addString(name);
    take.child("FileName").addString(name + QStringLiteral(".tak"));
    take.child("LocalTime").addInt64(0).addInt64(stop);
    take.child("ReferenceTime").addInt64(0).addInt64(stop);
}

} // namespace

QStringList FbxWriter::animationNames(const QList<AnimationClip> &clips)
{
    QStringList out;
    QSet<QString> used;
    for (int i = 0; i < clips.size(); ++i) {
        QString name = clips[i].name.trimmed();
        if (name.isEmpty())
            name = QStringLiteral("clip_%1").arg(i + 1);
        const QString base = name;
        for (int n = 2; used.contains(name); ++n)
            name = QStringLiteral("%1_%2").arg(base).arg(n);
        used.insert(name);
        out << name;
    }
    return out;
}

QByteArray FbxWriter::toFbx(const Skeleton &skeleton, const Motion &motion, const QList<AnimationClip> &clips, QString *error)
{
    const QString reason = unwritableReason(skeleton, motion, clips);
    if (!reason.isEmpty()) {
        if (error)
            *error = reason;
        return {};
    }
    const TimeMode time = timeModeFor(motion.fps());
    const QStringList names = animationNames(clips);
    std::int64_t longest = 0;
    for (const AnimationClip &c : clips)
        longest = std::max<std::int64_t>(longest, ticksAt(c.last - c.first, time));

    std::deque<FbxNode> top;
    addHeader(top);
    addGlobalSettings(top, time, longest > 0 ? longest : kTicksPerSecond);
    addDocuments(top, names.value(0));
    FbxNode &definitions = top.emplace_back("Definitions");
    FbxNode &objects = top.emplace_back("Objects");
    FbxNode &connections = top.emplace_back("Connections");
    FbxScene scene(objects, connections);
    const std::vector<std::int64_t> models = addSkeleton(scene, skeleton, !clips.isEmpty());

    FbxNode &takes = top.emplace_back("Takes");
    takes.child("Current").addString(names.value(0));
    const KeyTolerance tolerance = keyToleranceFor(skeleton);
    std::vector<ClipTimes> times;
    std::vector<std::int64_t> layers;
    for (int i = 0; i < clips.size(); ++i) {
        times.push_back(clipTimes(clips[i], time));
        layers.push_back(addStack(scene, names[i], times.back().stop));
        addTake(takes, names[i], times.back().stop);
    }
    // Joint by joint, so only one joint's tracks are held (for every clip, to find the curves
    // that stay at rest in all of them).
    for (size_t j = 0; j < skeleton.joints().size(); ++j) {
        const Joint &joint = skeleton.joints()[j];
        if (joint.isEndSite)
            continue;
        StillComponents stillTranslation{true, true, true};
        StillComponents stillRotation{true, true, true};
        std::vector<JointTracks> tracks;
        for (const AnimationClip &clip : clips) {
            tracks.push_back(jointTracks(joint, motion, clip, tolerance));
            keepStill(stillTranslation, tracks.back().translation, joint.offset);
            keepStill(stillRotation, tracks.back().rotation, Eigen::Vector3d::Zero());
        }
        for (size_t i = 0; i < tracks.size(); ++i)
            addJointCurves(scene, layers[i], models[j], tracks[i], stillTranslation, stillRotation, times[i],
                           tolerance);
    }
    addDefinitions(definitions, scene);
    return encodeFbxBinary(top, error);
}

bool FbxWriter::writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion,
                          const QList<AnimationClip> &clips, QString *error)
{
    const QByteArray data = toFbx(skeleton, motion, clips, error);
    if (data.isEmpty())
        return false;
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
        if (error)
            *error = f.errorString();
        return false;
    }
    return true;
}

} // namespace mocapcut
