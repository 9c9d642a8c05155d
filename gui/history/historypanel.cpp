#include "gui/history/historypanel.h"

#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/historycsv.h"
#include "gui/history/whydialog.h"
#include "gui/models/historymodel.h"
#include "gui/session/session.h"
#include "gui/style/flowlayout.h"
#include "gui/style/style.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateEdit>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableView>
#include <QVBoxLayout>

namespace ts::gui {

namespace {

QString eventWord(HistoryEntry::Event e)
{
    switch (e) {
    case HistoryEntry::Event::Started:
        return QCoreApplication::translate("ts::gui::HistoryPanel", "started");
    case HistoryEntry::Event::Stopped:
        return QCoreApplication::translate("ts::gui::HistoryPanel", "stopped");
    case HistoryEntry::Event::Preempted:
        return QCoreApplication::translate("ts::gui::HistoryPanel", "broken off");
    case HistoryEntry::Event::Completed:
        return QCoreApplication::translate("ts::gui::HistoryPanel", "finished");
    case HistoryEntry::Event::Action:
        return QCoreApplication::translate("ts::gui::HistoryPanel", "step");
    case HistoryEntry::Event::Failed:
        return QCoreApplication::translate("ts::gui::HistoryPanel", "went wrong");
    }
    return {};
}

QDate dateOf(Millis t)
{
    return housetime::toDateTime(t).date();
}

} // namespace

HistoryPanel::HistoryPanel(Session& session, QWidget* parent) : QWidget(parent), m_session(session)
{
    setObjectName(QStringLiteral("historyPanel"));
    m_model = new HistoryModel(session.history(), &session.behaviours(), this);

    // The day.
    auto* dayLabel = new QLabel(tr("Da&y:"), this);
    m_before = new QPushButton(tr("◀ &Before"), this);
    m_before->setObjectName(QStringLiteral("dayBefore"));
    m_before->setToolTip(tr("Show the day before"));
    m_date = new QDateEdit(this);
    m_date->setObjectName(QStringLiteral("historyDay"));
    m_date->setCalendarPopup(true);
    m_date->setDisplayFormat(QStringLiteral("ddd d MMM")); // the year is in the calendar and the tooltip
    m_date->setAccessibleName(tr("The day shown"));
    dayLabel->setBuddy(m_date);
    m_after = new QPushButton(tr("&After ▶"), this);
    m_after->setObjectName(QStringLiteral("dayAfter"));
    m_after->setToolTip(tr("Show the day after"));
    m_today = new QPushButton(tr("T&oday"), this);
    m_today->setObjectName(QStringLiteral("dayToday"));
    m_today->setToolTip(tr("Show today (in the house's time)"));
    // The day and the buttons beside it wrap onto a second line where the names are long (decisions.md 144).
    auto* dayBox = new QWidget(this);
    auto* dayRow = new QHBoxLayout(dayBox);
    dayRow->setContentsMargins(0, 0, 0, 0);
    dayLabel->setParent(dayBox);
    m_date->setParent(dayBox);
    dayRow->addWidget(dayLabel);
    dayRow->addWidget(m_date, 1);
    auto* days = new FlowLayout;
    days->addWidget(dayBox);
    days->addWidget(m_before);
    days->addWidget(m_after);
    days->addWidget(m_today);
    setTabOrder(m_date, m_before); // in the order they are seen

    // Which behaviour, and the helper steps.
    auto* whichLabel = new QLabel(tr("Sho&w only:"), this);
    m_behaviour = new QComboBox(this);
    m_behaviour->setObjectName(QStringLiteral("historyBehaviour"));
    m_behaviour->setAccessibleName(tr("Which behaviour to show"));
    m_behaviour->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_behaviour->setMinimumContentsLength(6);
    whichLabel->setBuddy(m_behaviour);
    m_helpers = new QCheckBox(tr("Show the robot's helper ste&ps"), this);
    m_helpers->setObjectName(QStringLiteral("historyHelpers"));
    m_helpers->setToolTip(
        tr("Also list the small steps a taught behaviour uses to do things once per occasion"));
    auto* which = new QHBoxLayout;
    which->addWidget(whichLabel);
    which->addWidget(m_behaviour, 1);

    // The list, and the moment chosen in it.
    m_view = new QTableView(this);
    m_view->setObjectName(QStringLiteral("historyTable"));
    m_view->setModel(m_model);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setWordWrap(true);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setSectionResizeMode(HistoryModel::When, QHeaderView::ResizeToContents);
    m_view->setColumnWidth(HistoryModel::What, 250);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->setAccessibleName(tr("What I did"));

    m_picture = new QLabel(this);
    m_picture->setObjectName(QStringLiteral("historyPicture"));
    m_picture->setAlignment(Qt::AlignCenter);
    m_picture->setMinimumSize(160, 100);
    m_picture->setSizePolicy(QSizePolicy::Ignored,
                             QSizePolicy::Ignored); // the pixmap never pushes the layout
    m_picture->setAccessibleName(tr("The house at that moment"));
    m_picture->setWordWrap(true);
    m_reason = new QLabel(this);
    m_reason->setObjectName(QStringLiteral("historyReason"));
    m_reason->setWordWrap(true);
    m_reason->setTextFormat(Qt::PlainText); // it quotes the person's words (issue 12, item 9)
    m_reason->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_reason->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    m_reason->setAccessibleName(tr("Why, in full"));
    auto* reasonScroll = new QScrollArea(this);
    reasonScroll->setWidget(m_reason);
    reasonScroll->setWidgetResizable(true);
    reasonScroll->setFrameShape(QFrame::NoFrame);
    auto* moment = new QWidget(this);
    auto* ml = new QHBoxLayout(moment);
    ml->setContentsMargins(0, 0, 0, 0);
    ml->addWidget(m_picture, 1);
    ml->addWidget(reasonScroll, 1);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(m_view);
    split->addWidget(moment);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setChildrenCollapsible(false);
    split->setSizes({300, 340});
    m_picture->installEventFilter(this);

    m_why = new QPushButton(tr("Why d&idn't it do it?…"), this);
    m_why->setObjectName(QStringLiteral("historyWhy"));
    m_why->setToolTip(tr("Choose a behaviour and a time: I say which of its conditions were not met then"));
    m_export = new QPushButton(tr("E&xport to CSV…"), this);
    m_export->setObjectName(QStringLiteral("historyExport"));
    m_export->setToolTip(tr("Save the entries listed here as a file a spreadsheet can open"));
    auto* buttons = new FlowLayout;
    buttons->addWidget(m_why);
    buttons->addWidget(m_export);

    auto* l = new QVBoxLayout(this);
    l->addLayout(days);
    l->addLayout(which);
    l->addWidget(m_helpers);
    l->addWidget(split, 1);
    l->addLayout(buttons);

    setTabOrder(m_date, m_before);
    setTabOrder(m_before, m_after);
    setTabOrder(m_after, m_today);
    setTabOrder(m_today, m_behaviour);
    setTabOrder(m_behaviour, m_helpers);
    setTabOrder(m_helpers, m_view);
    setTabOrder(m_view, m_why);
    setTabOrder(m_why, m_export);

    connect(m_before, &QPushButton::clicked, this, [this] { m_date->setDate(m_date->date().addDays(-1)); });
    connect(m_after, &QPushButton::clicked, this, [this] { m_date->setDate(m_date->date().addDays(1)); });
    connect(m_today, &QPushButton::clicked, this, [this] { showDay(m_session.clock().now()); });
    connect(m_date, &QDateEdit::dateChanged, this, &HistoryPanel::onDateChanged);
    connect(m_behaviour, &QComboBox::currentIndexChanged, this,
            [this] { m_model->setBehaviourFilter(m_behaviour->currentData().toInt()); });
    connect(m_helpers, &QCheckBox::toggled, m_model, &HistoryModel::setShowHelpers);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &HistoryPanel::showSelected);
    connect(m_model, &QAbstractItemModel::modelReset, this, &HistoryPanel::showSelected);
    // "I did nothing on this day" goes as soon as the list grows (issue 12, item 8).
    connect(m_model, &QAbstractItemModel::rowsInserted, this, &HistoryPanel::showSelected);
    connect(m_model, &QAbstractItemModel::rowsRemoved, this, &HistoryPanel::showSelected);
    connect(m_why, &QPushButton::clicked, this, [this] { openWhy(); });
    connect(m_export, &QPushButton::clicked, this, &HistoryPanel::exportClicked);
    connect(&session.behaviours(), &BehaviourService::changed, this, &HistoryPanel::fillBehaviours);
    // Showing today, the list follows the clock past midnight.
    connect(&session.history(), &ActionHistory::recorded, this, [this](const HistoryEntry& e) {
        if (m_followToday && e.at >= day() + kDay && dateOf(e.at) == dateOf(m_session.clock().now()))
            showDay(e.at);
    });

