// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/evaluation.h"

#include <QObject>
#include <QPointer>
#include <map>

QT_BEGIN_NAMESPACE
class QWidget;
QT_END_NAMESPACE

namespace mocapcut {

class MotionDocument;

/**
 * Ground truth of the takes open in the editor: one imported
 * GroundTruth per take, kept as view state (no undo entry, not saved in the
 * project). Switching takes switches the truth shown by the chart markers and
 * the score panel, which both listen to truthChanged().
 */
class GroundTruthController : public QObject {
    Q_OBJECT
public:
    /** dialogParent is used for the file dialog and the error box. */
    explicit GroundTruthController(QWidget *dialogParent, QObject *parent = nullptr);
    ~GroundTruthController() override;

    /** Without interaction (tests): no dialogs, errors go to errorOccurred only. */
    void setInteractive(bool on) { mInteractive = on; }

    MotionDocument *currentDocument() const;
    /** The truth imported for doc, or null. */
    const GroundTruth *truthFor(const MotionDocument *doc) const;
    /** The truth of the current take, or null. */
    const GroundTruth *currentTruth() const;
    /** Path the current take's truth was read from (empty without one). */
    QString currentPath() const;

    bool markersVisible() const { return mMarkersVisible; }

public slots:
    void setCurrentDocument(MotionDocument *doc);
    /** Asks for a JSON file and imports it for the current take. */
    bool importDialog();
    /** Reads path for the current take; on failure reports "file: reason" and keeps the old truth. */
    bool importFile(const QString &path);
    /** Forgets the current take's truth. */
    void clearCurrent();
    void setMarkersVisible(bool on);

signals:
    /** The truth of the current take changed (import, clear, take switch). */
    void truthChanged();
    /** A file was imported successfully for the current take (after truthChanged()). */
    void truthImported();
    void markersVisibleChanged(bool on);
    void errorOccurred(const QString &message);
    void statusMessage(const QString &message);

private:
    struct Entry {
        GroundTruth truth;
        QString path;
    };
    void fail(const QString &message);

    QWidget *mDialogParent;
    QPointer<MotionDocument> mCurrent;
    std::map<const MotionDocument *, Entry> mEntries;
    bool mInteractive = true;
    bool mMarkersVisible = true;
};

} // namespace mocapcut
