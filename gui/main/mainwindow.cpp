#include "gui/main/mainwindow.h"

#include "gui/history/historypanel.h"
#include "gui/history/messagesdialog.h"
#include "gui/house/housewidget.h"
#include "gui/house/questionbar.h"
#include "gui/house/thingspanel.h"
#include "gui/i18n/language.h"
#include "gui/main/behaviourfiles.h"
#include "gui/main/behaviourpanel.h"
#include "gui/main/settingsdialog.h"
#include "gui/main/timecontrols.h"
#include "gui/models/behaviourlistmodel.h"
#include "gui/models/sensortablemodel.h"
#include "gui/models/technicalmodel.h"
#include "gui/session/session.h"
#include "gui/speech/robotvoice.h"
#include "gui/style/style.h"
#include "gui/teach/teachwizard.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QFileDialog>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace ts::gui {

MainWindow::MainWindow(Session& session, const QString& voice, QWidget* parent)
    : QMainWindow(parent), m_session(session)
{
    m_voice = new RobotVoice(session.sensors(), voice, this);
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(session.isRealHome()
                       ? tr("Teach Me – Show Me: %1 (the real house)").arg(session.house().name)
                       : tr("Teach Me – Show Me: %1").arg(session.house().name));

    auto* left = new QWidget(this);
    auto* ll = new QVBoxLayout(left);
    m_time = new TimeControls(session, left);
    m_house = new HouseWidget(session, left);
    m_said = new QLabel(left);
    m_said->setObjectName(QStringLiteral("said"));
    m_said->setWordWrap(true);
    m_said->setTextFormat(Qt::PlainText); // the robot's words are the person's own, shown as typed
    m_said->setText(tr("The robot has not said anything yet."));
    ll->addWidget(m_time);
    // "The robot said" bar: the words, and under them the answers the person can give (a reminder's
    // "OK, I've done it" / "Not now"), the same buttons as on the robot's screen in the house.
    auto* saidBar = new QFrame(left);
    saidBar->setObjectName(QStringLiteral("saidBar"));
    saidBar->setFrameShape(QFrame::StyledPanel);
    auto* sl = new QVBoxLayout(saidBar);
    sl->setContentsMargins(6, 4, 6, 4);
    m_said->setParent(saidBar);
    m_question = new QuestionBar(session, saidBar);
    sl->addWidget(m_said);
    sl->addWidget(m_question);
    // The house and, beside it, its things as a list (keyboard and screen readers).
    auto* houseRow = new QHBoxLayout;
    m_things = new ThingsPanel(session, *m_house, left);
    houseRow->addWidget(m_house, 1);
    houseRow->addWidget(m_things);
    ll->addLayout(houseRow, 1);
    ll->addWidget(saidBar);

    auto* right = new QWidget(this);
    auto* rl = new QVBoxLayout(right);
    m_teach = style::bigButton(tr("Teach me something &new"), right, true);
    m_teach->setObjectName(QStringLiteral("teachMe"));
    m_teach->setMinimumHeight(64);
    QFont f = m_teach->font();
    f.setPointSizeF(f.pointSizeF() * 1.2);
    m_teach->setFont(f);
    m_teach->setToolTip(tr("Teach the robot what to do, and when (Ctrl+N)"));
    m_tabs = new QTabWidget(right);
    m_tabs->setObjectName(QStringLiteral("panels"));
    // Every panel's tab stays in sight ("Show me" was hidden behind scroll arrows): long names
    // are written on two lines instead (keepTabsReadable()).
    m_tabs->setUsesScrollButtons(false);
    m_behaviours = new BehaviourPanel(session, m_tabs);
    m_tabs->addTab(m_behaviours, tr("What I was &taught"));
    m_tabs->addTab(makeHistoryPanel(), tr("What I &did"));
    m_tabs->addTab(makeSensorPanel(), tr("The &house now"));
    rl->addWidget(m_teach);
    rl->addWidget(m_tabs, 1);
    keepTabsReadable();

    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    split->setSizes({880, 720});
    setCentralWidget(split);
    buildMenus();
    // 1600x950 where there is room; a smaller screen (1366x768 is the smallest we design for) is filled.
    resize(QSize(1600, 950).boundedTo(style::screenRoom(this)));
    keepSaidHeight();

    connect(m_teach, &QPushButton::clicked, this, [this] { openTeachMe(); });
    connect(m_behaviours, &BehaviourPanel::editRequested, this, [this](int id) { openTeachMe(id); });
    connect(m_behaviours, &BehaviourPanel::message, this, &MainWindow::showMessage);
    connect(m_time, &TimeControls::message, this, &MainWindow::showMessage);
    connect(m_house, &HouseWidget::message, this, &MainWindow::showMessage);
    connect(m_things, &ThingsPanel::message, this, &MainWindow::showMessage);
    connect(m_question, &QuestionBar::message, this, &MainWindow::showMessage);
    connect(m_voice, &RobotVoice::unavailable, this, &MainWindow::showMessage);
    connect(&session, &Session::notice, this, &MainWindow::showMessage);
    connect(&session, &Session::said, this, [this](const QString& words) {
        m_said->setText(tr("The robot said: “%1” (at %2)")
                            .arg(words, housetime::formatTimeOfDay(m_session.clock().now()).left(5)));
        m_said->setToolTip(m_said->text());
    });
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* exportAction = file->addAction(tr("&Export behaviours…"), this, [this] { exportBehaviours(); });
    exportAction->setObjectName(QStringLiteral("exportBehavioursAction"));
    exportAction->setToolTip(tr("Save the behaviours in a file, to take them to another home"));
    QAction* importAction = file->addAction(tr("&Import behaviours…"), this, [this] { importBehaviours(); });
    importAction->setObjectName(QStringLiteral("importBehavioursAction"));
    importAction->setToolTip(tr("Add the behaviours of a file another home exported"));
    file->addSeparator();
    QAction* settings = file->addAction(tr("&Settings…"), this, [this] { openSettings(); });
    settings->setObjectName(QStringLiteral("settingsAction"));
    settings->setShortcut(QKeySequence(QStringLiteral("Ctrl+,")));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* teach = menuBar()->addMenu(tr("T&each"));
    QAction* teachNew = teach->addAction(tr("Teach me something &new…"), this, [this] { openTeachMe(); });
    teachNew->setShortcut(QKeySequence::New);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* bigger = view->addAction(tr("&Bigger text"), this, [this] { zoomText(1); });
    bigger->setShortcuts({QKeySequence::ZoomIn, QKeySequence(QStringLiteral("Ctrl+="))});
    QAction* smaller = view->addAction(tr("&Smaller text"), this, [this] { zoomText(-1); });
    smaller->setShortcut(QKeySequence::ZoomOut);
    QAction* speak = m_speak = view->addAction(tr("S&peak aloud"));
    speak->setObjectName(QStringLiteral("speakAction"));
    speak->setCheckable(true);
    speak->setChecked(true);
    speak->setToolTip(tr("The robot says its words out loud as well as in the speech bubble"));
    connect(speak, &QAction::toggled, this, [this](bool on) { m_voice->setMuted(!on); });
    QAction* messages = view->addAction(tr("&Messages to carers…"), this, [this] { openMessages(); });
    messages->setObjectName(QStringLiteral("messagesAction"));
    messages->setShortcut(QKeySequence(QStringLiteral("Ctrl+M")));
    view->addSeparator();
    QAction* technical = view->addAction(tr("&Technical details (for installers)"));
    technical->setObjectName(QStringLiteral("technicalAction"));
    technical->setCheckable(true);
    connect(technical, &QAction::toggled, this, &MainWindow::setTechnicalVisible);
}

