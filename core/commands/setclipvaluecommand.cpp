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

CommandText ClipLabelField::text(int clipIndex, const QString &label)
{
    if (label.isEmpty())
        return CommandText(QT_TRANSLATE_NOOP("Commands", "Clear label of clip %1")).arg(clipIndex + 1);
    return CommandText(QT_TRANSLATE_NOOP("Commands", "Label clip %1 \u201c%2\u201d")).arg(clipIndex + 1).arg(label);
}

bool ClipExcludedField::get(const EditableTake &doc, int clipIndex)
{
    return doc.clip(clipIndex).excluded;
}

void ClipExcludedField::set(EditableTake &doc, int clipIndex, const bool &excluded)
{
    doc.doSetClipExcluded(clipIndex, excluded);
}

CommandText ClipExcludedField::text(int clipIndex, const bool &excluded)
{
    if (excluded)
        return CommandText(QT_TRANSLATE_NOOP("Commands", "Exclude clip %1 from export")).arg(clipIndex + 1);
    return CommandText(QT_TRANSLATE_NOOP("Commands", "Include clip %1 in export")).arg(clipIndex + 1);
}

LoopRange ClipLoopField::get(const EditableTake &doc, int clipIndex)
{
    return doc.clip(clipIndex).loop;
}

void ClipLoopField::set(EditableTake &doc, int clipIndex, const LoopRange &loop)
{
    doc.doSetClipLoop(clipIndex, loop);
}

CommandText ClipLoopField::text(int clipIndex, const LoopRange &loop)
{
    if (loop.isSet())
        return CommandText(QT_TRANSLATE_NOOP("Commands", "Loop clip %1 over frames %2-%3")).arg(clipIndex + 1).arg(loop.first).arg(loop.last);
    return CommandText(QT_TRANSLATE_NOOP("Commands", "Clear the loop of clip %1")).arg(clipIndex + 1);
}

} // namespace mocapcut
