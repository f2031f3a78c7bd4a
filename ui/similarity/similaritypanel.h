#pragma once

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
    std::shared_ptr<SimilarityLibrary> snapshot() const;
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

    std::vector<SimilarityMatch> mMatches;
    std::vector<LabelSuggestion> mSuggestions;
    std::shared_ptr<SimilarityLibrary> mLibrary;  ///< snapshot the running job reads
    std::shared_ptr<std::atomic<bool>> mCancelFlag;
    quint64 mGeneration = 0;
    bool mShowingSuggestions = false;
    bool mBusy = false;  ///< a search or suggestion job runs or its results are not handled yet
    QFutureWatcher<std::vector<SimilarityMatch>> mSearchWatcher;
    QFutureWatcher<std::vector<LabelSuggestion>> mSuggestWatcher;
};

} // namespace mocapcut
