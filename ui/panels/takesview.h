#pragma once

#include <QTreeView>

namespace mocapcut {

class MotionDocument;
class Project;
class TakeListModel;

/**
 * The takes of the project. Choosing a row makes that take current
 * (currentTakeChanged); each take keeps its own undo stack, so switching takes
 * never loses history.
 */
class TakesView : public QTreeView {
    Q_OBJECT
public:
    explicit TakesView(QWidget *parent = nullptr);
    void setProject(Project *project);
    TakeListModel *takeModel() const { return mModel; }

public slots:
    void setCurrentDocument(MotionDocument *doc);

signals:
    void currentTakeChanged(MotionDocument *doc);

protected:
    void changeEvent(QEvent *event) override;

private:
    TakeListModel *mModel;
    bool mSyncing = false;
};

} // namespace mocapcut
