// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTimer>
#include <QWidget>

QT_BEGIN_NAMESPACE
class QLabel;
class QLineEdit;
QT_END_NAMESPACE

namespace mocapcut {

class TakesView;

/**
 * The Takes dock, a browser for libraries of thousands of takes: a filter box (TakeFilter:
 * name, source folder, clip label, state), the curation progress ("312 of 1,000 takes
 * curated") and the sortable take list (TakesView).
 */
class TakesPanel : public QWidget {
    Q_OBJECT
public:
    explicit TakesPanel(QWidget *parent = nullptr);

    TakesView *view() const { return mView; }
    QLineEdit *filterEdit() const { return mFilter; }
    /** The progress line's text now. */
    QString progressText() const;

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateProgress();

    QLineEdit *mFilter = nullptr;
    QLabel *mProgress = nullptr;
    TakesView *mView = nullptr;
    /** Coalesces recounts: opening a project adds its takes one by one. */
    QTimer mProgressTimer;
};

} // namespace mocapcut
