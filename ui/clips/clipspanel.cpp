// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipspanel.h"

#include "cliplistview.h"
#include "cliptablemodel.h"
#include "document/motiondocument.h"
#include "icons.h"

#include <QAction>
#include <QEvent>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QToolButton>
#include <QVBoxLayout>

namespace mocapcut {

ClipsPanel::ClipsPanel(QWidget *parent)
    : QWidget(parent)
    , mView(new ClipListView(this))
{
    setObjectName(QStringLiteral("clipsPanel"));
    mAcceptOne = new QAction(uiIcon("accept"), QString(), this);
    mAcceptOne->setObjectName(QStringLiteral("acceptSuggestedLabel"));
    mAcceptAll = new QAction(uiIcon("accept"), QString(), this);
    mAcceptAll->setObjectName(QStringLiteral("acceptAllSuggestedLabels"));
    connect(mAcceptOne, &QAction::triggered, this, &ClipsPanel::acceptSelected);
    connect(mAcceptAll, &QAction::triggered, this, &ClipsPanel::acceptAll);

    mBar = new QWidget(this);
    mBar->setObjectName(QStringLiteral("suggestionBar"));
    mBarText = new QLabel(mBar);
    mBarText->setObjectName(QStringLiteral("suggestionSummary"));
    mBarText->setWordWrap(true);
    mAcceptOneButton = new QToolButton(mBar);
    mAcceptOneButton->setDefaultAction(mAcceptOne);
    mAcceptOneButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    mAcceptAllButton = new QToolButton(mBar);
    mAcceptAllButton->setDefaultAction(mAcceptAll);
    mAcceptAllButton->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    auto *bar = new QHBoxLayout(mBar);
    bar->setContentsMargins(6, 3, 6, 3);
    bar->addWidget(mBarText, 1);
    bar->addWidget(mAcceptOneButton);
    bar->addWidget(mAcceptAllButton);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(mBar);
    layout->addWidget(mView, 1);

    mView->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(mView, &QWidget::customContextMenuRequested, this, [this](const QPoint &pos) {
        const QModelIndex index = mView->indexAt(pos);
        if (index.isValid())
            mView->setCurrentClip(index.row());
        updateSuggestions();
        if (!mAcceptOne->isEnabled() && !mAcceptAll->isEnabled())
            return;
        QMenu menu(this);
        menu.addAction(mAcceptOne);
        menu.addAction(mAcceptAll);
        menu.exec(mView->viewport()->mapToGlobal(pos));
    });
    connect(mView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &ClipsPanel::updateSuggestions);
    retranslateUi();
    setDocument(nullptr);
}

void ClipsPanel::setDocument(MotionDocument *document)
{
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mDocument = document;
    mView->setDocument(document);
    if (document) {
        mConnections << connect(document, &MotionDocument::cutsChanged, this, &ClipsPanel::updateSuggestions);
        mConnections << connect(document, &MotionDocument::suggestionsChanged, this, &ClipsPanel::updateSuggestions);
        mConnections << connect(document, &MotionDocument::reset, this, &ClipsPanel::updateSuggestions);
    }
    updateSuggestions();
}

void ClipsPanel::retranslateUi()
{
    mAcceptOne->setText(tr("Accept", "a suggested label"));
    mAcceptOne->setToolTip(tr("Give the selected clip its suggested label (a label you typed is never replaced)"));
    mAcceptAll->setText(tr("Accept All Labels", "suggested labels"));
    mAcceptAll->setToolTip(tr("Give every clip without a label its suggested label, as one undo step"));
    updateSuggestions();
}

void ClipsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void ClipsPanel::updateSuggestions()
{
    const int pending = mDocument ? mDocument->pendingSuggestionCount() : 0;
    const int clip = mView->currentClip();
    const bool selectedHasOne = mDocument && clip >= 0 && clip < mDocument->clipCount()
        && mDocument->clip(clip).label.isEmpty() && mDocument->suggestionFor(clip);
    mAcceptOne->setEnabled(selectedHasOne);
    mAcceptAll->setEnabled(pending > 0);
    mBar->setVisible(pending > 0);
    // Across performers the library recognises exercises poorly: the bar says so for as long as
    // the suggestions wait (the status bar's note of the proposal is gone after a few seconds).
    const bool others = mDocument && mDocument->proposal().labelsFromOtherPerformers;
    mBarText->setText(others ? tr("%n clip(s) with a suggested label, learned only from other performers' takes: check them", nullptr, pending)
                             : tr("%n clip(s) with a suggested label, learned from this project", nullptr, pending));
    mBarText->setToolTip(others ? tr("No curated take of this project is of this take's performer (by the bone lengths); "
                                     "across performers the library often takes one exercise for another.")
                                : QString());
}

void ClipsPanel::acceptSelected()
{
    if (!mDocument)
        return;
    const EditResult r = mDocument->acceptSuggestion(mView->currentClip());
    if (!r.ok())
        emit statusMessage(r.reason);
}

void ClipsPanel::acceptAll()
{
    if (!mDocument)
        return;
    const EditResult r = mDocument->acceptAllSuggestions();
    if (!r.ok())
        emit statusMessage(r.reason);
}

} // namespace mocapcut
