#pragma once

#include "analysis/analysisresult.h"
#include "analysis/detectionparams.h"
#include "model/cutlist.h"

#include <QUndoCommand>
#include <memory>
#include <optional>

namespace mocapcut {

class MotionDocument;

/**
 * Changes the detection method/parameters and, when given a detector output,
 * replaces the candidates in the same entry (confirmed cuts kept). With a
 * merge id >= 0, consecutive pushes with the same id merge (a slider drag is one
 * entry) until setCommitted(); undo restores parameters and cuts exactly.
 */
class SetDetectionParamsCommand : public QUndoCommand {
public:
    SetDetectionParamsCommand(MotionDocument *doc, const DetectionParams &params,
                              std::shared_ptr<const DetectionOutput> output = nullptr, int mergeId = -1,
                              QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

    int mergeId() const { return mMergeId; }
    bool isCommitted() const { return mCommitted; }
    void setCommitted(bool committed = true) { mCommitted = committed; }

private:
    MotionDocument *mDoc;
    DetectionParams mOld;
    DetectionParams mNew;
    std::optional<CutList> mBefore;   ///< set when candidates are replaced
    std::optional<CutList> mAfter;
    std::shared_ptr<const DetectionOutput> mOldOutput;
    std::shared_ptr<const DetectionOutput> mNewOutput;
    int mMergeId;
    bool mCommitted = false;
};

} // namespace mocapcut
