// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/**
 * Outcome of an edit request made to a document: either it was pushed onto the
 * undo stack, or it was refused (nothing pushed) with a translated reason the UI
 * can show in the status bar. An applied edit may carry a notice: a side effect the
 * user did not ask for directly and should hear of (a loop range it cleared).
 */
struct EditResult {
    QString reason;   ///< empty when the edit was applied
    QString notice;   ///< applied edits only: translated, for the status bar; usually empty

    bool ok() const { return reason.isEmpty(); }
    explicit operator bool() const { return ok(); }
    /** What the status bar should say: the reason of a refusal, else the notice (may be empty). */
    const QString &message() const { return ok() ? notice : reason; }
    static EditResult success(const QString &notice = {}) { return EditResult{QString(), notice}; }
    static EditResult refused(const QString &why) { return EditResult{why, QString()}; }
};

} // namespace mocapcut
