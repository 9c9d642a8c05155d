#pragma once
// A small house for the planner's tests: the robot house's kitchen, dining room and living room places,
// the objects (the meal too hot for the arm) and the microwave.

#include "core/planning/domain.h"
#include "core/planning/planner.h"

#include <QJsonDocument>

namespace ts::planning::test {

enum Ids {
    kKitchen = 10,
    kDiningRoom = 25,
    kLivingRoom = 2,
    kWorktop = 46,
    kInKitchen = 40,
    kTable = 15,
    kSmallCupboard = 18,
    kSofaArea = 14,
    kSofaSeat = 50,
    kCup = 120,
    kPlate = 121,
    kGlass = 122,
    kPills = 123,
    kPaper = 124,
    kRemote = 125,
    kMeal = 126,
    kMicrowave = 3,
};

inline PlanWorld smallHouse()
{
    PlanWorld w;
    w.places = {{kKitchen, "Kitchen", kKitchen, false, {}},
                {kDiningRoom, "Dining Room", kDiningRoom, true, {}},
                {kLivingRoom, "Living Room", kLivingRoom, true, {}},
                {kWorktop, "Kitchen Worktop", kKitchen, true, {}},
                {kInKitchen, "In the Kitchen", kKitchen, true, {}},
                {kTable, "Dining Room Table", kDiningRoom, true, {}},
                {kSmallCupboard, "Dining Room Small Cupboard", kDiningRoom, true, {}},
                {kSofaArea, "Living Room Sofa Area", kLivingRoom, true, {}},
                {kSofaSeat, "Sofa Seat 0", kLivingRoom, false, {}}};
    w.objects = {{kCup, "cup", true, {}},
                 {kPlate, "plate", true, {}},
                 {kGlass, "glass of water", true, {}},
                 {kPills, "pills box", true, {}},
                 {kPaper, "newspaper", true, {}},
                 {kRemote, "TV remote", true, {}},
                 {kMeal, "meal", false, {}}};
    w.sensors = {{kMicrowave, "Microwave", "On", "Off", {}}};
    w.trayCapacity = 2;
    w.index();
    return w;
}

inline PlanState startState()
{
    PlanState s;
    s.robotPlace = kSofaArea;
    s.personPlace = kSofaSeat;
    s.personRoom = kLivingRoom;
    s.where = {{kCup, kWorktop}, {kPlate, kTable},     {kGlass, kWorktop}, {kPills, kSmallCupboard},
               {kPaper, kTable}, {kRemote, kSofaArea}, {kMeal, kInKitchen}};
    s.sensors = {{kMicrowave, 0}};
    return s;
}

inline QJsonObject json(const char* text)
{
    return QJsonDocument::fromJson(QByteArray(text)).object();
}

} // namespace ts::planning::test
