// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The check every undoable edit gets: the edit pushes one undo entry, undo gives back exactly
// the document before it, redo exactly the document after it.
#include "documenttesthelpers.h"
#include "io/projectwriter.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTest>
#include <functional>

namespace mocapcut::testing {

/**
 * The document as the project file records it: cuts with their evidence, clips (labels, export
 * flags, loops), rejected frames, suggestions, the proposal record, detection parameters, bone
 * map; as compact JSON text, so a failed comparison prints both. Without "edited": undo and
 * redo are edits too and move that time on.
 */
inline QByteArray savedForm(const MotionDocument &doc)
{
    QJsonObject take = ProjectWriter::takeToJson(doc.data(), QString());
    take.remove(QStringLiteral("edited"));
    return QJsonDocument(take).toJson(QJsonDocument::Compact);
}

/** The document's signals during each step of a round trip (SignalLog's entries). */
struct UndoRoundTrip {
    bool ok = false;           ///< every check passed (a failed one is reported by QTest)
    QStringList editSignals;
    QStringList undoSignals;
    QStringList redoSignals;
};

/**
 * Applies edit (a request on doc, which must succeed and push exactly one undo entry), undoes
 * it and redoes it. After undo the cut list, the saved form and the modified flag must be what
 * they were before the edit; after redo what they were after it. The document is left in the
 * state after the edit. Use: `const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return
 * doc.insertCut(400); }); QVERIFY(trip.ok);`, then check the state and trip's signals.
 */
inline UndoRoundTrip checkUndoRoundTrip(MotionDocument &doc, const std::function<EditResult()> &edit)
{
    // QTest hears only of the check that fails, so that QEXPECT_FAIL before the call marks that
    // one; the round trip stops there, expected or not.
    auto same = [](const auto &got, const auto &want, const char *gotText, const char *wantText) {
        if (got == want)
            return true;
        QTest::qCompare(got, want, gotText, wantText, __FILE__, __LINE__);
        return false;
    };
    UndoRoundTrip trip;
    QUndoStack &stack = *doc.undoStack();
    const int entries = stack.count();
    const CutList cutsBefore = doc.cutList();
    const QByteArray before = savedForm(doc);
    const bool modifiedBefore = doc.isModified();
    SignalLog log(&doc);

    const EditResult result = edit();
    trip.editSignals = log.take();
    if (!result.ok()) {
        QTest::qVerify(false, "edit().ok()", qPrintable(result.reason), __FILE__, __LINE__);
        return trip;
    }
    if (!same(stack.count(), entries + 1, "undo entries after the edit", "entries before + 1"))
        return trip;
    const CutList cutsAfter = doc.cutList();
    const QByteArray after = savedForm(doc);
    const bool modifiedAfter = doc.isModified();

    stack.undo();
    trip.undoSignals = log.take();
    if (!same(doc.cutList(), cutsBefore, "cut list after undo", "cut list before the edit")
        || !same(savedForm(doc), before, "saved form after undo", "saved form before the edit")
        || !same(doc.isModified(), modifiedBefore, "modified after undo", "modified before the edit"))
        return trip;

    stack.redo();
    trip.redoSignals = log.take();
    if (!same(doc.cutList(), cutsAfter, "cut list after redo", "cut list after the edit")
        || !same(savedForm(doc), after, "saved form after redo", "saved form after the edit")
        || !same(doc.isModified(), modifiedAfter, "modified after redo", "modified after the edit"))
        return trip;
    trip.ok = true;
    return trip;
}

} // namespace mocapcut::testing
