// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "library/takesummary.h"

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * The take browser's filter, one rule for the editor's Takes panel and `mocapcut-cli project
 * show --filter`. The text is split at spaces into terms and a take must match every term:
 *  - a state word ("curated", "uncurated", "proposed", "missing", "changed", "modified", in
 *    English or in the user's language, whole word, any case) matches takes in that state;
 *    "uncurated" means every take that is not curated, proposed ones included;
 *  - any other term matches when the take's name, its source path (relative to the project:
 *    folders that name the performer, CMU's subject-numbered files) or one of its clip labels
 *    contains it, ignoring case.
 * A term in double quotes ("\"Jump Jack\"") keeps its spaces and is never a state word.
 */
class TakeFilter {
public:
    explicit TakeFilter(const QString &text = {});

    bool isEmpty() const { return mTerms.empty(); }
    bool matches(const TakeSummary &take) const;

    enum class State { Curated, Uncurated, Proposed, Missing, Changed, Modified };
    /** The state a word names (untranslated or translated), or false. */
    static bool stateOfWord(const QString &word, State &out);
    /** The state's word in the user's language (what the State column shows). */
    static QString stateName(State state);
    /** The untranslated state words, for help texts. */
    static QStringList stateWords();

private:
    struct Term {
        QString text;  ///< lower case; empty for a state term
        State state = State::Curated;
    };
    static bool matchesState(const TakeSummary &take, State state);

    std::vector<Term> mTerms;
};

} // namespace mocapcut