void MainWindow::exportBehaviours()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export behaviours"), tr("behaviours.json"),
                                                      tr("Behaviours (*.json)"));
    if (path.isEmpty())
        return;
    const BehaviourFiles::Outcome o = BehaviourFiles(m_session).exportTo(path);
    if (o.ok)
        showMessage(o.message);
    else
        QMessageBox::warning(this, tr("Export behaviours"), o.message);
}

void MainWindow::importBehaviours()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import behaviours"), {}, tr("Behaviours (*.json)"));
    if (path.isEmpty())
        return;
    const BehaviourFiles::Outcome o = BehaviourFiles(m_session).importFrom(path);
    if (o.ok)
        showMessage(o.message);
    else
        QMessageBox::warning(this, tr("Import behaviours"), o.message);
}

SettingsDialog* MainWindow::openSettings()
{
    auto* dialog = new SettingsDialog(m_session, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this] { showMessage(tr("Settings saved.")); });
    dialog->open();
    return dialog;
}

MessagesDialog* MainWindow::openMessages()
{
    auto* dialog = new MessagesDialog(m_session, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
    return dialog;
}

void MainWindow::keepSaidHeight()
{
    // Three lines, whatever is said: a long sentence must not take the house's room (decisions.md 123).
    const QMargins m = m_said->contentsMargins();
    m_said->setFixedHeight(3 * m_said->fontMetrics().lineSpacing() + m.top() + m.bottom() + 4);
}

void MainWindow::zoomText(int steps)
{
    const double s = style::zoom(*qApp, steps);
    keepSaidHeight();
    keepTabsReadable();
    showMessage(tr("Text size %1 %").arg(int(s * 100)));
}

QWidget* MainWindow::makeSensorPanel()
{
    auto* view = new QTableView(m_tabs);
    view->setObjectName(QStringLiteral("sensorTable"));
    view->setModel(new SensorTableModel(m_session.sensors(), m_session.house(), view));
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->verticalHeader()->hide();
    view->setAccessibleName(tr("The house now"));
    // The names share the width and wrap; nothing scrolls sideways beside the house.
    view->setWordWrap(true);
    view->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    QHeaderView* header = view->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::Stretch);
    view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return view;
}

