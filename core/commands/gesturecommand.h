// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "commandtext.h"

namespace mocapcut {

/**
 * An edit made by a continuous gesture (dragging a cut, moving a slider): while the
 * gesture lasts, every push with the same gesture id merges into one undo entry; the
 * view calls setCommitted() when the gesture ends (mouse release), after which the
 * entry stays as it is. A gesture id < 0 means a one-off edit that never merges.
 * Subclasses say how a later step of the same gesture extends this entry.
 */
class GestureCommand : public TranslatedCommand {
public:
    int gestureId() const { return mGestureId; }
    bool isCommitted() const { return mCommitted; }
    /** The gesture ended: stop merging. */
    void setCommitted(bool committed = true) { mCommitted = committed; }

    bool mergeWith(const QUndoCommand *other) final;

protected:
    GestureCommand(int gestureId, QUndoCommand *parent) : TranslatedCommand(parent), mGestureId(gestureId) {}
    /**
     * other (same id() and gesture, already applied by QUndoStack::push()) continues
     * this entry: take over its end state. Set this command obsolete when the gesture
     * is back where it began, so the stack drops the entry.
     */
    virtual void continueWith(const GestureCommand &other) = 0;
    /** Whether other continues exactly where this entry ends (e.g. a drag from our end frame). */
    virtual bool continues(const GestureCommand &) const { return true; }

private:
    int mGestureId;
    bool mCommitted = false;
};

} // namespace mocapcut
