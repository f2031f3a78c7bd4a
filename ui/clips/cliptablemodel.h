// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QAbstractTableModel>
#include "document/motiondocument.h"

#include <QPointer>

namespace mocapcut {

class MotionDocument;

/**
 * Item-model adapter presenting the clips of a MotionDocument as table rows.
 *
 * Driven by the document's fine-grained signals (clipAboutToBeInserted →
 * beginInsertRows, clipRangeChanged → dataChanged, …), so views keep their
 * selection and scroll position while cuts are edited. Edits (label, exclude)
 * go through the document's request methods, which push undo commands; the
 * model changes only when the document says so.
 */
class ClipTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { IndexColumn, LabelColumn, StartColumn, EndColumn, DurationColumn, LoopColumn, ExcludeColumn, ColumnCount };
    /**
     * Data roles beyond Qt's: the label the library suggests for a clip without a label
     * (QString, invalid when none) and its confidence (double, 0..1). The label column shows
     * such a suggestion greyed and in italics, never as the clip's label (EditRole stays empty).
     * LoopRangeRole: the clip's loop range as QPoint(first, last), invalid when it has none
     * (the loop column shows "272–404 ×2", frames and whole cycles, with a loop icon).
     */
    enum Role { SuggestedLabelRole = Qt::UserRole + 1, SuggestionConfidenceRole, LoopRangeRole };

    explicit ClipTableModel(QObject *parent = nullptr);
    ~ClipTableModel() override;

    void setDocument(MotionDocument *document);
    MotionDocument *document() const { return mDocument; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;

signals:
    /** The document refused an edit made through the model (translated reason). */
    void editRefused(const QString &reason);

private:
    void beginReset();
    void endReset();
    void renumberFrom(int row);

    QPointer<MotionDocument> mDocument;
    QList<QMetaObject::Connection> mConnections;
    bool mResetting = false;
};

} // namespace mocapcut
