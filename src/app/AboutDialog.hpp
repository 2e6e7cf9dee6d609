#pragma once
// Help > About Vesalius: the version (ves::kVersion), what Vesalius is, the sample data with the
// licences it comes under (the phantom is ours; the abdominal CT is CC BY 4.0 with its attribution;
// the TotalSegmentator repository it comes from is Apache-2.0), and the libraries the programs are
// built with, each with its version and licence. "About Qt" is the Help menu's next entry.
#include <QDialog>
#include <QString>

class QTextBrowser;

namespace ves {

// The dialog's text (HTML): every line of it comes from the build (version, library versions), the
// compiled-in attribution texts (core/io/Samples.hpp) or where the sample was found, now.
QString aboutVesaliusHtml();

class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);
    QTextBrowser* textView() const { return m_text; }

private:
    QTextBrowser* m_text = nullptr;
};

} // namespace ves
