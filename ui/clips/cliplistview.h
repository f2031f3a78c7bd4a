// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTableView>

namespace mocapcut {

class ClipTableModel;
class LabelDelegate;
class MotionDocument;

/**
 * The clip list: one row per clip (index, label, start, end, duration,
 * exclude). Selecting a row selects the clip in the chart (clipSelected),
 * double clicking a non-editable cell plays it (playRequested); the label is
 * edited in place with completion from the project's labels.
 */
class ClipListView : public QTableView {
    Q_OBJECT
public:
    explicit ClipListView(QWidget *parent = nullptr);
    ~ClipListView() override;

    void setDocument(MotionDocument *document);
    ClipTableModel *clipModel() const { return mModel; }
    LabelDelegate *labelDelegate() const { return mLabelDelegate; }
    /** Selected clip row, or -1. */
    int currentClip() const;
    /** Wide enough for every column with typical values: the default layout gives it this much. */
    QSize sizeHint() const override;

public slots:
    /** Selects (and scrolls to) a clip without emitting clipSelected. */
    void setCurrentClip(int index);

signals:
    void clipSelected(int index);
    void playRequested(int index);
    void statusMessage(const QString &message);

protected:
    void changeEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    /** The label column as wide as its longest label, or all the width the others leave. */
    void fitLabelColumn();
    void scheduleFitLabelColumn();

    void onDoubleClicked(const QModelIndex &index);
    void onCurrentRowChanged(const QModelIndex &current);

    ClipTableModel *mModel = nullptr;
    LabelDelegate *mLabelDelegate = nullptr;
    bool mSyncing = false;
    bool mFitPending = false;
};

} // namespace mocapcut
