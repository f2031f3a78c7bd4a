// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QTreeView>

namespace mocapcut {

class MotionDocument;
class Project;
class TakeFilterProxy;
class TakeListModel;

/**
 * The takes of the project, filtered and sortable (click a column header). Choosing a row
 * makes that take current (currentTakeChanged); each take keeps its own undo stack, so
 * switching takes never loses history.
 */
class TakesView : public QTreeView {
    Q_OBJECT
public:
    explicit TakesView(QWidget *parent = nullptr);
    void setProject(Project *project);
    TakeListModel *takeModel() const { return mModel; }
    TakeFilterProxy *filterProxy() const { return mProxy; }

    /**
     * The take "Next Take to Review" goes to from the current one, among the takes the filter
     * shows (nextTakeToReview()); null when none is left.
     */
    MotionDocument *nextTakeToReview() const;
    /** As wide as the columns; the default layout gives it that much where the screen allows. */
    QSize sizeHint() const override;

public slots:
    void setCurrentDocument(MotionDocument *doc);
    void setFilterText(const QString &text);

signals:
    void currentTakeChanged(MotionDocument *doc);

protected:
    void changeEvent(QEvent *event) override;

private:
    /** Each column as wide as its title and a typical value; growOnly keeps wider columns. */
    void fitColumns(bool growOnly);

    TakeListModel *mModel;
    TakeFilterProxy *mProxy;
    QPointer<MotionDocument> mCurrent;  ///< the editor's current take, even while the filter hides it
    bool mSyncing = false;
    int mEditedWidth = 0; ///< what the stretched Edited column needs for a date (fitColumns()), for sizeHint()
};

} // namespace mocapcut
