// Fixture for check_includes.py: a plugin including the application.
#include "app/gui/mainwindow.h"
#include "cube/cube.h"
