// SPDX-License-Identifier: GPL-3.0-or-later
#include "openfailurereport.h"

#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QMessageBox>
#include <QSpacerItem>

#include <algorithm>

namespace mocapcut {

namespace {
/** Lines in the box's text; the rest is in its details (a folder of a hundred broken takes). */
constexpr int kShownLines = 12;
/** The list's width in pixels. */
constexpr int kListWidth = 760;
} // namespace

void OpenFailureReport::orderBy(const QStringList &files)
{
    QStringList order;
    for (const QString &f : files)
        order << QFileInfo(f).absoluteFilePath();
    const auto rank = [&order](const Entry &e) {
        const qsizetype i = order.indexOf(QFileInfo(e.file).absoluteFilePath());
        return i < 0 ? order.size() : i;
    };
    std::stable_sort(mEntries.begin(), mEntries.end(), [&rank](const Entry &a, const Entry &b) { return rank(a) < rank(b); });
}

QString OpenFailureReport::line(const Entry &entry)
{
    // The reader's message starts with the path the file was given by; the list names the
    // file (first, always), the details keep the full message.
    const QString native = QDir::toNativeSeparators(entry.file);
    for (const QString &prefix : {entry.file, native})
        if (!prefix.isEmpty() && entry.message.startsWith(prefix))
            return QFileInfo(entry.file).fileName() + entry.message.mid(prefix.size());
    return tr("%1: %2").arg(QFileInfo(entry.file).fileName(), entry.message);
}

QMessageBox *OpenFailureReport::createMessageBox(QWidget *parent) const
{
    if (mEntries.size() == 1) {
        auto *box = new QMessageBox(QMessageBox::Warning, mEntries.first().title, mEntries.first().message, QMessageBox::Ok, parent);
        box->setObjectName(QStringLiteral("openFailureReport"));
        return box;
    }
    int refused = 0;
    for (const Entry &e : mEntries)
        refused += e.opened ? 0 : 1;
    const int warned = int(mEntries.size()) - refused;
    QString text;
    if (warned == 0)
        text = tr("%n file(s) could not be opened:", nullptr, refused);
    else if (refused == 0)
        text = tr("%n file(s) opened with problems:", nullptr, warned);
    else
        //: %1 is "N files could not be opened", %2 "M opened with problems"
        text = tr("%1; %2:").arg(tr("%n file(s) could not be opened", nullptr, refused), tr("%n opened with problems", nullptr, warned));
    QStringList shown;
    QStringList all;
    for (const Entry &e : mEntries) {
        const QString item = e.opened ? tr("%1 (opened)", "a take that opened with a warning").arg(line(e)) : line(e);
        if (shown.size() < kShownLines)
            shown << QStringLiteral("\u2022 ") + item;
        const QString native = QDir::toNativeSeparators(e.file);
        all << (e.message.startsWith(e.file) || e.message.startsWith(native) ? e.message : tr("%1: %2").arg(native, e.message));
    }
    if (mEntries.size() > kShownLines)
        shown << tr("\u2026 and %n more (Show Details)", nullptr, int(mEntries.size()) - kShownLines);
    auto *box = new QMessageBox(QMessageBox::Warning, tr("Some Files Did Not Open"), text, QMessageBox::Ok, parent);
    box->setObjectName(QStringLiteral("openFailureReport"));
    if (refused == 0)
        box->setWindowTitle(tr("Files Opened With Problems"));
    box->setInformativeText(shown.join(QLatin1Char('\n')));
    box->setDetailedText(all.join(QLatin1Char('\n')));
    // Wide enough for a reader's message on one line: QMessageBox keeps itself narrow, and a
    // list of wrapped lines is hard to read. Its grid layout takes a spacer as the width it needs.
    if (auto *grid = qobject_cast<QGridLayout *>(box->layout()))
        grid->addItem(new QSpacerItem(kListWidth, 0, QSizePolicy::Minimum, QSizePolicy::Expanding), grid->rowCount(), 0, 1, grid->columnCount());
    return box;
}

} // namespace mocapcut
