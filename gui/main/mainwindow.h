#pragma once
// MainWindow: the program's one window. On the left the live house with the clock and its controls
// and a line with what the robot last said; on the right the big "Teach me something new" button
// and the panels: "Things I've been taught", the sensors, and "What I did" (the history). More
// panels (Show Me) are added with addPanel(). A technical view (all generated behaviours, their
// priorities, flags and SQL) is behind View > Technical details.

#include <QMainWindow>

class QAction;
class QLabel;
class QPushButton;
class QTabWidget;
class QTableView;

class QMessageBox;

namespace ts::gui {

class BehaviourPanel;
class HistoryPanel;
class Language;
class MessagesDialog;
class HouseWidget;
class ThingsPanel;
class QuestionBar;
class RobotVoice;
class Session;
class SettingsDialog;
class TeachWizard;
class TimeControls;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// `voice`: the speech engine for the robot's words (empty: the system's; "none": silent).
    explicit MainWindow(Session& session, const QString& voice = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Adds a panel as a tab on the right (Show Me uses this); returns its tab index.
    int addPanel(QWidget* panel, const QString& title);
    void showPanel(QWidget* panel);

    /// Opens Teach Me for a new behaviour, or to change user behaviour `id`.
    TeachWizard* openTeachMe(int id = 0);
    TeachWizard* wizard() const { return m_wizard; }
    Session& session() const { return m_session; }
    /// File > Settings: opens the settings dialog (not modal to the house, closed by OK or Cancel).
    SettingsDialog* openSettings();
    /// View > Messages to carers: what "tell a carer" sent (not modal; follows the house).
    MessagesDialog* openMessages();
    /// File > Export behaviours… and File > Import behaviours… (a file dialog, then BehaviourFiles).
    void exportBehaviours();
    void importBehaviours();
    HouseWidget* house() const { return m_house; }
    BehaviourPanel* behaviourPanel() const { return m_behaviours; }
    HistoryPanel* historyPanel() const { return m_history; }
    TimeControls* timeControls() const { return m_time; }
    QTabWidget* panels() const { return m_tabs; }
    void setTechnicalVisible(bool on);
    /// The technical view's window (null until it was first shown).
    QWidget* technicalView() const { return m_technical; }
    void showMessage(const QString& text);
    /// What the house said as it started (a planning file left out, nothing can be fetched or carried,
    /// its time moved backwards), in a box that leaves the window usable; null when it said nothing.
    QMessageBox* showStartNotices(const QStringList& notices);
    /// Adds the Language menu (the seven languages; the current one ticked). Choosing one while
    /// Teach Me is open is refused with a message: the rebuilt window would lose what was being taught.
    void setLanguage(Language* language);
    bool speaking() const;
    void setSpeaking(bool on);

private:
    void buildMenus();
    QWidget* makeSensorPanel();
    QWidget* makeHistoryPanel();
    QWidget* makeTechnicalPanel();
    void zoomText(int steps);
    void keepTabsReadable();
    void keepSaidHeight();

    Session& m_session;
    HouseWidget* m_house;
    ThingsPanel* m_things = nullptr;
    TimeControls* m_time;
    QLabel* m_said;
    QuestionBar* m_question = nullptr;
    QPushButton* m_teach;
    QTabWidget* m_tabs;
    BehaviourPanel* m_behaviours;
    HistoryPanel* m_history = nullptr;
    QWidget* m_technical = nullptr;
    TeachWizard* m_wizard = nullptr;
    RobotVoice* m_voice = nullptr;
    QAction* m_speak = nullptr;
};

} // namespace ts::gui
