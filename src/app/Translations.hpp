#pragma once
// The interface languages (issue 17, item 2): English, the language of the sources, and those whose
// translation is embedded under :/i18n (resources/translations/vesalius_<code>.ts, compiled by
// lrelease). The choice is kept in the settings ("interfaceLanguage": a code, or "" for the
// system's language when it has a translation, else English).
#include <QList>
#include <QString>

namespace ves {

struct InterfaceLanguage {
    QString code;       // "en", "sv", "de"
    QString nativeName; // "English", "Svenska", "Deutsch": as the language's speakers name it
};

inline constexpr const char* kInterfaceLanguageKey = "interfaceLanguage";

// English first, then every embedded translation.
QList<InterfaceLanguage> interfaceLanguages();
// The language of `setting` ("" = the system's, QLocale::system()) among interfaceLanguages();
// English when there is no translation for it.
QString resolveInterfaceLanguage(const QString& setting);
// Installs the application's translators for `code` (ours, and Qt's own for its standard dialogs
// when the system has them), replacing those of the language before; "en" removes them. False
// when `code` has no embedded translation (the interface stays as it was).
bool applyInterfaceLanguage(const QString& code);
// The code applied last ("en" before any).
QString currentInterfaceLanguage();

} // namespace ves