QWidget* MainWindow::makeHistoryPanel()
{
    m_history = new HistoryPanel(m_session, m_tabs);
    connect(m_history, &HistoryPanel::message, this, &MainWindow::showMessage);
    return m_history;
}

QWidget* MainWindow::makeTechnicalPanel()
{
    auto* w = new QWidget(this, Qt::Window);
    w->setObjectName(QStringLiteral("technicalPanel"));
    w->setWindowTitle(tr("Technical details: every behaviour I run"));
    // Inside the screen (decisions.md 143): the long columns share the width and wrap, nothing scrolls
    // sideways.
    w->resize(QSize(1400, 760).boundedTo(style::screenRoom(this) - QSize(16, 40)));
    auto* l = new QVBoxLayout(w);
    l->addWidget(style::note(
        tr("Every behaviour I run, as the templates made it. Double-click a priority to "
           "change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per "
           "occasion” so it acts once until its conditions have stopped holding."),
        w));
    auto* view = new QTableView(w);
    view->setObjectName(QStringLiteral("technicalTable"));
    auto* model = new TechnicalModel(m_session.behaviours(), m_session.houseIndex(), view);
    view->setModel(model);
    view->setWordWrap(true);
    view->verticalHeader()->hide();
    view->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    QHeaderView* header = view->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    for (int c : {TechnicalModel::Name, TechnicalModel::Preconditions, TechnicalModel::Actions})
        header->setSectionResizeMode(c, QHeaderView::Stretch);
    view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    l->addWidget(view, 1);
    return w;
}

void MainWindow::setTechnicalVisible(bool on)
{
    // A window of its own: the table is wide, and it stays out of the carer's way.
    if (on && !m_technical)
        m_technical = makeTechnicalPanel();
    if (m_technical)
        m_technical->setVisible(on);
}

bool MainWindow::speaking() const
{
    return m_speak->isChecked();
}

void MainWindow::setSpeaking(bool on)
{
    m_speak->setChecked(on);
}

void MainWindow::setLanguage(Language* language)
{
    QMenu* menu = menuBar()->addMenu(tr("&Language"));
    menu->setObjectName(QStringLiteral("languageMenu"));
    auto* group = new QActionGroup(menu);
    for (const LanguageInfo& l : Language::available()) {
        QAction* a = menu->addAction(l.nativeName);
        a->setObjectName(QStringLiteral("language_") + l.code);
        a->setCheckable(true);
        a->setChecked(l.code == language->current());
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, language, code = l.code, group] {
            if (m_wizard && m_wizard->isVisible()) {
                for (QAction* other : group->actions())
                    other->setChecked(other->objectName() ==
                                      QStringLiteral("language_") + language->current());
                showMessage(tr("Please finish or cancel Teach Me first, then choose the language."));
                return;
            }
            if (Status s = language->set(code, true); !s)
                showMessage(s.error());
        });
    }
}

int MainWindow::addPanel(QWidget* panel, const QString& title)
{
    const int i = m_tabs->addTab(panel, title);
    keepTabsReadable();
    return i;
}

