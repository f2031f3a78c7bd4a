// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvhmotionparser.h"

#include "bvhtokenizer.h"

#include <QThread>
#include <algorithm>
#include <atomic>
#include <climits>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mocapcut::bvh {
namespace {

enum class Stop { End, Full, Checkpoint, Error };

MotionError::Kind kindOf(NumberStatus s)
{
    switch (s) {
    case NumberStatus::NonFinite:
        return MotionError::Kind::NonFinite;
    case NumberStatus::OutOfRange:
        return MotionError::Kind::OutOfRange;
    case NumberStatus::Ok:
    case NumberStatus::NotANumber:
        break;
    }
    return MotionError::Kind::NotANumber;
}

/**
 * Parses whole rows from p into dst (room for `capacity` rows, `rows` already
 * there). Returns at the end of the text, when full, on an error, or at the
 * first row start at or after `checkpoint` so the caller can report progress
 * and check for cancellation outside this loop.
 */
Stop parseRows(const char *&p, const char *end, const char *checkpoint, float *dst, int channels,
               qint64 &rows, qint64 capacity, MotionError &error)
{
    for (;;) {
        while (p < end && isSpace(*p))
            ++p;
        if (p >= end)
            return Stop::End;
        if (p >= checkpoint)
            return Stop::Checkpoint;
        if (rows >= capacity)
            return Stop::Full;
        float *d = dst + rows * channels;
        int c = 0;
        for (;;) {
            const char *token = p;
            const NumberStatus status = scanNumber(p, end, d[c]);
            if (Q_UNLIKELY(status != NumberStatus::Ok)) {
                error = {kindOf(status), token, rows, c};
                return Stop::Error;
            }
            ++c;
            while (p < end && isBlank(*p))
                ++p;
            if (p >= end || isLineBreak(*p))
                break;
            if (Q_UNLIKELY(c == channels)) {
                error = {MotionError::Kind::TooManyValues, p, rows, c};
                return Stop::Error;
            }
        }
        if (Q_UNLIKELY(c < channels)) {
            error = {MotionError::Kind::TooFewValues, p, rows, c};
            return Stop::Error;
        }
        ++rows;
    }
}

/** Rows of text [b, e): line breaks (CRLF counted once) plus an unterminated last line. */
qint64 countLines(const char *b, const char *e)
{
    qint64 n = 0;
    for (const char *p = b; p < e;) {
        const void *hit = std::memchr(p, '\n', static_cast<size_t>(e - p));
        if (!hit)
            break;
        ++n;
        p = static_cast<const char *>(hit) + 1;
    }
    for (const char *p = b; p < e;) {
        const void *hit = std::memchr(p, '\r', static_cast<size_t>(e - p));
        if (!hit)
            break;
        const char *q = static_cast<const char *>(hit);
        if (q + 1 >= e || q[1] != '\n')
            ++n;
        p = q + 1;
    }
    if (e > b && !isLineBreak(e[-1]))
        ++n;
    return n;
}

/** First byte after the line break at or after p (or e). */
const char *nextLineStart(const char *p, const char *e)
{
    while (p < e && !isLineBreak(*p))
        ++p;
    if (p < e && *p == '\r')
        ++p;
    if (p < e && *p == '\n')
        ++p;
    return p;
}

/**
 * With MotionParseOptions::releaseInput: drops the whole pages of [released, upTo) from
 * the resident set and advances released. The pages stay in the page cache.
 */
void releaseParsed(const MotionParseOptions &o, const char *&released, const char *upTo)
{
#ifdef __linux__
    if (!o.releaseInput)
        return;
    static const uintptr_t page = uintptr_t(sysconf(_SC_PAGESIZE));
    const uintptr_t from = (reinterpret_cast<uintptr_t>(released) + page - 1) & ~(page - 1);
    const uintptr_t to = reinterpret_cast<uintptr_t>(upTo) & ~(page - 1);
    if (to > from) {
        madvise(reinterpret_cast<void *>(from), to - from, MADV_DONTNEED);
        released = reinterpret_cast<const char *>(to);
    }
#else
    (void)o;
    (void)released;
    (void)upTo;
#endif
}

/** countLines in 1 MB slices, releasing each slice after it was counted (see releaseParsed). */
qint64 countLinesReleasing(const MotionParseOptions &o, const char *b, const char *e)
{
    if (!o.releaseInput)
        return countLines(b, e);
    qint64 n = 0;
    const char *released = b;
    for (const char *p = b; p < e;) {
        // Slices end just after a line break, so their counts add up exactly.
        const char *q = e - p > BvhMotionParser::progressStep ? nextLineStart(p + BvhMotionParser::progressStep, e) : e;
        n += countLines(p, q);
        releaseParsed(o, released, q);
        p = q;
    }
    return n;
}

bool reportProgress(const MotionParseOptions &o, qint64 done)
{
    return !o.progress || !*o.progress || (*o.progress)(o.progressOffset + done, o.progressTotal);
}

bool resizeRows(std::vector<float> &data, qint64 rows, int channels)
{
    const size_t n = static_cast<size_t>(rows * channels); // within ReadLimits::maxValues
    try {
#ifdef __linux__
        // For big takes, ask for transparent huge pages before the vector first touches
        // the memory: 2 MB pages cut the number of page faults, a large part of reading a
        // big take (docs/PERFORMANCE.md, "Measurements behind the code").
        if (n > data.capacity() && n * sizeof(float) >= (size_t(8) << 20)) {
            std::vector<float> bigger;
            bigger.reserve(n);
            const uintptr_t page = uintptr_t(2) << 20;
            const uintptr_t from = (reinterpret_cast<uintptr_t>(bigger.data()) + page - 1) & ~(page - 1);
            const uintptr_t to = (reinterpret_cast<uintptr_t>(bigger.data() + n)) & ~(page - 1);
            if (to > from)
                madvise(reinterpret_cast<void *>(from), to - from, MADV_HUGEPAGE);
            bigger.assign(data.begin(), data.end());
            data.swap(bigger);
        }
#endif
        data.resize(n);
    } catch (const std::bad_alloc &) {
        return false;
    } catch (const std::length_error &) {
        return false;
    }
    return true;
}

bool parseSingle(const char *begin, const char *end, const MotionParseOptions &o,
                 std::vector<float> &data, qint64 &frames, MotionError &error)
{
    const int ch = o.channels;
    const qint64 byteBound = BvhMotionParser::rowBound(end - begin, ch);
    const qint64 hardCap = std::min({byteBound, o.maxFrames, o.maxValues / ch});
    qint64 capacity = std::min(std::max<qint64>(o.declaredFrames, 0), hardCap);
    if (!resizeRows(data, capacity, ch)) {
        error = {MotionError::Kind::OutOfMemory, begin, 0, 0};
        return false;
    }
    const char *p = begin;
    const char *checkpoint = begin + BvhMotionParser::progressStep;
    const char *released = begin;
    qint64 rows = 0;
    for (;;) {
        const Stop stop = parseRows(p, end, checkpoint, data.data(), ch, rows, capacity, error);
        if (stop == Stop::End)
            break;
        if (stop == Stop::Error)
            return false;
        if (stop == Stop::Checkpoint) {
            releaseParsed(o, released, p);
            if (!reportProgress(o, p - begin)) {
                error = {MotionError::Kind::Cancelled, p, rows, 0};
                return false;
            }
            checkpoint = p + BvhMotionParser::progressStep;
            continue;
        }
        // Full: Frames: understated the rows (or was 0). Grow geometrically, within the bounds.
        if (capacity >= hardCap) {
            error = {MotionError::Kind::TooManyFrames, p, rows, 0};
            return false;
        }
        capacity = std::min(std::max<qint64>(capacity * 2, 4096), hardCap);
        if (!resizeRows(data, capacity, ch)) {
            error = {MotionError::Kind::OutOfMemory, p, rows, 0};
            return false;
        }
    }
    data.resize(static_cast<size_t>(rows * ch));
    if (data.capacity() > data.size() + data.size() / 4 + 4096)
        data.shrink_to_fit(); // Frames: overstated a lot; give the memory back
    frames = rows;
    return true;
}

constexpr int maxPieces = 8;

struct Piece {
    const char *begin = nullptr;
    const char *end = nullptr;
    qint64 bound = 0;   ///< rows it can hold at most
    qint64 offset = 0;  ///< first output row
    qint64 rows = 0;
    bool failed = false;
    MotionError error;
    std::atomic<qint64> done{0};
};

/** Lets workers wake the calling thread when they finish or pass a progress step. */
struct WorkerSync {
    std::mutex mutex;
    std::condition_variable wake;
    int remaining = 0;
    quint64 steps = 0; ///< progress steps passed by all workers together

