// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QLabel;
class QProgressBar;
class QToolButton;
QT_END_NAMESPACE

namespace mocapcut {

class LibraryProposer;

/**
 * Status-bar indicator of the library detector's background work: "Learning from this
 * project…", a progress bar and Cancel. Hidden while nothing runs.
 */
class LibraryProgress : public QWidget {
    Q_OBJECT
public:
    explicit LibraryProgress(LibraryProposer *proposer, QWidget *parent = nullptr);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void showProgress(int done, int total);

    LibraryProposer *mProposer;
    QLabel *mText = nullptr;
    QProgressBar *mBar = nullptr;
    QToolButton *mCancel = nullptr;
};

} // namespace mocapcut
