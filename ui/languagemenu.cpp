// SPDX-License-Identifier: GPL-3.0-or-later
#include "languagemenu.h"

#include "i18n/translationmanager.h"

#include <QActionGroup>
#include <QEvent>

namespace mocapcut {

LanguageMenu::LanguageMenu(TranslationManager *manager, QWidget *parent)
    : QMenu(parent), mManager(manager)
{
    setObjectName(QStringLiteral("languageMenu"));
    if (!mManager)
        mManager = TranslationManager::instance();
    if (!mManager)
        mManager = new TranslationManager(this);

    mGroup = new QActionGroup(this);
    mGroup->setExclusive(true);
    for (const QString &code : TranslationManager::availableLanguages()) {
        QAction *a = addAction(TranslationManager::nativeName(code));
        a->setCheckable(true);
        a->setData(code);
        a->setObjectName(QStringLiteral("language_") + code);
        mGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, code] { choose(code); });
    }
    connect(mManager, &TranslationManager::languageChanged, this, &LanguageMenu::syncChecks);
    syncChecks();
    retranslate();
}

QAction *LanguageMenu::actionForLanguage(const QString &code) const
{
    const QString c = TranslationManager::matchLanguage(code);
    for (QAction *a : mGroup->actions())
        if (a->data().toString() == c)
            return a;
    return nullptr;
}

void LanguageMenu::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QMenu::changeEvent(event);
}

void LanguageMenu::choose(const QString &code)
{
    if (mManager->setLanguage(code))
        TranslationManager::saveLanguage(code);
    syncChecks(); // a failed switch leaves the old language checked
}

void LanguageMenu::syncChecks()
{
    const QString current = mManager->language().isEmpty() ? QStringLiteral("en") : mManager->language();
    for (QAction *a : mGroup->actions())
        a->setChecked(a->data().toString() == current);
}

void LanguageMenu::retranslate()
{
    setTitle(tr("&Language"));
    // The entries keep their native names; only the tooltips follow the UI language.
    for (QAction *a : mGroup->actions())
        a->setToolTip(tr("Switch the user interface to %1").arg(a->text()));
}

} // namespace mocapcut
