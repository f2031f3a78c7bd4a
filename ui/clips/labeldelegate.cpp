// SPDX-License-Identifier: GPL-3.0-or-later
#include "labeldelegate.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPointer>
#include <QStringListModel>

namespace mocapcut {

namespace {

/**
 * While the completion list is open it takes Return from the label editor: the list closes
 * (completing the label when an entry is chosen) and the editor never sees the key, so the
 * user had to press Return again to label the clip. This filter on the list commits the label
 * and closes the editor once the list has done its part, for the same single Return as without
 * the list.
 */
class CommitOnReturnInList : public QObject {
public:
    CommitOnReturnInList(QAbstractItemDelegate *delegate, QLineEdit *editor)
        : QObject(editor)
        , mDelegate(delegate)
        , mEditor(editor)
    {
    }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::KeyPress) {
            const int key = static_cast<QKeyEvent *>(event)->key();
            if (key == Qt::Key_Return || key == Qt::Key_Enter) {
                // Queued: the completer handles the key after this filter and completes the text.
                QMetaObject::invokeMethod(
                    mDelegate,
                    [delegate = mDelegate, editor = mEditor] {
                        if (!delegate || !editor)
                            return;
                        emit delegate->commitData(editor);
                        emit delegate->closeEditor(editor, QAbstractItemDelegate::SubmitModelCache);
                    },
                    Qt::QueuedConnection);
            }
        }
        return QObject::eventFilter(watched, event);
    }

private:
    QPointer<QAbstractItemDelegate> mDelegate;
    QPointer<QLineEdit> mEditor;
};

} // namespace

LabelDelegate::LabelDelegate(QObject *parent)
    : QStyledItemDelegate(parent)
{
}

QWidget *LabelDelegate::createEditor(QWidget *parent, const QStyleOptionViewItem &option,
                                     const QModelIndex &index) const
{
    QWidget *w = QStyledItemDelegate::createEditor(parent, option, index);
    auto *edit = qobject_cast<QLineEdit *>(w);
    if (edit && mVocabulary) {
        edit->setObjectName(QStringLiteral("clipLabelEditor"));
        auto *completer = new QCompleter(mVocabulary(), edit);
        completer->setCaseSensitivity(Qt::CaseInsensitive);
        completer->setFilterMode(Qt::MatchContains);
        completer->setCompletionMode(QCompleter::PopupCompletion);
        edit->setCompleter(completer);
        // Installed after the completer's own filter, so it sees the key first.
        completer->popup()->installEventFilter(new CommitOnReturnInList(const_cast<LabelDelegate *>(this), edit));
        edit->setPlaceholderText(tr("label, e.g. walk"));
    }
    return w;
}

} // namespace mocapcut
