#include "app/AboutDialog.hpp"

#include <QDialogButtonBox>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QtGlobal>

#include "core/Version.hpp"
#include "core/io/IoLibraries.hpp"
#include "core/io/Samples.hpp"
#include "core/text/TextLibraries.hpp"

namespace ves {

namespace {

QString fromView(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

// One row of the libraries' table.
QString libraryRow(const ThirdPartyNotice& library)
{
    const QString url = QString::fromStdString(library.url);
    return QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td><a href=\"%4\">%4</a></td></tr>")
        .arg(QString::fromStdString(library.name).toHtmlEscaped(),
             QString::fromStdString(library.version).toHtmlEscaped(),
             QString::fromStdString(library.licence).toHtmlEscaped(), url.toHtmlEscaped());
}

// Where the abdominal CT sample is, or that this installation lacks it.
QString sampleWhereabouts()
{
    const SampleLookup found = locateSample("abdomen-ct", sampleRootsBesideExecutable());
    if (found.spec)
        return AboutDialog::tr("Installed in %1.").arg(QString::fromStdString(found.spec->ct.parent_path().string()));
    return AboutDialog::tr("Not installed with this copy of Vesalius (File &gt; Open sample says where it was "
                           "looked for).");
}

} // namespace

QString aboutVesaliusHtml()
{
    QString html;
    html += QStringLiteral("<h2>Vesalius %1</h2>").arg(fromView(kVersion));
    html += AboutDialog::tr(
        "<p>Illustrative anatomy from segmented CT, for students of anatomy: a real, segmented human body "
        "rendered straight from CT data by a GPU ray caster, with an organ tree grouped by body system, labels "
        "with leader lines, a focus lens, sessions and a quiz. <code>vesalius-render</code> renders the same "
        "images without a window.</p>");

    html += AboutDialog::tr("<h3>Sample data</h3>");
    html += AboutDialog::tr("<p><b>Torso phantom</b> (File &gt; Open sample &gt; Torso phantom)</p>");
    html += QStringLiteral("<pre>%1</pre>").arg(fromView(sampleAttribution("phantom")).toHtmlEscaped());
    html += AboutDialog::tr("<p><b>Abdominal CT (TotalSegmentator)</b> (File &gt; Open sample &gt; Abdominal CT). "
                            "%1</p>")
                .arg(sampleWhereabouts());
    html += QStringLiteral("<pre>%1</pre>").arg(fromView(sampleAttribution("abdomen-ct")).toHtmlEscaped());

    html += AboutDialog::tr("<h3>Libraries</h3><p>Vesalius is built with these libraries, each under its own "
                            "licence (Qt's version is the one running, the others' the one Vesalius was "
                            "compiled against):</p>");
    html += AboutDialog::tr("<table cellspacing=\"0\" cellpadding=\"3\"><tr><th align=\"left\">Library</th>"
                            "<th align=\"left\">Version</th><th align=\"left\">Licence</th>"
                            "<th align=\"left\">Home</th></tr>");
    // Qt: the version running, which the package's dependency may have updated since the build.
    html += libraryRow({"Qt", qVersion(), "LGPL-3.0-only", "https://www.qt.io"});
    for (const ThirdPartyNotice& library : ioLibraryNotices())
        html += libraryRow(library);
    for (const ThirdPartyNotice& library : textLibraryNotices())
        html += libraryRow(library);
    html += libraryRow({"libepoxy", "", "MIT", "https://github.com/anholt/libepoxy"});
    html += QStringLiteral("</table>");
    return html;
}

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent)
{
    setObjectName("aboutDialog");
    setWindowTitle(tr("About Vesalius"));
    m_text = new QTextBrowser;
    m_text->setObjectName("aboutText");
    m_text->setOpenExternalLinks(true);
    m_text->setHtml(aboutVesaliusHtml());
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_text);
    layout->addWidget(buttons);
    resize(760, 640);
}

} // namespace ves
