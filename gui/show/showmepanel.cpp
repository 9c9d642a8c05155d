#include "gui/show/showmepanel.h"

#include "gui/session/session.h"
#include "gui/show/recordinglistmodel.h"
#include "gui/show/rulesdialog.h"
#include "gui/show/showme.h"
#include "gui/show/testview.h"
#include "gui/style/style.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace ts::gui {

namespace {
QString moments(int n)
{
    return n == 1 ? QCoreApplication::translate("ts::gui::ShowMePanel", "1 moment")
                  : QCoreApplication::translate("ts::gui::ShowMePanel", "%1 moments").arg(n);
}

QString clockText(Millis d)
{
    const qint64 s = d / kSecond;
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}
} // namespace

ShowMePanel::ShowMePanel(ShowMe& showMe, QWidget* parent) : QWidget(parent), m_showMe(showMe)
{
    setObjectName(QStringLiteral("showMePanel"));
    confirm = [this](const QString& question) {
        return QMessageBox::question(this, tr("Show me"), question, QMessageBox::Yes | QMessageBox::No,
                                     QMessageBox::No) == QMessageBox::Yes;
    };
    askName = [this](const QString& current) {
        return QInputDialog::getText(this, tr("Rename"), tr("What should this activity be called?"),
                                     QLineEdit::Normal, current);
    };
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    m_pages = new QStackedWidget(this);
    // The recording part scrolls; Learn it, Read the rules and Test me stay in sight below it, at any
    // text size (decision 164).
    auto* showPage = new QWidget(m_pages);
    auto* sl = new QVBoxLayout(showPage);
    sl->setContentsMargins(0, 0, 0, 0);
    m_scroll = new QScrollArea(showPage);
    m_scroll->setObjectName(QStringLiteral("showScroll"));
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_scroll->setWidget(makeShowPage());
    sl->addWidget(m_scroll, 1);
    sl->addWidget(makeFooter(showPage));
    m_pages->addWidget(showPage);
    m_test = new TestView(showMe, m_pages);
    m_pages->addWidget(m_test);
    l->addWidget(m_pages);

    connect(m_test, &TestView::backRequested, this, &ShowMePanel::showRecording);
    connect(&showMe, &ShowMe::recordingStateChanged, this, &ShowMePanel::updateState);
    connect(&showMe, &ShowMe::recordingsChanged, this, &ShowMePanel::updateState);
    connect(&showMe.session(), &Session::advanced, this, &ShowMePanel::updateLevels);
    connect(&showMe, &ShowMe::learningProgress, this, [this](double done, const QString& name) {
        m_progress->setValue(qRound(done * 100));
        if (!name.isEmpty())
            m_progress->setFormat(tr("Learning “%1”… %p %").arg(name));
        else if (m_showMe.isLearning()) // the check after learning
            m_progress->setFormat(tr("Checking what I learnt on what you showed me… %p %"));
        if (m_progress->isHidden() && m_showMe.isLearning())
            updateState();
    });
    connect(&showMe, &ShowMe::learningFinished, this, [this](bool ok, const QString& text) {
        updateState();
        if (ok)
            say(text);
        else
            refuse(text);
        updateCheck();
        if (ok && !m_checkLabel->isHidden())
            m_scroll->ensureWidgetVisible(m_checkLabel);
    });
    connect(&showMe, &ShowMe::recordingsChanged, this, &ShowMePanel::updateCheck);
    updateState();
    updateCheck();
}

void ShowMePanel::updateCheck()
{
    const QStringList words = m_showMe.selfCheckWords();
    m_checkLabel->setVisible(!words.isEmpty());
    if (words.isEmpty())
        return m_checkLabel->clear();
    const QString intro =
        tr("How well I recognise what you showed me (I checked each demonstration with what I "
           "learnt from the others):");
    m_checkLabel->setText(intro + QStringLiteral("\n• ") + words.join(QStringLiteral("\n• ")));
}

