// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QWidget>

QT_BEGIN_NAMESPACE
class QAction;
class QLabel;
class QToolButton;
QT_END_NAMESPACE

namespace mocapcut {

class ClipListView;
class MotionDocument;

/**
 * The Clips dock: the clip list and, above it while the take has label suggestions (the
 * library detector's), a bar that says how many clips have one and accepts the selected
 * clip's suggestion or all of them. The same two actions are in the list's context menu.
 * Accepting goes through the document (one undo entry each; Accept All is one entry) and
 * never replaces a label the user typed.
 */
class ClipsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ClipsPanel(QWidget *parent = nullptr);

    void setDocument(MotionDocument *document);
    ClipListView *view() const { return mView; }
    QAction *acceptSuggestionAction() const { return mAcceptOne; }
    QAction *acceptAllSuggestionsAction() const { return mAcceptAll; }

signals:
    void statusMessage(const QString &message);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateSuggestions();
    void acceptSelected();
    void acceptAll();

    ClipListView *mView = nullptr;
    QWidget *mBar = nullptr;
    QLabel *mBarText = nullptr;
    QToolButton *mAcceptOneButton = nullptr;
    QToolButton *mAcceptAllButton = nullptr;
    QAction *mAcceptOne = nullptr;
    QAction *mAcceptAll = nullptr;
    QPointer<MotionDocument> mDocument;
    QList<QMetaObject::Connection> mConnections;
};

} // namespace mocapcut
