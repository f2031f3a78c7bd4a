// SPDX-License-Identifier: GPL-3.0-or-later
#include "libraryclipsdialog.h"

#include "libraryclipsmodel.h"

#include "document/project.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTimer>
#include <QUndoGroup>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

namespace mocapcut {

LibraryClipsDialog::LibraryClipsDialog(Project *project, QWidget *parent)
    : QDialog(parent)
    , mProject(project)
    , mLabel(new QComboBox(this))
    , mLabelCaption(new QLabel(this))
    , mSummary(new QLabel(this))
    , mView(new QTableView(this))
    , mModel(new LibraryClipsModel(this))
    , mProxy(new QSortFilterProxyModel(this))
    , mPlay(new QPushButton(this))
    , mExport(new QPushButton(this))
    , mClose(new QPushButton(this))
    , mRefresh(new QTimer(this))
{
    setObjectName(QStringLiteral("libraryClipsDialog"));
    mLabel->setObjectName(QStringLiteral("libraryClipsLabel"));
    mLabel->setEditable(true);
    mLabel->setInsertPolicy(QComboBox::NoInsert);
    mLabel->setMinimumContentsLength(18);
    mLabelCaption->setBuddy(mLabel);
    mSummary->setObjectName(QStringLiteral("libraryClipsSummary"));
    mProxy->setSourceModel(mModel);
    mProxy->setSortRole(LibraryClipsModel::SortRole);
    mView->setObjectName(QStringLiteral("libraryClipsView"));
    mView->setModel(mProxy);
    mView->setSortingEnabled(true);
    mView->sortByColumn(-1, Qt::AscendingOrder); // take order, then clip order, until a header is clicked
    mView->setSelectionBehavior(QAbstractItemView::SelectRows);
    mView->setSelectionMode(QAbstractItemView::ExtendedSelection);
    mView->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mView->verticalHeader()->hide();
    mView->horizontalHeader()->setStretchLastSection(true);
    mView->setAlternatingRowColors(true);
    mPlay->setObjectName(QStringLiteral("libraryClipsPlay"));
    mExport->setObjectName(QStringLiteral("libraryClipsExport"));
    mPlay->setAutoDefault(false);
    mExport->setAutoDefault(false);
    mClose->setAutoDefault(false);

    auto *top = new QHBoxLayout;
    top->addWidget(mLabelCaption);
    top->addWidget(mLabel, 1);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(mSummary, 1);
    buttons->addWidget(mPlay);
    buttons->addWidget(mExport);
    buttons->addWidget(mClose);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(mView, 1);
    layout->addLayout(buttons);

    // Edits arrive in bursts (a drag, Accept All): one search after they settle.
    mRefresh->setSingleShot(true);
    mRefresh->setInterval(150);
    connect(mRefresh, &QTimer::timeout, this, &LibraryClipsDialog::refresh);
    connect(mLabel, &QComboBox::currentTextChanged, mRefresh, qOverload<>(&QTimer::start));
    if (project) {
        connect(project, &Project::labelVocabularyChanged, mRefresh, qOverload<>(&QTimer::start));
        connect(project, &Project::labelVocabularyChanged, this, &LibraryClipsDialog::rebuildLabels);
        connect(project->undoGroup(), &QUndoGroup::indexChanged, mRefresh, qOverload<>(&QTimer::start));
    }
    connect(mView->selectionModel(), &QItemSelectionModel::selectionChanged, this, &LibraryClipsDialog::updateButtons);
    connect(mView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] {
        const int row = currentSourceRow();
        if (row >= 0)
            emit clipActivated(mModel->clipAt(row).take, mModel->clipAt(row).clip);
    });
    connect(mView, &QTableView::doubleClicked, this, [this] {
        const int row = currentSourceRow();
        if (row >= 0)
            emit playRequested(mModel->clipAt(row).take, mModel->clipAt(row).clip);
    });
    connect(mPlay, &QPushButton::clicked, this, [this] {
        const int row = currentSourceRow();
        if (row >= 0)
            emit playRequested(mModel->clipAt(row).take, mModel->clipAt(row).clip);
    });
    connect(mExport, &QPushButton::clicked, this, [this] {
        const std::vector<LibraryClip> clips = selectedClips();
        if (!clips.empty())
            emit exportRequested(clips);
    });
    connect(mClose, &QPushButton::clicked, this, &QDialog::close);
    rebuildLabels();
    retranslateUi();
    refresh();
    resize(720, 480);
}

void LibraryClipsDialog::setLabel(const QString &label)
{
    mLabel->setCurrentText(label);
    refresh();
}

QString LibraryClipsDialog::label() const
{
    return mLabel->currentText().trimmed();
}

