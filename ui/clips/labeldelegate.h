// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStyledItemDelegate>
#include <functional>

namespace mocapcut {

/**
 * Editor for clip labels: a line edit that completes from the labels already
 * used in the project, so "walk" is typed the same way in every take.
 */
class LabelDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    using VocabularyProvider = std::function<QStringList()>;
    explicit LabelDelegate(QObject *parent = nullptr);
    void setVocabularyProvider(VocabularyProvider provider) { mVocabulary = std::move(provider); }

    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &option,
                          const QModelIndex &index) const override;

private:
    VocabularyProvider mVocabulary;
};

} // namespace mocapcut
