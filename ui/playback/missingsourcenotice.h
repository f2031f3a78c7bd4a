// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QWidget>

QT_BEGIN_NAMESPACE
class QLabel;
class QPushButton;
QT_END_NAMESPACE

namespace mocapcut {

class MotionDocument;

/**
 * Covers the 3D player while the current take's source file is missing: without its motion
 * the player would be an empty floor. Says which file was not found and how to point the take
 * at it (Take ▸ Locate Source File…, also the button, which emits locateRequested()); the
 * take's cuts and labels stay editable meanwhile. Follows the document's source state and
 * the covered widget's size.
 */
class MissingSourceNotice : public QWidget {
    Q_OBJECT
public:
    /** A child of covered, kept over all of it. */
    explicit MissingSourceNotice(QWidget *covered);
    ~MissingSourceNotice() override;

    void setDocument(MotionDocument *document);
    /** Whether the notice is up (the current take's source is missing). */
    bool isShown() const;
    QString text() const;

signals:
    void locateRequested();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;

private:
    void refresh();

    QPointer<MotionDocument> mDocument;
    QList<QMetaObject::Connection> mConnections;
    QLabel *mTitle;
    QLabel *mText;
    QPushButton *mLocate;
};

} // namespace mocapcut
