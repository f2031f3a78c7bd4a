#include "projectwriter.h"

#include "document/project.h"
#include "projectformat.h"
#include "projectreader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace mocapcut {

namespace {
QString stateName(CutState s)
{
    return s == CutState::Confirmed ? QStringLiteral("confirmed") : QStringLiteral("candidate");
}
QString kindName(Candidate::Kind k)
{
    switch (k) {
    case Candidate::Kind::Maximum: return QStringLiteral("maximum");
    case Candidate::Kind::Minimum: return QStringLiteral("minimum");
    case Candidate::Kind::Score: return QStringLiteral("score");
    }
    return QStringLiteral("maximum");
}
}

QJsonObject ProjectWriter::takeToJson(const MotionDocument &doc, const QString &projectDir)
{
    const TakeData &d = doc.data();
    QJsonObject take;
    take.insert(QStringLiteral("name"), d.name);
    QJsonObject src;
    const QString abs = QDir::cleanPath(d.source.absolutePath);
    src.insert(QStringLiteral("relative"), projectDir.isEmpty() ? QString() : QDir(projectDir).relativeFilePath(abs));
    src.insert(QStringLiteral("absolute"), abs);
    src.insert(QStringLiteral("sha256"), QString::fromLatin1(d.source.sha256));
    src.insert(QStringLiteral("frameCount"), doc.frameCount());
    take.insert(QStringLiteral("source"), src);
    if (d.boneMapOverride) {
        QJsonObject bm;
        for (int b = 0; b < kFeatureBoneCount; ++b) {
            const auto &pair = (*d.boneMapOverride)[static_cast<size_t>(b)];
            bm.insert(featureBoneId(static_cast<FeatureBone>(b)), QJsonArray{pair.first, pair.second});
        }
        take.insert(QStringLiteral("boneMap"), bm);
    } else {
        take.insert(QStringLiteral("boneMap"), QJsonValue::Null);
    }
    QJsonObject det;
    det.insert(QStringLiteral("method"), d.params.method);
    det.insert(QStringLiteral("param"), d.params.param);
    det.insert(QStringLiteral("cutoffHz"), d.params.cutoffHz);
    det.insert(QStringLiteral("minGapSeconds"), d.params.minGapSeconds);
    take.insert(QStringLiteral("detection"), det);
    QJsonArray cuts;
    for (const Cut &c : d.cuts.cuts()) {
        QJsonObject cut;
        cut.insert(QStringLiteral("frame"), c.frame);
        cut.insert(QStringLiteral("state"), stateName(c.state));
        if (!c.isConfirmed() || !c.evidence.detector.isEmpty()) {
            QJsonObject ev;
            ev.insert(QStringLiteral("kind"), kindName(c.evidence.kind));
            // float -> double is exact, and the reader narrows back to the same float.
            ev.insert(QStringLiteral("swingLeft"), static_cast<double>(c.evidence.swingLeft));
            ev.insert(QStringLiteral("swingRight"), static_cast<double>(c.evidence.swingRight));
            ev.insert(QStringLiteral("ratio"), static_cast<double>(c.evidence.ratio));
            ev.insert(QStringLiteral("score"), static_cast<double>(c.evidence.score));
            ev.insert(QStringLiteral("param"), static_cast<double>(c.evidence.param));
            ev.insert(QStringLiteral("detector"), c.evidence.detector);
            cut.insert(QStringLiteral("evidence"), ev);
        }
        cuts.append(cut);
    }
    take.insert(QStringLiteral("cuts"), cuts);
    QJsonArray clips;
    for (const ClipAttributes &a : d.cuts.allClipAttributes()) {
        QJsonObject clip;
        clip.insert(QStringLiteral("label"), a.label);
        clip.insert(QStringLiteral("excluded"), a.excluded);
        clips.append(clip);
    }
    take.insert(QStringLiteral("clips"), clips);
    return take;
}

QJsonObject ProjectWriter::toJson(const Project &project, const QString &projectPath)
{
    const QString dir = projectPath.isEmpty() ? QString() : QFileInfo(projectPath).absolutePath();
    QJsonObject root;
    root.insert(QStringLiteral("format"), QLatin1String(ProjectFormat::formatName()));
    root.insert(QStringLiteral("formatVersion"), ProjectFormat::kCurrentVersion);
    root.insert(QStringLiteral("generator"), QStringLiteral("MocapCut " MOCAPCUT_VERSION));
    root.insert(QStringLiteral("labels"), QJsonArray::fromStringList(project.extraLabels()));
    QJsonArray takes;
    for (const MotionDocument *doc : project.takes())
        takes.append(takeToJson(*doc, dir));
    root.insert(QStringLiteral("takes"), takes);
    return root;
}

bool ProjectWriter::writeFile(const Project &project, const QString &path, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = QCoreApplication::translate("ProjectWriter", "Cannot save %1: %2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    const int existing = ProjectReader::peekVersion(path);
    if (existing > ProjectFormat::kCurrentVersion)
        return fail(QCoreApplication::translate("ProjectWriter",
                                                "the file was written by a newer MocapCut (format version %1); it is left untouched.")
                        .arg(existing));
    const QByteArray json = QJsonDocument(toJson(project, QFileInfo(path).absoluteFilePath())).toJson(QJsonDocument::Indented);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(file.errorString());
    if (file.write(json) != json.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return fail(why);
    }
    if (!file.commit())
        return fail(file.errorString());
    return true;
}

bool saveProject(Project &project, const QString &path, QString *error)
{
    const QString abs = QFileInfo(path).absoluteFilePath();
    if (!ProjectWriter::writeFile(project, abs, error))
        return false;
    project.setPath(abs);
    project.markSaved();
    return true;
}

} // namespace mocapcut