QWidget* ShowMePanel::makeShowPage()
{
    auto* page = new QWidget;
    auto* l = new QVBoxLayout(page);
    l->addWidget(style::heading(tr("Show me what you do"), page));
    l->addWidget(
        style::note(tr("Type what you are doing, press the green button and do it in the house (switch "
                       "things on and off, move the person). Press the red button when you have finished."),
                    page));
    m_nameLabel = new QLabel(tr("What are you &doing?"), page);
    m_name = new QLineEdit(page);
    m_name->setObjectName(QStringLiteral("activityName"));
    m_name->setPlaceholderText(tr("for example: Preparing food"));
    m_name->setToolTip(tr("A few words for what you are doing, such as “Preparing food” or “Watching TV”"));
    m_nameLabel->setBuddy(m_name);
    l->addWidget(m_nameLabel);
    l->addWidget(m_name);

    m_now = new QLabel(page);
    m_now->setObjectName(QStringLiteral("nowShowing"));
    m_now->setWordWrap(true);
    m_now->setTextFormat(Qt::PlainText);
    QFont nowFont = m_now->font();
    nowFont.setBold(true);
    m_now->setFont(nowFont);
    l->addWidget(m_now);
    m_start = style::bigButton(tr("Start showin&g me"), page, true);
    m_start->setObjectName(QStringLiteral("startButton"));
    m_start->setMinimumHeight(64);
    m_finish = style::bigButton(tr("I have &finished"), page);
    m_finish->setObjectName(QStringLiteral("finishButton"));
    m_finish->setMinimumHeight(64);
    m_finish->setStyleSheet(
        QStringLiteral("QPushButton { background: #b3261e; color: white; font-weight: bold;"
                       " border: 2px solid #6b0f0a; border-radius: 6px; padding: 6px 18px; }"
                       "QPushButton:focus { border: 3px solid #ffbf00; }"));
    m_finish->setToolTip(tr("Press this when you have finished what you are showing me"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_start, 1);
    buttons->addWidget(m_finish, 1);
    l->addLayout(buttons);

    m_levels = new QTreeWidget(page);
    m_levels->setObjectName(QStringLiteral("levels"));
    m_levels->setColumnCount(2);
    m_levels->setHeaderLabels({tr("What you are showing me"), tr("For")});
    m_levels->header()->setStretchLastSection(false);
    m_levels->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_levels->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_levels->setRootIsDecorated(false);
    m_levels->setItemsExpandable(false);
    m_levels->setIndentation(28);
    m_levels->setMaximumHeight(170);
    m_levels->setFocusPolicy(Qt::NoFocus);
    m_levels->setAccessibleName(tr("What you are showing me now"));
    l->addWidget(m_levels);
    m_status = style::note(QString(), page);
    m_status->setObjectName(QStringLiteral("recordingStatus"));
    l->addWidget(m_status);

    m_negative = style::bigButton(tr("Record what I am &NOT doing"), page);
    m_negative->setObjectName(QStringLiteral("negativeButton"));
    m_negative->setToolTip(
        tr("Do other things in the house (none of your activities), so I can tell them apart"));
    l->addWidget(m_negative);
    m_problem = style::problemLabel(page);
    m_message = style::note(QString(), page);
    m_message->setObjectName(QStringLiteral("message"));
    m_message->hide();
    l->addWidget(m_problem);
    l->addWidget(m_message);
    m_checkLabel = style::note(QString(), page);
    m_checkLabel->setObjectName(QStringLiteral("selfCheck"));
    m_checkLabel->setTextFormat(Qt::PlainText);
    m_checkLabel->hide();
    l->addWidget(m_checkLabel);

    l->addSpacing(12);
    l->addWidget(style::heading(tr("What you have shown me"), page));
    m_list = new QListView(page);
    m_list->setObjectName(QStringLiteral("recordingList"));
    m_model = new RecordingListModel(m_showMe, m_list);
    m_list->setModel(m_model);
    m_list->setMinimumHeight(150);
    m_list->setAccessibleName(tr("Recordings"));
    l->addWidget(m_list);
    auto* listButtons = new QHBoxLayout;
    m_more = style::bigButton(tr("Show me m&ore of this"), page);
    m_more->setObjectName(QStringLiteral("moreButton"));
    m_more->setToolTip(tr("Record the chosen activity once more, so I learn it better"));
    m_rename = style::bigButton(tr("&Rename…"), page);
    m_rename->setObjectName(QStringLiteral("renameButton"));
    m_rename->setToolTip(tr("Give the chosen activity another name"));
    m_delete = style::bigButton(tr("De&lete…"), page);
    m_delete->setObjectName(QStringLiteral("deleteButton"));
    m_delete->setToolTip(tr("Delete the chosen recording"));
    l->addWidget(m_more);
    listButtons->addWidget(m_rename);
    listButtons->addWidget(m_delete);
    l->addLayout(listButtons);

    l->addStretch(1);

    connect(m_name, &QLineEdit::returnPressed, this, &ShowMePanel::startOrNest);
    connect(m_start, &QPushButton::clicked, this, &ShowMePanel::startOrNest);
    connect(m_finish, &QPushButton::clicked, this, &ShowMePanel::finish);
    connect(m_negative, &QPushButton::clicked, this, &ShowMePanel::recordNegative);
    connect(m_more, &QPushButton::clicked, this, &ShowMePanel::showMore);
    connect(m_rename, &QPushButton::clicked, this, &ShowMePanel::renameSelected);
    connect(m_delete, &QPushButton::clicked, this, &ShowMePanel::deleteSelected);
    connect(m_list->selectionModel(), &QItemSelectionModel::currentChanged, this, &ShowMePanel::updateState);
    return page;
}

QWidget* ShowMePanel::makeFooter(QWidget* parent)
{
    auto* footer = new QWidget(parent);
    footer->setObjectName(QStringLiteral("showFooter"));
    auto* l = new QVBoxLayout(footer);
    auto* learnRow = new QHBoxLayout;
    m_learn = style::bigButton(tr("Le&arn it"), footer, true);
    m_learn->setObjectName(QStringLiteral("learnButton"));
    m_learn->setToolTip(tr("Learn every activity you have shown me"));
    m_rules = style::bigButton(tr("Read the r&ules"), footer);
    m_rules->setObjectName(QStringLiteral("rulesButton"));
    m_rules->setToolTip(tr("See, in words, how I recognise each activity"));
    m_testButton = style::bigButton(tr("Test &me"), footer, true);
    m_testButton->setObjectName(QStringLiteral("testButton"));
    m_testButton->setToolTip(tr("Do an activity again and see whether I recognise it"));
    learnRow->addWidget(m_learn, 1);
    learnRow->addWidget(m_rules, 1);
    l->addLayout(learnRow);
    m_testButton->setMinimumHeight(64);
    l->addWidget(m_testButton);
    auto* progressRow = new QHBoxLayout;
    m_progress = new QProgressBar(footer);
    m_progress->setObjectName(QStringLiteral("learnProgress"));
    m_progress->setRange(0, 100);
    m_progress->setMinimumHeight(style::kMinTarget);
    m_cancel = style::bigButton(tr("Sto&p learning"), footer);
    m_cancel->setObjectName(QStringLiteral("cancelLearning"));
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_cancel);
    l->addLayout(progressRow);
    connect(m_learn, &QPushButton::clicked, this, &ShowMePanel::learn);
    connect(m_rules, &QPushButton::clicked, this, &ShowMePanel::openRules);
    connect(m_testButton, &QPushButton::clicked, this, &ShowMePanel::showTest);
    connect(m_cancel, &QPushButton::clicked, this, [this] { m_showMe.cancelLearning(); });
    return footer;
}

