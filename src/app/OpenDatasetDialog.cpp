#include "app/OpenDatasetDialog.hpp"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/io/DatasetCompanions.hpp"

namespace ves {

OpenDatasetDialog::OpenDatasetDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Open data set"));
    auto* form = new QFormLayout;
    const QString volumes = tr("Volumes (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti);;All files (*)");
    // The CT may also be one slice of a DICOM series (its series is read) or a disc's DICOMDIR.
    const QString ctVolumes =
        tr("Volumes (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti *.dcm DICOMDIR);;All files (*)");
    m_ct =
        addPathRow(form, tr("&CT:"),
                   tr("A CT file, a DICOM folder, slice or DICOMDIR, or a TotalSegmentator folder holding ct.nii.gz"),
                   true, ctVolumes);
    m_ct->setObjectName("ctPath");
    m_labels = addPathRow(form, tr("&Label map:"), tr("A label map, or a folder of one-structure masks (optional)"),
                          true, volumes);
    m_labels->setObjectName("labelsPath");
    m_names =
        addPathRow(form, tr("&Names:"), tr("An anatomy description (.xml) or a TotalSegmentator class list (optional)"),
                   false, tr("Descriptions (*.xml *.tsv *.txt);;All files (*)"));
    m_names->setObjectName("namesPath");
    connect(m_ct, &QLineEdit::editingFinished, this, &OpenDatasetDialog::fillCompanions);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
    connect(box, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(box);
    resize(640, sizeHint().height());
}

QLineEdit* OpenDatasetDialog::addPathRow(QFormLayout* form, const QString& label, const QString& toolTip,
                                         bool folderToo, const QString& filter)
{
    auto* edit = new QLineEdit;
    edit->setToolTip(toolTip);
    auto* fileButton = new QPushButton(tr("File..."));
    auto* line = new QHBoxLayout;
    line->addWidget(edit, 1);
    line->addWidget(fileButton);
    connect(fileButton, &QPushButton::clicked, this, [this, edit, filter] {
        const QString path = QFileDialog::getOpenFileName(this, {}, {}, filter);
        if (!path.isEmpty()) {
            edit->setText(path);
            if (edit == m_ct)
                fillCompanions();
        }
    });
    if (folderToo) {
        auto* folderButton = new QPushButton(tr("Folder..."));
        line->addWidget(folderButton);
        connect(folderButton, &QPushButton::clicked, this, [this, edit] {
            const QString path = QFileDialog::getExistingDirectory(this);
            if (!path.isEmpty()) {
                edit->setText(path);
                if (edit == m_ct)
                    fillCompanions();
            }
        });
    }
    // A QLabel with the field as buddy: the mnemonic focuses it, and the "&" is not shown
    // literally (QFormLayout only sets a buddy when the field is a widget, not a layout).
    auto* caption = new QLabel(label);
    caption->setBuddy(edit);
    form->addRow(caption, line);
    return edit;
}

void OpenDatasetDialog::fillCompanions()
{
    const DatasetSpec guess = specWithCompanions(m_ct->text().trimmed().toStdString());
    if (m_labels->text().isEmpty() && !guess.labels.empty())
        m_labels->setText(QString::fromStdString(guess.labels.string()));
    if (m_names->text().isEmpty() && !(guess.anatomy.empty() && guess.classes.empty()))
        m_names->setText(QString::fromStdString((guess.anatomy.empty() ? guess.classes : guess.anatomy).string()));
    if (m_ct->text().trimmed() != QString::fromStdString(guess.ct.string()))
        m_ct->setText(QString::fromStdString(guess.ct.string()));
}

bool OpenDatasetDialog::hasCt() const
{
    return !m_ct->text().trimmed().isEmpty();
}

DatasetSpec OpenDatasetDialog::spec() const
{
    DatasetSpec spec = specWithCompanions(m_ct->text().trimmed().toStdString());
    spec.labels = m_labels->text().trimmed().toStdString();
    spec.anatomy.clear();
    spec.classes.clear();
    const QString names = m_names->text().trimmed();
    if (names.endsWith(".xml", Qt::CaseInsensitive))
        spec.anatomy = names.toStdString();
    else if (!names.isEmpty())
        spec.classes = names.toStdString();
    return spec;
}

} // namespace ves
