#include "gui/main/behaviourpanel.h"

#include "core/behaviour/houseindex.h"
#include "gui/models/behaviourlistmodel.h"
#include "gui/session/session.h"
#include "gui/style/style.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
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
    m_view->setAccessibleName(tr("What I was taught"));
    m_empty = style::note(tr("I have not been taught anything yet. Press “Teach me something new” to start."),
                          this);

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
    m_skillsLabel = new QLabel(tr("Only when you tell me (s&kills):"), this);
    m_skills = new QListWidget(this);
    m_skills->setObjectName(QStringLiteral("skillsTaught"));
    m_skills->setAccessibleName(tr("What I do only when you tell me"));
    m_skills->setMaximumHeight(120);
    m_skillsLabel->setBuddy(m_skills);
    m_doNow = style::bigButton(tr("D&o it now"), this);
    m_doNow->setObjectName(QStringLiteral("doSkillNow"));
    m_doNow->setToolTip(tr("I do the selected skill now, in the house, so you can watch"));
    auto* skillRow = new QHBoxLayout;
    skillRow->addWidget(m_skills, 1);
    skillRow->addWidget(m_doNow, 0, Qt::AlignTop);

    auto* l = new QVBoxLayout(this);
    l->addWidget(m_empty);
    l->addWidget(m_view, 1);
    l->addLayout(buttons);
    l->addWidget(m_skillsLabel);
    l->addLayout(skillRow);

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
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &BehaviourPanel::updateButtons);
    connect(m_doNow, &QPushButton::clicked, this, &BehaviourPanel::doSkillNow);
    connect(m_skills, &QListWidget::itemActivated, this, [this] { doSkillNow(); });
    connect(m_skills, &QListWidget::currentRowChanged, this, &BehaviourPanel::updateButtons);
    connect(&session.behaviours(), &BehaviourService::changed, this, &BehaviourPanel::fillSkills);
    fillSkills();
    updateButtons();
}

void BehaviourPanel::fillSkills()
{
    const QListWidgetItem* current = m_skills->currentItem();
    const QString keep = current ? current->data(Qt::UserRole).toString() : QString();
    m_skills->clear();
    const QSet<QString> builtIn = m_session.behaviours().builtInSkillNames();
    if (auto list = m_session.behaviours().skills()) {
        for (const Behaviour& b : *list) {
            // The robot's own skills are not what the person taught. Their "go to <place>" names were
            // made in the language of the day they were installed, so they are known by their start too
            // (as the wizard's list of skills knows them).
            if (builtIn.contains(b.name) || b.name.startsWith(QLatin1String("go "), Qt::CaseInsensitive))
                continue;
            QStringList steps;
            for (const ActionPtr& a : b.actions)
                steps << a->text(m_session.houseIndex());
            auto* item = new QListWidgetItem(tr("%1: %2").arg(b.name, steps.join(tr(", then "))), m_skills);
            item->setData(Qt::UserRole, b.name);
            if (b.name == keep)
                m_skills->setCurrentItem(item);
        }
    }
    const bool any = m_skills->count() > 0;
    m_skillsLabel->setVisible(any);
    m_skills->setVisible(any);
    m_doNow->setVisible(any);
    updateButtons();
}

bool BehaviourPanel::doSkillNow()
{
    QListWidgetItem* item = m_skills->currentItem();
    if (!item) {
        emit message(tr("First choose, in the list, what I should do."));
        return false;
    }
    const QString name = item->data(Qt::UserRole).toString();
    if (Status s = m_session.doSkillNow(name); !s) {
        emit message(s.error());
        return false;
    }
    emit message(tr("Watch the house: I am doing “%1” now.").arg(name));
    return true;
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
    m_doNow->setEnabled(m_skills->currentItem() != nullptr);
    m_empty->setVisible(m_model->rowCount() == 0 && m_skills->count() == 0);
}

bool BehaviourPanel::forgetSelected(bool ask)
{
    const int id = selectedId();
    if (!id)
        return false;
    const QString name = m_model->nameAt(m_model->rowOf(id));
    if (ask && QMessageBox::question(this, tr("Forget it?"),
                                     tr("Shall I forget “%1”? I will stop doing it, and it cannot be "
                                        "brought back.")
                                         .arg(name),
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
