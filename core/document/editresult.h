#pragma once

#include <QString>

namespace mocapcut {

/**
 * Outcome of an edit request made to a document: either it was pushed onto the
 * undo stack, or it was refused (nothing pushed) with a translated reason the UI
 * can show in the status bar.
 */
struct EditResult {
    QString reason;   ///< empty when the edit was applied

    bool ok() const { return reason.isEmpty(); }
    explicit operator bool() const { return ok(); }
    static EditResult success() { return {}; }
    static EditResult refused(const QString &why) { return EditResult{why}; }
};

} // namespace mocapcut
