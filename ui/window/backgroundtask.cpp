// SPDX-License-Identifier: GPL-3.0-or-later
#include "backgroundtask.h"

#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent>
#include <atomic>

namespace mocapcut {

bool BackgroundTask::run(QWidget *parent, const QString &label, const Job &job, bool *cancelled)
{
    struct Shared {
        std::atomic<qint64> done{0};
        std::atomic<qint64> total{0};
        std::atomic<bool> cancel{false};
    };
    auto shared = std::make_shared<Shared>();
    const ProgressCallback progress = [shared](qint64 done, qint64 total) {
        shared->done.store(done, std::memory_order_relaxed);
        shared->total.store(total, std::memory_order_relaxed);
        return !shared->cancel.load(std::memory_order_relaxed);
    };

    QProgressDialog dialog(label, QProgressDialog::tr("Cancel"), 0, 1000, parent);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(400);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    dialog.setValue(0);

    QFutureWatcher<bool> watcher;
    QEventLoop loop;
    QObject::connect(&watcher, &QFutureWatcher<bool>::finished, &loop, &QEventLoop::quit);
    QObject::connect(&dialog, &QProgressDialog::canceled, &dialog,
                     [shared] { shared->cancel.store(true); });
    QTimer poll;
    poll.setInterval(50);
    QObject::connect(&poll, &QTimer::timeout, &dialog, [&] {
        const qint64 total = shared->total.load();
        if (total > 0)
            dialog.setValue(int(std::min<qint64>(999, shared->done.load() * 1000 / total)));
    });
    watcher.setFuture(QtConcurrent::run([job, progress] { return job(progress); }));
    poll.start();
    if (!watcher.isFinished())
        loop.exec(); // the modal dialog keeps input away from the window, Cancel stays live
    poll.stop();
    // Read the flag first: closing a QProgressDialog emits canceled().
    if (cancelled)
        *cancelled = shared->cancel.load();
    QObject::disconnect(&dialog, &QProgressDialog::canceled, nullptr, nullptr);
    dialog.hide();
    return watcher.result();
}

} // namespace mocapcut
