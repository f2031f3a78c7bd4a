// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

QT_BEGIN_NAMESPACE
class QTextBrowser;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Help ▸ User Guide: docs/USER-GUIDE.md (or its translation for the UI language) with its
 * screenshots, installed in share/doc/mocapcut beside the programs (the build tree has the
 * same layout: the build copies them there), shown as rendered Markdown.
 */
class UserGuideWindow : public QDialog {
    Q_OBJECT
public:
    explicit UserGuideWindow(QWidget *parent = nullptr);

    /**
     * The folders that may hold the guide, in order: share/doc/mocapcut beside the program's
     * folder (the installed layout and the build tree), then doc/mocapcut in each of the
     * system's data folders (XDG_DATA_DIRS).
     */
    static QStringList searchFolders();
    /** The guide for a UI language ("zh_CN": USER-GUIDE.zh_CN.md when there is one), else USER-GUIDE.md; empty when none is found. */
    static QString findGuide(const QString &language);
    /** The language the editor speaks now ("en" when no translation is installed). */
    static QString currentLanguage();

    /** Shows the guide of the current language; false (and a note in the window) when it is not installed. */
    bool showGuide();
    /** The file shown, empty when none. */
    QString guidePath() const { return mPath; }
    QTextBrowser *browser() const { return mBrowser; }

protected:
    void changeEvent(QEvent *event) override;

private:
    QTextBrowser *mBrowser;
    QString mPath;
};

} // namespace mocapcut
