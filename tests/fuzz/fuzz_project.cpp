// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: ProjectReader::readData (JSON parse, version check,
// migrations, per-field validation) on arbitrary bytes, and its fast path against the
// QJsonDocument one (readDataWithQJsonDocument): both must give the same answer.
#include "fuzz_common.h"

#include "io/projectreader.h"

#include <QByteArray>
#include <QString>

extern "C" int MOCAPCUT_FUZZ_ENTRY(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    const QByteArray bytes = QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    ProjectData project;
    LoadError error;
    const bool ok = ProjectReader::readData(bytes, QStringLiteral("fuzz.mocapcut"), QStringLiteral("/nonexistent-fuzz-dir"),
                                            project, error);
    if (!ok && error.message.isEmpty())
        __builtin_trap();
    // The fast path (a FlatJsonTree per take) and QJsonDocument must agree: the same answer,
    // message and takes.
    ProjectData viaDocument;
    LoadError documentError;
    const bool documentOk = ProjectReader::readDataWithQJsonDocument(bytes, QStringLiteral("fuzz.mocapcut"),
                                                                     QStringLiteral("/nonexistent-fuzz-dir"), viaDocument, documentError);
    if (ok != documentOk || error.message != documentError.message || project.takes.size() != viaDocument.takes.size()
        || project.notes != viaDocument.notes || project.extraLabels != viaDocument.extraLabels)
        __builtin_trap();
    for (size_t i = 0; i < project.takes.size(); ++i)
        if (!(project.takes[i].cuts == viaDocument.takes[i].cuts) || !(project.takes[i].source == viaDocument.takes[i].source)
            || project.takes[i].proposal != viaDocument.takes[i].proposal || project.takes[i].name != viaDocument.takes[i].name)
            __builtin_trap();
    return 0;
}
