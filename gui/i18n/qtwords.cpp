// Qt's own words that the window shows (the text-field menu, standard buttons, the tab bar's scroll
// buttons, the wizard's commit button), listed here so our translation files carry them too. Debian's
// Qt translations have no Norwegian, and ours are installed after Qt's, so they are found first
// (gui/i18n/language.cpp). Nothing calls this: lupdate reads the marks.
#include <QtGlobal>

namespace ts::gui {
namespace {

[[maybe_unused]] const char* const kQtWords[] = {
    QT_TRANSLATE_NOOP("QLineEdit", "&Undo"),       QT_TRANSLATE_NOOP("QLineEdit", "&Redo"),
    QT_TRANSLATE_NOOP("QLineEdit", "Cu&t"),        QT_TRANSLATE_NOOP("QLineEdit", "&Copy"),
    QT_TRANSLATE_NOOP("QLineEdit", "&Paste"),      QT_TRANSLATE_NOOP("QLineEdit", "Delete"),
    QT_TRANSLATE_NOOP("QLineEdit", "Select All"),  QT_TRANSLATE_NOOP("QPlatformTheme", "OK"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "Cancel"), QT_TRANSLATE_NOOP("QPlatformTheme", "Close"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "&Yes"),   QT_TRANSLATE_NOOP("QPlatformTheme", "&No"),
    QT_TRANSLATE_NOOP("QTabBar", "Scroll Left"),   QT_TRANSLATE_NOOP("QTabBar", "Scroll Right"),
    QT_TRANSLATE_NOOP("QWizard", "Commit"),        QT_TRANSLATE_NOOP("QWizard", "Help"),
};

} // namespace
} // namespace ts::gui
