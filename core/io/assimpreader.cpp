// SPDX-License-Identifier: GPL-3.0-or-later
#include "assimpreader.h"

#include "assimpsceneconverter.h"

#include "model/regularfile.h"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <Eigen/LU>
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace mocapcut {

namespace {

/** Forwards Assimp's progress (0..1) to MocapCut's callback, which may cancel. */
class ProgressForwarder : public Assimp::ProgressHandler {
public:
    explicit ProgressForwarder(const ProgressCallback &callback, bool &cancelled)
        : mCallback(callback), mCancelled(cancelled) {}
    bool Update(float percentage) override
    {
        if (mCallback && percentage >= 0 && !mCallback(qint64(percentage * 1000), 1000))
            mCancelled = true;
        return !mCancelled;
    }

private:
    ProgressCallback mCallback;
    bool &mCancelled;
};

template<typename T>
bool metaNumber(const aiScene &scene, const char *key, T &value)
{
    return scene.mMetaData && scene.mMetaData->Get(key, value);
}

/** FBX declares its axes: which file axis is up, front and right, each with a sign. */
Eigen::Matrix3d fbxAxes(const aiScene &scene)
{
    int up = 1, upSign = 1, front = 2, frontSign = 1, coord = 0, coordSign = 1;
    metaNumber(scene, "UpAxis", up);
    metaNumber(scene, "UpAxisSign", upSign);
    metaNumber(scene, "FrontAxis", front);
    metaNumber(scene, "FrontAxisSign", frontSign);
    metaNumber(scene, "CoordAxis", coord);
    metaNumber(scene, "CoordAxisSign", coordSign);
    if (up < 0 || up > 2 || front < 0 || front > 2 || coord < 0 || coord > 2 || up == front || up == coord || front == coord)
        return Eigen::Matrix3d::Identity(); // contradictory settings: trust the data as Y-up
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m(0, coord) = coordSign < 0 ? -1 : 1;
    m(1, up) = upSign < 0 ? -1 : 1;
    m(2, front) = frontSign < 0 ? -1 : 1;
    if (m.determinant() < 0)
        m.row(2) *= -1; // keep the take right-handed rather than mirror the body
    return m;
}

double fbxMetersPerUnit(const aiScene &scene)
{
    float f = 0;
    double d = 0;
    double cmPerUnit = 1.0; // FBX's default unit is the centimetre
    if (metaNumber(scene, "UnitScaleFactor", f))
        cmPerUnit = f;
    else if (metaNumber(scene, "UnitScaleFactor", d))
        cmPerUnit = d;
    if (!(cmPerUnit > 0) || !std::isfinite(cmPerUnit))
        cmPerUnit = 1.0;
    return cmPerUnit / 100.0;
}

/** Parses the file; on failure fills error with Assimp's own message. */
std::unique_ptr<aiScene> importScene(Assimp::Importer &importer, const QString &path, LoadError &error,
                           const ProgressCallback &progress, const ReadLimits &limits, bool &cancelled)
{
    error = LoadError();
    error.file = path;
    const QFileInfo info(path);
    const QString fileName = info.fileName();
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        error.message = why;
        return nullptr;
    }
    if (info.size() > limits.maxFileBytes) {
        error.message = QCoreApplication::translate("AssimpReader", "%1 is larger than %2 bytes").arg(fileName).arg(limits.maxFileBytes);
        return nullptr;
    }
    if (info.size() == 0) {
        error.message = QCoreApplication::translate("AssimpReader", "%1 is empty").arg(fileName);
        return nullptr;
    }
    // One node per FBX model instead of Assimp's extra pivot nodes, and nothing the take does not use.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_MATERIALS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_TEXTURES, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_CAMERAS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_LIGHTS, false);
    importer.SetProgressHandler(new ProgressForwarder(progress, cancelled)); // the importer owns it

    // Only the importers of the file's extension may read it: Importer::ReadFile falls back to
    // guessing from the content, so a damaged .glb would be reported by the OBJ reader.
    const std::string file = QFile::encodeName(path).toStdString();
    const std::string suffix = info.suffix().toLower().toStdString();
    std::vector<Assimp::BaseImporter *> candidates;
    for (size_t i = 0; i < importer.GetImporterCount(); ++i) {
        Assimp::BaseImporter *reader = importer.GetImporter(i);
        std::set<std::string> extensions;
        if (reader)
            reader->GetExtensionList(extensions);
        if (extensions.count(suffix))
            candidates.push_back(reader);
    }
    Assimp::BaseImporter *chosen = nullptr;
    for (Assimp::BaseImporter *reader : candidates) // glTF 1 and 2 share extensions: ask the content
        if (!chosen && reader->CanRead(file, importer.GetIOHandler(), true))
            chosen = reader;
    if (!chosen && !candidates.empty())
        chosen = candidates.back(); // the newest (glTF 2) reader explains best what is wrong
    std::unique_ptr<aiScene> scene;
    QString why;
    if (chosen) {
        scene.reset(chosen->ReadFile(&importer, file, importer.GetIOHandler()));
        why = QString::fromUtf8(chosen->GetErrorText().c_str()).trimmed();
    }
    if (cancelled) {
        error.cancelled = true;
        return nullptr;
    }
    if (!scene) {
        // The importer's own words (English) come after ours: what kind of file, and the likely
        // cause; error.file names the file.
        const QString kind = suffix == "fbx" ? QStringLiteral("FBX") : suffix == "dae" ? QStringLiteral("Collada") : QStringLiteral("glTF");
        error.message = QCoreApplication::translate("AssimpReader", "not a readable %1 file (cut short or damaged?): %2")
                            .arg(kind, why.isEmpty() ? QCoreApplication::translate("AssimpReader", "unknown error") : why);
    }
    return scene;
}

} // namespace

