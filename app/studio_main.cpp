// payload-studio: the desktop application.
#include "app/MainWindow.hpp"

#include <QApplication>

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Payload Studio"));
  QApplication::setOrganizationName(QStringLiteral("Payload Studio"));
  payload::app::MainWindow window;
  window.show();
  return QApplication::exec();
}
