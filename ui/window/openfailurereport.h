// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCoreApplication>
#include <QList>
#include <QString>
#include <QStringList>

QT_BEGIN_NAMESPACE
class QMessageBox;
class QWidget;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * What went wrong while files were opened together (several chosen at once, dropped, or given
 * on the command line): gathered file by file and shown as one message once the files that
 * could be read are open, instead of one dialog per file.
 */
class OpenFailureReport {
    Q_DECLARE_TR_FUNCTIONS(OpenFailureReport)
public:
    struct Entry {
        QString file;    ///< the file the entry is about
        QString title;   ///< the dialog title it would have on its own ("Cannot Open Take")
        QString message; ///< the reader's message: "file:line:col: what was expected"
        bool opened = false; ///< opened with a warning (e.g. an incomplete bone map), not refused
    };

    void add(const Entry &entry) { mEntries.append(entry); }
    bool isEmpty() const { return mEntries.isEmpty(); }
    const QList<Entry> &entries() const { return mEntries; }
    void clear() { mEntries.clear(); }
    /** Puts the entries in the order of the files given (projects are opened before takes, but listed where they were given). */
    void orderBy(const QStringList &files);

    /**
     * One message box: the entry's own box (its title and message) when there is one, else one
     * box listing every file with what went wrong (the first ones in the text, all of them in
     * the details). The caller owns it.
     */
    QMessageBox *createMessageBox(QWidget *parent) const;

    /** The line of one entry in the list: the file's name, then the message without the file's path. */
    static QString line(const Entry &entry);

private:
    QList<Entry> mEntries;
};

} // namespace mocapcut
