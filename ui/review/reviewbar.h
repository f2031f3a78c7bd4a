// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFrame>

QT_BEGIN_NAMESPACE
class QLabel;
class QToolButton;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * The strip above the signal chart while a take's proposals are reviewed: where the review
 * is ("Reviewing 3 of 12"), what the current proposal is and how confident its detector was,
 * the keys, and buttons for the same decisions. It only shows; ReviewController decides.
 */
class ReviewBar : public QFrame {
    Q_OBJECT
public:
    explicit ReviewBar(QWidget *parent = nullptr);

    /** position is 1-based; confidence 0..1. */
    void showItem(int position, int count, const QString &what, double confidence, bool canNudge);
    QString progressText() const;
    QString itemText() const;
    QString confidenceText() const;

signals:
    void acceptClicked();
    void rejectClicked();
    void nextClicked();
    void endClicked();
    /** The language changed: the owner re-describes the item (showItem()). */
    void retranslateRequested();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();

    QLabel *mProgress;
    QLabel *mItem;
    QLabel *mConfidence;
    QLabel *mKeys;
    QToolButton *mAccept;
    QToolButton *mReject;
    QToolButton *mNext;
    QToolButton *mEnd;
    int mPosition = 0;
    int mCount = 0;
    double mConfidenceValue = 0.0;
    bool mCanNudge = true;
};

} // namespace mocapcut
