#include "gui/show/testview.h"

#include "gui/session/session.h"
#include "gui/show/confidencebar.h"
#include "gui/show/confidencechart.h"
#include "gui/show/showme.h"
#include "gui/style/style.h"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace ts::gui {

TestView::TestView(ShowMe& showMe, QWidget* parent) : QWidget(parent), m_showMe(showMe)
{
    setObjectName(QStringLiteral("testView"));
    auto* l = new QVBoxLayout(this);
    l->addWidget(style::heading(tr("Test me"), this));
    l->addWidget(
        style::note(tr("Do the activity again in the house. A bar turns green when I think you are doing "
                       "it (more than 50 % sure)."),
                    this));
    m_empty = style::note(tr("I have not learnt any activity yet. Show me one first, then press “Learn it”."),
                          this);
    l->addWidget(m_empty);
    m_grid = new QGridLayout;
    m_grid->setColumnStretch(0, 1);
    l->addLayout(m_grid);
    m_why = new QLabel(this);
    m_why->setObjectName(QStringLiteral("whyText"));
    m_why->setWordWrap(true);
    m_why->setTextFormat(Qt::PlainText);
    m_why->setFrameShape(QFrame::StyledPanel);
    m_why->setMargin(8);
    m_why->hide();
    l->addWidget(m_why);
    l->addWidget(style::note(tr("How sure I was over the last %1 minutes:").arg(kChartMinutes), this));
    m_chart = new ConfidenceChart(this);
    m_chart->setObjectName(QStringLiteral("confidenceChart"));
    l->addWidget(m_chart, 1);
    auto* back = style::bigButton(tr("&Back to showing me"), this);
    back->setObjectName(QStringLiteral("backButton"));
    back->setToolTip(tr("Stop testing and go back to recording and learning"));
    l->addWidget(back);
    connect(back, &QPushButton::clicked, this, &TestView::backRequested);
    // At most once a batch of steps (the house runs up to 600x), and only while it can be seen.
    connect(&showMe.session(), &Session::advanced, this, [this] {
        if (isVisible())
            refresh();
    });
    connect(&showMe, &ShowMe::recordingsChanged, this, &TestView::rebuild);
    connect(&showMe, &ShowMe::learningFinished, this, &TestView::rebuild);
    rebuild();
}

void TestView::rebuild()
{
    qDeleteAll(m_rowWidgets);
    m_rowWidgets.clear();
    m_bars.clear();
    int row = 0;
    for (const learn::ActivityConfidence& c : m_showMe.recogniser().current()) {
        const auto a = m_showMe.activities().find(c.activityId);
        const int depth = a ? a->depth : 1;
        auto* name = new QLabel(c.name, this);
        name->setTextFormat(Qt::PlainText);
        name->setWordWrap(true);
        QFont f = name->font();
        f.setBold(depth == 1);
        name->setFont(f);
        name->setIndent(24 * (depth - 1));
        if (a && a->parentId)
            if (const auto parent = m_showMe.activities().find(a->parentId))
                name->setText(tr("%1 (part of “%2”)").arg(c.name, parent->name));
        auto* bar = new ConfidenceBar(this);
        bar->setObjectName(QStringLiteral("bar_%1").arg(c.activityId));
        name->setBuddy(bar);
        auto* why = new QPushButton(tr("Why?"), this);
        why->setObjectName(QStringLiteral("why_%1").arg(c.activityId));
        why->setToolTip(tr("Show the rules behind my answer for “%1”").arg(c.name));
        why->setEnabled(c.hasModel);
        connect(why, &QPushButton::clicked, this, [this, id = c.activityId] { explain(id); });
        // The name on its own line, so long names are never cut; the bar and "Why?" below it.
        m_grid->addWidget(name, 2 * row, 0, 1, 2);
        m_grid->addWidget(bar, 2 * row + 1, 0);
        m_grid->addWidget(why, 2 * row + 1, 1);
        m_rowWidgets << name << bar << why;
        m_bars.insert(c.activityId, bar);
        ++row;
    }
    m_empty->setVisible(m_bars.isEmpty() || m_showMe.recogniser().modelCount() == 0);
    if (m_explained && !m_bars.contains(m_explained)) {
        m_explained = 0;
        m_why->hide();
    }
    refresh();
}

void TestView::explain(int activityId)
{
    m_explained = activityId;
    refresh();
}

void TestView::refresh()
{
    learn::Recogniser& r = m_showMe.recogniser();
    QList<ConfidenceChart::Series> series;
    for (const learn::ActivityConfidence& c : r.current()) {
        if (ConfidenceBar* bar = m_bars.value(c.activityId))
            bar->setConfidence(c.confidence, c.hasModel);
        if (c.hasModel)
            series << ConfidenceChart::Series{c.name, r.history(c.activityId, kChartMinutes * kMinute)};
        if (c.activityId == m_explained) {
            const QStringList rules = r.why(c.activityId);
            QString text =
                tr("I am %1 % sure you are “%2” because:").arg(qRound(c.confidence * 100)).arg(c.name);
            for (const QString& rule : rules)
                text += QStringLiteral("\n  • ") + rule;
            if (rules.isEmpty())
                text += QStringLiteral("\n  • ") + tr("no rule fits what is happening now.");
            m_why->setText(text);
            m_why->show();
        }
    }
    m_chart->setSeries(series, m_showMe.session().clock().now(), kChartMinutes * kMinute);
}

} // namespace ts::gui
