// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "retrieval/detectorchooser.h"

#include <QByteArray>
#include <QString>

#include <atomic>

#include <functional>
#include <vector>

namespace mocapcut {

/**
 * What the Automatic choice (DetectorChooser::choose()) was computed from: the curated takes'
 * library samples, cuts and labels, the chooser's settings and this build (an algorithm
 * change must not be served an old answer). Empty when a take is known only from its motion
 * (no cached samples): such a choice is not kept.
 */
QByteArray detectorChoiceKey(const std::vector<CuratedTake> &curated);

/**
 * DetectorChooser::choose() over curated takes, kept in the file choicePath (the project's
 * cache folder) with detectorChoiceKey(): the next `project add` or `detect --library` of a
 * project whose curated takes did not change reads it instead of holding every take out of
 * the library again, which takes seconds with hundreds of curated takes. A missing, damaged
 * or stale file is recomputed and rewritten (atomically; a folder that cannot be written
 * only costs the time). choosing is called before a choice is computed (to say so: it takes
 * time), not when the kept one is used. The editor and the command line share the file: the
 * choice is the same whether a take is known from its samples or its motion.
 */
DetectorChoice keptDetectorChoice(const QString &choicePath, const std::vector<CuratedTake> &curated,
                                  const std::function<void()> &choosing = {}, const std::atomic<bool> *cancel = nullptr);

/** The file keptDetectorChoice() uses in a project's cache folder. */
QString detectorChoicePath(const QString &cacheDir);

} // namespace mocapcut