    fillBehaviours();
    m_date->blockSignals(true);
    m_date->setDate(dateOf(session.clock().now()));
    m_date->blockSignals(false);
    onDateChanged();
}

Millis HistoryPanel::day() const
{
    return housetime::fromDateTime(m_date->date(), QTime(0, 0));
}

void HistoryPanel::showDay(Millis t)
{
    const QDate d = dateOf(t);
    if (d == m_date->date())
        onDateChanged(); // reload anyway: the clock may have moved on
    else
        m_date->setDate(d);
}

void HistoryPanel::onDateChanged()
{
    m_date->setToolTip(QLocale().toString(m_date->date(), QLocale::LongFormat));
    m_followToday = m_date->date() == dateOf(m_session.clock().now());
    m_model->showDay(day());
}

void HistoryPanel::setBehaviour(int id)
{
    const int i = m_behaviour->findData(id);
    if (i >= 0)
        m_behaviour->setCurrentIndex(i);
}

void HistoryPanel::fillBehaviours()
{
    const int keep = m_behaviour->currentData().toInt();
    m_behaviour->blockSignals(true);
    m_behaviour->clear();
    m_behaviour->addItem(tr("All behaviours"), 0);
    if (auto list = m_session.behaviours().userBehaviours())
        for (const UserBehaviour& ub : *list)
            m_behaviour->addItem(ub.name, ub.id);
    const int i = m_behaviour->findData(keep);
    m_behaviour->setCurrentIndex(i >= 0 ? i : 0);
    m_behaviour->blockSignals(false);
    m_model->setBehaviourFilter(m_behaviour->currentData().toInt());
}

