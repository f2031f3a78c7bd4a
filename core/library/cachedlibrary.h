// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/projectcache.h"

#include "retrieval/labellibrary.h"
#include "retrieval/similaritylibrary.h"

#include <vector>

namespace mocapcut {

/**
 * The library-wide inputs of a project opened from its feature caches, built without
 * reading any motion: what similarityLibraryOf() and curatedTakesOf() give for a loaded
 * Project, in project order.
 */

/** The similarity library (default options) from the cached down-sampled sequences; a take without a cache never matches. */
SimilarityLibrary cachedSimilarityLibrary(CachedProject &project);

/** The curated takes (confirmed cuts and labels from the project, library samples from the caches), leaving out take except. */
std::vector<CuratedTake> cachedCuratedTakes(CachedProject &project, int except = -1);

} // namespace mocapcut
