#include "MainWindow.h"
namespace ib {
MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent) { setWindowTitle(tr("Inbetween Studio")); }
} // namespace ib
