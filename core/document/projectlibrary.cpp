#include "projectlibrary.h"

#include "project.h"

namespace mocapcut {

SimilarityLibrary similarityLibraryOf(const Project &project, SequenceOptions options)
{
    SimilarityLibrary library(options);
    for (const MotionDocument *doc : project.takes())
        library.addTake(doc->name(), doc->features(), doc->cutList());
    library.prepare();
    return library;
}

} // namespace mocapcut
