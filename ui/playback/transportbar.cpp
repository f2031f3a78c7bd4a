// SPDX-License-Identifier: GPL-3.0-or-later
#include "transportbar.h"

#include "icons.h"
#include "keynames.h"
#include "playbackcontroller.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QLayout>
#include <QSpinBox>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace mocapcut {

TransportBar::TransportBar(PlaybackController *controller, QWidget *parent)
    : QWidget(parent)
    , mController(controller)
{
    setObjectName(QStringLiteral("transportBar"));
    auto makeAction = [this](const char *name, const char *icon, const QList<QKeySequence> &keys) {
        auto *a = new QAction(uiIcon(icon), QString(), this);
        a->setObjectName(QLatin1String(name));
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WindowShortcut);
        a->setAutoRepeat(true);
        return a;
    };
    mToStart = makeAction("transportToStart", "to-start", {Qt::Key_Home});
    mJumpBack = makeAction("transportJumpBack", "prev-cut", {QKeySequence(Qt::SHIFT | Qt::Key_Left), Qt::Key_PageUp});
    mJumpBack->setIcon(QIcon());
    mStepBack = makeAction("transportStepBack", "step-back", {Qt::Key_Left});
    mPlay = makeAction("transportPlay", "play", {Qt::Key_Space});
    mPlay->setAutoRepeat(false);
    mStepForward = makeAction("transportStepForward", "step-forward", {Qt::Key_Right});
    mJumpForward = makeAction("transportJumpForward", "next-cut", {QKeySequence(Qt::SHIFT | Qt::Key_Right), Qt::Key_PageDown});
    mJumpForward->setIcon(QIcon());
    mToEnd = makeAction("transportToEnd", "to-end", {Qt::Key_End});
    mLoop = makeAction("transportLoop", "loop", {Qt::Key_L});
    mLoop->setCheckable(true);
    mLoop->setAutoRepeat(false);

    connect(mToStart, &QAction::triggered, controller, &PlaybackController::goToStart);
    connect(mToEnd, &QAction::triggered, controller, &PlaybackController::goToEnd);
    connect(mStepBack, &QAction::triggered, controller, [controller] { controller->stepFrames(-1); });
    connect(mStepForward, &QAction::triggered, controller, [controller] { controller->stepFrames(1); });
    connect(mJumpBack, &QAction::triggered, controller, [controller] { controller->stepSeconds(-1.0); });
    connect(mJumpForward, &QAction::triggered, controller, [controller] { controller->stepSeconds(1.0); });
    connect(mPlay, &QAction::triggered, controller, &PlaybackController::togglePlay);
    connect(mLoop, &QAction::toggled, controller, &PlaybackController::setLooping);
    connect(controller, &PlaybackController::loopingChanged, mLoop, &QAction::setChecked);

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->setSpacing(2);
    auto addButton = [&](QAction *a) {
        auto *b = new QToolButton(this);
        b->setDefaultAction(a);
        b->setAutoRaise(true);
        b->setIconSize(QSize(20, 20));
        b->setFocusPolicy(Qt::NoFocus);
        layout->addWidget(b);
        return b;
    };
    addButton(mToStart);
    addButton(mStepBack);
    QToolButton *play = addButton(mPlay);
    play->setIconSize(QSize(24, 24));
    addButton(mStepForward);
    addButton(mToEnd);
    layout->addSpacing(6);
    addButton(mLoop);
    layout->addSpacing(8);

    mFrameLabel = new QLabel(this);
    layout->addWidget(mFrameLabel);
    mFrame = new QSpinBox(this);
    mFrame->setObjectName(QStringLiteral("transportFrame"));
    mFrame->setKeyboardTracking(false);
    mFrame->setAlignment(Qt::AlignRight);
    mFrame->setButtonSymbols(QAbstractSpinBox::NoButtons);
    // Six digits: an hour at 240 fps is 864,000 frames.
    mFrame->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("000000")) + 12);
    connect(mFrame, &QSpinBox::valueChanged, controller, &PlaybackController::setFrame);
    layout->addWidget(mFrame);
    mFrameTotal = new QLabel(this);
    layout->addWidget(mFrameTotal);
    layout->addSpacing(8);
    mTime = new QLabel(this);
    mTime->setObjectName(QStringLiteral("transportTime"));
    QFont mono = mTime->font();
    mono.setFamily(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::Monospace);
    mTime->setFont(mono);
    // Never squeezed: a clipped time reads as a wrong time. A bar too narrow for it hides it
    // (and the speed's label; resizeEvent), the frame number stays.
    mTime->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
    // As wide as any time below 100 minutes from the start, so the bar's width (and the
    // default layout, which measures it before a take is open) does not change with the take.
    mTime->setMinimumWidth(QFontMetrics(mono).horizontalAdvance(QStringLiteral("88:88.888 / 88:88.888")) + 2);
    mFrameTotal->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
    layout->addWidget(mTime);
    layout->addStretch(1);
    layout->addSpacing(8);
    mSpeedLabel = new QLabel(this);
    layout->addWidget(mSpeedLabel);
    mSpeed = new QDoubleSpinBox(this);
    mSpeed->setObjectName(QStringLiteral("transportSpeed"));
    mSpeed->setRange(PlaybackController::kMinSpeed, PlaybackController::kMaxSpeed);
    mSpeed->setSingleStep(0.1);
    mSpeed->setDecimals(2);
    mSpeed->setValue(controller->speed());
    mSpeed->setSuffix(QStringLiteral("\u00d7"));
    mSpeed->setKeyboardTracking(false);
    connect(mSpeed, &QDoubleSpinBox::valueChanged, controller, &PlaybackController::setSpeed);
    connect(controller, &PlaybackController::speedChanged, mSpeed, &QDoubleSpinBox::setValue);
    layout->addWidget(mSpeed);

    connect(controller, &PlaybackController::frameChanged, this, &TransportBar::updateFrame);
    connect(controller, &PlaybackController::playingChanged, this, &TransportBar::updatePlaying);
    retranslateUi();
    updateFrame(controller->currentFrame());
}

