#pragma once
// What a name or a sentence typed by a person may hold: limits shared by every place that stores one
// (house files, behaviours, skills, activities, recordings), so the same text is refused everywhere
// with the same plain reason. Text that passes is stored exactly as it was typed.

#include <QString>

namespace ts::plaintext {

/// Longest name of a behaviour, skill, house, room, place or sensor.
constexpr int kMaxName = 100;
/// Longest sentence for the robot to say or a message for a carer.
constexpr int kMaxWords = 500;

/// True when the text holds a character that cannot be shown or said: NUL and other control
/// characters (new lines are allowed only when `newlines`), or a broken surrogate pair.
bool hasUnshowable(const QString& text, bool newlines = false);

/// True when the text holds an invisible character or one that turns the text's direction (a
/// zero-width space, a right-to-left override, other bidi controls and format characters), which
/// would let two different names look the same. Zero-width joiners between two visible characters
/// (emoji families, Persian and Indic words) and the tags of a flag emoji are allowed.
bool hasInvisible(const QString& text);

/// Text a person typed, made safe to quote in a message: characters that cannot be shown become
/// "?", and more than `max` characters are cut with "…".
QString shown(const QString& text, int max = 40);

/// Why a name cannot be used ("the name is empty", "...is too long", "...has a character that cannot be
/// shown", "...has an invisible character"), beginning with `what` ("the name", "the activity's name"); empty
/// when it can.
QString nameProblem(const QString& name, const QString& what, int maxLength = kMaxName);
/// Why words for the robot to say cannot be used; empty when they can.
QString wordsProblem(const QString& words);

} // namespace ts::plaintext