bool ShowMePanel::isTesting() const
{
    return m_pages->currentWidget() == m_test;
}

void ShowMePanel::showTest()
{
    m_test->rebuild();
    m_pages->setCurrentWidget(m_test);
}

void ShowMePanel::showRecording()
{
    m_pages->setCurrentIndex(0);
}

QString ShowMePanel::problem() const
{
    return m_problem->isHidden() ? QString() : m_problem->text();
}

QString ShowMePanel::message() const
{
    return m_message->text();
}

void ShowMePanel::say(const QString& text)
{
    style::showProblem(m_problem, {});
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

void ShowMePanel::refuse(const QString& text)
{
    m_message->hide();
    style::showProblem(m_problem, text);
}

QString ShowMePanel::nameProblem(const QString& raw, bool nest) const
{
    const QString name = raw.trimmed();
    if (name.isEmpty())
        return nest
                   ? tr("Please type what you are doing inside “%1” first, for example “Making a hot drink”.")
                         .arg(m_showMe.activities().find(m_showMe.recorder().labels().back())->name)
                   : tr("Please type what you are doing first, for example “Preparing food”.");
    if (name.size() > kMaxName)
        return tr("That name is too long (%1 letters). Please use a few words, at most %2 letters.")
            .arg(name.size())
            .arg(kMaxName);
    if (nest) {
        if (m_showMe.recorder().labels().size() >= learn::kMaxActivityDepth)
            return tr(
                "You are already showing me three activities inside each other, which is as deep as I can "
                "go. Press “I have finished” first.");
        return {};
    }
    if (const auto existing = m_showMe.activities().findByName(name))
        return tr("You have already shown me “%1”. To show me more of it, choose one of its recordings below "
                  "and "
                  "press “Show me more of this”; or type another name.")
            .arg(existing->name);
    return {};
}

void ShowMePanel::startOrNest()
{
    if (m_showMe.isLearning())
        return;
    learn::Recorder& r = m_showMe.recorder();
    const bool nest = r.isRecording();
    if (nest && r.labels().isEmpty())
        return refuse(tr("You are recording what you are NOT doing; press “I have finished” first."));
    if (const QString why = nameProblem(m_name->text(), nest); !why.isEmpty())
        return refuse(why);
    const QString name = m_name->text().trimmed();
    if (nest) {
        if (Status s = m_showMe.nest(name); !s)
            return refuse(s.error());
        say(tr("Do it in the house now. Press the red button when it is done."));
    } else {
        if (auto s = m_showMe.start(name); !s)
            return refuse(s.error());
        say(tr("Do it in the house now. Press the red button when it is done."));
    }
    m_name->clear();
}

void ShowMePanel::showMore()
{
    const learn::Recording* rec = m_model->at(selectedRow());
    if (!rec || m_showMe.recorder().isRecording())
        return;
    if (rec->negative) {
        recordNegative();
        return;
    }
    if (auto s = m_showMe.start(rec->name); !s)
        return refuse(s.error());
    say(tr("Do it in the house now. Press the red button when it is done."));
}

void ShowMePanel::finish()
{
    learn::Recorder& r = m_showMe.recorder();
    if (!r.isRecording())
        return;
    const bool last = r.labels().size() <= 1;
    const QString what = r.labels().isEmpty() ? tr("what you are not doing")
                                              : m_showMe.activities().find(r.labels().back())->name;
    const int samples = r.samplesTaken();
    if (Status s = m_showMe.finishLevel(); !s)
        return refuse(s.error());
    if (!last) {
        say(tr("“%1” has finished. Carry on, or press the red button again.").arg(what));
        return;
    }
    say(tr("Thank you: I stored %1 of “%2”.").arg(moments(samples), what));
    if (!m_showMe.recordedActivities().isEmpty())
        learn(); // learning starts by itself; its answer replaces the thank-you
}

void ShowMePanel::recordNegative()
{
    if (m_showMe.recorder().isRecording() || m_showMe.isLearning())
        return;
    if (auto s = m_showMe.startNegative(); !s)
        return refuse(s.error());
    say(tr("Now do other things in the house, none of your activities. Press the red button when you have "
           "finished."));
}

int ShowMePanel::selectedRow() const
{
    const QModelIndex i = m_list->currentIndex();
    return i.isValid() ? i.row() : -1;
}

void ShowMePanel::renameSelected()
{
    const learn::Recording* rec = m_model->at(selectedRow());
    if (!rec || rec->negative)
        return;
    const QString oldName = rec->name;
    const QString typed = askName(oldName);
    if (typed.isNull())
        return;
    if (typed.trimmed().compare(oldName, Qt::CaseInsensitive) == 0 && typed.trimmed() == oldName)
        return;
    if (typed.trimmed().isEmpty())
        return refuse(tr("Please type a name, for example “Preparing food”."));
    if (typed.trimmed().size() > kMaxName)
        return refuse(tr("That name is too long (%1 letters). Please use a few words, at most %2 letters.")
                          .arg(typed.trimmed().size())
                          .arg(kMaxName));
    const auto activity = m_showMe.activities().findByName(oldName);
    if (activity) {
        if (Status s = m_showMe.activities().rename(activity->id, typed); !s)
            return refuse(s.error());
    }
    for (const learn::Recording& other : m_showMe.recorder().recordings())
        if (!other.negative && other.name == oldName)
            if (Status s = m_showMe.recorder().rename(other.id, typed.trimmed()); !s)
                return refuse(s.error());
    m_model->refresh();
    say(tr("“%1” is now called “%2”.").arg(oldName, typed.trimmed()));
}

void ShowMePanel::deleteSelected()
{
    const learn::Recording* rec = m_model->at(selectedRow());
    if (!rec)
        return;
    const int id = rec->id;
    const QString name = rec->negative ? tr("what you are NOT doing") : rec->name;
    if (!confirm(tr("Delete this recording of “%1”? This cannot be undone.").arg(name)))
        return;
    if (Status s = m_showMe.recorder().remove(id); !s)
        return refuse(s.error());
    m_model->refresh();
    say(tr("The recording is deleted. Press “Learn it” to learn again from what is left."));
}

void ShowMePanel::learn()
{
    if (m_showMe.isLearning())
        return;
    m_progress->setValue(0);
    // Its answer, success or the reason it stopped, arrives through learningFinished and is said there.
    const Status started = m_showMe.learnAll();
    Q_UNUSED(started)
}

void ShowMePanel::openRules()
{
    RulesDialog dialog(m_showMe, this);
    dialog.exec();
}

void ShowMePanel::updateState()
{
    const learn::Recorder& r = m_showMe.recorder();
    const bool recording = r.isRecording();
    const bool learning = m_showMe.isLearning();
    const bool nestable = recording && !r.labels().isEmpty();
    const QString inner = nestable ? m_showMe.activities().find(r.labels().back())->name : QString();
    m_nameLabel->setText(nestable ? tr("Doing something as part of it? Type &what:")
                                  : tr("What are you &doing?"));
    m_start->setText(nestable ? tr("Start this &inside it") : tr("Start showin&g me"));
    m_start->setToolTip(nestable ? tr("Start a smaller activity inside “%1” (up to three levels)").arg(inner)
                                 : tr("Start recording what you do in the house"));
    m_name->setPlaceholderText(nestable ? tr("for example: Making a hot drink")
                                        : tr("for example: Preparing food"));
    m_start->setEnabled(!learning && (!recording || nestable));
    m_name->setEnabled(!learning && (!recording || nestable));
    m_finish->setVisible(recording);
    m_finish->setToolTip(
        recording
            ? tr("Press this when “%1” is done").arg(r.labels().isEmpty() ? tr("what I am NOT doing") : inner)
            : QString());
    m_now->setVisible(recording);
    QString now;
    if (recording && !nestable)
        now = tr("I am watching what you do that is NOT one of your activities.");
    else if (recording && r.labels().size() == 1)
        now = tr("I am watching: “%1”.").arg(inner);
    else if (recording)
        now = tr("I am watching: “%1”, inside “%2”.")
                  .arg(inner, m_showMe.activities().find(r.labels()[r.labels().size() - 2])->name);
    m_now->setText(now);
    m_levels->setVisible(recording);
    m_negative->setEnabled(!recording && !learning);
    const learn::Recording* selected = m_model->at(selectedRow());
    m_more->setEnabled(selected && !recording && !learning);
    m_rename->setEnabled(selected && !selected->negative && !learning);
    m_delete->setEnabled(selected && selected->id != r.currentRecording() && !learning);
    m_learn->setEnabled(!recording && !learning);
    m_testButton->setEnabled(!learning);
    m_progress->setVisible(learning);
    m_cancel->setVisible(learning);
    updateLevels();
}

void ShowMePanel::updateLevels()
{
    const learn::Recorder& r = m_showMe.recorder();
    if (!r.isRecording()) {
        m_levels->clear();
        m_status->clear();
        return;
    }
    const Millis now = m_showMe.session().clock().now();
    const QList<Millis>& starts = m_showMe.levelStarts();
    QStringList names;
    if (r.labels().isEmpty())
        names << tr("What I am NOT doing");
    for (int id : r.labels())
        if (auto a = m_showMe.activities().find(id))
            names << a->name;
    if (m_levels->topLevelItemCount() != 1 || m_levels->property("levels").toStringList() != names) {
        m_levels->clear();
        QTreeWidgetItem* parent = nullptr;
        for (const QString& n : names) {
            auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(m_levels);
            item->setText(0, n);
            parent = item;
        }
        m_levels->expandAll();
        m_levels->setProperty("levels", names);
    }
    QTreeWidgetItem* item = m_levels->topLevelItem(0);
    for (qsizetype i = 0; item; ++i) {
        item->setText(1, clockText(now - starts.value(i, now)));
        item = item->childCount() ? item->child(0) : nullptr;
    }
    m_status->setText(tr("Stored so far: %1.").arg(moments(r.samplesTaken())));
}

} // namespace ts::gui
