// SPDX-License-Identifier: GPL-3.0-or-later
#include "similaritypanel.h"

#include "library/labelmatches.h"
#include "document/project.h"
#include "library/projectlibrary.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace mocapcut {
namespace {
constexpr int kRoleIndex = Qt::UserRole + 1;
}

SimilarityPanel::SimilarityPanel(QWidget *parent)
    : QWidget(parent)
    , mQueryLabel(new QLabel(this))
    , mTopLabel(new QLabel(this))
    , mTop(new QSpinBox(this))
    , mFind(new QPushButton(this))
    , mCancel(new QPushButton(this))
    , mProgress(new QLabel(this))
    , mResults(new QTreeWidget(this))
    , mLabel(new QLineEdit(this))
    , mLabelAll(new QPushButton(this))
    , mSuggest(new QPushButton(this))
    , mAccept(new QPushButton(this))
{
    setObjectName(QStringLiteral("similarityPanel"));
    mFind->setObjectName(QStringLiteral("findSimilar"));
    mCancel->setObjectName(QStringLiteral("cancelSearch"));
    mResults->setObjectName(QStringLiteral("similarityResults"));
    mQueryLabel->setObjectName(QStringLiteral("similarityQuery"));
    mLabel->setObjectName(QStringLiteral("matchLabel"));
    mLabelAll->setObjectName(QStringLiteral("labelAllMatches"));
    mSuggest->setObjectName(QStringLiteral("suggestLabels"));
    mAccept->setObjectName(QStringLiteral("acceptSuggestions"));
    mTop->setRange(1, 200);
    mTop->setValue(10);
    mQueryLabel->setWordWrap(true);
    mResults->setColumnCount(4);
    mResults->setRootIsDecorated(false);
    mResults->setUniformRowHeights(true);
    mResults->header()->setStretchLastSection(true);
    // Distance, take and frames are short and must be read whole; the clip column takes the rest.
    for (int c = 0; c < 3; ++c)
        mResults->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    // A few rows stay visible even when the dock shares its column with others.
    mResults->setMinimumHeight(mResults->fontMetrics().height() * 4);
    mProgress->setObjectName(QStringLiteral("similarityProgress"));
    mProgress->setWordWrap(true);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(mQueryLabel);
    auto *row = new QHBoxLayout;
    row->addWidget(mTopLabel);
    row->addWidget(mTop);
    row->addWidget(mFind);
    row->addWidget(mCancel);
    layout->addLayout(row);
    layout->addWidget(mProgress);
    layout->addWidget(mResults, 1);
    auto *labelRow = new QHBoxLayout;
    labelRow->addWidget(mLabel, 1);
    labelRow->addWidget(mLabelAll);
    layout->addLayout(labelRow);
    auto *suggestRow = new QHBoxLayout;
    suggestRow->addWidget(mSuggest);
    suggestRow->addWidget(mAccept);
    layout->addLayout(suggestRow);

    connect(mFind, &QPushButton::clicked, this, &SimilarityPanel::findSimilar);
    connect(mCancel, &QPushButton::clicked, this, &SimilarityPanel::cancel);
    connect(mLabelAll, &QPushButton::clicked, this, &SimilarityPanel::labelAllMatches);
    connect(mLabel, &QLineEdit::textChanged, this, &SimilarityPanel::updateButtons);
    connect(mSuggest, &QPushButton::clicked, this, &SimilarityPanel::suggestLabels);
    connect(mAccept, &QPushButton::clicked, this, &SimilarityPanel::acceptSuggestions);
    connect(mResults, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem *item, int) { onItemActivated(item); });
    connect(mResults, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem *item, int) { onItemActivated(item); });
    connect(&mSearchWatcher, &QFutureWatcherBase::finished, this, &SimilarityPanel::onSearchFinished);
    connect(&mSuggestWatcher, &QFutureWatcherBase::finished, this, &SimilarityPanel::onSuggestFinished);
    retranslateUi();
    updateButtons();
}

