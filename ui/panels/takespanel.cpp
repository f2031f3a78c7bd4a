// SPDX-License-Identifier: GPL-3.0-or-later
#include "takespanel.h"

#include "takefilterproxy.h"
#include "takelistmodel.h"
#include "takesview.h"

#include <QEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QVBoxLayout>
#include <cmath>

namespace mocapcut {

TakesPanel::TakesPanel(QWidget *parent)
    : QWidget(parent)
    , mFilter(new QLineEdit(this))
    , mProgress(new QLabel(this))
    , mView(new TakesView(this))
{
    setObjectName(QStringLiteral("takesPanel"));
    mFilter->setObjectName(QStringLiteral("takeFilter"));
    mFilter->setClearButtonEnabled(true);
    mProgress->setObjectName(QStringLiteral("takeProgress"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(mFilter);
    layout->addWidget(mProgress);
    layout->addWidget(mView, 1);

    mProgressTimer.setSingleShot(true);
    mProgressTimer.setInterval(0);
    connect(&mProgressTimer, &QTimer::timeout, this, &TakesPanel::updateProgress);
    auto later = [this] { mProgressTimer.start(); };
    connect(mView->takeModel(), &TakeListModel::summariesChanged, this, later);
    connect(mView->filterProxy(), &QAbstractItemModel::rowsInserted, this, later);
    connect(mView->filterProxy(), &QAbstractItemModel::rowsRemoved, this, later);
    connect(mView->filterProxy(), &QAbstractItemModel::modelReset, this, later);
    connect(mView->filterProxy(), &QAbstractItemModel::layoutChanged, this, later);
    connect(mFilter, &QLineEdit::textChanged, mView, &TakesView::setFilterText);
    retranslateUi();
    updateProgress();
}

QString TakesPanel::progressText() const
{
    const TakeListModel *model = mView->takeModel();
    const int total = model->rowCount();
    int curated = 0;
    for (int r = 0; r < total; ++r)
        curated += model->summary(r).curation == CurationState::Curated ? 1 : 0;
    // Rounded (2 of 3: 67 %), but 100 % only when every take is, and 0 % only when none is.
    int percent = total > 0 ? static_cast<int>(std::lround(100.0 * curated / total)) : 0;
    if (curated < total)
        percent = std::min(percent, 99);
    if (curated > 0)
        percent = std::max(percent, 1);
    QString text = tr("%1 of %Ln take(s) curated (%2 %)", "the Takes panel's progress", total)
                       .arg(QLocale().toString(curated))
                       .arg(percent);
    const int shown = mView->filterProxy()->rowCount();
    if (!mView->filterProxy()->filterText().trimmed().isEmpty())
        text = tr("%1 \u00b7 %2 shown", "progress, then how many takes the filter shows").arg(text, QLocale().toString(shown));
    return text;
}

void TakesPanel::updateProgress()
{
    mProgress->setText(progressText());
}

void TakesPanel::retranslateUi()
{
    mFilter->setPlaceholderText(tr("Filter: name, folder, label, or a state (curated, uncurated, proposed)"));
    QStringList states;
    for (TakeFilter::State s : {TakeFilter::State::Curated, TakeFilter::State::Uncurated, TakeFilter::State::Proposed,
                                TakeFilter::State::Missing, TakeFilter::State::Changed, TakeFilter::State::Modified})
        states << TakeFilter::stateName(s);
    mFilter->setToolTip(tr("Every word must match: a take's name, its file's path or a clip label contains it, or it names "
                           "the take's state (%1). \"Quoted words\" match as one text.")
                            .arg(states.join(tr(", "))));
    updateProgress();
}

void TakesPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace mocapcut
