#include "gui/main/windowhost.h"

#include "gui/i18n/language.h"
#include "gui/main/mainwindow.h"
#include "gui/session/session.h"
#include "gui/show/showmepanel.h"

#include <QTabWidget>

namespace ts::gui {

WindowHost::WindowHost(Session& session, ShowMe& showMe, Language& language, const QString& voice,
                       QObject* parent)
    : QObject(parent), m_session(session), m_showMe(showMe), m_language(language), m_voice(voice)
{
    connect(&m_language, &Language::changed, this, [this] {
        if (m_window)
            rebuild();
    });
}

WindowHost::~WindowHost()
{
    delete m_window;
}

void WindowHost::build()
{
    m_window = new MainWindow(m_session, m_voice);
    m_window->setAttribute(Qt::WA_DeleteOnClose, false);
    m_window->addPanel(new ShowMePanel(m_showMe), MainWindow::tr("&Show me"));
    m_window->setLanguage(&m_language);
}

void WindowHost::show()
{
    const bool first = !m_window;
    if (first)
        build();
    m_window->show();
    if (first) // once: a window rebuilt for another language does not say it again
        m_window->showStartNotices(m_session.runtime().notices());
}

void WindowHost::rebuild()
{
    MainWindow* old = m_window;
    const QByteArray geometry = old->saveGeometry();
    const QRect place = old->geometry();
    const Qt::WindowStates state = old->windowState();
    const int panel = old->panels()->currentIndex();
    const bool technical = old->technicalView() && old->technicalView()->isVisible();
    const bool speaking = old->speaking();
    const bool visible = old->isVisible();
    build();
    m_window->restoreGeometry(geometry);
    m_window->panels()->setCurrentIndex(panel);
    m_window->setSpeaking(speaking);
    if (technical)
        m_window->setTechnicalVisible(true);
    if (visible)
        m_window->show();
    // The same place and size as before (issue 12, item 10): the new window's own size (and a window
    // manager placing a new window) must not win over what the person had.
    if (!(state & (Qt::WindowMaximized | Qt::WindowFullScreen)) && place.isValid()) {
        m_window->resize(place.size());
        m_window->move(old->pos());
    }
    old->hide();
    old->deleteLater();
    emit rebuilt(m_window);
}

} // namespace ts::gui
