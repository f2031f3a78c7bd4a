// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "library/projectlibrary.h"
#include "retrieval/labelsuggester.h"
#include "retrieval/similaritysearch.h"

#include <QFutureWatcher>
#include <QPointer>
#include <QWidget>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTreeWidget;
class QTreeWidgetItem;

namespace mocapcut {

class Project;

/**
 * "Find similar motions": searches every take of the project for stretches like the
 * selected clip or range (SimilaritySearch on a worker thread), lists the matches with
 * their distance as they arrive, can be cancelled, and offers "Label all matches as …"
 * and "Suggest labels". It knows nothing of the main window: the window tells it the
 * query (setQuery) and opens a take at a range when matchActivated() is emitted.
 *
 * The library a search or a suggestion run needs is built by the same worker job (reading
 * the cached sequences of the takes not shown, half a second for a thousand takes): the
 * panel gathers only the takes' values on the GUI thread, reports the build's progress
 * through message() and can cancel it like the search.
 */
class SimilarityPanel : public QWidget {
    Q_OBJECT
public:
    explicit SimilarityPanel(QWidget *parent = nullptr);
    ~SimilarityPanel() override;

    /** The project to search (may be null). Cancels a running search. */
    void setProject(Project *project);
    /**
     * What "Find similar" looks for: frames [first, last] of take takeIndex (-1 = nothing
     * selected); a range given right to left is swapped. The query label shows the range and its length.
     */
    void setQuery(int takeIndex, int first, int last);

    /** A search or suggestion run is going on (true until its results are listed). */
    bool isSearching() const;
    /** Matches listed now, best first. */
    const std::vector<SimilarityMatch> &matches() const { return mMatches; }
    /** The listed matches are for another query than the current one (it changed after the search). */
    bool resultsStale() const { return mStale; }
    /** Suggestions listed now. */
    const std::vector<LabelSuggestion> &suggestions() const { return mSuggestions; }
    /** The library the listed results refer to; null until a job has built one. */
    const SimilarityLibrary *library() const { return mLibrary.get(); }

public slots:
    /** Starts a search for the current query (replaces the list). */
    void findSimilar();
    void cancel();
    /** Labels the clips of the listed matches with the text in the label field. */
    void labelAllMatches();
    /** Proposes labels for the unlabelled clips from the labelled ones (runs in the background). */
    void suggestLabels();
    /** Applies the checked suggestions (one undo macro per take). */
    void acceptSuggestions();

signals:
    /** The user picked a match: open take takeIndex and select frames [first, last]. */
    void matchActivated(int takeIndex, int first, int last);
    /** A search or suggestion run started or ended. */
    void busyChanged(bool busy);
    /** One line for the status bar (translated). */
    void message(const QString &text);
    /**
     * Reading the feature cache for the library: done of total takes. The panel shows it in its
     * own progress line; it is not a status-bar message (a long build would keep others off).
     */
    void cacheReadProgress(int done, int total);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateButtons();
    void addTakeMatches(quint64 generation, const std::vector<SimilarityMatch> &matches, int done, int total);
    void showMatches();
    void showSuggestions();
    void onSearchFinished();
    void onSuggestFinished();
    void onItemActivated(QTreeWidgetItem *item);
    /** Starts a job: gathers the project's takes here, a new cancel flag and generation; false without a project. */
    bool beginJob();
    /** What a job posts while it builds its library (progress) and when the library is ready. */
    LibraryBuildProgress buildProgress(quint64 generation);
    std::function<void(std::shared_ptr<const SimilarityLibrary>)> libraryReady(quint64 generation);
    void showBuildProgress(quint64 generation, int done, int total);
    /** Sets the progress line; text is called again on a language change. */
    void setProgress(std::function<QString()> text);
    void updateStaleNote();

    QPointer<Project> mProject;
    int mQueryTake = -1;
    int mQueryFirst = 0;
    int mQueryLast = -1;
    int mResultTake = -1;  ///< the query the listed matches answer
    int mResultFirst = 0;
    int mResultLast = -1;
    bool mStale = false;
    std::function<QString()> mProgressText;

    QLabel *mQueryLabel;
    QLabel *mTopLabel;
    QSpinBox *mTop;
    QPushButton *mFind;
    QPushButton *mCancel;
    QLabel *mProgress;
    QTreeWidget *mResults;
    QLineEdit *mLabel;
    QPushButton *mLabelAll;
    QPushButton *mSuggest;
    QPushButton *mAccept;

    /** What a job gives back: the library it built (null when cancelled first), its results, a failed query's reason. */
    struct SearchJob {
        std::shared_ptr<const SimilarityLibrary> library;
        std::vector<SimilarityMatch> matches;
        QString error;
    };
    struct SuggestJob {
        std::shared_ptr<const SimilarityLibrary> library;
        std::vector<LabelSuggestion> suggestions;
    };

    std::vector<SimilarityMatch> mMatches;
    std::vector<LabelSuggestion> mSuggestions;
    std::shared_ptr<const SimilarityLibrary> mLibrary;  ///< what the listed results refer to
    std::shared_ptr<const SimilarityLibraryInputs> mInputs; ///< what the running job builds its library from
    std::shared_ptr<std::atomic<bool>> mCancelFlag;
    quint64 mGeneration = 0;
    int mLastBuildStep = -1; ///< the last progress step shown (in twentieths)
    bool mShowingSuggestions = false;
    bool mBusy = false;  ///< a search or suggestion job runs or its results are not handled yet
    QFutureWatcher<SearchJob> mSearchWatcher;
    QFutureWatcher<SuggestJob> mSuggestWatcher;
};

} // namespace mocapcut
