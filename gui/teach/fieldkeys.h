#pragma once
// The wizard's field names (QWizard::registerField / field()), in one place.

namespace ts::gui::field {
inline constexpr char kWords[] = "words"; ///< WHAT: the words to say
inline constexpr char kTime[] = "time";   ///< WHEN: the diary's "at this time" box
inline constexpr char kName[] = "name";   ///< REVIEW: what the behaviour is called
} // namespace ts::gui::field
