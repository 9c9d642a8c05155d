#include "core/util/plaintext.h"

#include "core/util/words.h"

namespace ts::plaintext {

bool hasUnshowable(const QString& text, bool newlines)
{
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (c.isHighSurrogate()) {
            if (i + 1 >= text.size() || !text.at(i + 1).isLowSurrogate())
                return true;
            ++i;
            continue;
        }
        if (c.isLowSurrogate())
            return true;
        if (c.category() == QChar::Other_Control &&
            !(newlines && (c == QLatin1Char('\n') || c == QLatin1Char('\t'))))
            return true;
    }
    return false;
}

bool hasInvisible(const QString& text)
{
    const QList<uint> cps = text.toUcs4();
    auto visible = [&](qsizetype i) {
        if (i < 0 || i >= cps.size())
            return false;
        const QChar::Category cat = QChar::category(char32_t(cps[i]));
        return cat != QChar::Other_Format && cat != QChar::Other_Control && cat != QChar::Separator_Space &&
               cat != QChar::Separator_Line && cat != QChar::Separator_Paragraph;
    };
    bool inFlag = false; // after U+1F3F4 (black flag): tag characters spell a region, U+E007F ends it
    for (qsizetype i = 0; i < cps.size(); ++i) {
        const char32_t c = char32_t(cps[i]);
        if (c == 0x1F3F4) {
            inFlag = true;
            continue;
        }
        if (inFlag && c >= 0xE0020 && c <= 0xE007F) {
            inFlag = c != 0xE007F;
            continue;
        }
        inFlag = false;
        if (c == 0x200C || c == 0x200D) { // zero-width non-joiner and joiner: only inside a word or an emoji
            if (!visible(i - 1) || !visible(i + 1))
                return true;
            continue;
        }
        // Format characters (zero-width space, LRM/RLM, embeddings, overrides, isolates, word joiner,
        // BOM, soft hyphen...), and the Hangul fillers and other blanks that are letters in name only.
        if (QChar::category(c) == QChar::Other_Format || c == 0x115F || c == 0x1160 || c == 0x3164 ||
            c == 0xFFA0)
            return true;
    }
    return false;
}

QString shown(const QString& text, int max)
{
    QString out;
    for (qsizetype i = 0; i < text.size() && out.size() < max; ++i) {
        const QChar c = text.at(i);
        if (c.isHighSurrogate() && i + 1 < text.size() && text.at(i + 1).isLowSurrogate()) {
            out += c;
            out += text.at(++i);
        } else if (c.isSurrogate() || c.category() == QChar::Other_Control) {
            out += QLatin1Char('?');
        } else {
            out += c;
        }
    }
    if (out.size() < text.size())
        out += QChar(0x2026);
    return out;
}

QString nameProblem(const QString& name, const QString& what, int maxLength)
{
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty())
        return words::Behaviours::tr("%1 is empty: please type a few words").arg(what);
    if (trimmed.size() > maxLength)
        return words::Behaviours::tr("%1 is too long (%2 letters): please use at most %3")
            .arg(what, QString::number(trimmed.size()), QString::number(maxLength));
    if (hasUnshowable(name))
        return words::Behaviours::tr(
                   "%1 has a character that cannot be shown (such as a NUL or a control character): "
                   "please type it again")
            .arg(what);
    if (hasInvisible(name))
        return words::Behaviours::tr(
                   "%1 has an invisible character or one that turns the writing around (such as a "
                   "zero-width space or a right-to-left override): please type it again")
            .arg(what);
    return {};
}

QString wordsProblem(const QString& words)
{
    if (words.trimmed().isEmpty())
        return words::Behaviours::tr("there are no words to say");
    if (words.size() > kMaxWords)
        return words::Behaviours::tr("the words to say are too long (%1 letters): please use at most %2")
            .arg(words.size())
            .arg(kMaxWords);
    if (hasUnshowable(words, true))
        return words::Behaviours::tr(
            "the words to say have a character that cannot be said (such as a NUL or a "
            "control character): please type them again");
    if (hasInvisible(words))
        return words::Behaviours::tr(
            "the words to say have an invisible character or one that turns the writing "
            "around (such as a zero-width space or a right-to-left override): please type "
            "them again");
    return {};
}

} // namespace ts::plaintext