void LibraryClipsDialog::rebuildLabels()
{
    if (!mProject)
        return;
    const QString text = mLabel->currentText();
    const QSignalBlocker block(mLabel);
    mLabel->clear();
    mLabel->addItems(mProject->labelVocabulary());
    mLabel->setCurrentText(text);
}

void LibraryClipsDialog::refresh()
{
    mRefresh->stop();
    std::vector<LibraryClip> clips = mProject ? findLibraryClips(*mProject, label()) : std::vector<LibraryClip>();
    // Showing a clip makes its take current, which is an undo-group change too: nothing to re-list.
    if (clips == mModel->clips()) {
        retranslateUi();
        return;
    }
    // Keep the selection and the current row on the same clips across a refresh (an edit elsewhere re-lists them).
    std::set<std::pair<int, int>> selected;
    for (const LibraryClip &c : selectedClips())
        selected.insert({c.take, c.clip});
    const int currentRow = currentSourceRow();
    const std::pair<int, int> current = currentRow >= 0 ? std::pair(mModel->clipAt(currentRow).take, mModel->clipAt(currentRow).clip)
                                                        : std::pair(-1, -1);
    mModel->setClips(std::move(clips));
    QItemSelection keep;
    QModelIndex keepCurrent;
    for (int r = 0; r < mModel->rowCount(); ++r) {
        const std::pair<int, int> key(mModel->clipAt(r).take, mModel->clipAt(r).clip);
        if (selected.count(key))
            keep.select(mProxy->mapFromSource(mModel->index(r, 0)), mProxy->mapFromSource(mModel->index(r, LibraryClipsModel::ColumnCount - 1)));
        if (key == current)
            keepCurrent = mProxy->mapFromSource(mModel->index(r, 0));
    }
    {
        const QSignalBlocker block(mView->selectionModel());
        mView->selectionModel()->select(keep, QItemSelectionModel::ClearAndSelect);
        if (keepCurrent.isValid())
            mView->selectionModel()->setCurrentIndex(keepCurrent, QItemSelectionModel::NoUpdate);
    }
    mView->resizeColumnsToContents();
    retranslateUi();
    updateButtons();
}

std::vector<LibraryClip> LibraryClipsDialog::selectedClips() const
{
    std::vector<LibraryClip> out;
    for (const QModelIndex &i : mView->selectionModel()->selectedRows())
        out.push_back(mModel->clipAt(mProxy->mapToSource(i).row()));
    std::sort(out.begin(), out.end(), [](const LibraryClip &a, const LibraryClip &b) {
        return a.take != b.take ? a.take < b.take : a.clip < b.clip;
    });
    return out;
}

void LibraryClipsDialog::selectRow(int row)
{
    if (row < 0 || row >= mModel->rowCount()) {
        mView->clearSelection();
        return;
    }
    const QModelIndex proxy = mProxy->mapFromSource(mModel->index(row, 0));
    mView->selectionModel()->setCurrentIndex(proxy, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

int LibraryClipsDialog::currentSourceRow() const
{
    const QModelIndex current = mView->selectionModel()->currentIndex();
    return current.isValid() ? mProxy->mapToSource(current).row() : -1;
}

void LibraryClipsDialog::updateButtons()
{
    const int selected = int(mView->selectionModel()->selectedRows().size());
    mPlay->setEnabled(currentSourceRow() >= 0);
    mExport->setEnabled(selected > 0);
    mExport->setText(selected > 0 ? tr("&Export %n Selected\u2026", nullptr, selected) : tr("&Export Selected\u2026"));
}

QString LibraryClipsDialog::summaryText() const
{
    return mSummary->text();
}

void LibraryClipsDialog::retranslateUi()
{
    setWindowTitle(tr("Clips by Label"));
    mLabelCaption->setText(tr("&Label:"));
    mLabel->lineEdit()->setPlaceholderText(tr("every labelled clip"));
    mPlay->setText(tr("&Play"));
    mPlay->setToolTip(tr("Show the clip in its take and play it (its loop, when it has one)"));
    mExport->setToolTip(tr("Write the selected clips through the project's export: one folder, one manifest"));
    mClose->setText(tr("Close"));
    std::set<int> takes;
    for (const LibraryClip &c : mModel->clips())
        takes.insert(c.take);
    const int n = mModel->rowCount();
    const QString clips = label().isEmpty() ? tr("%n labelled clip(s)", nullptr, n) : tr("%n clip(s) labelled \u201c%1\u201d", nullptr, n).arg(label());
    //: "3 clips labelled “JumpJack”" in "2 takes"
    mSummary->setText(tr("%1 in %2").arg(clips, tr("%n take(s)", nullptr, int(takes.size()))));
    mModel->retranslate();
    updateButtons();
}

void LibraryClipsDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

} // namespace mocapcut
