// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QtGlobal>
#include <string_view>
#include <vector>

namespace mocapcut {

/** A whitespace-separated word of an ASF/AMC line, with its 1-based byte column. */
struct AsfToken {
    std::string_view text;
    int column = 0;
};

/**
 * Splits ASF/AMC text into lines (LF, CRLF or CR, mixed) and each line into
 * tokens. A token starting with '#' starts a comment that runs to the end of the
 * line. A UTF-8 byte-order mark is skipped. The token vector is reused from line
 * to line, so scanning a long AMC file does not allocate per line.
 *
 * Text never holds NUL bytes or lines longer than ReadLimits::maxLineBytes; the
 * scanner stops at the first of either (problem() says which), so a huge file of
 * garbage costs at most one bounded line.
 */
class AsfLineScanner {
public:
    /** Why next() returned false before the end of the text. */
    enum class Problem { None, LineTooLong, NulByte };

    AsfLineScanner(const char *begin, const char *end, qint64 maxLineBytes);

    /**
     * Moves to the next line (blank and comment-only lines included); false at the
     * end or at a problem() on the new line (line() is then that line).
     */
    bool next();
    /** Like next(), but skips lines without tokens. */
    bool nextNonEmpty();
    Problem problem() const { return mProblem; }
    /** 1-based byte column of the NUL byte (Problem::NulByte). */
    int problemColumn() const { return mProblemColumn; }
    qint64 maxLineBytes() const { return mMaxLine; }

    int line() const { return mLine; }
    const std::vector<AsfToken> &tokens() const { return mTokens; }
    /** Column just after the last character of the current line (for "missing value" errors). */
    int endColumn() const { return mEndColumn; }
    /** Bytes consumed so far (for progress). */
    qint64 offset() const { return mPos - mBegin; }
    qint64 size() const { return mEnd - mBegin; }

private:
    const char *mBegin;
    const char *mPos;
    const char *mEnd;
    int mLine = 0;
    int mEndColumn = 1;
    qint64 mMaxLine;
    Problem mProblem = Problem::None;
    int mProblemColumn = 0;
    std::vector<AsfToken> mTokens;
};

/** Parses a whole token as a finite double (locale-independent, '+' allowed). */
bool asfParseDouble(std::string_view text, double &value);
/** Parses a whole token as an int. */
bool asfParseInt(std::string_view text, int &value);
/** Case-insensitive ASCII comparison. */
bool asfEqualsNoCase(std::string_view a, std::string_view b);
/** The token as a QString for messages, shortened when absurdly long. */
QString asfTokenText(std::string_view text);
/**
 * The message for a scanner problem: which line, what was found, and that the
 * file does not look like `kind` (a translated "ASF skeleton" / "AMC motion" file).
 */
QString asfProblemMessage(const AsfLineScanner &scanner, bool skeleton);

} // namespace mocapcut
