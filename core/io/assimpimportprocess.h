// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "assimpreader.h"
#include "model/loaderror.h"
#include "model/take.h"
#include "takereader.h"

#include <QString>
#include <QStringList>

namespace mocapcut {

/**
 * Runs AssimpReader in a helper process (mocapcut-import) with a time limit, so that an
 * FBX, glTF or Collada file that crashes or hangs Assimp itself costs only that import,
 * never the editor or a batch run. The helper writes the take (TakeCodec) or the error to
 * its standard output and its progress to standard error.
 */
class AssimpImportProcess {
public:
    /** The helper readTake() uses; empty (the default) reads in this process. Thread-safe. */
    static void setHelperPath(const QString &path);
    static QString helperPath();
    /** Uses mocapcut-import beside the running executable, when it is there. */
    static void useHelperBesideApplication();

    /**
     * Reads path through helper. timeoutMs 0 picks a limit from the file size (60 s plus
     * 2 s per MB). When the helper cannot be started at all, reads in this process.
     */
    static bool readFile(const QString &helper, const QString &path, Take &out, LoadError &error,
                         const AssimpReadOptions &options = {}, const ProgressCallback &progress = {},
                         const ReadLimits &limits = {}, int timeoutMs = 0);

    /** The names of path's animations, read by helper (as AssimpReader::animationNames). */
    static bool animationNames(const QString &helper, const QString &path, QStringList &names, LoadError &error,
                               const ReadLimits &limits = {});

    /** The helper's main: arguments FILE [--animation N | --list-animations] [--lang CODE]; returns the exit code. */
    static int runHelper(const QStringList &arguments);
};

} // namespace mocapcut