SimilarityPanel::~SimilarityPanel()
{
    // The jobs read the library snapshot they share; stop them before the watchers go.
    if (mCancelFlag)
        *mCancelFlag = true;
    mSearchWatcher.waitForFinished();
    mSuggestWatcher.waitForFinished();
}

void SimilarityPanel::setProject(Project *project)
{
    if (mProject == project)
        return;
    cancel();
    mProject = project;
    mMatches.clear();
    mSuggestions.clear();
    mQueryTake = -1;
    showMatches();
    retranslateUi();
    updateButtons();
}

void SimilarityPanel::setQuery(int takeIndex, int first, int last)
{
    if (first > last)
        std::swap(first, last);  // a range dragged right to left
    mQueryTake = takeIndex;
    mQueryFirst = first;
    mQueryLast = last;
    mStale = !mMatches.empty() && !mShowingSuggestions
        && (takeIndex != mResultTake || first != mResultFirst || last != mResultLast);
    retranslateUi();
    updateButtons();
}

bool SimilarityPanel::isSearching() const
{
    // Not the watchers' isRunning(): a job can be finished before its finished() handler
    // has stored the results, and callers must not see "idle" with the list still empty.
    return mBusy;
}

bool SimilarityPanel::beginJob()
{
    if (!mProject)
        return false;
    // Values only (names, cut lists, shared features, cache files): the job reads the rest.
    mInputs = std::make_shared<const SimilarityLibraryInputs>(similarityLibraryInputsOf(*mProject));
    mCancelFlag = std::make_shared<std::atomic<bool>>(false);
    ++mGeneration;
    mLastBuildStep = -1;
    return true;
}

LibraryBuildProgress SimilarityPanel::buildProgress(quint64 generation)
{
    QPointer<SimilarityPanel> self(this);
    return [self, generation](int done, int total) {
        // At most twenty updates however many takes: each one is a queued call and a repaint.
        const int step = total > 0 ? done * 20 / total : 20;
        QMetaObject::invokeMethod(
            self.data(), [self, generation, done, total, step] {
                if (self && step != self->mLastBuildStep) {
                    self->mLastBuildStep = step;
                    self->showBuildProgress(generation, done, total);
                }
            },
            Qt::QueuedConnection);
    };
}

void SimilarityPanel::showBuildProgress(quint64 generation, int done, int total)
{
    if (generation != mGeneration)
        return;
    const auto text = [done, total] { return tr("Reading the feature cache: %1 of %n take(s)…", nullptr, total).arg(done); };
    // Shown in the panel only: repeated as status messages, a long build would keep every
    // other message off the status bar.
    setProgress(text);
    emit cacheReadProgress(done, total);
}

std::function<void(std::shared_ptr<const SimilarityLibrary>)> SimilarityPanel::libraryReady(quint64 generation)
{
    QPointer<SimilarityPanel> self(this);
    return [self, generation](std::shared_ptr<const SimilarityLibrary> library) {
        QMetaObject::invokeMethod(
            self.data(), [self, generation, library] {
                // Before any match of the job arrives (same thread, queued in order): the list names takes from it.
                if (self && generation == self->mGeneration)
                    self->mLibrary = library;
            },
            Qt::QueuedConnection);
    };
}

