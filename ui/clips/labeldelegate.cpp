// SPDX-License-Identifier: GPL-3.0-or-later
#include "labeldelegate.h"

#include <QCompleter>
#include <QLineEdit>
#include <QStringListModel>

namespace mocapcut {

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
        edit->setPlaceholderText(tr("label, e.g. walk"));
    }
    return w;
}

} // namespace mocapcut