void HistoryPanel::showSelected()
{
    const QModelIndex current = m_view->selectionModel()->currentIndex();
    m_png.clear();
    if (!current.isValid() || current.row() >= m_model->rowCount()) {
        m_reason->setText(m_model->rowCount() == 0
                              ? tr("I did nothing on this day that is listed here.")
                              : tr("Choose a line to see the house at that moment and why."));
        showPicture();
        return;
    }
    const int row = current.row();
    m_reason->setText(m_model->fullReason(row));
    const HistoryEntry& e = m_model->entryAt(row);
    if (e.hasPicture)
        if (auto png = m_session.history().picture(e.id))
            m_png = *png;
    showPicture();
}

void HistoryPanel::showPicture()
{
    QPixmap pixmap;
    if (!m_png.isEmpty() && pixmap.loadFromData(m_png, "PNG")) {
        const QSize room = m_picture->contentsRect().size().boundedTo(pixmap.size());
        m_picture->setPixmap(
            pixmap.scaled(room.expandedTo(QSize(120, 80)), Qt::KeepAspectRatio, Qt::SmoothTransformation));
        return;
    }
    m_picture->setPixmap(QPixmap());
    const QModelIndex current = m_view->selectionModel()->currentIndex();
    m_picture->setText(current.isValid() ? tr("No picture was taken for this moment.") : QString());
}

void HistoryPanel::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    showPicture();
}

bool HistoryPanel::eventFilter(QObject* watched, QEvent* event)
{
    // The picture follows its label's size (the splitter moves it, not the panel).
    if (watched == m_picture && event->type() == QEvent::Resize && !m_png.isEmpty())
        QMetaObject::invokeMethod(this, &HistoryPanel::showPicture, Qt::QueuedConnection);
    return QWidget::eventFilter(watched, event);
}

Status HistoryPanel::exportTo(const QString& path)
{
    QList<HistoryCsvRow> rows;
    rows.reserve(m_model->rowCount());
    for (int r = m_model->rowCount() - 1; r >= 0; --r) { // oldest first, as a diary reads
        const HistoryEntry& e = m_model->entryAt(r);
        rows << HistoryCsvRow{e.at, m_model->taughtName(r), eventWord(e.event), m_model->whatText(r),
                              m_model->whyText(r)};
    }
    const QStringList header{tr("date"), tr("time"), tr("behaviour"), tr("event"), tr("what"), tr("why")};
    return csv::save(path, historyCsv(rows, header));
}

void HistoryPanel::exportClicked()
{
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    const QString suggested = QDir(folder).filePath(
        tr("what-the-robot-did-%1.csv").arg(m_date->date().toString(QStringLiteral("yyyy-MM-dd"))));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export to CSV"), suggested,
                                                      tr("CSV files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    if (Status s = exportTo(path); !s) {
        QMessageBox::warning(this, tr("Could not export"), tr("The list was not saved: %1").arg(s.error()));
        return;
    }
    const int rows = m_model->rowCount();
    const QString where = QDir::toNativeSeparators(path);
    emit message(rows == 1 ? tr("Saved 1 line to %1.").arg(where)
                           : tr("Saved %1 lines to %2.").arg(rows).arg(where));
}

WhyDialog* HistoryPanel::openWhy()
{
    if (!m_whyDialog)
        m_whyDialog = new WhyDialog(m_session, this);
    const QModelIndex current = m_view->selectionModel()->currentIndex();
    int behaviour = m_behaviour->currentData().toInt();
    Millis at = m_session.clock().now();
    if (current.isValid()) {
        const HistoryEntry& e = m_model->entryAt(current.row());
        at = e.at;
        if (e.userBehaviourId)
            behaviour = e.userBehaviourId;
    }
    m_whyDialog->ask(behaviour, at);
    m_whyDialog->show();
    m_whyDialog->raise();
    m_whyDialog->activateWindow();
    return m_whyDialog;
}

} // namespace ts::gui
