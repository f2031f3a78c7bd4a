// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/projectcache.h"
#include "retrieval/detectorchooser.h"

#include <QCommandLineParser>

namespace mocapcut::cli {

/** Adds --cache-location project|user and, with withJobs, --jobs N (the verbs that open a project from its caches). */
void addCacheOptions(QCommandLineParser &parser, bool withJobs = true);

/** Reads those options (and rebuild) into options; ExitOk or a usage error. */
int cacheOptionsFromParser(const QCommandLineParser &parser, ProjectCacheOptions &options, bool rebuild = false);

/**
 * Opens path from its caches and analyses the takes without one (a progress line on stderr
 * while it does), printing notes and warnings on stderr. false when the project file
 * cannot be read (message printed).
 */
bool openCachedForCli(const QString &path, const ProjectCacheOptions &options, CachedProject &out);

/**
 * The Automatic detector's choice over a project's curated takes (cachedCuratedTakes(project)),
 * the one kept in its cache folder when they have not changed since (keptDetectorChoice()),
 * else computed (a line on stderr says so first) and kept. Its explanation goes to stderr.
 */
DetectorChoice automaticChoiceForCli(const CachedProject &project, const std::vector<CuratedTake> &curated);

} // namespace mocapcut::cli
