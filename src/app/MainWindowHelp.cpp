// MainWindow: File > Open sample (the samples of core/io/Samples.hpp: greyed, with the reason as
// tooltip, when not installed) and the Help menu (About Vesalius, About Qt).
#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>

#include "app/AboutDialog.hpp"
#include "app/MainWindow.hpp"

#include "core/io/Samples.hpp"
#include <QCoreApplication>

namespace ves {

void MainWindow::buildSampleMenu(QMenu* file)
{
    m_sampleMenu = file->addMenu(tr("Open &sample"));
    m_sampleMenu->setObjectName("sampleMenu");
    m_sampleMenu->setToolTipsVisible(true); // the reason a sample is greyed
    for (const SampleInfo& sample : sampleCatalogue()) {
        const std::string name(sample.name);
        QAction* action =
            m_sampleMenu->addAction(QCoreApplication::translate("ves::Samples", std::string(sample.title).c_str()),
                                    this, [this, name] { openSample(name); });
        action->setObjectName(QString::fromStdString("sample-" + name));
        action->setData(QString::fromStdString(name));
    }
    // Installed or removed while the window is open: looked up again whenever the menu opens.
    connect(m_sampleMenu, &QMenu::aboutToShow, this, &MainWindow::refreshSampleMenu);
    refreshSampleMenu();
}

void MainWindow::refreshSampleMenu()
{
    for (QAction* action : m_sampleMenu->actions()) {
        const std::string name = action->data().toString().toStdString();
        const SampleLookup found = locateSample(name, sampleRootsBesideExecutable());
        action->setEnabled(found.spec.has_value());
        if (!found.spec)
            action->setToolTip(QString::fromStdString(found.error));
        else if (found.spec->phantom)
            action->setToolTip(tr("A procedural torso built into Vesalius: skin, muscle, skeleton and the main "
                                  "organs"));
        else
            action->setToolTip(tr("TotalSegmentator's example abdominal CT, 3 mm voxels, with 58 labelled "
                                  "structures (CC BY 4.0; Help > About Vesalius has the attribution)"));
    }
}

void MainWindow::openSample(const std::string& name)
{
    const SampleLookup found = locateSample(name, sampleRootsBesideExecutable());
    if (!found.spec) {
        report(tr("Sample not available"), QString::fromStdString(found.error));
        return;
    }
    openDataset(*found.spec);
}

void MainWindow::buildHelpMenu()
{
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Vesalius"), this, &MainWindow::showAbout);
    about->setObjectName("aboutAction");
    about->setMenuRole(QAction::AboutRole);
    QAction* aboutQt = help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    aboutQt->setObjectName("aboutQtAction");
    aboutQt->setMenuRole(QAction::AboutQtRole);
}

void MainWindow::showAbout()
{
    // Modeless and kept: opening it again raises the one already there.
    auto* dialog = findChild<AboutDialog*>();
    if (dialog == nullptr)
        dialog = new AboutDialog(this);
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
}

} // namespace ves
