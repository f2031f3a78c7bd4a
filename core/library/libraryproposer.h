// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QStringList>
#include <QTimer>

#include "retrieval/detectorchooser.h"

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace mocapcut {

class LabelLibrary;
class MotionDocument;
class Project;
struct FeatureSignal;

/**
 * The editor side of the library detector ("Learned from this project"): keeps the proposals
 * of a project's not yet curated takes up to date with what its curated takes teach.
 *
 *  - A take the user adds (takeOpened()) to a project with a curated take (isCurated():
 *    a confirmed cut and kMinimumLabelledClips labelled clips) gets the library's candidates
 *    and label suggestions; without one it keeps the change-point candidates it came with.
 *  - propose() is the explicit choice (method combo, Re-detect); without a curated take it
 *    says so (message()) and applies the change-point detector instead.
 *  - When the curated content changes (a cut confirmed, a clip labelled, a curated take
 *    removed…), kDebounceMs after the last such edit the library is rebuilt and every take
 *    that is not curated and either uses the library or still has no decision of the user
 *    (no confirmed cut, no label, method changepoint) gets new proposals. Opening a project
 *    re-proposes nothing: what was saved is shown.
 *
 * Each proposal is one undo entry on its take's stack (MotionDocument::applyProposal()).
 * The work (forward kinematics of the bone directions, the library, the proposals) runs on a
 * worker thread (QtConcurrent), reports progress and can be cancelled; a newer change
 * cancels older work. The worker reads the takes' motion, so this object waits for it
 * before a take it reads is reset or removed, and on destruction: destroy it before the
 * project (the project deletes its takes in its destructor without a signal).
 */
class LibraryProposer : public QObject {
    Q_OBJECT
public:
    static constexpr int kDebounceMs = 800;

    explicit LibraryProposer(Project *project, QObject *parent = nullptr);
    ~LibraryProposer() override;

    void setDebounceInterval(int ms) { mDebounce.setInterval(ms); }

    /**
     * Whether added takes and curation edits bring proposals on their own (the editor's
     * "Learn from curated takes" preference, on by default). Off: only propose() (the user
     * choosing the detector, Re-detect) proposes; what the takes have stays.
     */
    void setAutomatic(bool on);
    bool isAutomatic() const { return mAutomatic; }

    /** Curated takes of the project now. */
    int curatedTakeCount() const;
    /** At least kMinimumCuratedTakes curated takes. */
    bool hasLibrary() const;

    /** Background work running (the progress is meaningful). */
    bool isBusy() const;
    /** Nothing running, nothing waiting (no debounce, no queued take): tests wait for this. */
    bool isIdle() const;
    /**
     * The Automatic detector's last decision (DetectorChooser: leave-one-take-out over the
     * curated takes), made when a take was proposed on its own; empty before the first.
     */
    std::optional<DetectorChoice> choice() const { return mChoice; }
    /** choice() was measured on the curated takes as they are now. */
    bool isChoiceCurrent() const;
    /** Progress of the running work: steps done and the total (0 when idle). */
    int progressDone() const { return mProgressDone; }
    int progressTotal() const { return mProgressTotal; }

public slots:
    /**
     * Proposes for doc from the project's other curated takes, in the background. Without a
     * curated take, emits message() and applies the change-point detector (returns false).
     */
    bool propose(MotionDocument *doc);
    /** A take the user just added: library proposals when the project has a curated take. */
    void takeOpened(MotionDocument *doc);
    /** Stops the running work; queued takes keep what they have. */
    void cancel();
    /** The project was replaced: what is curated now is the baseline, nothing is re-proposed. */
    void resetBaseline();
    /**
     * Makes the Automatic choice again in the background when the curated takes changed since
     * it was made (How the Proposals Did shows it); choiceChanged() when it is made.
     */
    void refreshChoice();

signals:
    void busyChanged(bool busy);
    void progressChanged(int done, int total);
    /** A translated line for the status bar (what was proposed, why nothing was). */
    void message(const QString &text);
    /** doc received new proposals (one undo entry on its stack). */
    void proposalApplied(MotionDocument *doc);
    /** choice() was made again. */
    void choiceChanged();

private:
    struct CuratedKey;
    struct Job;
    struct Result;

    static std::shared_ptr<Result> runJob(const std::shared_ptr<Job> &job);
    void watch(MotionDocument *doc);
    void curatedContentMayHaveChanged();
    void checkLibrary();
    std::vector<CuratedKey> curatedKeys() const;
    /** The key of one take; false when it is not curated. */
    static bool curatedKeyOf(const MotionDocument &doc, CuratedKey &key);
    /**
     * The key of what the user curated in doc (cuts, labels, what its features are), readable
     * or not; false when its cut list is not curated. Compared to tell a curation from features
     * becoming readable.
     */
    static bool curatedContentKeyOf(const MotionDocument &doc, CuratedKey &key);
    static void contentKeyOf(const MotionDocument &doc, CuratedKey &key);
    std::vector<CuratedKey> curatedContent() const;
    /** The keys keyOf gives the project's takes, in project order. */
    std::vector<CuratedKey> keysOf(bool (*keyOf)(const MotionDocument &, CuratedKey &)) const;
    /** A take the library refreshes on its own: renewsWithCuration(), with features to propose from. */
    bool refreshesAutomatically(const MotionDocument &doc) const;
    void enqueue(MotionDocument *doc);
    void startJob();
    void jobFinished();
    /** Cancels the running work and waits for it (before a take it reads changes). */
    void stopAndWait();
    void setBusy(bool busy);
    void updateBusy();

    Project *mProject;
    QTimer mDebounce;
    QTimer mPoll;
    std::vector<CuratedKey> mBaseline;
    std::vector<CuratedKey> mBaselineContent; ///< curatedContent() when mBaseline was taken
    std::vector<QPointer<MotionDocument>> mQueue;
    QFutureWatcher<std::shared_ptr<Result>> mWatcher;
    std::shared_ptr<Job> mJob;               ///< the running job (null when idle)
    std::shared_ptr<const LabelLibrary> mLibrary;
    std::vector<CuratedKey> mLibraryKeys;    ///< what mLibrary was built from
    std::optional<DetectorChoice> mChoice;
    std::vector<CuratedKey> mChoiceKeys;     ///< what mChoice was measured on
    /** Takes the user asked the library for (propose()): the Automatic choice does not apply to them. */
    std::vector<QPointer<MotionDocument>> mExplicit;
    /** Bone directions per take, valid while the take has the same features. */
    struct Directions {
        std::weak_ptr<const FeatureSignal> features;
        std::shared_ptr<const std::vector<float>> values;
    };
    std::map<const MotionDocument *, Directions> mDirections;
    bool mAutomatic = true;
    bool mChoiceWanted = false; ///< refreshChoice() asked for a choice no added take needed yet
    /** What was curated when the user cancelled the learning: refreshChoice() waits for a change. */
    std::vector<CuratedKey> mCancelledKeys;
    bool mUserCancelled = false;
    bool mBusy = false;
    int mProgressDone = 0;
    int mProgressTotal = 0;
};

} // namespace mocapcut
