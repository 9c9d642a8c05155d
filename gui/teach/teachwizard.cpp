#include "gui/teach/teachwizard.h"

#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/reviewpage.h"
#include "gui/teach/whatpage.h"
#include "gui/teach/whenpage.h"

#include <QAbstractButton>
#include <QAction>
#include <QMessageBox>

namespace ts::gui {

TeachWizard::TeachWizard(Session& session, QWidget* parent) : QWizard(parent), m_session(session)
{
    setObjectName(QStringLiteral("teachWizard"));
    setWindowTitle(tr("Teach me something new"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage, true);
    setOption(QWizard::NoCancelButtonOnLastPage, false);
    m_what = new WhatPage(*this);
    m_when = new WhenPage(*this);
    m_review = new ReviewPage(*this);
    setPage(What, m_what);
    setPage(When, m_when);
    setPage(Review, m_review);
    setStartId(What);
    setButtonText(QWizard::NextButton, tr("&Next"));
    setButtonText(QWizard::BackButton, tr("&Back"));
    setButtonText(QWizard::CancelButton, tr("Cancel"));
    setButtonText(QWizard::FinishButton, tr("&Make me do this from now on"));
    for (auto which :
         {QWizard::NextButton, QWizard::BackButton, QWizard::CancelButton, QWizard::FinishButton}) {
        button(which)->setMinimumHeight(44);
        button(which)->setObjectName(QStringLiteral("wizardButton%1").arg(int(which)));
    }
    button(QWizard::FinishButton)->setProperty("primary", true);
    button(QWizard::NextButton)->setToolTip(tr("Go on to the next question"));
    button(QWizard::BackButton)->setToolTip(tr("Go back and change what you said"));

    auto* undo = m_edit.undoStack()->createUndoAction(this, tr("Undo"));
    undo->setShortcuts({QKeySequence::Undo});
    undo->setShortcutContext(Qt::WindowShortcut);
    addAction(undo);
    auto* redo = m_edit.undoStack()->createRedoAction(this, tr("Redo"));
    redo->setShortcuts({QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence::Redo});
    redo->setShortcutContext(Qt::WindowShortcut);
    addAction(redo);
    // As large as suits the pages, but inside the screen with its title bar (1366x768 is the smallest
    // screen we design for; decisions.md 140): the pages scroll up and down when they need more.
    resize(QSize(1180, 800).boundedTo(style::screenRoom(this) - QSize(16, 40)));
}

void TeachWizard::teachNew()
{
    m_savedId = 0;
    m_edit.reset(Draft{});
    restart();
}

bool TeachWizard::edit(int id)
{
    auto ub = m_session.behaviours().userBehaviour(id);
    if (!ub) {
        QMessageBox::warning(this, windowTitle(), ub.error());
        return false;
    }
    auto draft = Draft::fromSpec(ub->spec, id, m_session.houseIndex());
    if (!draft) {
        QMessageBox::information(this, windowTitle(), draft.error());
        return false;
    }
    m_savedId = 0;
    m_edit.reset(*draft);
    setWindowTitle(tr("Change “%1”").arg(ub->name));
    restart();
    return true;
}

void TeachWizard::setSavedId(int id)
{
    m_savedId = id;
    emit saved(id);
}

void TeachWizard::placePicked(int placeId)
{
    if (currentId() == What)
        m_what->placePicked(placeId);
    else if (currentId() == When)
        m_when->placePicked(placeId);
}

} // namespace ts::gui
