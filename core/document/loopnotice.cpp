// SPDX-License-Identifier: GPL-3.0-or-later
#include "loopnotice.h"

#include <QCoreApplication>
#include <algorithm>

namespace mocapcut {

LoopNotice LoopNotice::of(const CutList &cuts, int firstClip, int lastClip)
{
    LoopNotice out;
    for (int i = std::max(0, firstClip); i <= std::min(lastClip, cuts.clipCount() - 1); ++i) {
        const LoopRange &loop = cuts.clipAttributes(i).loop;
        if (loop.isSet())
            out.mLoops.append(Entry{i, loop});
    }
    return out;
}

QVarLengthArray<LoopNotice::Entry, 4> LoopNotice::missing(const LoopNotice &a, const LoopNotice &b)
{
    QVarLengthArray<Entry, 4> out;
    for (const Entry &e : a.mLoops) {
        const bool kept = std::any_of(b.mLoops.begin(), b.mLoops.end(), [&](const Entry &o) { return o.loop.sameFrames(e.loop); });
        if (!kept)
            out.append(e);
    }
    return out;
}

QString LoopNotice::notice(const LoopNotice &before, const LoopNotice &after)
{
    const auto gone = missing(before, after);
    if (gone.size() == 1)
        return QCoreApplication::translate("LoopNotice", "The loop of clip %1 (frames %2\u2013%3) no longer fits inside the clip and was cleared; Undo brings it back.")
            .arg(gone[0].clip + 1).arg(gone[0].loop.first).arg(gone[0].loop.last);
    if (gone.size() > 1)
        return QCoreApplication::translate("LoopNotice", "%n loop range(s) no longer fit inside their clips and were cleared; Undo brings them back.", nullptr,
                                           int(gone.size()));
    const auto back = missing(after, before);
    if (back.size() == 1)
        return QCoreApplication::translate("LoopNotice", "The loop of clip %1 (frames %2\u2013%3) fits inside the clip again and is kept.")
            .arg(back[0].clip + 1).arg(back[0].loop.first).arg(back[0].loop.last);
    if (back.size() > 1)
        return QCoreApplication::translate("LoopNotice", "%n loop range(s) fit inside their clips again and are kept.", nullptr, int(back.size()));
    return {};
}

} // namespace mocapcut
