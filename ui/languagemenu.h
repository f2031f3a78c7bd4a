// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMenu>

class QActionGroup;

namespace mocapcut {

class TranslationManager;

/**
 * View ▸ Language: one checkable entry per shipped language, each in its own script
 * ("English", "中文 (简体)") so it can be found whatever the current UI language is.
 * Choosing one switches at once (TranslationManager::setLanguage, no restart) and is
 * remembered for the next start.
 */
class LanguageMenu : public QMenu {
    Q_OBJECT
public:
    /**
     * manager may be nullptr: the menu then uses TranslationManager::instance() (the one
     * main() created) or, when there is none, a manager of its own.
     */
    explicit LanguageMenu(TranslationManager *manager, QWidget *parent = nullptr);
    explicit LanguageMenu(QWidget *parent = nullptr) : LanguageMenu(nullptr, parent) {}

    /** The entry of a language code ("en", "zh_CN"), or nullptr. */
    QAction *actionForLanguage(const QString &code) const;
    TranslationManager *manager() const { return mManager; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void choose(const QString &code);
    void syncChecks();
    void retranslate();

    TranslationManager *mManager = nullptr;
    QActionGroup *mGroup = nullptr;
};

} // namespace mocapcut
