// SPDX-License-Identifier: GPL-3.0-or-later
#include "exportformats.h"

#include <QCoreApplication>
#include <QStringList>

namespace mocapcut {

std::vector<ExportFormatInfo> exportFormats()
{
    return {
        {ExportFormat::Bvh, QStringLiteral("bvh"), QCoreApplication::translate("ExportFormat", "BVH (.bvh)"), false},
        {ExportFormat::Glb, QStringLiteral("glb"), QCoreApplication::translate("ExportFormat", "glTF 2.0 binary (.glb)"), true},
        {ExportFormat::Fbx, QStringLiteral("fbx"), QCoreApplication::translate("ExportFormat", "FBX 7.4 binary (.fbx)"), true},
    };
}

ExportFormatInfo exportFormatInfo(ExportFormat format)
{
    for (const ExportFormatInfo &info : exportFormats())
        if (info.format == format)
            return info;
    return exportFormats().front();
}

std::optional<ExportFormat> exportFormatById(const QString &id)
{
    for (const ExportFormatInfo &info : exportFormats())
        if (info.id == id)
            return info.format;
    // The format's own name: the editor and the guide call it glTF, and .glb is binary glTF.
    if (id == QLatin1String("gltf"))
        return ExportFormat::Glb;
    return std::nullopt;
}

QString exportFormatIds()
{
    QStringList ids;
    for (const ExportFormatInfo &info : exportFormats())
        ids << (info.format == ExportFormat::Glb // see exportFormatById()
                    ? QCoreApplication::translate("ExportFormats", "%1 (or %2)", "a format's id and its other name").arg(info.id, QStringLiteral("gltf"))
                    : info.id);
    return ids.join(QLatin1String(", "));
}

} // namespace mocapcut
