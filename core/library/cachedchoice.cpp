// SPDX-License-Identifier: GPL-3.0-or-later
#include "cachedchoice.h"

#include "buildinfo.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace mocapcut {
namespace {

template <typename T>
void addValues(QCryptographicHash &hash, const std::vector<T> &values)
{
    const qint64 count = static_cast<qint64>(values.size());
    hash.addData(QByteArrayView(reinterpret_cast<const char *>(&count), sizeof count));
    if (!values.empty())
        hash.addData(QByteArrayView(reinterpret_cast<const char *>(values.data()), static_cast<qsizetype>(values.size() * sizeof(T))));
}

template <typename T>
void addValue(QCryptographicHash &hash, T value)
{
    hash.addData(QByteArrayView(reinterpret_cast<const char *>(&value), sizeof value));
}

bool readChoice(const QString &path, const QByteArray &key, DetectorChoice &choice)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
    if (o.value(QStringLiteral("key")).toString().toLatin1() != key)
        return false;
    const QString method = o.value(QStringLiteral("method")).toString();
    if (method != QLatin1String(kLibraryMethodId) && method != QLatin1String(ChangePointDetector::kId))
        return false;
    choice.method = method;
    choice.param = o.value(QStringLiteral("param")).toDouble(0.5);
    choice.heldOutTakes = o.value(QStringLiteral("heldOutTakes")).toInt();
    choice.libraryEdits = o.value(QStringLiteral("libraryEdits")).toDouble();
    choice.changepointEdits = o.value(QStringLiteral("changepointEdits")).toDouble();
    choice.byHand = o.value(QStringLiteral("byHand")).toDouble();
    return true;
}

void writeChoice(const QString &path, const QByteArray &key, const DetectorChoice &choice)
{
    const QJsonObject o{{QStringLiteral("key"), QString::fromLatin1(key)},
                        {QStringLiteral("method"), choice.method},
                        {QStringLiteral("param"), choice.param},
                        {QStringLiteral("heldOutTakes"), choice.heldOutTakes},
                        {QStringLiteral("libraryEdits"), choice.libraryEdits},
                        {QStringLiteral("changepointEdits"), choice.changepointEdits},
                        {QStringLiteral("byHand"), choice.byHand}};
    QSaveFile file(path);
    if (file.open(QIODevice::WriteOnly)) {
        file.write(QJsonDocument(o).toJson(QJsonDocument::Indented));
        file.commit(); // a folder that cannot be written only costs the time of the next choice
    }
}

} // namespace

QByteArray detectorChoiceKey(const std::vector<CuratedTake> &curated)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(BuildInfo::versionLine().toUtf8());
    addValue(hash, DetectorChooser::kMaxHeldOutTakes);
    addValue(hash, DetectorChooser::kChangePointSensitivity);
    for (const CuratedTake &t : curated) {
        if (!t.samples)
            return {};
        const LabelSamples &s = *t.samples;
        addValue(hash, s.n);
        addValue(hash, s.skip);
        addValue(hash, s.step);
        addValue(hash, s.m);
        addValue(hash, s.frameTime);
        addValue(hash, s.hasSplitPoints);
        addValues(hash, s.means);
        addValues(hash, s.changePoints);
        addValues(hash, s.splitPoints);
        addValues(hash, s.boneLengths);
        addValues(hash, t.cuts);
        addValue(hash, static_cast<qint64>(t.clipLabels.size()));
        for (const QString &label : t.clipLabels) {
            const QByteArray utf8 = label.toUtf8();
            addValue(hash, static_cast<qint64>(utf8.size()));
            hash.addData(utf8);
        }
    }
    return hash.result().toHex();
}

QString detectorChoicePath(const QString &cacheDir)
{
    return cacheDir.isEmpty() ? QString() : QDir(cacheDir).filePath(QStringLiteral("automatic-choice.json"));
}

DetectorChoice keptDetectorChoice(const QString &choicePath, const std::vector<CuratedTake> &curated,
                                  const std::function<void()> &choosing, const std::atomic<bool> *cancel)
{
    const QByteArray key = choicePath.isEmpty() ? QByteArray() : detectorChoiceKey(curated);
    DetectorChoice choice;
    if (!key.isEmpty() && readChoice(choicePath, key, choice))
        return choice;
    if (choosing)
        choosing();
    choice = DetectorChooser::choose(curated, cancel);
    if (!key.isEmpty() && !choice.cancelled)
        writeChoice(choicePath, key, choice);
    return choice;
}

} // namespace mocapcut