void SimilarityPanel::findSimilar()
{
    if (!mProject || mQueryTake < 0 || isSearching() || !beginJob())
        return;
    const quint64 generation = mGeneration;
    mMatches.clear();
    mShowingSuggestions = false;
    mStale = false;
    mResultTake = mQueryTake;
    mResultFirst = mQueryFirst;
    mResultLast = mQueryLast;
    showMatches();
    SearchOptions options;
    options.topK = mTop->value();
    // Each finished take is posted to the GUI thread, so the list fills while the search runs.
    QPointer<SimilarityPanel> self(this);
    auto onTake = [self, generation](int, const std::vector<SimilarityMatch> &m, int done, int total) {
        QMetaObject::invokeMethod(
            self.data(), [self, generation, m, done, total] {
                if (self)
                    self->addTakeMatches(generation, m, done, total);
            },
            Qt::QueuedConnection);
    };
    const auto inputs = mInputs;
    const auto flag = mCancelFlag;
    const SimilarityQuery query{mQueryTake, mQueryFirst, mQueryLast};
    const auto progress = buildProgress(generation);
    const auto ready = libraryReady(generation);
    mSearchWatcher.setFuture(QtConcurrent::run([inputs, flag, query, options, onTake, progress, ready] {
        SearchJob job;
        auto library = std::make_shared<SimilarityLibrary>();
        if (!buildSimilarityLibrary(*inputs, *library, progress, flag.get()))
            return job;
        job.library = library;
        ready(library);
        job.matches = SimilaritySearch(*library).run(query, options, onTake, flag.get(), &job.error);
        return job;
    }));
    mBusy = true;
    const int takes = static_cast<int>(mInputs->takes.size());
    setProgress([takes] { return tr("Searching %n take(s)…", nullptr, takes); });
    emit busyChanged(true);
    updateButtons();
}

void SimilarityPanel::cancel()
{
    if (mCancelFlag)
        *mCancelFlag = true;
}

void SimilarityPanel::addTakeMatches(quint64 generation, const std::vector<SimilarityMatch> &matches, int done, int total)
{
    if (generation != mGeneration)
        return;  // a late result of a search that was replaced
    mMatches.insert(mMatches.end(), matches.begin(), matches.end());
    std::sort(mMatches.begin(), mMatches.end());
    if (static_cast<int>(mMatches.size()) > mTop->value())
        mMatches.resize(static_cast<size_t>(mTop->value()));
    setProgress([done, total] { return tr("Searched %1 of %n take(s)…", nullptr, total).arg(done); });
    showMatches();
}

void SimilarityPanel::onSearchFinished()
{
    mBusy = false;
    mInputs.reset(); // the job's copy of the takes is not needed any more
    const bool cancelled = mCancelFlag && mCancelFlag->load();
    const SearchJob job = mSearchWatcher.result();
    if (job.library)
        mLibrary = job.library;
    if (!cancelled)
        mMatches = job.matches;
    showMatches();
    const int found = static_cast<int>(mMatches.size());
    if (!cancelled && !job.error.isEmpty()) {
        // The query itself was refused (a range too short, a take without features).
        const QString error = job.error;
        setProgress([error] { return error; });
        emit message(error);
    } else {
        setProgress([cancelled, found] {
            return cancelled ? tr("Search cancelled; %n match(es) so far.", nullptr, found) : tr("%n match(es).", nullptr, found);
        });
    }
    emit busyChanged(false);
    updateButtons();
}

void SimilarityPanel::showMatches()
{
    mResults->clear();
    mResults->setHeaderLabels({tr("Distance"), tr("Take"), tr("Frames"), tr("Clip")});
    for (size_t i = 0; i < mMatches.size(); ++i) {
        const SimilarityMatch &m = mMatches[i];
        auto *item = new QTreeWidgetItem(mResults);
        item->setText(0, QString::number(double(m.distance), 'f', 3));
        const LibraryTake *t = mLibrary && m.take < mLibrary->takeCount() ? &mLibrary->take(m.take) : nullptr;
        item->setText(1, t ? t->name : QString());
        // A run of a repeated motion says how many periods of the query it holds.
        item->setText(2, m.cycles > 1 ? tr("%1–%2 (%n cycle(s))", nullptr, m.cycles).arg(m.first).arg(m.last)
                                      : tr("%1–%2").arg(m.first).arg(m.last));
        if (m.clip >= 0 && t) {
            const QString label = t->cuts.clipAttributes(m.clip).label;
            item->setText(3, label.isEmpty() ? tr("Clip %1").arg(m.clip + 1) : tr("Clip %1: %2").arg(m.clip + 1).arg(label));
        }
        item->setData(0, kRoleIndex, QVariant::fromValue(i)); // the row's index in mMatches / mSuggestions
    }
    mResults->resizeColumnToContents(0);
    updateButtons();
}

