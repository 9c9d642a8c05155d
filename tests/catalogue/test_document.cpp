// The catalogue and docs/bad-input.md agree: every case of this program is a row of the document (the
// same id, entry point, input and outcome), and every row whose id belongs to this program is a case.
// TEACHSHOW_WRITE_CATALOGUE=<file> writes this program's rows, to paste into the document.
#include "catalogue.h"

#include <QFile>
#include <QRegularExpression>
#include <QSet>
#include <gtest/gtest.h>

namespace ts::catalogue {
namespace {

TEST(CatalogueDocument, EveryCaseIsARowAndEveryRowACase)
{
    ASSERT_FALSE(all().empty());
    QFile doc(QStringLiteral(TEACHSHOW_SOURCE_DIR "/docs/bad-input.md"));
    ASSERT_TRUE(doc.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString::fromUtf8(doc.readAll()).split(QLatin1Char('\n'));
    const QByteArray out = qgetenv("TEACHSHOW_WRITE_CATALOGUE");
    if (!out.isEmpty()) {
        QFile f(QString::fromLocal8Bit(out));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Text));
        for (const Entry& e : all())
            f.write((docRow(e) + QLatin1Char('\n')).toUtf8());
    }
    QSet<QString> ids, prefixes;
    static const QRegularExpression prefix(QStringLiteral("^([a-z]+)-"));
    for (const Entry& e : all()) {
        EXPECT_FALSE(ids.contains(e.id)) << e.id.toStdString() << " is used twice";
        ids.insert(e.id);
        prefixes.insert(prefix.match(e.id).captured(1));
        EXPECT_TRUE(lines.contains(docRow(e)))
            << "docs/bad-input.md lacks the row: " << docRow(e).toStdString();
    }
    static const QRegularExpression row(QStringLiteral("^\\| ([a-z]+)-(\\d+) \\|"));
    for (const QString& l : lines) {
        const auto m = row.match(l);
        if (m.hasMatch() && prefixes.contains(m.captured(1))) {
            EXPECT_TRUE(ids.contains(m.captured(1) + QLatin1Char('-') + m.captured(2)))
                << "the document lists a case the catalogue does not have: " << l.toStdString();
        }
    }
}

} // namespace
} // namespace ts::catalogue