QList<QAction *> TransportBar::transportActions() const
{
    return {mPlay, mStepBack, mStepForward, mJumpBack, mJumpForward, mToStart, mToEnd, mLoop};
}

void TransportBar::retranslateUi()
{
    updatePlaying(mController->isPlaying());
    mStepBack->setText(tr("Previous Frame"));
    mStepBack->setToolTip(tr("Previous frame (%1)").arg(keyNames(mStepBack->shortcuts())));
    mStepForward->setText(tr("Next Frame"));
    mStepForward->setToolTip(tr("Next frame (%1)").arg(keyNames(mStepForward->shortcuts())));
    mJumpBack->setText(tr("Back 1 Second"));
    mJumpBack->setToolTip(tr("Back one second (%1)").arg(keyNames(mJumpBack->shortcuts())));
    mJumpForward->setText(tr("Forward 1 Second"));
    mJumpForward->setToolTip(tr("Forward one second (%1)").arg(keyNames(mJumpForward->shortcuts())));
    mToStart->setText(tr("First Frame"));
    mToStart->setToolTip(tr("First frame (%1)").arg(keyNames(mToStart->shortcuts())));
    mToEnd->setText(tr("Last Frame"));
    mToEnd->setToolTip(tr("Last frame (%1)").arg(keyNames(mToEnd->shortcuts())));
    mLoop->setText(tr("Loop Selected Clip"));
    mLoop->setToolTip(tr("Loop the selected clip while playing (%1)").arg(keyNames(mLoop->shortcuts())));
    mSpeedLabel->setText(tr("Speed"));
    mSpeed->setToolTip(tr("Playback speed, 0.1\u00d7 to 4\u00d7"));
    mFrame->setToolTip(tr("Current frame, counted from 0 (type to jump)"));
    mFrameLabel->setText(tr("Frame", "transport: before the current frame number"));
    mFrameLabel->setBuddy(mFrame);
    // As wide as the total of an hour-long take, for the same reason as the time's width.
    mFrameTotal->setMinimumWidth(mFrameTotal->fontMetrics().horizontalAdvance(frameTotalText(888888)) + 2);
    updateFrame(mController->currentFrame());
}

int TransportBar::optionalWidth() const
{
    return mTime->sizeHint().width() + mSpeedLabel->sizeHint().width() + 2 * layout()->spacing();
}

QSize TransportBar::sizeHint() const
{
    QSize size = QWidget::sizeHint();
    if (mTime->isHidden())
        size.rwidth() += optionalWidth();
    return size;
}

QSize TransportBar::minimumSizeHint() const
{
    QSize size = QWidget::minimumSizeHint();
    if (!mTime->isHidden())
        size.rwidth() -= optionalWidth();
    return size;
}

void TransportBar::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    fitOptionalParts();
}

bool TransportBar::event(QEvent *event)
{
    const bool handled = QWidget::event(event);
    // A longer time (a take's length) asks for more room without resizing the bar.
    if (event->type() == QEvent::LayoutRequest)
        fitOptionalParts();
    return handled;
}

void TransportBar::fitOptionalParts()
{
    // Shown only where every part gets its preferred width: below that the layout would squeeze
    // the time first.
    const bool room = width() >= sizeHint().width();
    if (room == mTime->isHidden()) {
        mTime->setVisible(room);
        mSpeedLabel->setVisible(room);
    }
}

void TransportBar::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

QString TransportBar::formatTime(double seconds) const
{
    // Round to whole milliseconds first so 59.9996 s reads 01:00.000, not 00:59.000.
    const long long totalMs = std::llround(std::max(0.0, seconds) * 1000.0);
    const int total = int(totalMs / 1000);
    const int ms = int(totalMs % 1000);
    return QStringLiteral("%1:%2.%3")
        .arg(total / 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'))
        .arg(ms, 3, 10, QLatin1Char('0'));
}

QString TransportBar::frameTotalText(int frames) const
{
    return tr("of %1", "transport: after the current frame number; %1 = number of frames").arg(frames);
}

void TransportBar::updateFrame(int frame)
{
    const int frames = mController->frameCount();
    {
        const QSignalBlocker block(mFrame);
        mFrame->setRange(0, std::max(0, frames - 1));
        mFrame->setValue(frame);
    }
    // Frames are numbered from 0 and the total is the number of frames, as in the Takes
    // list: "Frame 0 of 4593" ... "Frame 4592 of 4593".
    mFrameTotal->setText(frameTotalText(std::max(0, frames)));
    mTime->setText(tr("%1 / %2")
                       .arg(formatTime(frame * mController->frameTime()),
                            formatTime(std::max(0, frames - 1) * mController->frameTime())));
}

void TransportBar::updatePlaying(bool playing)
{
    mPlay->setIcon(uiIcon(playing ? "pause" : "play"));
    mPlay->setText(playing ? tr("Pause") : tr("Play"));
    mPlay->setToolTip((playing ? tr("Pause (%1)") : tr("Play (%1)")).arg(keyNames(mPlay->shortcuts())));
}

} // namespace mocapcut