void SimilarityPanel::onItemActivated(QTreeWidgetItem *item)
{
    const size_t i = item->data(0, kRoleIndex).value<size_t>();
    if (mShowingSuggestions) {
        if (i < mSuggestions.size() && mProject) {
            const LabelSuggestion &s = mSuggestions[i];
            if (MotionDocument *doc = mProject->take(s.take); doc && s.clip < doc->clipCount())
                emit matchActivated(s.take, doc->clip(s.clip).first, doc->clip(s.clip).last);
        }
        return;
    }
    if (i < mMatches.size()) {
        const auto &match = mMatches[i];
        emit matchActivated(match.take, match.first, match.last);
    }
}

void SimilarityPanel::labelAllMatches()
{
    const QString label = mLabel->text().trimmed();
    if (!mProject || label.isEmpty() || mMatches.empty() || mShowingSuggestions)
        return;
    const LabelMatchesResult r = LabelMatches::apply(*mProject, mMatches, label);
    emit message(tr("Labelled %n clip(s) as \"%1\"; %2 match(es) did not cover a clip.", nullptr, r.clipsLabelled)
                     .arg(label).arg(r.skipped));
}

void SimilarityPanel::suggestLabels()
{
    if (!mProject || isSearching() || !beginJob())
        return;
    const auto inputs = mInputs;
    const auto flag = mCancelFlag;
    const auto progress = buildProgress(mGeneration);
    const auto ready = libraryReady(mGeneration);
    mSuggestWatcher.setFuture(QtConcurrent::run([inputs, flag, progress, ready] {
        SuggestJob job;
        auto library = std::make_shared<SimilarityLibrary>();
        if (!buildSimilarityLibrary(*inputs, *library, progress, flag.get()))
            return job;
        job.library = library;
        ready(library);
        job.suggestions = LabelSuggester(*library).suggest({}, flag.get());
        return job;
    }));
    mBusy = true;
    setProgress([] { return tr("Comparing unlabelled clips with labelled ones…"); });
    emit busyChanged(true);
    updateButtons();
}

void SimilarityPanel::onSuggestFinished()
{
    mBusy = false;
    mInputs.reset();
    SuggestJob job = mSuggestWatcher.result();
    if (job.library)
        mLibrary = job.library;
    mSuggestions = std::move(job.suggestions);
    mShowingSuggestions = true;
    showSuggestions();
    mStale = false;
    const bool cancelled = mCancelFlag && mCancelFlag->load();
    const int suggested = static_cast<int>(mSuggestions.size());
    setProgress([cancelled, suggested] {
        return cancelled ? tr("Suggestions cancelled.") : tr("%n suggestion(s); check the ones to accept.", nullptr, suggested);
    });
    emit busyChanged(false);
    updateButtons();
}

void SimilarityPanel::showSuggestions()
{
    mResults->clear();
    mResults->setHeaderLabels({tr("Distance"), tr("Take"), tr("Clip"), tr("Suggested label")});
    for (size_t i = 0; i < mSuggestions.size(); ++i) {
        const LabelSuggestion &s = mSuggestions[i];
        auto *item = new QTreeWidgetItem(mResults);
        item->setText(0, QString::number(double(s.distance), 'f', 3));
        item->setText(1, mLibrary ? mLibrary->take(s.take).name : QString());
        item->setText(2, tr("Clip %1").arg(s.clip + 1));
        item->setText(3, tr("%1 (like %2, clip %3)").arg(s.label, mLibrary ? mLibrary->take(s.sourceTake).name : QString()).arg(s.sourceClip + 1));
        item->setCheckState(0, Qt::Checked);
        item->setData(0, kRoleIndex, QVariant::fromValue(i)); // the row's index in mMatches / mSuggestions
    }
    mResults->resizeColumnToContents(0);
}

