#pragma once
/// \file GuiTestMain.h
/// The main() of the workbench's QtTest executables: a QApplication with the views' OpenGL set
/// up as the workbench sets it up (setupViewGraphics: no multisampling on software OpenGL, as
/// under xvfb-run), settings under the organisation "pvgrid-tests" so a user's saved layout
/// and recent files are never read or changed.

#include <QApplication>
#include <QtTest>

#include "pvgrid/widgets/ViewGraphics.h"

/// Defines main() running the test class `Class`.
#define PVGRID_GUI_TEST_MAIN(Class)                    \
  int main(int argc, char** argv) {                    \
    QApplication app(argc, argv);                      \
    QApplication::setOrganizationName("pvgrid-tests"); \
    pvgrid::widgets::setupViewGraphics();              \
    Class test;                                        \
    return QTest::qExec(&test, argc, argv);            \
  }
