// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"

#include <QString>
#include <functional>

QT_BEGIN_NAMESPACE
class QWidget;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Runs a loader on a worker thread (QtConcurrent::run) while the GUI thread
 * keeps processing events behind a window-modal progress dialog with Cancel.
 * The job gets a thread-safe ProgressCallback; the dialog polls it, so the
 * worker never touches a widget. Returns the job's result once it finished;
 * *cancelled tells whether the user pressed Cancel.
 */
class BackgroundTask {
public:
    using Job = std::function<bool(const ProgressCallback &progress)>;
    static bool run(QWidget *parent, const QString &label, const Job &job, bool *cancelled = nullptr);
};

} // namespace mocapcut
