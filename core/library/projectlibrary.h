// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/featuresignal.h"
#include "retrieval/similaritylibrary.h"

#include <QByteArray>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace mocapcut {

class Project;

/**
 * What the similarity library of a project is built from, gathered on the project's thread:
 * values and shared pointers only, no documents, so that the build (which reads the cached
 * sequences of the takes not shown, a thousand files in a large library) runs on a worker.
 */
struct SimilarityLibraryInputs {
    struct Take {
        QString name;
        CutList cuts;
        std::shared_ptr<const FeatureSignal> features; ///< null for a take opened from the cache and not shown
        QString cacheFile;                             ///< its feature cache, when it has one
        QByteArray sha256;
        QByteArray cacheKey;
    };
    std::vector<Take> takes;
    SequenceOptions options;
};

/** The inputs of project's library, in project order (cheap: copies of the cut lists). */
SimilarityLibraryInputs similarityLibraryInputsOf(const Project &project, SequenceOptions options = {});

/** Cached takes read so far, of total; from worker threads, one call at a time. */
using LibraryBuildProgress = std::function<void(int done, int total)>;

/**
 * Builds and prepares the library of inputs on any thread: the takes not shown stand in
 * with their cached down-sampled sequence (same values), read on all cores. False (out
 * unchanged) when cancel became true.
 */
bool buildSimilarityLibrary(const SimilarityLibraryInputs &inputs, SimilarityLibrary &out,
                            const LibraryBuildProgress &progress = {}, const std::atomic<bool> *cancel = nullptr);

/**
 * A prepared similarity library of every take of a project, in project order
 * (library take index = project take index). A value: search it on worker threads
 * while the user keeps editing.
 */
SimilarityLibrary similarityLibraryOf(const Project &project, SequenceOptions options = {});

} // namespace mocapcut
