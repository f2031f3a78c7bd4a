#pragma once

#include "retrieval/similaritylibrary.h"

namespace mocapcut {

class Project;

/**
 * A prepared similarity library of every take of a project, in project order
 * (library take index = project take index). A value: search it on worker threads
 * while the user keeps editing.
 */
SimilarityLibrary similarityLibraryOf(const Project &project, SequenceOptions options = {});

} // namespace mocapcut
