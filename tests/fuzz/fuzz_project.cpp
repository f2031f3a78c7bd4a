// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: ProjectReader::readData (JSON parse, version check,
// migrations, per-field validation) on arbitrary bytes.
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
    if (!ProjectReader::readData(bytes, QStringLiteral("fuzz.mocapcut"), QStringLiteral("/nonexistent-fuzz-dir"),
                                 project, error)) {
        if (error.message.isEmpty())
            __builtin_trap();
    }
    return 0;
}
