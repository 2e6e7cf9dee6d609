#pragma once
// File > Open data set: a CT (file, DICOM folder or TotalSegmentator folder), an optional label
// map (file or folder of masks) and optional names (anatomy XML or class list). What lies next to
// the CT is filled in as soon as the CT is entered (core/io/DatasetCompanions.hpp).
#include <QDialog>

#include "core/io/Dataset.hpp"

class QFormLayout;
class QLineEdit;

namespace ves {

class OpenDatasetDialog : public QDialog {
    Q_OBJECT
public:
    explicit OpenDatasetDialog(QWidget* parent = nullptr);

    // False when no CT was given.
    bool hasCt() const;
    // The data set as entered: the CT's companions, then the fields as the user left them.
    DatasetSpec spec() const;

private:
    QLineEdit* addPathRow(QFormLayout* form, const QString& label, const QString& toolTip, bool folderToo,
                          const QString& filter);
    void fillCompanions();

    QLineEdit* m_ct = nullptr;
    QLineEdit* m_labels = nullptr;
    QLineEdit* m_names = nullptr;
};

} // namespace ves
