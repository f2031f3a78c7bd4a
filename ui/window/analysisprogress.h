// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QLabel;
class QProgressBar;
QT_END_NAMESPACE

namespace mocapcut {

class TakeLoader;

/**
 * Status-bar indicator of the feature-cache analysis of an opened project's takes ("Analysing
 * takes: 312 of 1,000" and a bar). It has its own place beside the status message because on
 * a large project the analysis runs for minutes: as messages, its updates would hide every
 * other message (a save, a refused edit) for all that time. Hidden while nothing runs.
 */
class AnalysisProgress : public QWidget {
    Q_OBJECT
public:
    explicit AnalysisProgress(TakeLoader *loader, QWidget *parent = nullptr);

    /** The analysis of the previous project was dropped (the project was replaced). */
    void reset();

protected:
    void changeEvent(QEvent *event) override;

private:
    void showProgress(int done, int total);
    void retranslateUi();

    QLabel *mText = nullptr;
    QProgressBar *mBar = nullptr;
    int mDone = 0;
    int mTotal = 0;
};

} // namespace mocapcut