void MainWindow::keepTabsReadable()
{
    // The right side is never narrower than its tabs' whole names (German and Dutch ones are long):
    // the house on the left scales, a cut name ("Was ich gel…") would have to be guessed. Nor narrower
    // than what its layout needs whole (the big button's words, the panel's buttons). Where the whole
    // names do not fit beside the house on the screen, each is written on two lines (decisions.md 142).
    QWidget* right = m_tabs->parentWidget();
    QTabBar* bar = m_tabs->tabBar();
    for (int i = 0; i < bar->count(); ++i)
        if (!bar->tabData(i).isValid())
            bar->setTabData(i, bar->tabText(i)); // the whole name, as given
    const QMargins margins = right->layout()->contentsMargins();
    const int room =
        style::screenRoom(this).width() - m_house->parentWidget()->minimumSizeHint().width() - 48;
    auto needFor = [&](bool twoLines) {
        for (int i = 0; i < bar->count(); ++i) {
            const QString whole = bar->tabData(i).toString();
            bar->setTabText(i, twoLines ? style::onTwoLines(whole) : whole);
        }
        return std::max(bar->sizeHint().width() + margins.left() + margins.right() + 8,
                        right->layout()->minimumSize().width());
    };
    // Never elided: the style shortens a name on two lines as if it were one ("What I w…"), and the
    // right side is given the room the names need wherever the screen has it.
    bar->setElideMode(Qt::ElideNone);
    int need = needFor(false);
    const bool twoLines = need > room;
    // QTabBar makes a tab one line high whatever its name holds: two lines need the height said.
    const int pad = bar->style()->pixelMetric(QStyle::PM_TabBarTabVSpace, nullptr, bar);
    bar->setStyleSheet(twoLines ? QStringLiteral("QTabBar::tab { min-height: %1px; }")
                                      .arg(2 * bar->fontMetrics().lineSpacing() + pad)
                                : QString());
    if (twoLines)
        need = needFor(true);
    right->setMinimumWidth(std::max(std::min(need, room), 0));
}

void MainWindow::showPanel(QWidget* panel)
{
    m_tabs->setCurrentWidget(panel);
}

void MainWindow::showMessage(const QString& text)
{
    statusBar()->showMessage(text, 8000);
}

QMessageBox* MainWindow::showStartNotices(const QStringList& notices)
{
    if (notices.isEmpty())
        return nullptr;
    // At most a few, so that a folder of bad planning files cannot make a box taller than the screen.
    constexpr qsizetype kShown = 4;
    QStringList shown = notices.mid(0, kShown);
    if (notices.size() > kShown)
        shown << tr("… and %n more (teachshow simulate lists them all).", nullptr,
                    static_cast<int>(notices.size() - kShown));
    // Plain text: a notice quotes file names and a technician's words, which are shown as written.
    auto* box = new QMessageBox(QMessageBox::Information, tr("When the house started"),
                                tr("The house has started. Please note:") + QStringLiteral("\n\n") +
                                    shown.join(QStringLiteral("\n\n")),
                                QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("startNotices"));
    box->setTextFormat(Qt::PlainText);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::NonModal); // the house runs and the window answers meanwhile
    box->show();
    return box;
}

TeachWizard* MainWindow::openTeachMe(int id)
{
    // Every teaching starts fresh (issue 12, item 4): a new wizard, so nothing of the last behaviour
    // (its timing, "remind again", place) is carried over; only where the wizard stood is kept.
    QRect geometry;
    if (m_wizard) {
        geometry = m_wizard->geometry();
        delete m_wizard;
        m_wizard = nullptr;
    }
    {
        m_wizard = new TeachWizard(m_session, this);
        if (geometry.isValid())
            m_wizard->setGeometry(geometry);
        m_wizard->setWindowFlag(Qt::Window);
        m_wizard->setModal(false);
        connect(m_wizard, &TeachWizard::placeWanted, this, [this](bool forRobot) {
            m_house->pickPlace(forRobot);
            m_house->setFocus();
            showMessage(tr("Click the place on the house."));
        });
        connect(m_house, &HouseWidget::placePicked, m_wizard, [this](int place) {
            m_wizard->placePicked(place);
            m_wizard->raise();
            m_wizard->activateWindow();
        });
        connect(m_wizard, &TeachWizard::saved, this, [this](int savedId) {
            m_behaviours->model()->refresh();
            m_behaviours->select(savedId);
            m_tabs->setCurrentWidget(m_behaviours);
            showMessage(tr("I will do this from now on."));
        });
    }
    if (id > 0) {
        if (!m_wizard->edit(id))
            return nullptr;
    } else {
        m_wizard->setWindowTitle(tr("Teach me something new"));
        m_wizard->teachNew();
    }
    m_wizard->show();
    m_wizard->raise();
    return m_wizard;
}

} // namespace ts::gui
