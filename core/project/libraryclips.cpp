// SPDX-License-Identifier: GPL-3.0-or-later
#include "libraryclips.h"

#include "document/project.h"

#include "model/takedata.h"

namespace mocapcut {

namespace {
void collect(std::vector<LibraryClip> &out, int take, const QString &name, const CutList &cuts, double frameTime, const QString &label)
{
    const QString wanted = label.trimmed();
    for (int i = 0; i < cuts.clipCount(); ++i) {
        const ClipAttributes &a = cuts.clipAttributes(i);
        if (a.label.isEmpty() || (!wanted.isEmpty() && a.label.compare(wanted, Qt::CaseInsensitive) != 0))
            continue;
        const Clip c = cuts.clip(i);
        LibraryClip l;
        l.take = take;
        l.takeName = name;
        l.clip = i;
        l.first = c.first;
        l.last = c.last;
        l.frameTime = frameTime;
        l.label = a.label;
        l.loop = c.hasLoop() ? c.loop : LoopRange();
        l.excluded = a.excluded;
        out.push_back(std::move(l));
    }
}

/** MotionDocument::frameTime() of a take as read from a project file (no motion read). */
double frameTimeOf(const TakeData &t)
{
    if (t.take.motion.frameTime() > 0)
        return t.take.motion.frameTime();
    return t.features ? t.features->frameTime : t.frameTime;
}
} // namespace

std::vector<LibraryClip> findLibraryClips(const Project &project, const QString &label)
{
    std::vector<LibraryClip> out;
    for (int t = 0; t < project.takeCount(); ++t) {
        const MotionDocument *doc = project.take(t);
        collect(out, t, doc->name(), doc->cutList(), doc->frameTime(), label);
    }
    return out;
}

std::vector<LibraryClip> findLibraryClips(const std::vector<TakeData> &takes, const QString &label)
{
    std::vector<LibraryClip> out;
    for (size_t t = 0; t < takes.size(); ++t)
        collect(out, int(t), takes[t].name, takes[t].cuts, frameTimeOf(takes[t]), label);
    return out;
}

} // namespace mocapcut
