// The moving parts of the picture: the person, the robot with its tray, its planned path and what
// it is doing, its speech bubble, and the clock (see houserenderer.h).
#include "core/clock/clock.h"
#include "core/util/words.h"
#include "sim/houserenderer.h"
#include "sim/simworld.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>
#include <optional>

namespace ts::sim::agents {

namespace {

const QColor kPerson(0xE0, 0x7A, 0x4F);
const QColor kRobotBody(0xF4, 0xF6, 0xF7);
const QColor kRobotDark(0x37, 0x47, 0x4F);
const QColor kTeal(0x1E, 0x9E, 0x8F);

QFont font(double pixels, bool bold = false)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(std::max(9, static_cast<int>(std::lround(pixels))));
    f.setBold(bold);
    return f;
}

void tag(QPainter& p, const QPointF& centreTop, const QString& text, const QFont& f, const QColor& fg,
         const QColor& bg)
{
    const QFontMetricsF fm(f);
    QRectF r(0, 0, fm.horizontalAdvance(text) + 10, fm.height() + 4);
    r.moveCenter(QPointF(centreTop.x(), centreTop.y() + r.height() / 2));
    p.setPen(Qt::NoPen);
    p.setBrush(bg);
    p.drawRoundedRect(r, r.height() / 2, r.height() / 2);
    p.setFont(f);
    p.setPen(fg);
    p.drawText(r, Qt::AlignCenter, text);
}

} // namespace