void SimilarityPanel::acceptSuggestions()
{
    if (!mProject || !mShowingSuggestions)
        return;
    std::vector<LabelSuggestion> accepted;
    for (int r = 0; r < mResults->topLevelItemCount(); ++r) {
        QTreeWidgetItem *item = mResults->topLevelItem(r);
        const size_t i = item->data(0, kRoleIndex).value<size_t>();
        if (item->checkState(0) == Qt::Checked && i < mSuggestions.size())
            accepted.push_back(mSuggestions[i]);
    }
    const LabelMatchesResult r = LabelMatches::applySuggestions(*mProject, accepted);
    emit message(tr("Accepted %n suggested label(s).", nullptr, r.clipsLabelled));
    mSuggestions.clear();
    mShowingSuggestions = false;
    setProgress({});
    showMatches();
}

void SimilarityPanel::setProgress(std::function<QString()> text)
{
    mProgressText = std::move(text);
    updateStaleNote();
}

void SimilarityPanel::updateStaleNote()
{
    QString text = mProgressText ? mProgressText() : QString();
    if (mStale) {
        const MotionDocument *doc = mProject ? mProject->take(mResultTake) : nullptr;
        const QString note = tr("These matches are for %1, frames %2–%3; press Find similar to search for the new selection.")
                                 .arg(doc ? doc->name() : QString())
                                 .arg(mResultFirst)
                                 .arg(mResultLast);
        text = text.isEmpty() ? note : tr("%1 %2").arg(text, note);
    }
    mProgress->setText(text);
    // Stale rows are drawn in the disabled colour, but stay clickable.
    const QColor colour = palette().color(mStale ? QPalette::Disabled : QPalette::Active, QPalette::Text);
    for (int r = 0; r < mResults->topLevelItemCount(); ++r)
        for (int c = 0; c < mResults->columnCount(); ++c)
            mResults->topLevelItem(r)->setForeground(c, colour);
}

void SimilarityPanel::updateButtons()
{
    const bool busy = isSearching();
    mFind->setEnabled(!busy && mProject && mQueryTake >= 0);
    mCancel->setEnabled(busy);
    mLabelAll->setEnabled(!busy && mProject && !mMatches.empty() && !mShowingSuggestions && !mLabel->text().trimmed().isEmpty());
    mSuggest->setEnabled(!busy && mProject && mProject->takeCount() > 0);
    mAccept->setEnabled(!busy && mShowingSuggestions && !mSuggestions.empty());
}

void SimilarityPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void SimilarityPanel::retranslateUi()
{
    MotionDocument *doc = mProject && mQueryTake >= 0 ? mProject->take(mQueryTake) : nullptr;
    if (doc) {
        // Frames are inclusive: A-B spans B - A + 1 frames.
        const double seconds = (mQueryLast - mQueryFirst + 1) * doc->frameTime();
        mQueryLabel->setText(tr("Query: %1, frames %2–%3 (%4 s)")
                                 .arg(doc->name())
                                 .arg(mQueryFirst)
                                 .arg(mQueryLast)
                                 .arg(QLocale().toString(seconds, 'f', 1)));
    } else {
        mQueryLabel->setText(tr("Select a clip or a range, then press Find similar."));
    }
    mTopLabel->setText(tr("Matches:"));
    mFind->setText(tr("Find similar"));
    mCancel->setText(tr("Cancel"));
    mLabel->setPlaceholderText(tr("Label"));
    mLabelAll->setText(tr("Label all matches"));
    mSuggest->setText(tr("Suggest labels"));
    mAccept->setText(tr("Accept checked"));
    if (mShowingSuggestions)
        showSuggestions();
    else
        showMatches();
    updateStaleNote();
}

} // namespace mocapcut
