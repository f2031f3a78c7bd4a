// SPDX-License-Identifier: GPL-3.0-or-later
#include "labelmatches.h"

#include "commands/macroguard.h"

#include "document/project.h"
#include "retrieval/labelsuggester.h"
#include "retrieval/similaritysearch.h"

#include <QCoreApplication>

#include <algorithm>
#include <map>
#include <set>

namespace mocapcut {
namespace {

/** Pushes one macro per take labelling the given clips; clips already labelled so are skipped. */
LabelMatchesResult labelClips(Project &project, const std::map<int, std::map<int, QString>> &byTake, int skipped)
{
    LabelMatchesResult result;
    result.skipped = skipped;
    for (const auto &[takeIndex, clips] : byTake) {
        MotionDocument *doc = project.take(takeIndex);
        std::vector<std::pair<int, QString>> todo;
        for (const auto &[clip, label] : clips) {
            if (doc->clip(clip).label == label.trimmed())
                ++result.skipped;
            else
                todo.emplace_back(clip, label);
        }
        if (todo.empty())
            continue;
        CommandText text;
        if (todo.size() == 1 || std::all_of(todo.begin(), todo.end(), [&](const auto &p) { return p.second == todo.front().second; }))
            text = CommandText(QT_TRANSLATE_N_NOOP("Commands", "Label %n clip(s) as \"%1\""), int(todo.size()))
                       .arg(todo.front().second.trimmed());
        else
            text = CommandText(QT_TRANSLATE_N_NOOP("Commands", "Accept %n suggested label(s)"), int(todo.size()));
        MacroGuard macro(doc->undoStack(), text);
        for (const auto &[clip, label] : todo)
            if (doc->setClipLabel(clip, label).ok())
                ++result.clipsLabelled;
        ++result.takesChanged;
    }
    return result;
}

} // namespace

LabelMatchesResult LabelMatches::apply(Project &project, const std::vector<SimilarityMatch> &matches,
                                       const QString &label, double minCoverage)
{
    std::map<int, std::map<int, QString>> byTake;
    int skipped = 0;
    for (const SimilarityMatch &m : matches) {
        MotionDocument *doc = project.take(m.take);
        const int clip = doc ? doc->clipAt((m.first + m.last) / 2) : -1;
        if (clip < 0) {
            ++skipped;
            continue;
        }
        const Clip c = doc->clip(clip);
        const int overlap = std::min(c.last, m.last) - std::max(c.first, m.first) + 1;
        const bool isClip = c.first == m.first && c.last == m.last;
        if (!isClip && overlap < minCoverage * c.frameCount()) {
            ++skipped;
            continue;
        }
        auto &clips = byTake[m.take];
        if (!clips.emplace(clip, label).second)
            ++skipped;  // two matches in the same clip
    }
    return labelClips(project, byTake, skipped);
}

LabelMatchesResult LabelMatches::applySuggestions(Project &project, const std::vector<LabelSuggestion> &suggestions)
{
    std::map<int, std::map<int, QString>> byTake;
    int skipped = 0;
    for (const LabelSuggestion &s : suggestions) {
        MotionDocument *doc = project.take(s.take);
        if (!doc || s.clip < 0 || s.clip >= doc->clipCount()) {
            ++skipped;
            continue;
        }
        byTake[s.take][s.clip] = s.label;
    }
    return labelClips(project, byTake, skipped);
}

} // namespace mocapcut