AssimpConversion AssimpReader::conversionFor(const aiScene &scene, const QString &suffix)
{
    AssimpConversion conversion;
    const QString s = suffix.toLower();
    if (s == QLatin1String("fbx")) {
        conversion.formatName = QStringLiteral("FBX");
        conversion.ticksAreFrames = true;
        conversion.metersPerUnit = fbxMetersPerUnit(scene);
        conversion.toYUp = fbxAxes(scene);
    } else if (s == QLatin1String("dae")) {
        conversion.formatName = QStringLiteral("Collada"); // Assimp applies <unit> and <up_axis> itself
    } else {
        conversion.formatName = QStringLiteral("glTF");    // metres and Y-up by definition
    }
    return conversion;
}

bool AssimpReader::readFile(const QString &path, Take &out, LoadError &error, const AssimpReadOptions &options,
                            const ProgressCallback &progress, const ReadLimits &limits)
{
    Assimp::Importer importer;
    bool cancelled = false;
    const std::unique_ptr<aiScene> scene = importScene(importer, path, error, progress, limits, cancelled);
    if (!scene)
        return false;

    AssimpConversion conversion = conversionFor(*scene, QFileInfo(path).suffix());
    conversion.animationIndex = options.animationIndex;
    Take take;
    if (!AssimpSceneConverter::convert(*scene, path, conversion, limits, take, error))
        return false;
    if (scene->mNumAnimations > 1) {
        const aiAnimation *a = scene->mAnimations[options.animationIndex];
        take.warnings.prepend(QCoreApplication::translate("AssimpReader", "%1 holds %2 animations; this take is number %3, '%4'")
                                  .arg(QFileInfo(path).fileName())
                                  .arg(scene->mNumAnimations)
                                  .arg(options.animationIndex + 1)
                                  .arg(QString::fromUtf8(a->mName.C_Str())));
    }
    out = std::move(take);
    return true;
}

bool AssimpReader::animationNames(const QString &path, QStringList &names, LoadError &error, const ReadLimits &limits)
{
    names.clear();
    Assimp::Importer importer;
    bool cancelled = false;
    const std::unique_ptr<aiScene> scene = importScene(importer, path, error, {}, limits, cancelled);
    if (!scene)
        return false;
    for (unsigned i = 0; scene->mAnimations && i < scene->mNumAnimations; ++i)
        names << (scene->mAnimations[i] ? QString::fromUtf8(scene->mAnimations[i]->mName.C_Str()) : QString());
    return true;
}

} // namespace mocapcut
