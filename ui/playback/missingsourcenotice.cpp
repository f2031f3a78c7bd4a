// SPDX-License-Identifier: GPL-3.0-or-later
#include "missingsourcenotice.h"

#include "document/motiondocument.h"

#include <QDir>
#include <QEvent>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

namespace mocapcut {

MissingSourceNotice::MissingSourceNotice(QWidget *covered)
    : QWidget(covered)
    , mTitle(new QLabel(this))
    , mText(new QLabel(this))
    , mLocate(new QPushButton(this))
{
    setObjectName(QStringLiteral("missingSourceNotice"));
    mTitle->setObjectName(QStringLiteral("missingSourceTitle"));
    mText->setObjectName(QStringLiteral("missingSourceText"));
    mLocate->setObjectName(QStringLiteral("missingSourceLocate"));
    QFont titleFont = mTitle->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.15);
    mTitle->setFont(titleFont);
    for (QLabel *l : {mTitle, mText}) {
        l->setAlignment(Qt::AlignCenter);
        l->setWordWrap(true);
        // The path can be copied into a file manager or a terminal.
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(32, 24, 32, 24);
    layout->setSpacing(10);
    layout->addStretch(1);
    layout->addWidget(mTitle);
    layout->addWidget(mText);
    layout->addWidget(mLocate, 0, Qt::AlignHCenter);
    layout->addStretch(1);
    connect(mLocate, &QPushButton::clicked, this, &MissingSourceNotice::locateRequested);
    covered->installEventFilter(this);
    setGeometry(covered->rect());
    hide();
    refresh();
}

MissingSourceNotice::~MissingSourceNotice() = default;

void MissingSourceNotice::setDocument(MotionDocument *document)
{
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mDocument = document;
    if (document) {
        mConnections << connect(document, &MotionDocument::sourceStateChanged, this, &MissingSourceNotice::refresh);
        mConnections << connect(document, &MotionDocument::reset, this, &MissingSourceNotice::refresh);
        mConnections << connect(document, &MotionDocument::nameChanged, this, &MissingSourceNotice::refresh);
    }
    refresh();
}

bool MissingSourceNotice::isShown() const
{
    return !isHidden();
}

QString MissingSourceNotice::text() const
{
    return mTitle->text() + QLatin1Char('\n') + mText->text();
}

void MissingSourceNotice::refresh()
{
    const bool missing = mDocument && mDocument->sourceState() == SourceState::Missing;
    mLocate->setText(tr("Locate Source File\u2026"));
    if (missing) {
        mTitle->setText(tr("Source file not found"));
        mText->setText(tr("%1 was read from %2, which is not there any more.\n"
                          "Take \u25b8 Locate Source File\u2026 points the take at the file where it is now; "
                          "its cuts and labels are kept.")
                           .arg(mDocument->name(), QDir::toNativeSeparators(mDocument->source().absolutePath)));
    }
    setVisible(missing);
    if (missing)
        raise();
}

bool MissingSourceNotice::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == parent() && event->type() == QEvent::Resize)
        setGeometry(parentWidget()->rect());
    return QWidget::eventFilter(watched, event);
}

void MissingSourceNotice::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        refresh();
    QWidget::changeEvent(event);
}

void MissingSourceNotice::paintEvent(QPaintEvent *)
{
    // Opaque: the empty floor of the 3D view behind would suggest a take that is loaded.
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Window));
}

} // namespace mocapcut
