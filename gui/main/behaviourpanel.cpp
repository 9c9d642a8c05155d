#include "main/behaviourpanel.h"

#include "models/behaviourlistmodel.h"
#include "session/session.h"
#include "style/style.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace ts::gui {

BehaviourPanel::BehaviourPanel(Session& session, QWidget* parent) : QWidget(parent), m_session(session)
{
    setObjectName(QStringLiteral("behaviourPanel"));
    m_model = new BehaviourListModel(session.behaviours(), this);
    m_view = new QTableView(this);
    m_view->setObjectName(QStringLiteral("behaviourList"));
    m_view->setModel(m_model);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setWordWrap(true);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setSectionResizeMode(BehaviourListModel::On, QHeaderView::ResizeToContents);
    m_view->horizontalHeader()->setSectionResizeMode(BehaviourListModel::Name, QHeaderView::Interactive);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->setColumnWidth(BehaviourListModel::Name, 220);
    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->setAccessibleName(tr("Things I've been taught"));
    m_empty = style::note(tr("I have not been taught anything yet. Press “Teach me something new” to start."), this);

    m_edit = style::bigButton(tr("&Change it"), this);
    m_edit->setObjectName(QStringLiteral("editBehaviour"));
    m_edit->setToolTip(tr("Open the selected behaviour in Teach Me to change it"));
    m_test = style::bigButton(tr("&Test it now"), this);
    m_test->setObjectName(QStringLiteral("testBehaviour"));
    m_test->setToolTip(tr("I do the selected behaviour now, in the house, so you can watch"));
    m_forget = style::bigButton(tr("&Forget it"), this);
    m_forget->setObjectName(QStringLiteral("forgetBehaviour"));
    m_forget->setToolTip(tr("I stop doing the selected behaviour and forget it"));

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_edit);
    buttons->addWidget(m_test);
    buttons->addStretch();
    buttons->addWidget(m_forget);
    auto* l = new QVBoxLayout(this);
    l->addWidget(m_empty);
    l->addWidget(m_view, 1);
    l->addLayout(buttons);

    connect(m_edit, &QPushButton::clicked, this, [this] {
        if (selectedId())
            emit editRequested(selectedId());
    });
    connect(m_view, &QTableView::doubleClicked, this, [this](const QModelIndex& i) {
        if (i.column() != BehaviourListModel::On)
            emit editRequested(m_model->idAt(i.row()));
    });
    connect(m_test, &QPushButton::clicked, this, &BehaviourPanel::testSelected);
    connect(m_forget, &QPushButton::clicked, this, [this] { forgetSelected(true); });
    connect(m_model, &QAbstractItemModel::modelReset, this, &BehaviourPanel::updateButtons);
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this, &BehaviourPanel::updateButtons);
    updateButtons();
}

int BehaviourPanel::selectedId() const
{
    const QModelIndexList rows = m_view->selectionModel()->selectedRows();
    return rows.isEmpty() ? 0 : m_model->idAt(rows.first().row());
}

void BehaviourPanel::select(int id)
{
    const int row = m_model->rowOf(id);
    if (row >= 0)
        m_view->selectRow(row);
}

void BehaviourPanel::updateButtons()
{
    const bool any = selectedId() != 0;
    m_edit->setEnabled(any);
    m_test->setEnabled(any);
    m_forget->setEnabled(any);
    m_empty->setVisible(m_model->rowCount() == 0);
}

bool BehaviourPanel::forgetSelected(bool ask)
{
    const int id = selectedId();
    if (!id)
        return false;
    const QString name = m_model->nameAt(m_model->rowOf(id));
    if (ask && QMessageBox::question(this, tr("Forget it?"),
                                     tr("Shall I forget “%1”? I will stop doing it, and it cannot be "
                                        "brought back.").arg(name),
                                     QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
        return false;
    if (Status s = m_session.behaviours().remove(id); !s) {
        emit message(s.error());
        return false;
    }
    emit message(tr("I have forgotten “%1”.").arg(name));
    return true;
}

bool BehaviourPanel::testSelected()
{
    const int id = selectedId();
    if (!id)
        return false;
    if (Status s = m_session.testNow(id); !s) {
        emit message(s.error());
        return false;
    }
    emit message(tr("Watch the house: I am doing “%1” now.").arg(m_model->nameAt(m_model->rowOf(id))));
    return true;
}

} // namespace ts::gui