    void stepPassed()
    {
        {
            std::lock_guard<std::mutex> lock(mutex);
            ++steps;
        }
        wake.notify_one();
    }
};

/**
 * Runs fn(i, sync) for i in [0, n) on n threads; false if a thread could not be
 * started. The calling thread reports progress whenever a worker passes a step (about
 * every 1 MB), so the callback never runs on a worker thread.
 */
template <typename Fn>
bool runOnThreads(int n, Fn fn, const MotionParseOptions &o, qint64 totalBytes,
                  std::atomic<int> &stopBelow, bool &cancelled, Piece *pieces)
{
    WorkerSync sync;
    sync.remaining = n;
    std::thread threads[maxPieces];
    int started = 0;
    try {
        for (; started < n; ++started) {
            threads[started] = std::thread([&, started] {
                fn(started, sync);
                {
                    std::lock_guard<std::mutex> lock(sync.mutex);
                    --sync.remaining;
                }
                sync.wake.notify_one();
            });
        }
    } catch (const std::system_error &) {
        stopBelow.store(-1);
        for (int i = 0; i < started; ++i)
            threads[i].join();
        return false;
    }
    {
        std::unique_lock<std::mutex> lock(sync.mutex);
        quint64 reported = 0;
        for (;;) {
            sync.wake.wait(lock, [&] { return sync.remaining == 0 || sync.steps != reported; });
            if (sync.remaining == 0)
                break;
            reported = sync.steps;
            if (cancelled || !o.progress || !*o.progress)
                continue;
            qint64 done = 0;
            for (int i = 0; i < n; ++i)
                done += pieces[i].done.load(std::memory_order_relaxed);
            lock.unlock();
            const bool goOn = reportProgress(o, std::min(done, totalBytes));
            lock.lock();
            if (!goOn) {
                cancelled = true;
                stopBelow.store(-1);
            }
        }
    }
    for (int i = 0; i < n; ++i)
        threads[i].join();
    return true;
}

void parsePiece(Piece &piece, int index, float *out, const MotionParseOptions &o, std::atomic<int> &stopBelow, WorkerSync &sync)
{
    const int ch = o.channels;
    const char *p = piece.begin;
    const char *checkpoint = p + BvhMotionParser::progressStep;
    const char *released = p;
    qint64 rows = 0;
    float *dst = out + piece.offset * ch;
    for (;;) {
        const Stop stop = parseRows(p, piece.end, checkpoint, dst, ch, rows, piece.bound, piece.error);
        piece.done.store(p - piece.begin, std::memory_order_relaxed);
        if (stop == Stop::End)
            break;
        if (stop == Stop::Checkpoint) {
            // An earlier piece failed (its error wins) or the user cancelled.
            if (stopBelow.load(std::memory_order_relaxed) < index)
                break;
            releaseParsed(o, released, p);
            sync.stepPassed();
            checkpoint = p + BvhMotionParser::progressStep;
            continue;
        }
        if (stop == Stop::Full) // cannot happen: bound counts every line
            piece.error = {MotionError::Kind::TooManyFrames, p, rows, 0};
        piece.failed = true;
        int expected = stopBelow.load();
        while (expected > index && !stopBelow.compare_exchange_weak(expected, index)) {
        }
        break;
    }
    piece.rows = rows;
}

/** Returns false with pieceCount = 0 when the parallel path does not apply (caller goes single). */
bool parseParallel(const char *begin, const char *end, const MotionParseOptions &o, int n,
                   std::vector<float> &data, qint64 &frames, MotionError &error, bool &handled)
{
    handled = false;
    const int ch = o.channels;
    Piece pieces[maxPieces];
    const qint64 size = end - begin;
    const char *cut = begin;
    for (int i = 0; i < n; ++i) {
        pieces[i].begin = cut;
        cut = i + 1 == n ? end : nextLineStart(begin + size * (i + 1) / n, end);
        cut = std::max(cut, pieces[i].begin);
        pieces[i].end = cut;
    }

    std::atomic<int> stopBelow{INT_MAX};
    bool cancelled = false;
    // Pass 1: an exact upper bound of rows per piece, so each piece knows where its rows go.
    if (!runOnThreads(n, [&](int i, WorkerSync &) {
            Piece &pc = pieces[i];
            pc.bound = std::min(countLinesReleasing(o, pc.begin, pc.end), BvhMotionParser::rowBound(pc.end - pc.begin, ch));
        }, MotionParseOptions{}, size, stopBelow, cancelled, pieces))
        return false;
    qint64 total = 0;
    for (int i = 0; i < n; ++i) {
        pieces[i].offset = total;
        total += pieces[i].bound;
    }
    if (total > o.maxFrames || total > o.maxValues / ch)
        return false; // the single pass reports exactly where the limit is crossed
    if (!resizeRows(data, total, ch)) {
        handled = true;
        error = {MotionError::Kind::OutOfMemory, begin, 0, 0};
        return false;
    }

    // Pass 2: parse every piece into its slot.
    float *out = data.data();
    if (!runOnThreads(n, [&](int i, WorkerSync &sync) { parsePiece(pieces[i], i, out, o, stopBelow, sync); }, o, size,
                      stopBelow, cancelled, pieces))
        return false;
    handled = true;
    if (cancelled) {
        error = {MotionError::Kind::Cancelled, begin, 0, 0};
        return false;
    }
    qint64 before = 0;
    for (int i = 0; i < n; ++i) {
        if (pieces[i].failed) {
            error = pieces[i].error;
            error.frame += before;
            return false;
        }
        before += pieces[i].rows;
    }
    // Close the gaps left where a piece had blank lines.
    qint64 rows = 0;
    for (int i = 0; i < n; ++i) {
        if (pieces[i].offset != rows)
            std::memmove(out + rows * ch, out + pieces[i].offset * ch,
                         static_cast<size_t>(pieces[i].rows * ch) * sizeof(float));
        rows += pieces[i].rows;
    }
    data.resize(static_cast<size_t>(rows * ch));
    if (data.capacity() > data.size() + data.size() / 4 + 4096)
        data.shrink_to_fit();
    frames = rows;
    return true;
}

} // namespace

bool BvhMotionParser::parse(const char *begin, const char *end, const MotionParseOptions &options,
                            std::vector<float> &data, qint64 &frames, MotionError &error)
{
    error = {};
    data.clear();
    frames = 0;
    if (options.channels <= 0) {
        // No channels: rows are empty lines, so the frame count is what Frames: says.
        const char *p = begin;
        while (p < end && isSpace(*p))
            ++p;
        if (p < end) {
            error = {MotionError::Kind::TooManyValues, p, 0, 0};
            return false;
        }
        frames = std::max<qint64>(options.declaredFrames, 0);
        return true;
    }
    int threads = options.maxThreads > 0 ? options.maxThreads : QThread::idealThreadCount();
    threads = std::min<qint64>({threads, maxPieces, (end - begin) / (parallelThreshold / 2)});
    if (end - begin >= parallelThreshold && threads >= 2) {
        bool handled = false;
        if (parseParallel(begin, end, options, threads, data, frames, error, handled))
            return true;
        if (handled)
            return false;
        error = {};
    }
    return parseSingle(begin, end, options, data, frames, error);
}

} // namespace mocapcut::bvh
