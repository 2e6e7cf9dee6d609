#pragma once
// Screenshots for docs/USER_GUIDE.md, taken from the real window as a student would use it
// (`vesalius --guide-screenshots DIR`, run by scripts/user-guide-images.sh): each step changes
// the window through its public actions, waits for a full-quality frame, and saves the window.
#include <QString>

namespace ves {

class MainWindow;

// Starts the tour; quits the application with 0 when every picture was saved, 1 otherwise.
void runGuideTour(MainWindow& window, const QString& directory);

} // namespace ves
