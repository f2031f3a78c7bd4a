// SPDX-License-Identifier: GPL-3.0-or-later
#include "setclipvaluecommand.h"

#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

QString ClipLabelField::get(const EditableTake &doc, int clipIndex)
{
    return doc.clip(clipIndex).label;
}

void ClipLabelField::set(EditableTake &doc, int clipIndex, const QString &label)
{
    doc.doSetClipLabel(clipIndex, label);
}

QString ClipLabelField::text(int clipIndex, const QString &label)
{
    if (label.isEmpty())
        return QCoreApplication::translate("Commands", "Clear label of clip %1").arg(clipIndex + 1);
    return QCoreApplication::translate("Commands", "Label clip %1 \u201c%2\u201d").arg(clipIndex + 1).arg(label);
}

bool ClipExcludedField::get(const EditableTake &doc, int clipIndex)
{
    return doc.clip(clipIndex).excluded;
}

void ClipExcludedField::set(EditableTake &doc, int clipIndex, const bool &excluded)
{
    doc.doSetClipExcluded(clipIndex, excluded);
}

QString ClipExcludedField::text(int clipIndex, const bool &excluded)
{
    if (excluded)
        return QCoreApplication::translate("Commands", "Exclude clip %1 from export").arg(clipIndex + 1);
    return QCoreApplication::translate("Commands", "Include clip %1 in export").arg(clipIndex + 1);
}

LoopRange ClipLoopField::get(const EditableTake &doc, int clipIndex)
{
    return doc.clip(clipIndex).loop;
}

void ClipLoopField::set(EditableTake &doc, int clipIndex, const LoopRange &loop)
{
    doc.doSetClipLoop(clipIndex, loop);
}

QString ClipLoopField::text(int clipIndex, const LoopRange &loop)
{
    if (loop.isSet())
        return QCoreApplication::translate("Commands", "Loop clip %1 over frames %2-%3").arg(clipIndex + 1).arg(loop.first).arg(loop.last);
    return QCoreApplication::translate("Commands", "Clear the loop of clip %1").arg(clipIndex + 1);
}

} // namespace mocapcut