void paintPath(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    const QList<QPointF> path = w.simRobot().remainingPath();
    if (path.size() < 2)
        return;
    QPolygonF line;
    for (const QPointF& pt : path)
        line << v.toPixel(pt);
    p.setPen(QPen(QColor(kTeal.red(), kTeal.green(), kTeal.blue(), 170), 2.5, Qt::DashLine, Qt::RoundCap,
                  Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
    const QPointF goal = line.last();
    p.setPen(QPen(kTeal, 2));
    p.setBrush(QColor(kTeal.red(), kTeal.green(), kTeal.blue(), 60));
    p.drawEllipse(goal, 7, 7);
    p.drawLine(goal + QPointF(-4, 0), goal + QPointF(4, 0));
    p.drawLine(goal + QPointF(0, -4), goal + QPointF(0, 4));
}

void paintPerson(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    if (!w.options().simulatePerson)
        return; // a real home: where the person is, only its sensors know
    const SimPerson& person = w.person();
    const QPointF c = v.toPixel(person.position());
    const double r = v.toPixels(person.radius());
    p.save();
    p.translate(c);
    const bool lying = person.posture() == SimPerson::Posture::Lying;
    // Shoulders and head, seen from above; lying down stretches along the bed.
    p.rotate(lying ? 0 : -person.heading() * 180 / M_PI);
    p.setPen(QPen(kPerson.darker(140), 1.5));
    p.setBrush(kPerson);
    if (lying)
        p.drawRoundedRect(QRectF(-r * 1.6, -r * 0.7, r * 3.2, r * 1.4), r * 0.6, r * 0.6);
    else
        p.drawEllipse(QRectF(-r * 0.75, -r, r * 1.5, r * 2));
    p.setBrush(QColor(0xF3, 0xD2, 0xB5));
    p.drawEllipse(lying ? QPointF(r * 1.1, 0) : QPointF(r * 0.1, 0), r * 0.48, r * 0.48);
    p.restore();
    QString text = w.house().person.name;
    if (person.posture() == SimPerson::Posture::Sitting || lying)
        text += QStringLiteral(" (%1)").arg(postureName(person.posture()));
    tag(p, c + QPointF(0, r + 3), text, font(std::clamp(v.toPixels(0.14), 10.0, 13.0), true),
        QColor(255, 255, 255), kPerson.darker(125));
}

// The Care-O-bot's light: the original's colours, "off" a dark grey.
QColor lightColour(const QString& name)
{
    if (name == QLatin1String("yellow"))
        return QColor(0xFF, 0xD5, 0x4F);
    if (name == QLatin1String("red"))
        return QColor(0xE5, 0x39, 0x35);
    if (name == QLatin1String("green"))
        return QColor(0x66, 0xBB, 0x6A);
    if (name == QLatin1String("blue"))
        return QColor(0x42, 0xA5, 0xF5);
    if (name == QLatin1String("off"))
        return QColor(0x78, 0x90, 0x9C);
    return QColor(0xCF, 0xD8, 0xDC); // white, as it was drawn before
}

// The face on the robot's screen, drawn in its head: two eyes and a mouth that says basic, happy, sad or
// surprised (the original Care-O-bot 3.6's expressions). The painter is turned with the robot: +x ahead.
void paintFace(QPainter& p, const QString& face, const QPointF& at, double r)
{
    p.save();
    p.translate(at);
    p.rotate(90); // upright when the robot looks up the screen
    p.setPen(QPen(kRobotDark, std::max(1.0, r * 0.12), Qt::SolidLine, Qt::RoundCap));
    p.setBrush(kRobotDark);
    const double e = r * 0.12;
    p.drawEllipse(QPointF(-r * 0.35, -r * 0.25), e, e);
    p.drawEllipse(QPointF(r * 0.35, -r * 0.25), e, e);
    p.setBrush(Qt::NoBrush);
    const QRectF mouth(-r * 0.45, -r * 0.1, r * 0.9, r * 0.6);
    if (face == QLatin1String("happy"))
        p.drawArc(mouth, 200 * 16, 140 * 16);
    else if (face == QLatin1String("sad"))
        p.drawArc(mouth.translated(0, r * 0.35), 20 * 16, 140 * 16);
    else if (face == QLatin1String("surprised"))
        p.drawEllipse(QPointF(0, r * 0.35), r * 0.18, r * 0.22);
    else
        p.drawLine(QPointF(-r * 0.3, r * 0.35), QPointF(r * 0.3, r * 0.35));
    p.restore();
}

void paintRobot(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    const SimRobot& robot = w.simRobot();
    const QPointF c = v.toPixel(robot.position());
    const double r = v.toPixels(robot.radius());
    p.save();
    p.translate(c);
    p.rotate(-robot.heading() * 180 / M_PI); // y points down on screen
    p.setPen(QPen(kRobotDark, 2));
    p.setBrush(kRobotBody);
    p.drawEllipse(QPointF(0, 0), r, r);
    // The head, towards the back, lit in the light's colour; the torso's gesture moves it (forward to
    // look down, back to lean back, to and fro for a nod, sideways for a shake).
    const RobotSignals& sig = robot.signalParts();
    QPointF head(-r * 0.25, 0);
    const double phase = std::sin(sig.gestureProgress() * 2 * M_PI);
    switch (sig.gesture() == Gesture::Home ? sig.posture() : sig.gesture()) {
    case Gesture::LookDown:
        head += QPointF(r * 0.3 * (sig.gesture() == Gesture::Home ? 1.0 : sig.gestureProgress()), 0);
        break;
    case Gesture::LeanBack:
        head -= QPointF(r * 0.25 * (sig.gesture() == Gesture::Home ? 1.0 : sig.gestureProgress()), 0);
        break;
    case Gesture::Nod:
        head += QPointF(r * 0.3 * phase, 0);
        break;
    case Gesture::Shake:
        head += QPointF(0, r * 0.25 * phase);
        break;
    case Gesture::Home:
        break;
    }
    p.setBrush(lightColour(sig.light()));
    p.drawEllipse(head, r * 0.38, r * 0.38);
    paintFace(p, sig.face(), head, r * 0.38);
    QPolygonF nose{QPointF(r * 0.95, 0), QPointF(r * 0.6, -r * 0.22), QPointF(r * 0.6, r * 0.22)};
    p.setBrush(kRobotDark);
    p.drawPolygon(nose);
    // The tray at the front: grows and turns teal as it rises.
    const double level = robot.trayLevel();
    const double tw = r * (0.45 + 0.3 * level), th = r * (0.9 + 0.3 * level);
    const QRectF tray(r * 0.15, -th / 2, tw, th);
    p.setPen(QPen(kRobotDark, 1.5));
    p.setBrush(level > 0.99 ? kTeal : QColor(0xB0, 0xBE, 0xC5));
    p.drawRoundedRect(tray, 3, 3);
    if (robot.trayFull()) {
        p.setBrush(QColor(0x8D, 0x5B, 0x3A));
        p.setPen(QPen(QColor(0xFF, 0xFF, 0xFF), 1.5));
        p.drawEllipse(tray.center(), r * 0.16, r * 0.16);
    }
    p.restore();
    const QFont small = font(std::clamp(v.toPixels(0.14), 10.0, 13.0), true);
    tag(p, c + QPointF(0, r + 3), w.house().robot.name, small, QColor(255, 255, 255), kRobotDark);
    if (robot.moving())
        tag(p, c + QPointF(0, r + 3 + QFontMetricsF(small).height() + 6), robot.activity(),
            font(std::clamp(v.toPixels(0.13), 10.0, 12.0)), QColor(255, 255, 255), kTeal.darker(115));
}

namespace {

struct QuestionLayout
{
    QRectF screen;
    QList<QRectF> lines; ///< the question first, then one per answer
    QStringList texts;
};

// Where the robot's screen and its answers are, for painting and for clicking an answer.
std::optional<QuestionLayout> questionLayout(const SimWorld& w, const ViewTransform& v, const QFont& f)
{
    const std::optional<RobotQuestion> q = w.simRobot().question();
    if (!q)
        return std::nullopt;
    // The robot's screen: the question and its numbered answers, below and to the left of the robot
    // (the speech bubble is above and to the right).
    const QPointF c = v.toPixel(w.simRobot().position());
    const double r = v.toPixels(w.simRobot().radius());
    QuestionLayout out;
    // Without a question, the standing choices the robot offers.
    out.texts << (q->text.isEmpty() ? ts::words::Simulation::tr("On my screen:") : q->text);
    for (int i = 0; i < q->answers.size(); ++i)
        out.texts << QStringLiteral("%1  %2").arg(i + 1).arg(q->answers.at(i).text);
    const QFontMetricsF fm(f);
    const double width = std::min(std::max(200.0, v.toPixels(3.0)), v.viewport().width() - 8);
    // Each answer is a button a finger can hit: at least 44 px high.
    QList<double> heights;
    double height = 12;
    for (int i = 0; i < out.texts.size(); ++i) {
        const QRectF b = fm.boundingRect(QRectF(0, 0, width - 20, 1000), Qt::TextWordWrap, out.texts.at(i));
        heights << (i == 0 ? b.height() : std::max(44.0, b.height() + 12));
        height += heights.last() + 4;
    }
    out.screen = QRectF(c.x() - width - r * 0.4, c.y() + r + 8, width, height);
    if (out.screen.left() < 4)
        out.screen.moveLeft(4);
    if (out.screen.bottom() > v.viewport().height() - 4)
        out.screen.moveBottom(c.y() - r - 8);
    double y = out.screen.top() + 6;
    for (double h : heights) {
        out.lines << QRectF(out.screen.left() + 8, y, width - 16, h);
        y += h + 4;
    }
    return out;
}

QFont questionFont(const ViewTransform& v, bool bold)
{
    return font(std::clamp(v.toPixels(0.15), 11.0, 14.0), bold);
}

} // namespace

int answerAt(const SimWorld& w, const ViewTransform& v, const QPointF& pixel)
{
    const std::optional<QuestionLayout> l = questionLayout(w, v, questionFont(v, false));
    if (!l)
        return 0;
    for (int i = 1; i < l->lines.size(); ++i)
        if (l->lines.at(i).contains(pixel))
            return i;
    return 0;
}

void paintQuestion(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    const QFont f = questionFont(v, false);
    const std::optional<QuestionLayout> l = questionLayout(w, v, f);
    if (!l)
        return;
    p.setPen(QPen(kRobotDark, 1.8));
    p.setBrush(QColor(0x26, 0x32, 0x38, 240));
    p.drawRoundedRect(l->screen, 8, 8);
    for (int i = 0; i < l->lines.size(); ++i) {
        const QRectF at = l->lines.at(i);
        if (i > 0) { // an answer: drawn as a button
            p.setPen(QPen(QColor(0xB2, 0xEB, 0xF2), 1.2));
            p.setBrush(QColor(0x37, 0x47, 0x4F));
            p.drawRoundedRect(at, 6, 6);
        }
        p.setFont(i == 0 ? questionFont(v, true) : f);
        p.setPen(i == 0 ? QColor(0xFF, 0xFF, 0xFF) : QColor(0xE0, 0xF7, 0xFA));
        p.drawText(i == 0 ? at : at.adjusted(8, 0, -8, 0), Qt::TextWordWrap | (i == 0 ? 0 : Qt::AlignVCenter),
                   l->texts.at(i));
    }
}

void paintSpeech(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    const SimRobot& robot = w.simRobot();
    if (!robot.speaking())
        return;
    const QPointF c = v.toPixel(robot.position());
    const double r = v.toPixels(robot.radius());
    const QFont f = font(std::clamp(v.toPixels(0.17), 12.0, 16.0));
    const QFontMetricsF fm(f);
    const double maxWidth = std::max(160.0, v.toPixels(3.2));
    QRectF text = fm.boundingRect(QRectF(0, 0, maxWidth, 1000), Qt::TextWordWrap, robot.speech());
    QRectF bubble = text.adjusted(-10, -8, 10, 8);
    // Above and to the right of the robot, kept inside the picture.
    bubble.moveBottomLeft(QPointF(c.x() + r * 0.4, c.y() - r - 14));
    const QSizeF vp = v.viewport();
    if (bubble.right() > vp.width() - 4)
        bubble.moveRight(vp.width() - 4);
    if (bubble.top() < 4)
        bubble.moveTop(c.y() + r + 40);
    QPainterPath path;
    path.addRoundedRect(bubble, 10, 10);
    const double tailX = std::clamp(c.x() + r * 0.3, bubble.left() + 12, bubble.right() - 24);
    const bool below = bubble.top() > c.y();
    QPolygonF tail = below ? QPolygonF{QPointF(tailX, bubble.top() + 1),
                                       QPointF(tailX + 14, bubble.top() + 1), c + QPointF(r * 0.2, r)}
                           : QPolygonF{QPointF(tailX, bubble.bottom() - 1),
                                       QPointF(tailX + 14, bubble.bottom() - 1), c + QPointF(r * 0.2, -r)};
    QPainterPath tailPath;
    tailPath.addPolygon(tail);
    path = path.united(tailPath);
    p.setPen(QPen(kRobotDark, 1.8));
    p.setBrush(QColor(0xFF, 0xFF, 0xFF, 245));
    p.drawPath(path);
    p.setFont(f);
    p.setPen(QColor(0x21, 0x21, 0x21));
    p.drawText(bubble.adjusted(10, 8, -10, -8), Qt::TextWordWrap, robot.speech());
}

void paintClock(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    Q_UNUSED(v);
    const QDateTime t = w.clock().dateTime();
    const QString day = QLocale().toString(t.date(), QStringLiteral("dddd d MMMM yyyy"));
    const QString time = t.time().toString(QStringLiteral("HH:mm:ss"));
    const QFont big = font(26, true), small = font(13);
    const QFontMetricsF fb(big), fs(small);
    const QRectF panel(10, 8, std::max(fb.horizontalAdvance(time), fs.horizontalAdvance(day)) + 28,
                       fb.height() + fs.height() + 14);
    p.setPen(QPen(QColor(0, 0, 0, 30), 1));
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRoundedRect(panel, 8, 8);
    p.setFont(big);
    p.setPen(QColor(0x33, 0x33, 0x33));
    p.drawText(QRectF(panel.left() + 14, panel.top() + 4, panel.width(), fb.height()),
               Qt::AlignLeft | Qt::AlignVCenter, time);
    p.setFont(small);
    p.setPen(QColor(0x66, 0x66, 0x66));
    p.drawText(QRectF(panel.left() + 14, panel.top() + 6 + fb.height(), panel.width(), fs.height()),
               Qt::AlignLeft | Qt::AlignVCenter, day);
    // The house's name, top right.
    const QFont title = font(15, true);
    p.setFont(title);
    p.setPen(QColor(0x5E, 0x5A, 0x55));
    p.drawText(QRectF(0, 12, v.viewport().width() - 16, 24), Qt::AlignRight | Qt::AlignVCenter,
               w.house().name);
}

} // namespace ts::sim::agents
