// Fixture for check_includes.py: core including QtGui, once by module path and once as a bare class header.
#include <QtGui/QColor>
#include <QImage>
#include <QString>

#include "util/up.h"
