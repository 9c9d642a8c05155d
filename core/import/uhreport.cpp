#include "core/import/uhreport.h"

#include "core/behaviour/condition.h"

namespace ts::uh {

namespace {

QString cell(QString text)
{
    return text.replace(QLatin1Char('|'), QStringLiteral("\\|"))
        .replace(QLatin1Char('\n'), QStringLiteral("<br>"));
}

QString houseName(int house)
{
    return house == 1 ? QStringLiteral("UH") : house == 2 ? QStringLiteral("ZUYD") : QString::number(house);
}

QString percent(int part, int whole)
{
    return whole ? QString::number(100.0 * part / whole, 'f', 0) + QLatin1Char('%') : QStringLiteral("-");
}

} // namespace

Counts count(const Mapping& mapping)
{
    Counts c;
    for (const MappedSequence& m : mapping.sequences) {
        ++c.sequences;
        (m.result == MappedSequence::Result::Full  ? c.full
         : m.result == MappedSequence::Result::Off ? c.off
                                                   : c.refused) += 1;
        if (m.original.schedulable) {
            ++c.schedulable;
            if (m.result == MappedSequence::Result::Full)
                ++c.schedulableFull;
        }
    }
    return c;
}

QString markdown(const Mapping& mapping, const ImportResult& result, const QString& source)
{
    const Counts c = count(mapping);
    QString out;
    out += QStringLiteral("# The original robot house's behaviours, imported\n\n");
    out += QStringLiteral(
               "Made by `teachshow import-uh %1 --report docs/original-behaviours.md` on the built-in robot "
               "house (docs/decisions.md 89-98 say how the original's rules are read). "
               "Do not edit: run it again.\n\n")
               .arg(source);
    out += QStringLiteral(
               "- sequences: %1 (%2 UH robot house, %3 ZUYD apartment); imported fully %4, switched off %5, "
               "refused %6\n")
               .arg(c.sequences)
               .arg(std::count_if(mapping.sequences.cbegin(), mapping.sequences.cend(),
                                  [](const MappedSequence& m) { return m.original.house == 1; }))
               .arg(std::count_if(mapping.sequences.cbegin(), mapping.sequences.cend(),
                                  [](const MappedSequence& m) { return m.original.house == 2; }))
               .arg(c.full)
               .arg(c.off)
               .arg(c.refused);
    out += QStringLiteral("- schedulable sequences: %1; imported fully and switched on: %2 (%3)\n")
               .arg(c.schedulable)
               .arg(c.schedulableFull)
               .arg(percent(c.schedulableFull, c.schedulable));
    out += QStringLiteral("- made here: %1 behaviours, %2 skills, %3 semantic sensors\n\n")
               .arg(result.behaviours)
               .arg(result.skills)
               .arg(result.sensors);
    out += QStringLiteral(
        "| sequence | house | priority | interruptible | schedulable | result | the original's words | ours "
        "| why, and notes |\n|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < mapping.sequences.size(); ++i) {
        const MappedSequence& m = mapping.sequences.at(i);
        QStringList why = m.problems;
        for (const QString& n : m.notes)
            why << QStringLiteral("note: ") + n;
        out += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 |\n")
                   .arg(cell(m.original.name), houseName(m.original.house))
                   .arg(m.original.priority)
                   .arg(m.original.interruptible ? QStringLiteral("yes") : QStringLiteral("no"),
                        m.original.schedulable ? QStringLiteral("yes") : QStringLiteral("no (a skill)"),
                        resultName(m.result), cell(m.originalText.join(QLatin1Char('\n'))),
                        cell(result.ours.value(i)), cell(why.join(QLatin1Char('\n'))));
    }
    out += QStringLiteral("\n## The original's sensors here\n\n| the original's | here |\n|---|---|\n");
    for (const auto& p : mapping.sensorMap)
        out += QStringLiteral("| %1 | %2 |\n").arg(cell(p.first), cell(p.second));
    if (!mapping.ignored.isEmpty()) {
        out += QStringLiteral("\n## Rules of sequences the dump does not list (not imported)\n\n");
        for (const QString& r : mapping.ignored)
            out += QStringLiteral("- %1\n").arg(r);
    }
    return out;
}

QString plainText(const Mapping& mapping)
{
    QString out;
    for (const MappedSequence& m : mapping.sequences) {
        out += QStringLiteral("%1  %2 (%3)")
                   .arg(resultName(m.result), -12)
                   .arg(m.original.name, houseName(m.original.house));
        if (!m.problems.isEmpty())
            out += QStringLiteral(": ") + m.problems.join(QStringLiteral("; "));
        out += QLatin1Char('\n');
    }
    const Counts c = count(mapping);
    out += QStringLiteral(
               "%1 sequences: %2 imported fully, %3 switched off, %4 refused. Schedulable: %5, of which %6 "
               "imported fully and switched on (%7).\n")
               .arg(c.sequences)
               .arg(c.full)
               .arg(c.off)
               .arg(c.refused)
               .arg(c.schedulable)
               .arg(c.schedulableFull)
               .arg(percent(c.schedulableFull, c.schedulable));
    return out;
}

} // namespace ts::uh
