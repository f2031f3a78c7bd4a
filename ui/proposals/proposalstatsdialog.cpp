// SPDX-License-Identifier: GPL-3.0-or-later
#include "proposalstatsdialog.h"

#include "analysis/detector.h"
#include "document/project.h"
#include "library/libraryproposer.h"
#include "library/proposalstats.h"
#include "retrieval/detectorchooser.h"

#include <QDialogButtonBox>
#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace mocapcut {

namespace {
enum Column { TakeColumn, MethodColumn, ProposedColumn, CuratedColumn, KeptColumn, MovedColumn, DeletedColumn,
              InsertedColumn, EditsColumn, ByHandColumn, LabelsColumn, ColumnCount };
}

ProposalStatsDialog::ProposalStatsDialog(Project *project, QWidget *parent)
    : QDialog(parent)
    , mProject(project)
{
    setObjectName(QStringLiteral("proposalStatsDialog"));
    mSummary = new QLabel(this);
    mSummary->setObjectName(QStringLiteral("proposalStatsSummary"));
    mSummary->setWordWrap(true);
    mChoice = new QLabel(this);
    mChoice->setObjectName(QStringLiteral("proposalStatsChoice"));
    mChoice->setWordWrap(true);
    mChoice->hide();
    mTable = new QTableWidget(0, ColumnCount, this);
    mTable->setObjectName(QStringLiteral("proposalStatsTable"));
    mTable->verticalHeader()->hide();
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    setColumnSizing();
    mNote = new QLabel(this);
    mNote->setWordWrap(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(mSummary);
    layout->addWidget(mChoice);
    layout->addWidget(mTable, 1);
    layout->addWidget(mNote);
    layout->addWidget(buttons);
    resize(1040, 420);

    mRefresh.setSingleShot(true);
    mRefresh.setInterval(150);
    connect(&mRefresh, &QTimer::timeout, this, &ProposalStatsDialog::refresh);
    connect(mTable, &QTableWidget::cellDoubleClicked, this, [this](int row) {
        const QTableWidgetItem *item = mTable->item(row, TakeColumn);
        const QVariant take = item ? item->data(Qt::UserRole) : QVariant(); // none on the pooled row
        const int index = take.isValid() ? take.toInt() : -1;
        if (mProject && index >= 0 && index < mProject->takeCount())
            emit takeActivated(mProject->take(index));
    });
    connect(project, &Project::takeChanged, this, [this](MotionDocument *, TakeChange change) {
        if (change == TakeChange::Cuts || change == TakeChange::Proposal || change == TakeChange::Name)
            scheduleRefresh();
    });
    connect(project, &Project::takeAdded, this, &ProposalStatsDialog::scheduleRefresh);
    connect(project, &Project::takeRemoved, this, &ProposalStatsDialog::scheduleRefresh);
    retranslate();
}

void ProposalStatsDialog::setProposer(LibraryProposer *proposer)
{
    if (mProposer)
        disconnect(mProposer, nullptr, this, nullptr);
    mProposer = proposer;
    if (proposer) { // a decision is made, or renewed, when the learner has finished
        connect(proposer, &LibraryProposer::busyChanged, this, &ProposalStatsDialog::scheduleRefresh);
        connect(proposer, &LibraryProposer::choiceChanged, this, &ProposalStatsDialog::scheduleRefresh);
    }
    refresh();
}

void ProposalStatsDialog::scheduleRefresh()
{
    // Hidden, nothing to redraw: showEvent() refreshes.
    if (isVisible())
        mRefresh.start();
}

void ProposalStatsDialog::showEvent(QShowEvent *event)
{
    refresh();
    QDialog::showEvent(event);
}

void ProposalStatsDialog::fillRow(int row, const QString &take, const QString &method, const ProposalEdits *e, bool pooled)
{
    const QString dash = QStringLiteral("\u2013");
    auto number = [&](int v) { return e ? QString::number(v) : dash; };
    const QStringList cells{take,
                            method,
                            e ? QString::number(e->proposedCuts) : dash,
                            number(e ? e->curatedCuts : 0),
                            number(e ? e->matched : 0),
                            number(e ? e->moved : 0),
                            number(e ? e->deleted : 0),
                            number(e ? e->inserted : 0),
                            number(e ? e->edits() : 0),
                            number(e ? e->byHand() : 0),
                            e && e->labelsProposed > 0 ? tr("%1 of %2").arg(e->labelsAccepted).arg(e->labelsProposed) : dash};
    for (int c = 0; c < ColumnCount; ++c) {
        auto *item = new QTableWidgetItem(cells[c]);
        if (c >= ProposedColumn)
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        if (pooled) {
            QFont f = item->font();
            f.setBold(true);
            item->setFont(f);
        }
        mTable->setItem(row, c, item);
    }
}

void ProposalStatsDialog::setColumnSizing()
{
    // The numbers as wide as they need, the detector's name takes the rest.
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->horizontalHeader()->setSectionResizeMode(MethodColumn, QHeaderView::Stretch);
}

void ProposalStatsDialog::refresh()
{
    if (!mProject)
        return;
    const ProjectProposalStats stats = proposalStatsOf(*mProject);
    // A ResizeToContents header measures its whole column again after every setItem() (the new
    // cell's repaint lays the header out), so filling a row per take cost O(takes²): seconds of
    // a frozen window on a library of 300 takes, and a refresh after every edit. Fill with fixed
    // sections, then measure once.
    QHeaderView *header = mTable->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::Fixed);
    mTable->setRowCount(static_cast<int>(stats.takes.size()) + 1);
    int row = 0;
    for (const TakeProposalStats &t : stats.takes) {
        fillRow(row, t.take, detectionMethodName(t.method), t.curated ? &t.edits : nullptr, false);
        if (!t.curated) {
            mTable->item(row, ProposedColumn)->setText(QString::number(t.edits.proposedCuts));
            mTable->item(row, CuratedColumn)->setText(tr("not curated yet"));
            for (int c = 0; c < ColumnCount; ++c)
                mTable->item(row, c)->setForeground(palette().brush(QPalette::Disabled, QPalette::Text));
        }
        // The take's index in the project, for double-click (names need not be unique).
        mTable->item(row, TakeColumn)->setData(Qt::UserRole, t.index);
        ++row;
    }
    fillRow(row, tr("Pooled"), tr("%n curated take(s)", nullptr, stats.curatedTakes), &stats.pooled, true);
    setColumnSizing();

    const ProposalEdits &p = stats.pooled;
    if (stats.curatedTakes == 0)
        mSummary->setText(tr("No take with a proposal is curated yet. A take counts once it has a confirmed cut and at "
                             "least two labelled clips; then its proposal is compared with what you made of it."));
    else if (p.labelsProposed == 0) // the change points label nothing: no "0 of 0 labels"
        mSummary->setText(tr("On %n curated take(s), the proposals needed %1 edits where cutting by hand takes %2 "
                             "(kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); no label was "
                             "proposed.", nullptr, stats.curatedTakes)
                              .arg(p.edits()).arg(p.byHand()).arg(p.matched).arg(p.proposedCuts).arg(p.moved)
                              .arg(p.deleted).arg(p.inserted));
    else
        mSummary->setText(tr("On %n curated take(s), the proposals needed %1 edits where cutting by hand takes %2 "
                             "(kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); %8 of %9 "
                             "proposed labels were accepted.", nullptr, stats.curatedTakes)
                              .arg(p.edits()).arg(p.byHand()).arg(p.matched).arg(p.proposedCuts).arg(p.moved)
                              .arg(p.deleted).arg(p.inserted).arg(p.labelsAccepted).arg(p.labelsProposed));
    // The choice made for the curated takes as they are now; one made before the last curation
    // is made again (in the background) rather than shown.
    const bool library = mProposer && mProposer->hasLibrary();
    const std::optional<DetectorChoice> choice = library ? mProposer->choice() : std::nullopt;
    const bool current = library && mProposer->isChoiceCurrent(); // measures every take: once per refresh
    if (library && !current) {
        mProposer->refreshChoice();
        mChoice->setText(mProposer->isBusy()
                             ? tr("Automatic detector for added takes: comparing the detectors on the %n curated take(s)\u2026", nullptr,
                                  mProposer->curatedTakeCount())
                             : tr("Automatic detector for added takes: not compared yet on the curated takes as they are now."));
    } else if (choice) {
        mChoice->setText(tr("Automatic detector for added takes: %1").arg(choice->explanation()));
    }
    mChoice->setVisible(library && (choice || !current));
    QString note = tr("Kept: a proposed cut within 0.5 s of a curated cut (nearest first, one to one); moved: kept but more "
                      "than 0.1 s away; edits = deleted + inserted + moved; by hand = the curated cuts. A proposed label is "
                      "accepted when the curated clip holding most of its frames has that label.");
    if (stats.takesWithoutRecord > 0)
        note += QLatin1Char(' ') + tr("%n take(s) have no recorded proposal (added without detection, or saved by an older MocapCut).",
                                      nullptr, stats.takesWithoutRecord);
    mNote->setText(note);
}

void ProposalStatsDialog::retranslate()
{
    setWindowTitle(tr("How the Proposals Did"));
    mTable->setHorizontalHeaderLabels({tr("Take"), tr("Detector"), tr("Proposed"), tr("Curated"), tr("Kept"), tr("Moved"),
                                       tr("Deleted"), tr("Inserted"), tr("Edits"), tr("By hand"), tr("Labels accepted")});
    refresh();
}

void ProposalStatsDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

} // namespace mocapcut
