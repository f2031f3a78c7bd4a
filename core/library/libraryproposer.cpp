// SPDX-License-Identifier: GPL-3.0-or-later
#include "libraryproposer.h"

#include "retrieval/detectorchooser.h"

#include "library/cachedchoice.h"
#include "library/curatedlibrary.h"
#include "document/motiondocument.h"
#include "document/project.h"
#include "project/takecache.h"

#include "analysis/bonedirections.h"
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "retrieval/labellibrary.h"

#include <QtConcurrent>

#include <algorithm>
#include <optional>

namespace mocapcut {

/** What the library is built from, compared to notice that the curated content changed. */
struct LibraryProposer::CuratedKey {
    const MotionDocument *doc = nullptr;
    // What the take's features are, not where they are held: the same source and bone map give
    // the same features whether they come from the cache or from the motion read later, so a
    // lazy take's motion arriving does not re-propose the others.
    QByteArray sha256;
    QByteArray mapKey;
    bool readable = false; ///< features in memory or a feature cache to read them from
    std::vector<int> cuts;
    QStringList labels;

    bool operator==(const CuratedKey &o) const
    {
        return doc == o.doc && sha256 == o.sha256 && mapKey == o.mapKey && readable == o.readable && cuts == o.cuts
            && labels == o.labels;
    }
};

/**
 * The inputs of one background run, copied on the GUI thread. The takes' motion is read
 * through pointers: stopAndWait() keeps them alive and unchanged while the job runs.
 */
struct LibraryProposer::Job {
    struct Source {
        const Take *take = nullptr;
        std::shared_ptr<const FeatureSignal> features;
        std::shared_ptr<const std::vector<float>> directions; ///< null: compute
        /**
         * The take's feature cache: a curated take opened from it and not shown (no motion, no
         * features) is known from the samples read from here, and every curated take with one is
         * for the Automatic choice (kept with the project's cache, shared with the command line).
         */
        QString cacheFile;
        QByteArray sha256;
        QByteArray mapKey;
    };
    struct Target {
        QPointer<MotionDocument> doc;
        Source source;
        int curatedIndex = -1; ///< the target is curated itself: its own library leaves it out
        bool automatic = true; ///< proposed on its own (added, learned again), not chosen by the user: the Automatic choice applies
    };
    std::vector<Source> curated;
    std::vector<CuratedTake> curatedTakes; ///< cuts and labels; features/directions filled by the worker
    std::vector<Target> targets;
    std::shared_ptr<const LabelLibrary> library; ///< null: build
    std::optional<DetectorChoice> choice;        ///< empty: choose (a target is automatic)
    bool choose = false;
    QString choicePath; ///< where the choice is kept (detectorChoicePath() of the project's cache folder); empty: not kept
    std::vector<CuratedKey> keys;
    std::atomic<bool> cancel{false};
    std::atomic<int> done{0};
    int total = 0;
};

struct LibraryProposer::Result {
    std::shared_ptr<const LabelLibrary> library;
    std::vector<std::shared_ptr<const std::vector<float>>> curatedDirections;
    std::vector<std::shared_ptr<const std::vector<float>>> targetDirections;
    std::vector<std::optional<LibraryProposal>> proposals; ///< per target; empty when not computed
    std::optional<DetectorChoice> choice;
};

LibraryProposer::LibraryProposer(Project *project, QObject *parent)
    : QObject(parent)
    , mProject(project)
{
    mDebounce.setSingleShot(true);
    mDebounce.setInterval(kDebounceMs);
    connect(&mDebounce, &QTimer::timeout, this, &LibraryProposer::checkLibrary);
    mPoll.setInterval(100);
    connect(&mPoll, &QTimer::timeout, this, [this] {
        if (!mJob)
            return;
        const int done = mJob->done.load(std::memory_order_relaxed);
        if (done != mProgressDone || mJob->total != mProgressTotal) {
            mProgressDone = done;
            mProgressTotal = mJob->total;
            emit progressChanged(mProgressDone, mProgressTotal);
        }
    });
    connect(&mWatcher, &QFutureWatcher<std::shared_ptr<Result>>::finished, this, &LibraryProposer::jobFinished);
    for (MotionDocument *d : project->takes())
        watch(d);
    connect(project, &Project::takeAdded, this, [this](int index) {
        MotionDocument *doc = mProject->take(index);
        watch(doc);
        // Loading a project adds its takes one by one; they are the baseline, not a change
        // (unless an edit before is still waiting to be checked). Takes are added at the end,
        // so the baseline (in project order) grows by the new take's key: recomputing every
        // take's key per added take made opening 10,000 takes quadratic.
        if (mDebounce.isActive())
            return;
        if (index != mProject->takeCount() - 1) {
            mBaseline = curatedKeys();
            mBaselineContent = curatedContent();
            return;
        }
        CuratedKey k;
        if (curatedKeyOf(*doc, k))
            mBaseline.push_back(std::move(k));
        CuratedKey content;
        if (curatedContentKeyOf(*doc, content))
            mBaselineContent.push_back(std::move(content));
    });
    connect(project, &Project::takeAboutToBeRemoved, this, [this](int index) {
        const MotionDocument *doc = mProject->take(index);
        stopAndWait();
        mDirections.erase(doc);
        mQueue.erase(std::remove_if(mQueue.begin(), mQueue.end(), [doc](const QPointer<MotionDocument> &p) { return !p || p == doc; }),
                     mQueue.end());
    });
    connect(project, &Project::takeRemoved, this, [this] {
        if (mProject->takeCount() == 0) {
            // The project was closed or cleared: nothing to learn from, nothing to wait for.
            mDebounce.stop();
            mBaseline.clear();
            mBaselineContent.clear();
            mQueue.clear();
            updateBusy();
            return;
        }
        curatedContentMayHaveChanged();
    });
    mBaseline = curatedKeys();
    mBaselineContent = curatedContent();
}

LibraryProposer::~LibraryProposer()
{
    stopAndWait();
}

void LibraryProposer::watch(MotionDocument *doc)
{
    if (!doc)
        return;
    connect(doc, &MotionDocument::cutsChanged, this, &LibraryProposer::curatedContentMayHaveChanged);
    connect(doc, &MotionDocument::featuresChanged, this, &LibraryProposer::curatedContentMayHaveChanged);
    connect(doc, &MotionDocument::aboutToReset, this, [this, doc] {
        // The worker may be reading this take's motion: let it finish before the motion goes.
        if (mJob) {
            bool reads = false;
            for (const Job::Target &t : mJob->targets)
                reads = reads || t.doc == doc;
            for (const CuratedKey &k : mJob->keys)
                reads = reads || k.doc == doc;
            if (reads)
                stopAndWait();
        }
    });
    connect(doc, &MotionDocument::reset, this, &LibraryProposer::curatedContentMayHaveChanged);
}

int LibraryProposer::curatedTakeCount() const
{
    return mocapcut::curatedTakeCount(*mProject);
}

bool LibraryProposer::hasLibrary() const
{
    return curatedTakeCount() >= kMinimumCuratedTakes;
}

bool LibraryProposer::isBusy() const
{
    return mBusy;
}

bool LibraryProposer::isIdle() const
{
    return !mJob && !mDebounce.isActive() && mQueue.empty();
}

bool LibraryProposer::curatedKeyOf(const MotionDocument &d, CuratedKey &k)
{
    if (!isCurated(d))
        return false;
    contentKeyOf(d, k);
    k.readable = d.features() != nullptr || !d.data().featureCacheFile.isEmpty();
    return true;
}

bool LibraryProposer::curatedContentKeyOf(const MotionDocument &d, CuratedKey &k)
{
    if (!isCurated(d.cutList(), true))
        return false;
    contentKeyOf(d, k);
    return true;
}

void LibraryProposer::contentKeyOf(const MotionDocument &d, CuratedKey &k)
{
    k = CuratedKey();
    k.doc = &d;
    k.sha256 = d.source().sha256;
    k.mapKey = cacheKeyOf(d.data());
    k.readable = false;
    const CutList &cuts = d.cutList();
    // As curatedTakeOf(): each clip between confirmed cuts labelled from its first frame.
    auto labelAt = [&cuts](int frame) {
        const ClipAttributes &a = cuts.clipAttributes(cuts.clipAt(frame));
        return a.excluded ? QString() : a.label.trimmed();
    };
    k.labels << labelAt(0);
    for (const Cut &c : cuts.cuts()) {
        if (!c.isConfirmed())
            continue;
        k.cuts.push_back(c.frame);
        k.labels << labelAt(c.frame);
    }
}

std::vector<LibraryProposer::CuratedKey> LibraryProposer::keysOf(bool (*keyOf)(const MotionDocument &, CuratedKey &)) const
{
    std::vector<CuratedKey> keys;
    for (const MotionDocument *d : mProject->takes()) {
        CuratedKey k;
        if (keyOf(*d, k))
            keys.push_back(std::move(k));
    }
    return keys;
}

std::vector<LibraryProposer::CuratedKey> LibraryProposer::curatedContent() const
{
    return keysOf(&LibraryProposer::curatedContentKeyOf);
}

std::vector<LibraryProposer::CuratedKey> LibraryProposer::curatedKeys() const
{
    return keysOf(&LibraryProposer::curatedKeyOf);
}

bool LibraryProposer::refreshesAutomatically(const MotionDocument &doc) const
{
    return doc.features() && doc.frameCount() >= 2 && renewsWithCuration(doc);
}

void LibraryProposer::curatedContentMayHaveChanged()
{
    mDebounce.start();
    updateBusy();
}

void LibraryProposer::checkLibrary()
{
    std::vector<CuratedKey> keys = curatedKeys();
    if (keys == mBaseline) {
        updateBusy();
        return;
    }
    const bool had = !mBaseline.empty();
    mBaseline = std::move(keys);
    // A curated take whose features became readable (read again after the project opened
    // without its cache, a source located) changes what the library can read, not what was
    // curated: the library's saved proposals stay, as for opening the project; only the takes
    // that still have the change points' candidates (added while nothing curated was
    // readable) get the library's now.
    std::vector<CuratedKey> content = curatedContent();
    const bool curationChanged = content != mBaselineContent;
    mBaselineContent = std::move(content);
    if (!mAutomatic) {
        updateBusy();
        return;
    }
    if (!hasLibrary()) {
        if (had && curationChanged)
            emit message(tr("The project has no curated take any more; the other takes keep their proposals."));
        updateBusy();
        return;
    }
    bool any = false;
    for (MotionDocument *d : mProject->takes()) {
        if (refreshesAutomatically(*d) && (curationChanged || d->detectionParams().method != QLatin1String(kLibraryMethodId))) {
            enqueue(d);
            any = true;
        }
    }
    if (any)
        startJob(); // cancels older work: it learned from what the curated takes were
    else
        updateBusy();
}

bool LibraryProposer::propose(MotionDocument *doc)
{
    if (!doc || mProject->indexOf(doc) < 0)
        return false;
    if (!doc->features()) {
        emit message(doc->featureMessage().isEmpty() ? tr("%1 has no features to learn proposals for.").arg(doc->name())
                                                     : doc->featureMessage());
        return false;
    }
    int others = 0;
    for (const MotionDocument *d : mProject->takes())
        others += d != doc && isCurated(*d) ? 1 : 0;
    if (others < kMinimumCuratedTakes) {
        emit message(tr("The project has no curated take to learn from yet (a take with confirmed cuts and at least %1 "
                        "labelled clips); %2 uses the change-point detector.")
                         .arg(kMinimumLabelledClips)
                         .arg(doc->name()));
        DetectionParams p = doc->detectionParams();
        p.method = QString::fromLatin1(ChangePointDetector::kId);
        if (p != doc->detectionParams())
            doc->setDetectionParams(p, true);
        else
            doc->applyDetection();
        return false;
    }
    enqueue(doc);
    if (std::find(mExplicit.begin(), mExplicit.end(), doc) == mExplicit.end())
        mExplicit.emplace_back(doc);
    startJob();
    return true;
}

void LibraryProposer::takeOpened(MotionDocument *doc)
{
    if (!doc || !doc->features() || mProject->indexOf(doc) < 0)
        return;
    for (const Cut &c : doc->cutList().cuts())
        if (c.isConfirmed())
            return;
    if (!mAutomatic || detectorForNewTake(curatedTakeCount(), doc->detectionParams().method) != QLatin1String(kLibraryMethodId))
        return; // the candidates of "Detector for new takes" it was opened with stay
    enqueue(doc);
    startJob();
}

void LibraryProposer::setAutomatic(bool on)
{
    mAutomatic = on;
}

void LibraryProposer::enqueue(MotionDocument *doc)
{
    for (const QPointer<MotionDocument> &p : mQueue)
        if (p == doc)
            return;
    mQueue.emplace_back(doc);
}

void LibraryProposer::cancel()
{
    mDebounce.stop();
    if (mJob) {
        mUserCancelled = true;
        mJob->cancel.store(true);
    }
    mQueue.clear();
    updateBusy();
}

void LibraryProposer::resetBaseline()
{
    stopAndWait();
    mDebounce.stop();
    mQueue.clear();
    mBaseline = curatedKeys();
    mBaselineContent = curatedContent();
    updateBusy();
}

void LibraryProposer::stopAndWait()
{
    if (!mJob)
        return;
    mJob->cancel.store(true);
    mWatcher.waitForFinished();
}

bool LibraryProposer::isChoiceCurrent() const
{
    return mChoice && mChoiceKeys == curatedKeys();
}

void LibraryProposer::refreshChoice()
{
    if (!hasLibrary() || isChoiceCurrent())
        return;
    if (!mCancelledKeys.empty() && mCancelledKeys == curatedKeys())
        return; // the user stopped it: not again before the curation changes
    mCancelledKeys.clear();
    mChoiceWanted = true;
    if (!mJob)
        startJob(); // else when the running work has finished
}

void LibraryProposer::startJob()
{
    mQueue.erase(std::remove_if(mQueue.begin(), mQueue.end(), [](const QPointer<MotionDocument> &p) { return !p; }), mQueue.end());
    if (mJob) {
        // Learned from an older state, or for fewer takes: start again when it has stopped.
        mJob->cancel.store(true);
        updateBusy();
        return;
    }
    if (mChoiceWanted && isChoiceCurrent())
        mChoiceWanted = false;
    if ((mQueue.empty() && !mChoiceWanted) || !hasLibrary()) {
        mQueue.clear();
        mChoiceWanted = false;
        updateBusy();
        return;
    }
    auto job = std::make_shared<Job>();
    job->keys = curatedKeys();
    const QString cacheDir = mProject->path().isEmpty() ? QString() : featureCacheDir(mProject->path(), cacheLocationSetting());
    job->choicePath = detectorChoicePath(cacheDir);
    auto sourceOf = [this, &cacheDir](const MotionDocument *d) {
        Job::Source s;
        s.take = &d->take();
        s.features = d->features();
        s.sha256 = d->source().sha256;
        s.mapKey = cacheKeyOf(d->data());
        s.cacheFile = d->data().featureCacheFile;
        if (s.cacheFile.isEmpty() && !cacheDir.isEmpty() && !s.sha256.isEmpty())
            s.cacheFile = cacheFilePath(cacheDir, s.sha256, s.mapKey); // a take added since the project was opened
        const auto it = mDirections.find(d);
        if (it != mDirections.end() && it->second.features.lock() == s.features)
            s.directions = it->second.values;
        return s;
    };
    for (const CuratedKey &k : job->keys) {
        job->curated.push_back(sourceOf(k.doc));
        CuratedTake c;
        c.cuts = k.cuts;
        c.clipLabels = k.labels;
        job->curatedTakes.push_back(std::move(c));
    }
    for (const QPointer<MotionDocument> &p : mQueue) {
        if (!p->features())
            continue;
        Job::Target t;
        t.doc = p;
        t.source = sourceOf(p);
        for (size_t i = 0; i < job->keys.size(); ++i)
            if (job->keys[i].doc == p)
                t.curatedIndex = static_cast<int>(i);
        job->targets.push_back(std::move(t));
    }
    if (mLibrary && mLibraryKeys == job->keys)
        job->library = mLibrary;
    // The Automatic choice is for takes that have not used the library yet: one the library
    // proposed keeps it when it learns again, one the user asked it for (propose()) gets it.
    for (Job::Target &t : job->targets)
        t.automatic = std::find(mExplicit.begin(), mExplicit.end(), t.doc) == mExplicit.end()
            && t.doc->detectionParams().method != QLatin1String(kLibraryMethodId);
    const bool anyAutomatic = std::any_of(job->targets.begin(), job->targets.end(), [](const Job::Target &t) { return t.automatic; });
    if (mChoice && mChoiceKeys == job->keys)
        job->choice = mChoice;
    else
        job->choose = anyAutomatic || mChoiceWanted;
    for (const Job::Source &s : job->curated)
        job->total += s.directions ? 0 : 1;
    for (const Job::Target &t : job->targets)
        job->total += (t.source.directions ? 0 : 1) + 1;
    job->total += job->library ? 0 : 1;
    mJob = job;
    mUserCancelled = false;
    mProgressDone = 0;
    mProgressTotal = job->total;
    setBusy(true);
    emit progressChanged(0, mProgressTotal);
    mWatcher.setFuture(QtConcurrent::run([job] { return runJob(job); }));
    mPoll.start();
}

void LibraryProposer::jobFinished()
{
    mPoll.stop();
    const std::shared_ptr<Job> job = std::move(mJob);
    mJob.reset();
    if (!job)
        return;
    const std::shared_ptr<Result> result = mWatcher.result();
    // What the worker computed stays useful whatever happens next: the directions of the
    // takes (until their features change) and the library (until the curated content does).
    for (size_t i = 0; i < job->curated.size() && result && i < result->curatedDirections.size(); ++i)
        if (result->curatedDirections[i] && mProject->indexOf(job->keys[i].doc) >= 0)
            mDirections[job->keys[i].doc] = {job->curated[i].features, result->curatedDirections[i]};
    for (size_t i = 0; i < job->targets.size() && result && i < result->targetDirections.size(); ++i)
        if (result->targetDirections[i] && job->targets[i].doc)
            mDirections[job->targets[i].doc.data()] = {job->targets[i].source.features, result->targetDirections[i]};
    if (result && result->library) {
        mLibrary = result->library;
        mLibraryKeys = job->keys;
    }
    if (mUserCancelled) {
        mUserCancelled = false;
        mQueue.clear();
        mChoiceWanted = false;
        mCancelledKeys = job->keys;
        emit message(tr("Learning from this project was cancelled; the takes keep the proposals they had."));
        setBusy(false);
        updateBusy();
        return;
    }
    if (result && result->choice && !result->choice->cancelled) {
        mChoice = result->choice;
        mChoiceKeys = job->keys;
        emit choiceChanged();
    }
    const bool chosen = result && result->choice && !result->choice->cancelled;
    const std::optional<DetectorChoice> choice = job->choice ? job->choice : (chosen ? result->choice : std::nullopt);
    int applied = 0;
    QStringList otherPerformers; // labelled takes no curated take is of the performer of
    bool automaticApplied = false; // the status bar says why only when a take got the choice
    const bool current = job->keys == curatedKeys();
    // A job cancelled to start again (another take added meanwhile) stops before it proposes for
    // every target, or before it proposes at all: the targets it has no proposal for stay queued.
    const size_t proposed = result ? std::min(job->targets.size(), result->proposals.size()) : 0;
    for (size_t i = 0; current && i < proposed; ++i) {
        MotionDocument *doc = job->targets[i].doc;
        const std::optional<LibraryProposal> &proposal = result->proposals[i];
        if (!doc || !proposal || proposal->cancelled || doc->features() != job->targets[i].source.features)
            continue; // stays queued when it is still there
        mExplicit.erase(std::remove(mExplicit.begin(), mExplicit.end(), QPointer<MotionDocument>(doc)), mExplicit.end());
        automaticApplied = automaticApplied || job->targets[i].automatic;
        if (job->targets[i].automatic && choice && choice->method != QLatin1String(kLibraryMethodId)) {
            // Automatic: the change points needed fewer edits on this project's curated takes.
            mQueue.erase(std::remove(mQueue.begin(), mQueue.end(), QPointer<MotionDocument>(doc)), mQueue.end());
            DetectionParams params = doc->detectionParams();
            params.method = choice->method;
            params.param = choice->param;
            const EditResult r = params != doc->detectionParams() ? doc->setDetectionParams(params, true) : EditResult{};
            if (!r.ok())
                emit message(tr("%1: %2").arg(doc->name(), r.reason));
            continue;
        }
        const EditResult r = applyLibraryProposal(*doc, *proposal);
        mQueue.erase(std::remove(mQueue.begin(), mQueue.end(), QPointer<MotionDocument>(doc)), mQueue.end());
        if (!r.ok()) {
            emit message(tr("%1: %2").arg(doc->name(), r.reason));
            continue;
        }
        ++applied;
        if (proposal->labelledFromOtherPerformersOnly())
            otherPerformers << doc->name();
        emit proposalApplied(doc);
    }
    QStringList text;
    if (applied > 0)
        text << tr("Proposed cuts and labels for %n take(s), learned from %1.", nullptr, applied)
                    .arg(tr("%n curated take(s)", nullptr, static_cast<int>(job->keys.size())));
    if (choice && automaticApplied)
        text << tr("Automatic detector: %1").arg(choice->explanation());
    if (!otherPerformers.isEmpty()) {
        // Across performers the library recognises exercises poorly and takes ones it does not
        // know for known ones (docs/EVALUATION.md): say so, whatever the confidence says.
        const QString names = otherPerformers.size() <= 3 ? otherPerformers.join(tr(", "))
                                                          : tr("%1 and %n more", nullptr, int(otherPerformers.size()) - 3)
                                                                .arg(otherPerformers.mid(0, 3).join(tr(", ")));
        text << tr("No curated take is of the performer of %1: the labels come from other people's takes, check them.").arg(names);
    }
    if (!text.isEmpty()) {
        // Sentences follow each other with a space in English, without one after a Chinese "。".
        QString joined = text.takeFirst();
        for (const QString &next : std::as_const(text))
            joined = tr("%1 %2", "two sentences of the status bar, one after the other").arg(joined, next);
        emit message(joined);
    }
    // Takes still queued (the curated content or a take changed meanwhile), or a choice still
    // wanted for what is curated now: learn again.
    if (!mQueue.empty() || (mChoiceWanted && !isChoiceCurrent())) {
        startJob();
        return;
    }
    mChoiceWanted = false;
    setBusy(false);
    updateBusy();
}

void LibraryProposer::setBusy(bool busy)
{
    if (busy == mBusy)
        return;
    mBusy = busy;
    if (!busy) {
        mProgressDone = 0;
        mProgressTotal = 0;
        emit progressChanged(0, 0);
    }
    emit busyChanged(busy);
}

void LibraryProposer::updateBusy()
{
    setBusy(mJob != nullptr);
}

std::shared_ptr<LibraryProposer::Result> LibraryProposer::runJob(const std::shared_ptr<Job> &job)
{
    auto out = std::make_shared<LibraryProposer::Result>();
    const std::atomic<bool> *cancel = &job->cancel;
    auto step = [&] { job->done.fetch_add(1, std::memory_order_relaxed); };
    auto directionsOf = [&](const LibraryProposer::Job::Source &s) {
        if (s.directions)
            return s.directions;
        step();
        return std::shared_ptr<const std::vector<float>>(
            std::make_shared<const std::vector<float>>(computeBoneDirections(*s.take, s.features->boneMap)));
    };
    out->curatedDirections.resize(job->curated.size());
    for (size_t i = 0; i < job->curated.size(); ++i) {
        if (cancel->load())
            return out;
        if (!job->curated[i].features) {
            // Not shown since the project was opened: the library detector's samples from its cache.
            CachedTake cached;
            if (readTakeCache(job->curated[i].cacheFile, job->curated[i].sha256, job->curated[i].mapKey, CacheLabelSamples,
                              cached, nullptr))
                job->curatedTakes[i].samples = std::move(cached.labelSamples);
            step();
            continue;
        }
        out->curatedDirections[i] = directionsOf(job->curated[i]);
        job->curatedTakes[i].features = job->curated[i].features;
        job->curatedTakes[i].directions = out->curatedDirections[i];
        job->curatedTakes[i].boneLengths = restBoneLengths(*job->curated[i].take, job->curated[i].features->boneMap);
    }
    out->library = job->library;
    if (!out->library) {
        auto built = std::make_shared<LabelLibrary>(LabelLibrary::build(job->curatedTakes, cancel));
        if (cancel->load())
            return out;
        out->library = std::move(built);
        step();
    }
    if (job->choose) {
        // Every curated take with a feature cache as its cached samples: the choice (the same
        // either way) then has the key `mocapcut-cli` keeps it under, and the file serves both.
        std::vector<CuratedTake> forChoice = job->curatedTakes;
        for (size_t i = 0; i < forChoice.size(); ++i) {
            if (forChoice[i].samples || job->curated[i].cacheFile.isEmpty())
                continue;
            CachedTake cached;
            if (readTakeCache(job->curated[i].cacheFile, job->curated[i].sha256, job->curated[i].mapKey, CacheLabelSamples,
                              cached, nullptr))
                forChoice[i].samples = std::move(cached.labelSamples);
        }
        out->choice = keptDetectorChoice(job->choicePath, forChoice, {}, cancel);
        if (cancel->load())
            return out;
    }
    out->targetDirections.resize(job->targets.size());
    out->proposals.resize(job->targets.size());
    for (size_t i = 0; i < job->targets.size(); ++i) {
        if (cancel->load())
            return out;
        const LibraryProposer::Job::Target &t = job->targets[i];
        out->targetDirections[i] = directionsOf(t.source);
        const std::vector<float> lengths = restBoneLengths(*t.source.take, t.source.features->boneMap);
        if (t.curatedIndex >= 0) {
            // A curated take asking for proposals learns from the others only.
            std::vector<CuratedTake> others = job->curatedTakes;
            others.erase(others.begin() + t.curatedIndex);
            const LabelLibrary own = LabelLibrary::build(others, cancel);
            out->proposals[i] = own.propose(*t.source.features, *out->targetDirections[i], lengths, cancel);
        } else {
            out->proposals[i] = out->library->propose(*t.source.features, *out->targetDirections[i], lengths, cancel);
        }
        step();
    }
    return out;
}

} // namespace mocapcut
