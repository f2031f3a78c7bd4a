// SPDX-License-Identifier: GPL-3.0-or-later
#include "detectorchooser.h"

#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/evaluation.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapcut {

QString DetectorChoice::explanation() const
{
    if (heldOutTakes == 0)
        return method == QLatin1String(kLibraryMethodId)
            ? QCoreApplication::translate("DetectorChooser", "Learned from this project (too few curated takes to compare the detectors on yet).")
            : QCoreApplication::translate("DetectorChooser", "Change points: no curated take to learn from yet.");
    if (method == QLatin1String(kLibraryMethodId))
        return QCoreApplication::translate("DetectorChooser", "Learned from this project: %1 edits per take vs %2 for change points, on %n curated take(s).",
                                           nullptr, heldOutTakes)
            .arg(libraryEdits, 0, 'f', 1)
            .arg(changepointEdits, 0, 'f', 1);
    return QCoreApplication::translate("DetectorChooser",
                                       "Change points (sensitivity %1): %2 edits per take vs %3 learned from this project, on %n curated take(s).",
                                       nullptr, heldOutTakes)
        .arg(param, 0, 'f', 2)
        .arg(changepointEdits, 0, 'f', 1)
        .arg(libraryEdits, 0, 'f', 1);
}

int DetectorChooser::edits(const std::vector<int> &proposed, const std::vector<int> &curated, double fps, int frameCount)
{
    GroundTruth truth;
    truth.fps = fps;
    truth.frames = frameCount;
    truth.cuts = curated;
    return matchCuts(truth, proposed, 0.5).editsFromCandidates(kDefaultDragToleranceSeconds).total();
}

namespace {

double frameTimeOf(const CuratedTake &t)
{
    return t.samples ? t.samples->frameTime : (t.features ? t.features->frameTime : 0.0);
}

int frameCountOf(const CuratedTake &t)
{
    return t.samples ? t.samples->n : (t.features ? t.features->frameCount : 0);
}

/** The change points of t at the shipped sensitivity: from its cached samples, else from its features. */
std::vector<int> changePointsOf(const CuratedTake &t)
{
    if (t.samples)
        return t.samples->changePoints;
    return t.features ? LabelLibrary::changePoints(*t.features) : std::vector<int>{};
}

} // namespace

DetectorChoice DetectorChooser::choose(const std::vector<CuratedTake> &curated, const std::atomic<bool> *cancel)
{
    DetectorChoice choice;
    std::vector<size_t> usable;
    for (size_t i = 0; i < curated.size(); ++i)
        if (frameTimeOf(curated[i]) > 0 && frameCountOf(curated[i]) > 1)
            usable.push_back(i);
    if (usable.size() < 2) {
        // Nothing to hold out: the library when there is a take to learn from, as without a choice.
        if (!usable.empty())
            choice.method = QString::fromLatin1(kLibraryMethodId);
        return choice;
    }
    // Held out: at most kMaxHeldOutTakes, spread evenly over the curated takes.
    std::vector<size_t> heldOut;
    const size_t n = std::min<size_t>(usable.size(), kMaxHeldOutTakes);
    for (size_t k = 0; k < n; ++k)
        heldOut.push_back(usable[k * usable.size() / n]);

    long long cpEdits = 0, libEdits = 0, cuts = 0;
    for (size_t i : heldOut) {
        if (cancel && cancel->load())
            return DetectorChoice{QString::fromLatin1(ChangePointDetector::kId), kChangePointSensitivity, 0, 0.0, 0.0, 0.0, true};
        const CuratedTake &t = curated[i];
        const double fps = 1.0 / frameTimeOf(t);
        const int frames = frameCountOf(t);
        cuts += static_cast<long long>(t.cuts.size());
        const std::vector<int> cp = changePointsOf(t);
        cpEdits += edits(cp, t.cuts, fps, frames);
        std::vector<CuratedTake> others;
        others.reserve(curated.size() - 1);
        for (size_t j = 0; j < curated.size(); ++j)
            if (j != i)
                others.push_back(curated[j]);
        const LabelLibrary library = LabelLibrary::build(others, cancel);
        LibraryProposal proposal;
        if (!library.isEmpty()) {
            if (t.samples)
                proposal = library.propose(*t.samples, cancel);
            else if (t.features && t.directions)
                proposal = library.propose(*t.features, *t.directions, t.boneLengths, cancel);
        }
        // An empty library proposes the change points, as the detector falls back to them.
        libEdits += edits(library.isEmpty() ? cp : proposal.cuts, t.cuts, fps, frames);
    }
    const double held = static_cast<double>(heldOut.size());
    choice.heldOutTakes = static_cast<int>(heldOut.size());
    choice.param = kChangePointSensitivity;
    choice.changepointEdits = cpEdits / held;
    choice.libraryEdits = libEdits / held;
    choice.byHand = cuts / held;
    choice.method = libEdits <= cpEdits ? QString::fromLatin1(kLibraryMethodId) : QString::fromLatin1(ChangePointDetector::kId);
    return choice;
}

} // namespace mocapcut
