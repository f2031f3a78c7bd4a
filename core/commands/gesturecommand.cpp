// SPDX-License-Identifier: GPL-3.0-or-later
#include "gesturecommand.h"

namespace mocapcut {

bool GestureCommand::mergeWith(const QUndoCommand *other)
{
    if (mGestureId < 0 || mCommitted || other->id() != id())
        return false;
    const auto *step = static_cast<const GestureCommand *>(other);
    if (step->mGestureId != mGestureId || !continues(*step))
        return false;
    continueWith(*step);
    return true;
}

} // namespace mocapcut
