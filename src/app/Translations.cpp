#include "app/Translations.hpp"

#include <memory>

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace ves {

namespace {

struct Installed {
    QString code = "en";
    std::unique_ptr<QTranslator> ours, qt;
};

Installed& installed()
{
    static Installed state; // lives as long as the application's translators must
    return state;
}

QString qmPath(const QString& code)
{
    return QString(":/i18n/vesalius_%1.qm").arg(code);
}

} // namespace

QList<InterfaceLanguage> interfaceLanguages()
{
    QList<InterfaceLanguage> languages{{"en", "English"}};
    const QStringList files = QDir(":/i18n").entryList({"vesalius_*.qm"}, QDir::Files, QDir::Name);
    for (const QString& file : files) {
        const QString code = file.mid(9, file.size() - 9 - 3); // "vesalius_" .. ".qm"
        const QString native = QLocale(code).nativeLanguageName();
        languages.push_back({code, native.isEmpty() ? code : native.left(1).toUpper() + native.mid(1)});
    }
    return languages;
}

QString resolveInterfaceLanguage(const QString& setting)
{
    const QString wanted = setting.isEmpty() ? QLocale::system().name().left(2) : setting;
    for (const InterfaceLanguage& l : interfaceLanguages())
        if (l.code == wanted)
            return l.code;
    return "en";
}

bool applyInterfaceLanguage(const QString& code)
{
    Installed& state = installed();
    std::unique_ptr<QTranslator> ours, qt;
    if (code != "en") {
        ours = std::make_unique<QTranslator>();
        if (!ours->load(qmPath(code)))
            return false;
        // Qt's own texts (the standard buttons of file dialogs and message boxes), when installed.
        qt = std::make_unique<QTranslator>();
        if (!qt->load("qtbase_" + code, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            qt.reset();
    }
    if (state.ours)
        QCoreApplication::removeTranslator(state.ours.get());
    if (state.qt)
        QCoreApplication::removeTranslator(state.qt.get());
    state.ours = std::move(ours);
    state.qt = std::move(qt);
    if (state.qt)
        QCoreApplication::installTranslator(state.qt.get());
    if (state.ours)
        QCoreApplication::installTranslator(state.ours.get());
    state.code = code;
    return true;
}

QString currentInterfaceLanguage()
{
    return installed().code;
}

} // namespace ves
