// SPDX-License-Identifier: GPL-3.0-or-later
#include "userguide.h"

#include "i18n/translationmanager.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QImage>
#include <QPushButton>
#include <QScrollBar>
#include <QStandardPaths>
#include <QAbstractTextDocumentLayout>
#include <QTextBlock>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>

namespace mocapcut {

namespace {

constexpr char kDocFolder[] = "doc/mocapcut";

/** Shows the guide's screenshots no wider than the view (they are taken at 1600 pixels). */
class GuideBrowser : public QTextBrowser {
public:
    using QTextBrowser::QTextBrowser;

    QVariant loadResource(int type, const QUrl &name) override
    {
        QVariant resource = QTextBrowser::loadResource(type, name);
        if (type != QTextDocument::ImageResource)
            return resource;
        QImage image = resource.value<QImage>();
        if (image.isNull())
            image.loadFromData(resource.toByteArray());
        const int width = std::max(320, viewport()->width() - 2 * int(document()->documentMargin()) - 24);
        if (!image.isNull() && image.width() > width)
            return image.scaledToWidth(width, Qt::SmoothTransformation);
        return image.isNull() ? resource : QVariant(image);
    }

protected:
    /** Links to a heading ("#browse-a-library", "EVALUATION.md#loops-of-cyclic-clips") go to it. */
    void doSetSource(const QUrl &name, QTextDocument::ResourceType type) override
    {
        QTextBrowser::doSetSource(name, type);
        if (name.hasFragment())
            scrollToHeading(name.fragment(QUrl::FullyDecoded));
    }

private:
    /** GitHub's anchor of a heading: lower case, punctuation dropped, spaces as dashes. */
    static QString headingAnchor(const QString &heading)
    {
        QString anchor;
        for (const QChar c : heading.trimmed().toLower()) {
            if (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_'))
                anchor += c;
            else if (c.isSpace())
                anchor += QLatin1Char('-');
        }
        return anchor;
    }

    /** Qt's Markdown reader gives headings no anchors: the heading is found by its text. */
    void scrollToHeading(const QString &anchor)
    {
        for (QTextBlock block = document()->begin(); block.isValid(); block = block.next()) {
            if (block.blockFormat().headingLevel() == 0 || headingAnchor(block.text()) != anchor)
                continue;
            QTextCursor cursor(block);
            setTextCursor(cursor);
            // The heading at the top of the view, not just somewhere on it.
            verticalScrollBar()->setValue(int(document()->documentLayout()->blockBoundingRect(block).top()));
            return;
        }
    }
};

} // namespace

UserGuideWindow::UserGuideWindow(QWidget *parent)
    : QDialog(parent)
    , mBrowser(new GuideBrowser(this))
{
    setObjectName(QStringLiteral("userGuide"));
    setWindowFlag(Qt::WindowMaximizeButtonHint);
    setWindowFlag(Qt::WindowContextHelpButtonHint, false);
    mBrowser->setObjectName(QStringLiteral("userGuideText"));
    mBrowser->setOpenExternalLinks(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(mBrowser);
    layout->addWidget(buttons);
    resize(1000, 800);
    setWindowTitle(tr("MocapCut User Guide"));
}

QStringList UserGuideWindow::searchFolders()
{
    QStringList folders{QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(QStringLiteral("../share/") + QLatin1String(kDocFolder))};
    for (const QString &data : QStandardPaths::standardLocations(QStandardPaths::GenericDataLocation))
        folders << QDir(data).filePath(QLatin1String(kDocFolder));
    for (QString &f : folders)
        f = QDir::cleanPath(f);
    folders.removeDuplicates();
    return folders;
}

QString UserGuideWindow::findGuide(const QString &language)
{
    QStringList names;
    if (!language.isEmpty() && language != QLatin1String("en"))
        names << QStringLiteral("USER-GUIDE.%1.md").arg(language);
    names << QStringLiteral("USER-GUIDE.md");
    // The translation in any folder before the English guide in the first one.
    for (const QString &name : std::as_const(names))
        for (const QString &folder : searchFolders())
            if (const QFileInfo file(QDir(folder).filePath(name)); file.isFile())
                return file.absoluteFilePath();
    return QString();
}

QString UserGuideWindow::currentLanguage()
{
    const TranslationManager *manager = TranslationManager::instance();
    return manager && !manager->language().isEmpty() ? manager->language() : QStringLiteral("en");
}

bool UserGuideWindow::showGuide()
{
    setWindowTitle(tr("MocapCut User Guide"));
    const QString path = findGuide(currentLanguage());
    if (path.isEmpty()) {
        mPath.clear();
        mBrowser->setPlainText(tr("The user guide is not installed here. It is USER-GUIDE.md in MocapCut's folder of documents "
                                  "(share/doc/mocapcut); looked in:\n%1")
                                   .arg(searchFolders().join(QLatin1Char('\n'))));
        return false;
    }
    mPath = path;
    // Through the browser's source, so the screenshots and the other guides it links to load
    // from the guide's folder.
    mBrowser->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);
    return true;
}

void UserGuideWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange && isVisible())
        showGuide(); // the guide of the new language
    QDialog::changeEvent(event);
}

} // namespace mocapcut
