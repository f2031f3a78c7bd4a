// SPDX-License-Identifier: GPL-3.0-or-later
#include "takefilter.h"

#include <QCoreApplication>

namespace mocapcut {

namespace {
struct StateWord {
    TakeFilter::State state;
    const char *word;
};
// The words the State column shows (TakeListModel::stateText()), so what a curator reads is what they type.
constexpr StateWord kStateWords[] = {
    {TakeFilter::State::Curated, QT_TRANSLATE_NOOP("TakeFilter", "curated")},
    {TakeFilter::State::Uncurated, QT_TRANSLATE_NOOP("TakeFilter", "uncurated")},
    {TakeFilter::State::Proposed, QT_TRANSLATE_NOOP("TakeFilter", "proposed")},
    {TakeFilter::State::Missing, QT_TRANSLATE_NOOP("TakeFilter", "missing")},
    {TakeFilter::State::Changed, QT_TRANSLATE_NOOP("TakeFilter", "changed")},
    {TakeFilter::State::Modified, QT_TRANSLATE_NOOP("TakeFilter", "modified")},
};

/** Splits at white space; "quoted text" stays one term (quoted = true). */
template<typename F>
void forEachTerm(const QString &text, F &&term)
{
    const qsizetype n = text.size();
    qsizetype i = 0;
    while (i < n) {
        while (i < n && text[i].isSpace())
            ++i;
        if (i >= n)
            break;
        if (text[i] == QLatin1Char('"')) {
            const qsizetype end = text.indexOf(QLatin1Char('"'), i + 1);
            const qsizetype stop = end < 0 ? n : end;
            term(text.mid(i + 1, stop - i - 1), true);
            i = stop + 1;
        } else {
            qsizetype j = i;
            while (j < n && !text[j].isSpace())
                ++j;
            term(text.mid(i, j - i), false);
            i = j;
        }
    }
}
} // namespace

TakeFilter::TakeFilter(const QString &text)
{
    forEachTerm(text, [this](const QString &t, bool quoted) {
        Term term;
        if (!quoted && stateOfWord(t, term.state)) {
            mTerms.push_back(term);
            return;
        }
        term.text = t.toLower();
        if (!term.text.isEmpty())
            mTerms.push_back(term);
    });
}

bool TakeFilter::stateOfWord(const QString &word, State &out)
{
    for (const StateWord &w : kStateWords) {
        if (word.compare(QLatin1String(w.word), Qt::CaseInsensitive) == 0
            || word.compare(QCoreApplication::translate("TakeFilter", w.word), Qt::CaseInsensitive) == 0) {
            out = w.state;
            return true;
        }
    }
    return false;
}

QString TakeFilter::stateName(State state)
{
    for (const StateWord &w : kStateWords)
        if (w.state == state)
            return QCoreApplication::translate("TakeFilter", w.word);
    return {};
}

QStringList TakeFilter::stateWords()
{
    QStringList words;
    for (const StateWord &w : kStateWords)
        words << QLatin1String(w.word);
    return words;
}

bool TakeFilter::matchesState(const TakeSummary &take, State state)
{
    switch (state) {
    case State::Curated: return take.curation == CurationState::Curated;
    case State::Uncurated: return take.curation != CurationState::Curated;
    case State::Proposed: return take.curation == CurationState::Proposed;
    case State::Missing: return take.source == SourceState::Missing;
    case State::Changed: return take.source == SourceState::Changed;
    case State::Modified: return take.modified;
    }
    return false;
}

bool TakeFilter::matches(const TakeSummary &take) const
{
    for (const Term &t : mTerms) {
        if (t.text.isEmpty() ? !matchesState(take, t.state) : !take.haystack.contains(t.text))
            return false;
    }
    return true;
}

} // namespace mocapcut
